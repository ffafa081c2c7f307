// Every limit, hit on purpose (FORMATS.md section 6): through the CLI, exit code 3 and one
// line naming the limit and how to raise it; through the C++ API, a LimitError saying the
// same. And Ctrl-C: the run stops at its next check, says so in one line, writes nothing,
// and exits with 130 (128 + SIGINT); request_stop() does the same inside a program.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "polycone/analysis/displacements.hpp"
#include "polycone/analysis/modes.hpp"
#include "polycone/cone/conversion.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/io/cdd_file.hpp"
#include "polycone/io/scene_json.hpp"
#include "run_cli.hpp"
#include "support/families.hpp"

namespace polycone {
namespace {

const fs::path kExamples = fs::path(POLYCONE_SOURCE_DIR) / "examples";

// The cyclic polytope C(n, d) as a V file: n points on the moment curve, a long conversion.
fs::path write_cyclic(const fs::path& dir, int n, int d) {
  const fs::path path = dir / ("cyclic_" + std::to_string(n) + "_" + std::to_string(d) + ".ext");
  std::ofstream(path) << io::to_cdd_string(families::cyclic_v(n, d));
  return path;
}

// C(n, d) as a cone: its points as rays (1, t, .., t^d).
SpanForm cyclic(int n, int d) { return families::homogenized_span(families::cyclic_v(n, d)); }

void expect_limit(const CliRun& run, const std::string& option) {
  EXPECT_EQ(run.code, 3) << run.err;
  EXPECT_TRUE(run.out.empty()) << run.out;
  EXPECT_TRUE(std::regex_search(run.err, std::regex("^polycone: [^\n]*\\(" + option +
                                                    "[^\n]*\\) (to go on|if memory allows)\n$")))
      << "the message names " << option << " and how to raise it: " << run.err;
  EXPECT_NE(run.err.find("raise"), std::string::npos) << run.err;
}

TEST(Limits, EveryCliLimitStopsWithExitThreeAndSaysHowToRaiseIt) {
  const fs::path tmp = fs::temp_directory_path() / ("polycone_limits_" + std::to_string(getpid()));
  fs::create_directories(tmp);
  const fs::path cyclic = write_cyclic(tmp, 16, 6);
  struct Case {
    std::vector<std::string> args;
    std::string option;
  };
  const std::string fig5 = (kExamples / "scenes" / "fig5.json").string();
  const std::string corner = (kExamples / "scenes" / "square_convex_corner.json").string();
  const std::vector<Case> cases = {
      {{"convert", cyclic.string(), "--max-rays", "10"}, "--max-rays"},
      {{"convert", cyclic.string(), "--max-rays", "10", "--method", "dd"}, "--max-rays"},
      {{"convert", cyclic.string(), "--max-rays", "10", "--method", "rs"}, "--max-rays"},
      {{"analyze", fig5, "--max-pieces", "1"}, "--max-pieces"},
      {{"analyze", corner, "--max-pieces", "1"}, "--max-pieces"},
      {{"cwc", fig5, "--max-pieces", "1"}, "--max-pieces"},
      {{"cwc", (kExamples / "scenes" / "sphere_3_fingers.json").string(), "--max-rays", "2"},
       "--max-rays"},
      {{"modes", fig5, "--max-pieces", "1"}, "--max-pieces"},
      {{"modes", (kExamples / "modes" / "box_on_table.json").string(), "--max-modes", "1"},
       "--max-modes"},
      {{"modes", (kExamples / "modes" / "box_on_table.json").string(), "--friction", "--max-modes",
        "2"},
       "--max-modes"},
      {{"convert", write_cyclic(tmp, 60, 8).string(), "--time-limit", "0.2"}, "--time-limit"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args[0] + " " + c.option);
    expect_limit(run_cli(c.args, tmp), c.option);
  }
  fs::remove_all(tmp);
}

TEST(Limits, EveryApiLimitThrowsLimitError) {
  // rays: ConversionOptions::max_rays, every method
  const SpanForm c16 = cyclic(16, 6);
  for (ConversionMethod m : {ConversionMethod::automatic, ConversionMethod::double_description,
                             ConversionMethod::reverse_search}) {
    ConversionOptions options;
    options.max_rays = 10;
    options.method = m;
    try {
      to_face_form(c16, options);
      ADD_FAILURE() << "no LimitError at max_rays = 10";
    } catch (const LimitError& e) {
      // the key, spelt the C++ way (the CLI spells it --max-rays)
      EXPECT_NE(std::string(e.what()).find("(max_rays)"), std::string::npos) << e.what();
      EXPECT_EQ(e.option_keys(), std::vector<std::string>{"max_rays"});
    }
  }
  // pieces: AnalysisOptions::max_pieces
  const Scene fig5 = io::load_scene_file((kExamples / "scenes" / "fig5.json").string());
  AnalysisOptions few;
  few.max_pieces = 1;
  EXPECT_THROW(admissible_displacements(fig5, few), LimitError);
  EXPECT_THROW(form_closure(fig5, few), LimitError);
  // modes: ModesOptions::max_modes
  ModesOptions modes;
  modes.max_modes = 1;
  EXPECT_THROW(
      contact_modes(io::load_scene_file((kExamples / "modes" / "box_on_table.json").string()),
                    modes),
      LimitError);
  // time: set_time_limit
  set_time_limit(0.05);
  try {
    ConversionOptions options;
    const SpanForm big = cyclic(60, 8);  // about 4 s
    to_face_form(big, options);
    ADD_FAILURE() << "C(60, 8) converted within 0.05 s";
  } catch (const LimitError& e) {
    EXPECT_NE(std::string(e.what()).find("(time_limit=SECONDS)"), std::string::npos) << e.what();
    EXPECT_EQ(e.option_keys(), std::vector<std::string>{"time_limit"});
  }
  clear_time_limit();
}

TEST(Interrupt, RequestStopEndsAConversionWithInterrupted) {
  const SpanForm big = cyclic(60, 8);  // about 4 s
  // the request comes once the conversion reports its stage, not after a fixed sleep (which
  // raced C(40, 8) once conversions got faster)
  std::atomic<bool> finished{false};
  std::thread stopper([&finished] {
    while (!finished.load() && Budget::process().progress().stage == nullptr)
      std::this_thread::yield();
    request_stop();
  });
  EXPECT_THROW(to_face_form(big), Interrupted);
  finished.store(true);
  stopper.join();
  EXPECT_TRUE(stop_requested());
  clear_stop_request();
  EXPECT_FALSE(stop_requested());
  // afterwards the library works again
  EXPECT_EQ(to_face_form(SpanForm{2, {{1, 0}, {0, 1}}, {}}).inequalities.size(), 2u);
}

// Runs polycone with ARGS, sends `signal` after `delay`, and waits at most 60 s.
CliRun interrupted_run(const std::vector<std::string>& args, int signal,
                       std::chrono::milliseconds delay, double* seconds_after_signal) {
  const fs::path base = fs::temp_directory_path() / ("polycone_sigint_" + std::to_string(getpid()));
  const std::string out = base.string() + ".out", err = base.string() + ".err";
  const pid_t pid = fork();
  if (pid == 0) {
    const int o = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    const int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    dup2(o, 1);
    dup2(e, 2);
    std::vector<char*> argv{const_cast<char*>(kCli.c_str())};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(kCli.c_str(), argv.data());
    _exit(127);
  }
  std::this_thread::sleep_for(delay);
  kill(pid, signal);
  const auto sent = std::chrono::steady_clock::now();
  int status = 0;
  CliRun run;
  for (;;) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (std::chrono::steady_clock::now() - sent > std::chrono::seconds(60)) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      ADD_FAILURE() << "no exit within 60 s of the signal";
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  *seconds_after_signal =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
  run.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = slurp(out);
  run.err = slurp(err);
  fs::remove(out);
  fs::remove(err);
  return run;
}

TEST(Interrupt, CtrlCStopsTheCliCleanly) {
  const fs::path tmp = fs::temp_directory_path() / ("polycone_ctrlc_" + std::to_string(getpid()));
  fs::create_directories(tmp);
  const std::string cyclic = write_cyclic(tmp, 60, 8).string();  // about 4 s of work
  for (int signal : {SIGINT, SIGTERM}) {
    for (const char* method : {"dd", "rs"}) {
      SCOPED_TRACE(std::string(method) + (signal == SIGINT ? " SIGINT" : " SIGTERM"));
      double after = 0;
      const CliRun run =
          interrupted_run({"convert", cyclic, "--method", method, "-o", (tmp / "out.ine").string()},
                          signal, std::chrono::milliseconds(300), &after);
      EXPECT_EQ(run.code, 128 + signal) << run.err;
      const std::string name = signal == SIGINT ? "Ctrl-C \\(SIGINT\\)" : "SIGTERM";
      EXPECT_TRUE(std::regex_match(
          run.err, std::regex("polycone: interrupted by " + name +
                              ": the conversion was interrupted before it finished; no answer\n")))
          << run.err;
      EXPECT_TRUE(run.out.empty()) << run.out;
      EXPECT_FALSE(fs::exists(tmp / "out.ine")) << "nothing is written";
      EXPECT_LT(after, 30.0) << "a guard against a hang, not a timing";
    }
  }
  fs::remove_all(tmp);
}

// A conversion whose answer cannot fit stops at once, at the default settings, saying how
// large the answer is (FORMATS.md section 6): the cube in R^199 (2^199 vertices) and the
// cross-polytope's facets, certainly (a product), and 13 triangles' product (3^13 =
// 1594323 vertices), each within seconds (under the sanitizers too) instead of minutes.
TEST(Limits, AConversionThatCannotFitStopsAtOnceSayingHowLargeItIs) {
  const fs::path tmp = fs::temp_directory_path() / ("polycone_blowup_" + std::to_string(getpid()));
  fs::create_directories(tmp);
  io::CddMatrix triangles = families::matrix(io::Representation::H, 27);
  for (std::size_t i = 0; i < 13; ++i) {
    for (std::size_t c : {2 * i + 1, 2 * i + 2}) {
      std::vector<Rational> r(27, Rational(0));
      r[c] = 1;
      triangles.rows.push_back(r);
    }
    std::vector<Rational> r(27, Rational(0));
    r[0] = 1;
    r[2 * i + 1] = r[2 * i + 2] = -1;
    triangles.rows.push_back(r);
  }
  struct Case {
    std::string file;
    io::CddMatrix matrix;
    std::string says;
  };
  const std::vector<Case> cases = {
      {"cube199.ine", families::cube_h(199), "at least 8.03e59 extreme rays, more than 1000000"},
      {"cross199.ext", families::cross_v(199), "at least 8.03e59 facets, more than 1000000"},
      {"triangles13.ine", triangles, "at least 1594323 extreme rays, more than 1000000"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file);
    std::ofstream(tmp / c.file) << io::to_cdd_string(c.matrix);
    for (const char* method : {"auto", "dd", "rs"}) {
      SCOPED_TRACE(method);
      const auto start = std::chrono::steady_clock::now();
      const CliRun run = run_cli({"convert", (tmp / c.file).string(), "--method", method}, tmp);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      expect_limit(run, "--max-rays");
      EXPECT_NE(run.err.find(c.says), std::string::npos) << run.err;
      EXPECT_LT(seconds, 20.0);
    }
  }
  // --float too: the bound comes before the double-precision path (which would grow to 10^6
  // rays of R^200 first)
  for (const char* file : {"cube199.ine", "cross199.ext"}) {
    SCOPED_TRACE(std::string(file) + " --float");
    const auto start = std::chrono::steady_clock::now();
    const CliRun run = run_cli({"convert", (tmp / file).string(), "--float"}, tmp);
    expect_limit(run, "--max-rays");
    EXPECT_NE(run.err.find("at least 8.03e59"), std::string::npos) << run.err;
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
              20.0);
  }
  // the cube in R^12 at a limit of its 2^12 vertices: converted; one less: stopped, exactly
  std::ofstream(tmp / "cube12.ine") << io::to_cdd_string(families::cube_h(12));
  const CliRun fits =
      run_cli({"convert", (tmp / "cube12.ine").string(), "--max-rays", "4096"}, tmp);
  EXPECT_EQ(fits.code, 0) << fits.err;
  EXPECT_NE(fits.out.find("begin\n 4096 13 integer\n"), std::string::npos);
  const CliRun over =
      run_cli({"convert", (tmp / "cube12.ine").string(), "--max-rays", "4095"}, tmp);
  expect_limit(over, "--max-rays");
  EXPECT_NE(over.err.find("at least 4096 extreme rays, more than 4095"), std::string::npos);
  fs::remove_all(tmp);
}

}  // namespace
}  // namespace polycone
