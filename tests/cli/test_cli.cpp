// Golden tests of the polycone CLI: runs the built binary as a user would, and checks exit
// codes (CONVENTIONS.md 4), messages and outputs.
//
// The bad inputs and what they must give are listed in bad/expected.tsv, one test each;
// the good inputs are in good/. The helpers that run the binary are in run_cli.hpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "polycone/io/cdd_file.hpp"
#include "run_cli.hpp"

namespace polycone {
namespace {

// ---- bad inputs, from bad/expected.tsv ----

struct BadCase {
  std::string file;
  int code = 0;
  std::string pattern;
};

// Names the case in gtest's output instead of dumping its bytes.
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.file; }

std::vector<BadCase> load_bad_cases() {
  std::ifstream in(kData / "bad" / "expected.tsv");
  std::vector<BadCase> cases;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const std::size_t tab1 = line.find('\t');
    const std::size_t tab2 = line.find('\t', tab1 + 1);
    if (tab1 == std::string::npos || tab2 == std::string::npos) {
      cases.push_back({"malformed table line: " + line, -1, ""});
      continue;
    }
    cases.push_back({line.substr(0, tab1),
                     std::atoi(line.substr(tab1 + 1, tab2 - tab1 - 1).c_str()),
                     line.substr(tab2 + 1)});
  }
  return cases;
}

class BadInput : public testing::TestWithParam<BadCase> {};

TEST_P(BadInput, ExitCodeAndMessage) {
  const BadCase& c = GetParam();
  ASSERT_NE(c.code, -1) << c.file;
  const CliRun run = run_cli({"convert", c.file}, kData / "bad");
  expect_one_line_error(run, c.code);
  std::string message = run.err;
  if (!message.empty() && message.back() == '\n') message.pop_back();
  EXPECT_TRUE(std::regex_search(message, std::regex(c.pattern)))
      << "stderr:   " << message << "\nexpected: " << c.pattern;
}

INSTANTIATE_TEST_SUITE_P(Table, BadInput, testing::ValuesIn(load_bad_cases()),
                         [](const testing::TestParamInfo<BadCase>& param_info) {
                           std::string name = param_info.param.file;
                           for (char& ch : name) {
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           }
                           return name;
                         });

TEST(BadInputTable, IsComplete) { EXPECT_GE(load_bad_cases().size(), 15u); }

TEST(BadInput, FailedRunLeavesNoOutputFile) {
  const fs::path out = fs::temp_directory_path() / "polycone_test_cli_not_written.ext";
  fs::remove(out);
  const CliRun run = run_cli({"convert", "truncated.ine", "-o", out.string()}, kData / "bad");
  expect_one_line_error(run, 2);
  EXPECT_FALSE(fs::exists(out));
}

// ---- good inputs ----

TEST(Convert, SquareGivesItsFourVertices) {
  const CliRun run = run_cli({"convert", "square.ine"});
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(run.err, "");
  const io::CddMatrix v = parse(run.out);
  EXPECT_EQ(v.representation, io::Representation::V);
  EXPECT_TRUE(v.linearity.empty());
  EXPECT_EQ(directions(v),
            (std::set<std::vector<Rational>>{row_of({1, 1, 1}), row_of({1, 1, -1}),
                                             row_of({1, -1, 1}), row_of({1, -1, -1})}));
}

TEST(Convert, CubeGivesItsEightVerticesAndBack) {
  const CliRun run = run_cli({"convert", "cube.ine"});
  ASSERT_EQ(run.code, 0) << run.err;
  const io::CddMatrix v = parse(run.out);
  std::set<std::vector<Rational>> vertices;
  for (const int x : {-1, 1}) {
    for (const int y : {-1, 1}) {
      for (const int z : {-1, 1}) vertices.insert(row_of({1, x, y, z}));
    }
  }
  EXPECT_EQ(directions(v), vertices);

  // V -> H gives exactly the six facets back.
  const fs::path ext = fs::temp_directory_path() / "polycone_test_cli_cube.ext";
  std::ofstream(ext) << run.out;
  const CliRun back = run_cli({"convert", ext.string()});
  fs::remove(ext);
  ASSERT_EQ(back.code, 0) << back.err;
  EXPECT_EQ(directions(parse(back.out)), directions(parse(slurp(kData / "good" / "cube.ine"))));
}

TEST(Convert, ConeBothWays) {
  const io::CddMatrix h = parse(slurp(kData / "good" / "cone.ine"));
  const io::CddMatrix v = parse(slurp(kData / "good" / "cone.ext"));
  const CliRun to_v = run_cli({"convert", "cone.ine"});
  ASSERT_EQ(to_v.code, 0) << to_v.err;
  EXPECT_EQ(directions(parse(to_v.out)), directions(v));
  const CliRun to_h = run_cli({"convert", "cone.ext"});
  ASSERT_EQ(to_h.code, 0) << to_h.err;
  EXPECT_EQ(directions(parse(to_h.out)), directions(h));
}

