#pragma once
// A minimal JSON document that keeps every number's text, built with nlohmann's SAX
// parser: nlohmann's own DOM turns 0.1 into a double, and scene numbers must stay exact.
#include <string>
#include <utility>
#include <vector>

namespace polycone::detail {

struct JsonValue {
  enum class Kind { null, boolean, number, string, array, object };
  Kind kind = Kind::null;
  bool boolean = false;
  std::string text;  ///< a number's spelling, or a string's value
  std::vector<JsonValue> items;
  std::vector<std::pair<std::string, JsonValue>> members;

  const char* kind_name() const;
};

/// Parses text. On malformed JSON, fills error with "line L, column C: what" and returns
/// false. Duplicate keys in an object are reported as errors too.
bool parse_json(const std::string& text, JsonValue& out, std::string& error);

}  // namespace polycone::detail
