#pragma once
// The layout of polycone's JSON output: indented two spaces like a pretty printer, but an
// array of numbers stays on one line (a report is mostly vectors).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace polycone::io {

/// Re-lays out a JSON text in polycone's layout, keeping the order of keys and each
/// number's text exactly as written (1e400 stays 1e400, a 40-digit integer keeps its digits).
/// @throws InputError "pretty_json: not JSON: line L, column C: what" if the text is not
///   JSON (RFC 8259), or nests arrays and objects more than 1000 deep.
std::string pretty_json(const std::string& json_text);

/// The value of `key` in the JSON object `json_text`, as JSON text with every number's
/// spelling kept (so "0.1" and a 40-digit integer stay exact, where a parser into doubles
/// would round them); nothing when the text is not an object with that key. For array
/// values of scalars, `items` gets each element's text (a string's value without quotes).
/// @throws InputError as pretty_json for text that is not JSON.
std::optional<std::string> json_member_text(const std::string& json_text, const std::string& key,
                                            std::vector<std::string>* items = nullptr);

/// `s` as a JSON string literal, quoted and escaped as every JSON text polycone writes (the
/// one escape, json_writer.cpp; invalid UTF-8 becomes U+FFFD).
std::string json_string(std::string_view s);

/// "unknown key 'bset'; did you mean 'best'?": the message for a key outside `allowed`,
/// suggesting the allowed key closest to it (by edit distance, when it is at most 2 edits
/// away). Every reader of polycone's JSON words it so.
std::string unknown_key_message(const std::string& key, const std::vector<std::string>& allowed);

}  // namespace polycone::io