// lrs's nonnegative (issue 26): the example of the issue is the unit square, as lrs gives it
// (it was one vertex and two rays: the option was dropped).
TEST(Convert, NonnegativeAddsTheRowsXiAtLeastZero) {
  const CliRun run = run_cli({"convert", "nonnegative.ine"});
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(directions(parse(run.out)),
            (std::set<std::vector<Rational>>{row_of({1, 0, 0}), row_of({1, 1, 0}),
                                             row_of({1, 0, 1}), row_of({1, 1, 1})}));
}

// maximize / minimize: the LP solved exactly, written as scdd writes it (known answers; the
// random LPs against scdd_gmp are in tests/scdd/compare_scdd_lp.py).
TEST(Convert, LpsAreSolvedWithTheirCertificates) {
  const CliRun cube = run_cli({"convert", "lp_cube.ine"});
  ASSERT_EQ(cube.code, 0) << cube.err;
  EXPECT_NE(cube.out.find("* LP status: a dual pair (x,y) of optimal solutions found.\nbegin\n"
                          "  primal_solution\n    1 :  1\n    2 :  1\n    3 :  1\n"),
            std::string::npos)
      << cube.out;
  EXPECT_NE(cube.out.find("  optimal_value :  3\nend\n"), std::string::npos) << cube.out;
  const CliRun eq = run_cli({"convert", "lp_equality.ine"});
  ASSERT_EQ(eq.code, 0) << eq.err;
  EXPECT_NE(eq.out.find("  optimal_value :  7/4\n"), std::string::npos) << eq.out;
  const CliRun none = run_cli({"convert", "lp_infeasible.ine"});
  ASSERT_EQ(none.code, 0) << none.err;
  EXPECT_NE(none.out.find("* LP status: LP is inconsistent.\n"), std::string::npos) << none.out;
  const CliRun far = run_cli({"convert", "lp_unbounded.ine"});
  ASSERT_EQ(far.code, 0) << far.err;
  EXPECT_NE(far.out.find("* LP status: LP is dual inconsistent.\n"), std::string::npos) << far.out;
  // the answer goes to -o like a conversion's
  const fs::path out = fs::temp_directory_path() / "polycone_test_cli_lp.lps";
  const CliRun to_file = run_cli({"convert", "lp_cube.ine", "-o", out.string()});
  ASSERT_EQ(to_file.code, 0) << to_file.err;
  EXPECT_EQ(slurp(out), cube.out);
  fs::remove(out);
}

TEST(Convert, LpsRefuseConversionFlagsAndOtherCommands) {
  const CliRun flt = run_cli({"convert", "lp_cube.ine", "--float"});
  expect_one_line_error(flt, 2);
  EXPECT_NE(flt.err.find("lp_cube.ine:12: option `maximize`"), std::string::npos) << flt.err;
  // a cone command would drop the objective: it refuses it, naming the file and the line
  const CliRun dual = run_cli({"dual", "lp_unbounded.ine"});
  expect_one_line_error(dual, 2);
  EXPECT_NE(dual.err.find("lp_unbounded.ine:9: option `maximize` is not supported here"),
            std::string::npos)
      << dual.err;
}

TEST(Convert, FloatGivesRealNumbers) {
  const CliRun run = run_cli({"convert", "cone.ine", "--float"});
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find(" real\n"), std::string::npos) << run.out;
  const io::CddMatrix v = parse(run.out);
  EXPECT_EQ(v.number_type, io::NumberType::real);
  EXPECT_EQ(directions(v), directions(parse(slurp(kData / "good" / "cone.ext"))));
}

TEST(Convert, OutputFile) {
  const fs::path out = fs::temp_directory_path() / "polycone_test_cli_square.ext";
  fs::remove(out);
  const CliRun run = run_cli({"convert", "square.ine", "-o", out.string()});
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(parse(slurp(out)).rows.size(), 4u);
  EXPECT_EQ(slurp(out), run_cli({"convert", "square.ine"}).out);  // deterministic bytes
  fs::remove(out);
}

TEST(Convert, UnwritableOutputIsExitCode2) {
  const CliRun run = run_cli({"convert", "square.ine", "-o", "/nonexistent/dir/out.ext"});
  expect_one_line_error(run, 2);
  EXPECT_NE(run.err.find("/nonexistent/dir/out.ext: cannot open for writing"), std::string::npos)
      << run.err;
}

TEST(Convert, EveryMethodAndThreadCountPrintsTheSameBytes) {
  const CliRun base = run_cli({"convert", "cube.ine"});
  ASSERT_EQ(base.code, 0) << base.err;
  for (const std::vector<std::string>& extra : {std::vector<std::string>{"--method", "dd"},
                                                {"--method", "auto"},
                                                {"--threads", "2"},
                                                {"--method", "dd", "--threads", "3"},
                                                {"--method", "rs"}}) {
    std::vector<std::string> args = {"convert", "cube.ine"};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliRun run = run_cli(args);
    EXPECT_EQ(run.code, 0) << run.err;
    EXPECT_EQ(run.out, base.out) << extra.front();
  }
}

