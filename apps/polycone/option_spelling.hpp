#pragma once
// The CLI's spelling of the library's option keys (errors.hpp): an error names an options
// field (`max_modes`, `fingers=5`); the CLI prints its flag (`--max-modes`, `--fingers 5`).
// Every message the CLI prints from a library error goes through cli_message().
#include <exception>
#include <string>
#include <string_view>

#include "polycone/core/errors.hpp"

namespace polycone::cli {

/// `--flag` (or `--flag ARGUMENT`) for the options field `key`.
inline std::string cli_spelling(std::string_view key, std::string_view argument) {
  std::string flag = "--";
  if (key == "pitch") {  // FixtureOptions::pitch is --lattice, radius --locator-radius
    flag += "lattice";
  } else if (key == "radius") {
    flag += "locator-radius";
  } else {
    for (const char c : key) flag += c == '_' ? '-' : c;
  }
  if (!argument.empty()) {
    flag += ' ';
    flag += argument;
  }
  return flag;
}

/// The message of `e` as the CLI prints it: option keys spelt as flags.
inline std::string cli_message(const std::exception& e) { return spelt_message(e, cli_spelling); }

}  // namespace polycone::cli
