#pragma once
// The CLI's subcommands. Each lives in its own file and registers itself on the top-level
// app; main() runs the one that was parsed and maps its exceptions to exit codes.
#include <CLI/CLI.hpp>
#include <functional>
#include <stdexcept>

namespace polycone::cli {

struct Command {
  CLI::App* app = nullptr;  ///< the subcommand, owned by the parent app
  /// Runs the subcommand once its options are parsed; returns the exit code. Throws the
  /// library's errors, which main() maps to exit codes.
  std::function<int()> run;
};

/// An output file that cannot be opened or written (exit code 2: the user can fix the path).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// `polycone convert FILE [--float] [-o OUT] [--max-rays N] [--benchmark]`.
Command add_convert_command(CLI::App& parent);

/// `polycone analyze SCENE [--json] [-o OUT] [--max-pieces N]`.
Command add_analyze_command(CLI::App& parent);

}  // namespace polycone::cli
