// Golden tests of what every polycone command shares: '-' as the standard input, the output
// paths checked before any work, --time-limit, the messages for unknown subcommands and for
// directories given as files, and the scene-wide friction key. Runs the built binary as a
// user would (run_cli.hpp).
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <functional>
#include <regex>
#include <string>
#include <vector>

#include "run_cli.hpp"

namespace polycone {
namespace {

const fs::path kCones = kData / "cones";
const fs::path kGood = kData / "good";
const fs::path kBad = kData / "bad";
const fs::path kScenes = kData.parent_path().parent_path() / "examples" / "scenes";
const fs::path kBadScenes = kData.parent_path() / "cli_analyze" / "bad";

std::string joined(const std::vector<std::string>& args) {
  std::string s = "polycone";
  for (const std::string& a : args) s += " " + a;
  return s;
}

void expect_error(const CliRun& run, int code, const std::string& pattern) {
  expect_one_line_error(run, code);
  EXPECT_TRUE(std::regex_search(run.err, std::regex(pattern)))
      << "stderr:   " << run.err << "expected: " << pattern;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

// A folder of its own for each test (ctest runs tests in parallel), removed at the end.
class CliIo : public testing::Test {
 protected:
  void SetUp() override {
    const std::string name = testing::UnitTest::GetInstance()->current_test_info()->name();
    dir_ = fs::temp_directory_path() /
           ("polycone_test_cli_io_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// ---- '-' is the standard input ----

struct StdinCase {
  std::vector<std::string> args;  // with "-" where the file goes
  fs::path cwd;
  std::string file;  // the file fed to the standard input, in cwd
};

TEST(Stdin, EveryCommandReadsIt) {
  const std::vector<StdinCase> cases = {
      {{"convert", "-"}, kGood, "square.ine"},
      {{"dual", "-"}, kCones, "orthant.ine"},
      {{"dual", "-", "--minimal"}, kCones, "fig5_A1.ine"},
      {{"intersect", "-", "orthant.ine"}, kCones, "square.ine"},
      {{"sum", "orthant.ext", "-"}, kCones, "minus_x.ext"},
      {{"project", "-", "--coords", "0 1"}, kCones, "orthant.ext"},
      {{"info", "-"}, kCones, "fig5_A1.ine"},
      {{"info", "-", "--json"}, kCones, "slab.ext"},
      {{"test", "nonzero", "-"}, kCones, "zero.ine"},
      {{"test", "contains", "-", "--vector", "1 1/2 0"}, kCones, "orthant.ext"},
      {{"test", "subset", "-", "orthant.ine"}, kCones, "fig5_ray.ext"},
      {{"test", "equal", "orthant.ine", "-"}, kCones, "orthant.ext"},
      {{"analyze", "-"}, kScenes, "fig5.json"},
      {{"analyze", "-", "--json"}, kScenes, "antipodal_friction.json"},
      {{"cwc", "-"}, kScenes, "antipodal_friction.json"},
  };
  for (const StdinCase& c : cases) {
    SCOPED_TRACE(joined(c.args) + " < " + c.file);
    std::vector<std::string> with_file = c.args;
    for (std::string& a : with_file) {
      if (a == "-") a = c.file;
    }
    const CliRun expected = run_cli(with_file, c.cwd);
    ASSERT_TRUE(expected.code == 0 || expected.code == 1) << expected.err;
    const CliRun run = run_cli(c.args, c.cwd, "", c.cwd / c.file);
    EXPECT_EQ(run.code, expected.code) << run.err;
    EXPECT_EQ(run.err, "");
    // the same answer; where the output names its input, it says <stdin>
    EXPECT_EQ(run.out, replaced(expected.out, c.file, "<stdin>"));
  }
}

TEST_F(CliIo, PlotReadsStandardInput) {
  const fs::path svg = dir_ / "cone.svg";
  const CliRun run =
      run_cli({"plot", "-", "--svg", svg.string()}, kCones, "", kCones / "orthant.ine");
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(slurp(svg).find("<svg"), std::string::npos);
}

TEST(Stdin, MessagesNameIt) {
  expect_error(run_cli({"convert", "-"}, kBad, "", kBad / "truncated.ine"), 2,
               "^polycone: <stdin>:7: truncated file: row 3 has 2 numbers, expected 3\n$");
  expect_error(run_cli({"info", "-"}, kCones, "", kCones / "polytope.ine"), 2,
               "^polycone: <stdin>: expected a cone \\(homogeneous cdd file");
  expect_error(
      run_cli({"test", "subset", "-", "quadrant2.ine"}, kCones, "", kCones / "orthant.ine"), 2,
      "^polycone: <stdin> is a cone in R\\^3 but quadrant2\\.ine is a cone in R\\^2");
  expect_error(run_cli({"analyze", "-"}, kBadScenes, "", kBadScenes / "duplicate_key.json"), 2,
               "^polycone: <stdin>: line 3, column 16: duplicate key \"point\" \\(first at line 2, "
               "column 16\\)\n$");
  expect_error(run_cli({"cwc", "-"}, kBadScenes, "", kBadScenes / "empty.json"), 2,
               "^polycone: <stdin>: empty file: expected a JSON scene\n$");
}

TEST(Stdin, TwiceIsRefused) {
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{"intersect", "-", "-"},
                                             {"sum", "-", "-"},
                                             {"test", "subset", "-", "-"},
                                             {"test", "equal", "-", "-"}}) {
    SCOPED_TRACE(joined(args));
    expect_error(run_cli(args, kCones, "", kCones / "orthant.ine"), 2,
                 "^polycone: '-' \\(the standard input\\) is given twice: it can be read once");
  }
}

// ---- output paths ----

// The cyclic polytope C(60, 8) in V form: 393,525 facets, about 4 s of work.
void write_cyclic(const fs::path& path, bool homogeneous) {
  std::ofstream out(path);
  out << "V-representation\nbegin\n 60 " << (homogeneous ? 10 : 9) << " integer\n";
  for (int t = 1; t <= 60; ++t) {
    Integer power = 1;
    out << (homogeneous ? " 0 1" : " 1");
    for (int k = 1; k <= 8; ++k) {
      power *= t;
      out << ' ' << power.get_str();
    }
    out << '\n';
  }
  out << "end\n";
}

TEST_F(CliIo, UnwritableSvgFailsBeforeTheReport) {
  // the report used to be printed first, then the run failed on the picture
  const CliRun run =
      run_cli({"analyze", "fig5.json", "--svg", "/nonexistent/dir/fig5.svg"}, kScenes);
  expect_error(run, 2,
               "^polycone: /nonexistent/dir/fig5\\.svg: cannot open for writing: No such file or "
               "directory\n$");
}

TEST_F(CliIo, EveryOutputIsCheckedBeforeAnyWork) {
  const std::string bad = "/nonexistent/dir/out";
  const std::string folder = dir_.string();
  struct Case {
    std::vector<std::string> args;
    fs::path cwd;
  };
  const std::vector<Case> cases = {
      {{"convert", "square.ine", "-o", bad}, kCones},
      {{"dual", "orthant.ine", "-o", bad}, kCones},
      {{"intersect", "orthant.ine", "orthant.ine", "-o", bad}, kCones},
      {{"sum", "orthant.ext", "orthant.ext", "--output", bad}, kCones},
      {{"project", "orthant.ext", "--coords", "0", "-o", bad}, kCones},
      {{"plot", "orthant.ine", "--svg", bad}, kCones},
      {{"analyze", "fig5.json", "-o", bad}, kScenes},
      {{"analyze", "fig5.json", "--json", "--svg", bad}, kScenes},
      {{"cwc", "antipodal_friction.json", "-o", bad}, kScenes},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(joined(c.args));
    expect_error(run_cli(c.args, c.cwd), 2,
                 "^polycone: /nonexistent/dir/out: cannot open for writing: No such file or "
                 "directory\n$");
    std::vector<std::string> to_folder = c.args;
    to_folder.back() = folder;
    expect_error(run_cli(to_folder, c.cwd), 2,
                 "^polycone: .*: cannot open for writing: is a directory\n$");
  }
}

TEST_F(CliIo, OutputCheckComesBeforeALongConversion) {
  // with the check after the conversion, the time limit would stop the run first (exit 3)
  const fs::path input = dir_ / "cyclic.ext";
  write_cyclic(input, false);
  expect_error(
      run_cli({"convert", input.string(), "-o", "/nonexistent/dir/out", "--time-limit", "0.5"},
              dir_),
      2, "cannot open for writing");
}

TEST_F(CliIo, SameFileTwiceIsRefused) {
  fs::create_directory(dir_ / "sub");
  const std::string out = (dir_ / "report.txt").string();
  const std::vector<std::string> other_spellings = {
      out, (dir_ / "sub" / ".." / "report.txt").string(), (dir_ / "." / "report.txt").string()};
  for (const std::string& svg : other_spellings) {
    SCOPED_TRACE(svg);
    expect_error(run_cli({"analyze", "fig5.json", "-o", out, "--svg", svg}, kScenes), 2,
                 "^polycone: -o .* and --svg .* are the same file: the second output would "
                 "overwrite the first; give two paths\n$");
    EXPECT_FALSE(fs::exists(out));
  }
  // a symbolic link to an existing report
  std::ofstream(out) << "keep";
  fs::create_symlink(out, dir_ / "link.svg");
  expect_error(
      run_cli({"analyze", "fig5.json", "-o", out, "--svg", (dir_ / "link.svg").string()}, kScenes),
      2, "are the same file");
  EXPECT_EQ(slurp(out), "keep");
  // the report goes to the standard output, and so would the picture
  expect_error(run_cli({"analyze", "fig5.json", "--svg", "-"}, kScenes), 2,
               "^polycone: the output \\(no -o\\) and --svg - both write to the standard output: "
               "give --svg a file\n$");
  expect_error(run_cli({"analyze", "fig5.json", "-o", "-", "--svg", "-"}, kScenes), 2,
               "^polycone: -o - and --svg - both write to the standard output");
}

TEST_F(CliIo, TwoDifferentOutputsAreWritten) {
  const fs::path report = dir_ / "report.txt", svg = dir_ / "fig5.svg";
  const CliRun run =
      run_cli({"analyze", "fig5.json", "-o", report.string(), "--svg", svg.string()}, kScenes);
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(slurp(report), run_cli({"analyze", "fig5.json"}, kScenes).out);
  EXPECT_NE(slurp(svg).find("<svg"), std::string::npos);
}

TEST_F(CliIo, FailedRunsLeaveNoFileAndKeepOldOnes) {
  const fs::path fresh = dir_ / "fresh.txt", fresh_svg = dir_ / "fresh.svg";
  expect_error(
      run_cli({"analyze", "zero_normal.json", "-o", fresh.string(), "--svg", fresh_svg.string()},
              kBadScenes),
      2, "the normal is zero");
  EXPECT_FALSE(fs::exists(fresh));  // the probe that checked it was removed
  EXPECT_FALSE(fs::exists(fresh_svg));
  const fs::path old = dir_ / "old.ext";
  std::ofstream(old) << "keep";
  expect_error(run_cli({"convert", "truncated.ine", "-o", old.string()}, kBad), 2, "truncated");
  EXPECT_EQ(slurp(old), "keep");  // checked without truncating it
}

TEST(Outputs, DashIsTheStandardOutput) {
  const CliRun plain = run_cli({"convert", "square.ine"});
  const CliRun dash = run_cli({"convert", "square.ine", "-o", "-"});
  ASSERT_EQ(dash.code, 0) << dash.err;
  EXPECT_EQ(dash.out, plain.out);
  EXPECT_FALSE(fs::exists(kGood / "-"));
  const CliRun dual = run_cli({"dual", "orthant.ine", "-o", "-"}, kCones);
  ASSERT_EQ(dual.code, 0) << dual.err;
  EXPECT_EQ(dual.out, run_cli({"dual", "orthant.ine"}, kCones).out);
}

// ---- --time-limit ----

double seconds_of(const std::function<void()>& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

TEST_F(CliIo, TimeLimitStopsALongRunFast) {
  write_cyclic(dir_ / "cyclic.ext", false);
  write_cyclic(dir_ / "cyclic_cone.ext", true);
  const std::string message =
      "^polycone: the conversion ran past the time limit of 0\\.3 s; raise it \\(--time-limit "
      "SECONDS\\) to go on\n$";
  const std::vector<std::vector<std::string>> runs = {
      {"convert", "cyclic.ext", "--time-limit", "0.3"},
      {"convert", "cyclic.ext", "--float", "--time-limit", "0.3"},
      {"--time-limit", "0.3", "convert", "cyclic.ext"},  // before the command too
      {"info", "cyclic_cone.ext", "--time-limit", "0.3"},
      {"dual", "cyclic_cone.ext", "--minimal", "--time-limit", "0.3"},
      {"test", "equal", "cyclic_cone.ext", "cyclic_cone.ext", "--method", "conversion",
       "--time-limit", "0.3"},
  };
  for (const std::vector<std::string>& args : runs) {
    SCOPED_TRACE(joined(args));
    CliRun run;
    const double seconds = seconds_of([&] { run = run_cli(args, dir_); });
    expect_error(run, 3, message);
    EXPECT_LT(seconds, 30.0);  // a guard against a hang, not a timing: 0.3 s plus reading the file
  }
}

TEST(TimeLimit, EveryCommandAcceptsIt) {
  struct Case {
    std::vector<std::string> args;
    fs::path cwd;
  };
  const std::vector<Case> cases = {
      {{"convert", "square.ine"}, kCones},
      {{"dual", "orthant.ine"}, kCones},
      {{"intersect", "orthant.ine", "square.ine"}, kCones},
      {{"sum", "orthant.ext", "slab.ext"}, kCones},
      {{"project", "orthant.ext", "--coords", "0"}, kCones},
      {{"info", "orthant.ext"}, kCones},
      {{"test", "nonzero", "zero.ine"}, kCones},
      {{"test", "contains", "orthant.ext", "--vector", "1 2 3"}, kCones},
      {{"test", "subset", "fig5_ray.ext", "orthant.ine"}, kCones},
      {{"test", "equal", "orthant.ine", "orthant.ext"}, kCones},
      {{"analyze", "fig5.json"}, kScenes},
      {{"cwc", "antipodal_friction.json"}, kScenes},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(joined(c.args));
    const CliRun plain = run_cli(c.args, c.cwd);
    std::vector<std::string> limited = c.args;
    limited.insert(limited.end(), {"--time-limit", "60"});
    const CliRun run = run_cli(limited, c.cwd);
    EXPECT_EQ(run.code, plain.code) << run.err;
    EXPECT_EQ(run.out, plain.out);
  }
  const CliRun help = run_cli({"test", "subset", "--help"});
  EXPECT_NE(help.out.find("--time-limit SECONDS"), std::string::npos) << help.out;
}

TEST(TimeLimit, BadValuesAreUsageErrors) {
  for (const std::string value : {"0", "-1", "abc", "inf", "nan", "1e10", "2s"}) {
    SCOPED_TRACE(value);
    expect_error(run_cli({"convert", "square.ine", "--time-limit", value}), 2,
                 "^polycone: --time-limit: expected a positive number of seconds");
  }
}

// ---- unknown subcommands, directories ----

TEST(Usage, UnknownSubcommandsAreNamed) {
  expect_error(run_cli({"test", "foo", "x.ine"}), 2,
               "^polycone: unknown test 'foo': expected nonzero, contains, subset, equal or "
               "resists \\(polycone test --help\\)\n$");
  expect_error(run_cli({"frobnicate", "x.ine"}), 2,
               "^polycone: unknown command 'frobnicate': expected convert, analyze, dual, "
               "intersect, sum, project, info, test, plot, cwc, contacts, modes, assembly, synth, "
               "quality or batch "
               "\\(polycone --help\\)\n$");
  expect_error(run_cli({"test"}), 2,
               "^polycone: `polycone test` needs a test: nonzero, contains, subset, equal or "
               "resists");
  expect_error(run_cli({}), 2, "^polycone: a command is required: convert, analyze, ");
}

TEST_F(CliIo, DirectoriesAreNamedAsSuch) {
  fs::create_directory(dir_ / "cone.ine");
  fs::create_directory(dir_ / "scene.json");
  const std::string cone_message = "^polycone: cone\\.ine: cannot read: is a directory\n$";
  const std::vector<std::vector<std::string>> cone_runs = {
      {"convert", "cone.ine"},
      {"dual", "cone.ine"},
      {"intersect", "cone.ine", "cone.ine"},
      {"sum", "cone.ine", "cone.ine"},
      {"project", "cone.ine", "--coords", "0"},
      {"info", "cone.ine"},
      {"test", "nonzero", "cone.ine"},
      {"test", "contains", "cone.ine", "--vector", "1"},
      {"test", "subset", "cone.ine", "cone.ine"},
      {"test", "equal", "cone.ine", "cone.ine"},
      {"plot", "cone.ine", "--svg", (dir_ / "x.svg").string()},
  };
  for (const std::vector<std::string>& args : cone_runs) {
    SCOPED_TRACE(joined(args));
    expect_error(run_cli(args, dir_), 2, cone_message);
  }
  for (const std::string command : {"analyze", "cwc"}) {
    SCOPED_TRACE(command);
    expect_error(run_cli({command, "scene.json"}, dir_), 2,
                 "^polycone: scene\\.json: cannot read: is a directory\n$");
  }
}

// ---- numbers past a double ----

TEST_F(CliIo, HugeAndTinyNumbersAreReadExactly) {
  // d = [n; x cross n] with n = (0, 1): [0, 1, x_x], made a primitive integer vector
  const std::string tiny = "0." + std::string(5000, '0') + "1";  // 10^-5001, 5,003 characters
  std::ofstream(dir_ / "huge.json")
      << "{\"polycone\": 1, \"space\": \"planar\", \"contacts\": [{\"point\": [1e400, 0], "
         "\"normal\": [0, 1]}]}";
  std::ofstream(dir_ / "tiny.json") << "{\"polycone\": 1, \"space\": \"planar\", \"contacts\": "
                                       "[{\"point\": [\""
                                    << tiny << "\", 0], \"normal\": [0, 1]}]}";
  const CliRun huge = run_cli({"cwc", "huge.json", "--span"}, dir_);
  ASSERT_EQ(huge.code, 0) << huge.err;
  EXPECT_NE(huge.out.find(" 0 0 1 1" + std::string(400, '0') + "\n"), std::string::npos)
      << huge.out;
  const CliRun small = run_cli({"cwc", "tiny.json", "--span"}, dir_);
  ASSERT_EQ(small.code, 0) << small.err;
  EXPECT_NE(small.out.find(" 0 0 1" + std::string(5001, '0') + " 1\n"), std::string::npos)
      << small.out.substr(0, 200);
}

// ---- "friction" for the whole scene ----

TEST_F(CliIo, SceneFrictionIsEachContactsDefault) {
  const std::string contacts_with =
      "{\"point\": [-1, 0], \"normal\": [-1, \"1/4\"], \"friction\": 0.5},"
      "{\"point\": [1, 0], \"normal\": [1, \"-1/4\"], \"friction\": 0.5}";
  const std::string contacts_without =
      "{\"point\": [-1, 0], \"normal\": [-1, \"1/4\"]},"
      "{\"point\": [1, 0], \"normal\": [1, \"-1/4\"]}";
  std::ofstream(dir_ / "per_contact.json")
      << "{\"polycone\": 1, \"space\": \"planar\", \"contacts\": [" << contacts_with << "]}";
  std::ofstream(dir_ / "scene_wide.json")
      << "{\"polycone\": 1, \"space\": \"planar\", \"friction\": \"1/2\", \"contacts\": ["
      << contacts_without << "]}";
  std::ofstream(dir_ / "frictionless.json")
      << "{\"polycone\": 1, \"space\": \"planar\", \"contacts\": [" << contacts_without << "]}";
  const CliRun per_contact = run_cli({"cwc", "per_contact.json"}, dir_);
  const CliRun scene_wide = run_cli({"cwc", "scene_wide.json"}, dir_);
  const CliRun frictionless = run_cli({"cwc", "frictionless.json"}, dir_);
  ASSERT_EQ(per_contact.code, 0) << per_contact.err;
  ASSERT_EQ(scene_wide.code, 0) << scene_wide.err;
  ASSERT_EQ(frictionless.code, 0) << frictionless.err;
  EXPECT_EQ(scene_wide.out, per_contact.out);
  EXPECT_NE(scene_wide.out, frictionless.out);  // the key is not ignored
  // the report agrees too: force closure with friction (Nguyen's antipodal grasp)
  const CliRun report = run_cli({"analyze", "scene_wide.json", "--json"}, dir_);
  ASSERT_EQ(report.code, 0) << report.err;
  EXPECT_NE(report.out.find("\"force_closure\": true"), std::string::npos) << report.out;
}

}  // namespace
}  // namespace polycone
