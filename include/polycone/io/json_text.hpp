#pragma once
// The layout of polycone's JSON output: indented two spaces like a pretty printer, but an
// array of numbers stays on one line (a report is mostly vectors).
#include <string>

namespace polycone {

/// Re-lays out a JSON text in polycone's layout, keeping the order of keys and each
/// number's text exactly as written (1e400 stays 1e400, a 40-digit integer keeps its digits).
/// @throws InputError "pretty_json: not JSON: line L, column C: what" if the text is not
///   JSON (RFC 8259), or nests arrays and objects more than 1000 deep.
std::string pretty_json(const std::string& json_text);

}  // namespace polycone
