#pragma once
// Shared by the CLI golden tests (test_cli, test_cli_ops): runs the built `polycone` through
// the shell as a user would, and reads its cdd output back. POLYCONE_CLI_PATH and
// POLYCONE_CLI_DATA come from CMake.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "polycone/io/cdd_file.hpp"

namespace polycone {

namespace fs = std::filesystem;

inline const std::string kCli = POLYCONE_CLI_PATH;
inline const fs::path kData = POLYCONE_CLI_DATA;

inline std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

struct CliRun {
  int code = -1;  // the exit code; -1 if the process did not exit normally
  std::string out, err;
};

// Runs `polycone ARGS` in directory `cwd` with extra environment assignments `env`, and the
// file `input` as its standard input (none: the test's own, untouched).
inline CliRun run_cli(const std::vector<std::string>& args, const fs::path& cwd = kData / "good",
                      const std::string& env = "", const fs::path& input = {}) {
  static int counter = 0;
  const fs::path base =
      fs::temp_directory_path() /
      ("polycone_test_cli_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  const fs::path out = base.string() + ".out", err = base.string() + ".err";
  // Appends only: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string here.
  std::string command = "cd ";
  command += shell_quoted(cwd.string());
  command += " && ";
  command += env;
  command += ' ';
  command += shell_quoted(kCli);
  for (const std::string& a : args) {
    command += ' ';
    command += shell_quoted(a);
  }
  if (!input.empty()) {
    command += " <";
    command += shell_quoted(input.string());
  }
  command += " >";
  command += shell_quoted(out.string());
  command += " 2>";
  command += shell_quoted(err.string());
  const int status = std::system(command.c_str());
  CliRun run;
  if (status != -1 && WIFEXITED(status)) run.code = WEXITSTATUS(status);
  run.out = slurp(out);
  run.err = slurp(err);
  fs::remove(out);
  fs::remove(err);
  return run;
}

inline io::CddMatrix parse(const std::string& text) {
  std::istringstream in(text);
  return io::read_cdd(in, "<polycone output>");
}

// The rows as a set, each scaled by a positive number to make its first nonzero entry
// +-1, so that outputs compare whatever positive scaling the conversion chose.
inline std::set<std::vector<Rational>> directions(const io::CddMatrix& m) {
  std::set<std::vector<Rational>> rows;
  for (std::vector<Rational> row : m.rows) {
    const auto nonzero =
        std::find_if(row.begin(), row.end(), [](const Rational& x) { return sgn(x) != 0; });
    if (nonzero != row.end()) {
      const Rational scale = abs(*nonzero);
      for (Rational& x : row) x /= scale;
    }
    rows.insert(row);
  }
  return rows;
}

inline std::vector<Rational> row_of(std::initializer_list<int> entries) {
  std::vector<Rational> row;
  for (const int e : entries) row.emplace_back(e);
  return row;
}

// An error: one line on stderr with the "polycone: " prefix (no stack trace), nothing on
// stdout.
inline void expect_one_line_error(const CliRun& run, int code) {
  EXPECT_EQ(run.code, code) << run.err;
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err.rfind("polycone: ", 0), 0u) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
}

}  // namespace polycone
