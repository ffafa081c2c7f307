#pragma once
// The layout of polycone's JSON output: indented two spaces like a pretty printer, but an
// array of numbers stays on one line (a report is mostly vectors).
#include <string>

namespace polycone {

/// Re-lays out a JSON text in polycone's layout, keeping the order of keys.
/// @throws InputError if the text is not JSON.
std::string pretty_json(const std::string& json_text);

}  // namespace polycone
