#pragma once
// A minimal JSON document that keeps every number's text, read by a strict RFC 8259 parser
// of our own (json_value.cpp).
//
// Why not nlohmann's parser (nlohmann holds the documents polycone writes, json_writer.hpp):
// - it converts every number as it reads it, so "1e400" fails with its own "number
//   overflow" exception and a 30-digit integer turns into a double, where a scene's
//   numbers must stay exact: this parser keeps each number's text, for parse_rational;
// - its SAX callbacks get no position for a key, so a duplicate key could not be located;
// - it places no bound on nesting, and the tree built from 10^6 nested brackets overflowed
//   the stack when destroyed: this parser is iterative and refuses nesting deeper than
//   kMaxJsonDepth, so that every recursive walk of a JsonValue (destruction, the writers)
//   is bounded too.
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace polycone::detail {

/// Arrays and objects nested deeper than this are refused (RFC 8259 section 9 lets a
/// parser limit the depth). A scene needs 4 levels; 1000 leaves room for any real file
/// while keeping recursion over the tree shallow.
inline constexpr std::size_t kMaxJsonDepth = 1000;

struct JsonMember;

struct JsonValue {
  enum class Kind { null, boolean, number, string, array, object };
  Kind kind = Kind::null;
  bool boolean = false;
  std::string text;  ///< a number's spelling, exactly as in the file, or a string's value (UTF-8)
  std::vector<JsonValue> items;
  /// In the file's order, keys unique. (Not std::pair: a pair of an incomplete type inside
  /// its own definition does not compile with Clang and libstdc++ in C++20.)
  std::vector<JsonMember> members;

  const char* kind_name() const;
};

/// One key of an object and its value.
struct JsonMember {
  std::string first;  ///< the key
  JsonValue second;
};

/// Where and why a text is not JSON (or is beyond kMaxJsonDepth).
struct JsonError {
  std::size_t line = 0;    ///< 1-based
  std::size_t column = 0;  ///< 1-based, in characters (UTF-8 code points) from the line's start
  std::string what;
  /// false when the text may be JSON but is refused all the same: nested deeper than
  /// kMaxJsonDepth, or an object with a duplicate key (RFC 8259 only says keys SHOULD be
  /// unique; a scene's meaning must not depend on which one wins)
  bool syntax = true;

  /// "line L, column C: what".
  std::string located() const;
};

/// Parses text, strictly by RFC 8259: one value (any kind) with optional whitespace around
/// it and an optional UTF-8 byte order mark before; no comments, no trailing commas; strings
/// of valid UTF-8 with the standard escapes (\uXXXX, surrogate pairs combined); a duplicate
/// key in an object is an error. Time and memory are linear in the text's size; the parser
/// does not recurse.
/// @returns false and fills error on malformed JSON.
bool parse_json(std::string_view text, JsonValue& out, JsonError& error);

/// Writes a value in polycone's layout (see polycone/io/json_text.hpp): two spaces per
/// level, arrays of scalars on one line, numbers as their text. Defined by the one JSON
/// writer, json_writer.cpp.
void write_pretty_json(std::string& out, const JsonValue& value, int indent = 0);

/// The one string escape, json_writer.hpp's.
std::string json_quoted(std::string_view s);

/// The length of the valid UTF-8 sequence at s[i] (s[i] >= 0x80; 2 to 4 bytes), or 0 when
/// it is invalid (overlong forms, surrogates, code points above U+10FFFF, a cut sequence);
/// then `bad` is the number of bytes that go into one U+FFFD: the lead byte alone when it can
/// start no sequence, else the bytes before the first one that cannot continue it. The
/// reader (which refuses invalid text) and the writer (which replaces it) both use it.
std::size_t utf8_sequence(std::string_view s, std::size_t i, std::size_t& bad);

}  // namespace polycone::detail
