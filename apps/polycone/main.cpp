// polycone: command-line interface. Dispatches to one subcommand and maps exceptions to
// the exit codes of CONVENTIONS.md 4; it never lets an exception escape (no abort, no
// stack trace). Every message goes to stderr, prefixed "polycone: ".
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "command.hpp"
#include "exit_codes.hpp"
#include "polycone/errors.hpp"

#ifndef POLYCONE_VERSION
#error "POLYCONE_VERSION must be defined by the build (the CMake project version)"
#endif

namespace polycone::cli {
namespace {

int report(const std::string& message, int code) {
  std::cerr << "polycone: " << message << '\n' << std::flush;
  return code;
}

// Drake's rule: throw for errors, catch only at the boundary. This is the boundary.
int run_guarded(const Command& command) {
  try {
    return command.run();
  } catch (const LimitError& e) {
    return report(e.what(), kExitLimit);
  } catch (const InputError& e) {  // ParseError included
    return report(e.what(), kExitBadInput);
  } catch (const OutputError& e) {
    return report(e.what(), kExitBadInput);
  } catch (const std::bad_alloc&) {
    return report("out of memory", kExitLimit);
  } catch (const std::exception& e) {
    return report(std::string("internal error: ") + e.what(), kExitInternal);
  } catch (...) {
    return report("internal error: unknown exception", kExitInternal);
  }
}

int run(int argc, char** argv) {
  CLI::App app{"polycone: polyhedral convex cones, face form and span form.", "polycone"};
  app.set_version_flag("--version", std::string("polycone ") + POLYCONE_VERSION);
  app.require_subcommand(1);
  app.failure_message([](const CLI::App* failed, const CLI::Error& e) {
    return "polycone: " + CLI::FailureMessage::simple(failed, e);
  });
  const std::vector<Command> commands = {
      add_convert_command(app),   add_analyze_command(app), add_dual_command(app),
      add_intersect_command(app), add_sum_command(app),     add_project_command(app),
      add_info_command(app),      add_test_command(app),    add_plot_command(app),
      add_cwc_command(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version arrive here too, with exit code 0.
    return app.exit(e) == 0 ? kExitOk : kExitBadInput;
  }
  for (const Command& command : commands) {
    if (command.app->parsed()) return run_guarded(command);
  }
  return report("no subcommand given; run with --help", kExitBadInput);
}

}  // namespace
}  // namespace polycone::cli

int main(int argc, char** argv) {
  try {
    return polycone::cli::run(argc, argv);
  } catch (const std::exception& e) {  // from setting up the parser: a bug
    std::cerr << "polycone: internal error: " << e.what() << '\n';
    return polycone::cli::kExitInternal;
  } catch (...) {
    std::cerr << "polycone: internal error: unknown exception\n";
    return polycone::cli::kExitInternal;
  }
}
