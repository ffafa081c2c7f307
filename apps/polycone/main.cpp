// polycone: command-line interface. Dispatches to one subcommand and maps exceptions to
// the exit codes of CONVENTIONS.md 4; it never lets an exception escape (no abort, no
// stack trace). Every message goes to stderr, prefixed "polycone: ".
#include <signal.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdlib>
#include <exception>
#include <functional>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "command.hpp"
#include "exit_codes.hpp"
#include "option_spelling.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "process_memory.hpp"
#include "progress_line.hpp"

#ifndef POLYCONE_VERSION
#error "POLYCONE_VERSION must be defined by the build (the CMake project version)"
#endif

namespace polycone::cli {
namespace {

int report(const std::string& message, int code) {
  std::cerr << "polycone: " << message << '\n' << std::flush;
  return code;
}

// Ctrl-C (SIGINT) and SIGTERM ask the computation to stop at its next check (the same
// check as --time-limit, every few hundred iterations of every long loop); it then unwinds,
// frees what it holds, writes nothing, and the run exits with 128 + the signal's number.
// SA_RESETHAND: a second Ctrl-C kills at once, for a user who will not wait.
void on_stop_signal(int signal) { request_stop(signal); }

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int interrupted(const Interrupted& e) {
  const int signal = stop_signal();
  const std::string name = signal == SIGTERM ? "SIGTERM" : "Ctrl-C (SIGINT)";
  report(std::string("interrupted by ") + name + ": " + cli_message(e), 0);
  return 128 + (signal != 0 ? signal : SIGINT);
}

// Drake's rule: throw for errors, catch only at the boundary. This is the boundary.
int run_guarded(const std::function<int()>& run) {
  try {
    return run();
  } catch (const Interrupted& e) {
    return interrupted(e);
  } catch (const LimitError& e) {  // option keys spelt as flags: --max-rays
    return report(cli_message(e), kExitLimit);
  } catch (const InputError& e) {  // ParseError included
    return report(cli_message(e), kExitBadInput);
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

std::vector<CLI::App*> subcommands_of(CLI::App& app) {
  return app.get_subcommands([](const CLI::App*) { return true; });
}

// `--time-limit SECONDS` on the top-level app and on every subcommand, all bound to one
// value, so that it goes anywhere on the line and each command's --help lists it.
void add_time_limit_option(CLI::App& app, std::string& seconds) {
  app.add_option("--time-limit", seconds,
                 "Stop with exit code 3 once the computation has run SECONDS of wall-clock "
                 "time (default: no limit)")
      ->option_text("SECONDS");
  for (CLI::App* sub : subcommands_of(app)) add_time_limit_option(*sub, seconds);
}

// `--quiet` likewise: it hides the progress line (progress_line.hpp).
void add_quiet_flag(CLI::App& app, bool& quiet) {
  app.add_flag("--quiet", quiet,
               "Show no progress line (shown on stderr, when it is a terminal, once a run has "
               "lasted one second)");
  for (CLI::App* sub : subcommands_of(app)) add_quiet_flag(*sub, quiet);
}

void start_time_limit(const std::string& seconds) {
  if (seconds.empty()) return;
  char* end = nullptr;
  const double value = std::strtod(seconds.c_str(), &end);
  if (end == seconds.c_str() || *end != '\0') {
    throw InputError("--time-limit: expected a positive number of seconds, found '" + seconds +
                     "'");
  }
  set_time_limit(value);  // throws InputError for 0, negative, inf, nan, > 1e9
}

std::string joined_names(const std::vector<CLI::App*>& apps) {
  std::string names;
  for (std::size_t i = 0; i < apps.size(); ++i) {
    names += i == 0 ? "" : i + 1 == apps.size() ? " or " : ", ";
    names += apps[i]->get_name();
  }
  return names;
}

// CLI11 says "A subcommand is required" both when none is given and when the word given is
// not one: name the word, and list the valid ones. Empty when `e` is another error.
std::string missing_subcommand_message(CLI::App& app, const CLI::ParseError& e) {
  if (dynamic_cast<const CLI::RequiredError*>(&e) == nullptr) return {};
  CLI::App* deepest = &app;
  for (bool descended = true; descended;) {
    descended = false;
    for (CLI::App* sub : subcommands_of(*deepest)) {
      if (sub->parsed()) {
        deepest = sub;
        descended = true;
        break;
      }
    }
  }
  const std::vector<CLI::App*> subs = subcommands_of(*deepest);
  if (subs.empty() || deepest->get_require_subcommand_min() == 0) return {};
  for (const CLI::App* sub : subs) {
    if (sub->parsed()) return {};
  }
  const bool top = deepest == &app;
  const std::string what = top ? "command" : deepest->get_name();
  const std::string usage = top ? "polycone --help" : "polycone " + deepest->get_name() + " --help";
  for (const std::string& word : deepest->remaining()) {
    if (!word.empty() && word.front() == '-') continue;
    std::string message = "unknown ";
    message += what;
    message += " '";
    message += word;
    message += "': expected ";
    message += joined_names(subs);
    message += " (";
    message += usage;
    message += ")";
    return message;
  }
  return (top ? "a command is required: "
              : "`polycone " + deepest->get_name() + "` needs a " + what + ": ") +
         joined_names(subs) + " (" + usage + ")";
}

int run(int argc, char** argv) {
  CLI::App app{"polycone: polyhedral convex cones, face form and span form.", "polycone"};
  app.set_version_flag("--version", std::string("polycone ") + POLYCONE_VERSION);
  app.require_subcommand(1);
  app.failure_message([](const CLI::App* failed, const CLI::Error& e) {
    return "polycone: " + CLI::FailureMessage::simple(failed, e);
  });
  const std::vector<Command> commands = {
      add_convert_command(app),   add_analyze_command(app),  add_dual_command(app),
      add_intersect_command(app), add_sum_command(app),      add_project_command(app),
      add_info_command(app),      add_test_command(app),     add_plot_command(app),
      add_cwc_command(app),       add_contacts_command(app), add_modes_command(app),
      add_assembly_command(app),  add_synth_command(app),    add_quality_command(app),
      add_batch_command(app)};
  std::string time_limit;
  add_time_limit_option(app, time_limit);
  bool quiet = false;
  add_quiet_flag(app, quiet);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const std::string missing = missing_subcommand_message(app, e);
    if (!missing.empty()) return report(missing, kExitBadInput);
    // --help and --version arrive here too, with exit code 0.
    return app.exit(e) == 0 ? kExitOk : kExitBadInput;
  }
  install_stop_handlers();
  for (const Command& command : commands) {
    if (command.app->parsed()) {
      ProgressLine progress;
      return run_guarded([&] {
        start_time_limit(time_limit);
        progress.start(quiet);
        // erased before the report returns, or before the error's message when one unwinds
        const struct Stop {
          ProgressLine& line;
          ~Stop() { line.stop(); }
        } stop{progress};
        return command.run();
      });
    }
  }
  return report("no subcommand given; run with --help", kExitBadInput);
}

}  // namespace
}  // namespace polycone::cli

int main(int argc, char** argv) {
  polycone::cli::set_up_process_memory();  // before any GMP number or thread exists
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