TEST(Convert, MaxRaysLimitIsExitCode3) {
  // The cube has 8 vertices: no conversion can hold only 1 ray.
  expect_one_line_error(run_cli({"convert", "cube.ine", "--max-rays", "1"}), 3);
  expect_one_line_error(run_cli({"convert", "cube.ine", "--max-rays", "7", "--method", "rs"}), 3);
  expect_one_line_error(run_cli({"convert", "cube.ine", "--max-rays", "1", "--float"}), 3);
}

// ---- --benchmark: the bench drivers' line ----

std::vector<std::string> tab_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, '\t')) fields.push_back(field);
  return fields;
}

void expect_benchmark_line(const std::string& file, const std::string& dir, int n_out, int n_lin) {
  const CliRun run = run_cli({"convert", file, "--benchmark"}, kData / "good", "BENCH_TARGET=0.02");
  ASSERT_EQ(run.code, 0) << run.err;
  ASSERT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 1) << run.out;
  ASSERT_EQ(run.out.back(), '\n');
  const std::vector<std::string> f = tab_fields(run.out.substr(0, run.out.size() - 1));
  ASSERT_EQ(f.size(), 8u) << run.out;
  EXPECT_EQ(f[0], "polycone");
  EXPECT_EQ(f[1], file);
  EXPECT_EQ(f[2], dir);
  EXPECT_EQ(f[3], std::to_string(n_out));
  EXPECT_EQ(f[4], std::to_string(n_lin));
  const std::regex microseconds(R"([0-9]+\.[0-9]{3})");
  EXPECT_TRUE(std::regex_match(f[5], microseconds)) << f[5];
  EXPECT_TRUE(std::regex_match(f[6], microseconds)) << f[6];
  EXPECT_LE(std::stod(f[6]), std::stod(f[5]));  // min <= median
  EXPECT_GE(std::stol(f[7]), 3);                // at least 3 batches of at least one call
}

TEST(Benchmark, DriversLineFormat) {
  expect_benchmark_line("cone.ine", "HtoV", 4, 0);
  expect_benchmark_line("cone.ext", "VtoH", 4, 0);
  expect_benchmark_line("halfspace.ine", "HtoV", 1, 2);
  expect_benchmark_line("halfplane.ext", "VtoH", 1, 1);
}

TEST(Benchmark, NamesTheBaseNameAndHonoursBenchLong) {
  // BENCH_LONG=0: the warm-up is longer, so it is the only sample.
  const CliRun run = run_cli({"convert", (kData / "good" / "cone.ine").string(), "--benchmark"},
                             kData, "BENCH_LONG=0");
  ASSERT_EQ(run.code, 0) << run.err;
  const std::vector<std::string> f = tab_fields(run.out.substr(0, run.out.size() - 1));
  ASSERT_EQ(f.size(), 8u) << run.out;
  EXPECT_EQ(f[1], "cone.ine");
  EXPECT_EQ(f[5], f[6]);
  EXPECT_EQ(f[7], "1");
}

// ---- usage ----

TEST(Usage, ErrorsAreExitCode2) {
  const std::vector<std::vector<std::string>> bad_usages = {
      {},
      {"frobnicate"},
      {"convert"},
      {"convert", "square.ine", "--no-such-flag"},
      {"convert", "square.ine", "--max-rays", "0"},
      {"convert", "square.ine", "--max-rays", "-1"},
      {"convert", "square.ine", "--max-rays", "many"},
      {"convert", "square.ine", "--benchmark", "-o", "x.ext"},
      {"convert", "square.ine", "cube.ine"},
      {"convert", "square.ine", "--method", "rs2"},
      {"convert", "square.ine", "--threads", "0"},
      {"convert", "square.ine", "--threads", "two"},
  };
  for (const std::vector<std::string>& args : bad_usages) {
    const CliRun run = run_cli(args);
    std::string joined;
    for (const std::string& a : args) joined += " " + a;
    EXPECT_EQ(run.code, 2) << "polycone" << joined << "\n" << run.err;
    EXPECT_EQ(run.out, "") << joined;
    EXPECT_EQ(run.err.rfind("polycone: ", 0), 0u) << joined << "\n" << run.err;
  }
}

TEST(Usage, HelpAndVersion) {
  const CliRun help = run_cli({"--help"});
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("convert"), std::string::npos) << help.out;
  const CliRun convert_help = run_cli({"convert", "--help"});
  EXPECT_EQ(convert_help.code, 0);
  EXPECT_NE(convert_help.out.find("--max-rays"), std::string::npos) << convert_help.out;
  EXPECT_NE(convert_help.out.find("1000000"), std::string::npos) << convert_help.out;
  EXPECT_NE(convert_help.out.find("--benchmark"), std::string::npos) << convert_help.out;
  const CliRun version = run_cli({"--version"});
  EXPECT_EQ(version.code, 0);
  EXPECT_EQ(version.out, std::string("polycone ") + POLYCONE_VERSION + "\n");
}

}  // namespace
}  // namespace polycone
