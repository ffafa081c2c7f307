#pragma once
// Internal: the one JSON writer of the io module. Every JSON text polycone writes (reports,
// scene files, batch lines) is built as an nlohmann document from the exact numbers below
// and written by write_json, which escapes strings (json_quoted, the one escape) and lays
// the text out (polycone/io/json_text.hpp describes the layout). nlohmann is private to
// the library: it holds documents, it never writes one.
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "polycone/cone/cone.hpp"
#include "polycone/numeric/integer.hpp"

namespace polycone::detail {

using Json = nlohmann::ordered_json;

// ---- exact numbers: the one place that turns Integer and Rational into JSON ----

/// An integer as a JSON number, or as a decimal string past 64 bits (so no reader rounds it).
Json json_integer(const Integer& x);
/// An exact rational: an integer as json_integer, else the string "p/q".
Json json_rational(const Rational& q);
/// A vector of integers as a JSON array of json_integer.
Json json_integers(const Vector& v);
/// A vector of rationals as a JSON array of json_rational.
Json json_rationals(const std::vector<Rational>& v);
/// Rows of integers as a JSON array of json_integers.
Json json_matrix(const Matrix& m);
/// A cone as {"rays", "lines", "faces", "equalities"}, its minimal forms (CONVENTIONS.md 3).
Json json_cone(const Cone& c);

// ---- the writer ----

enum class JsonLayout {
  /// polycone's: two spaces per level, an array of scalars on one line.
  polycone,
  /// every array and object spread over lines, two spaces per level (the layout of
  /// `polycone quality --json`, kept as it was first written).
  expanded,
  /// no whitespace at all: one line (batch's reports).
  one_line,
};

/// s as a JSON string literal, quotes included: '"', '\' and control characters escaped
/// (\b \f \n \r \t, others \u00XX), other characters as they are (UTF-8); each invalid UTF-8
/// sequence becomes U+FFFD (a file name in Latin-1, say), so the text is always JSON.
std::string json_quoted(std::string_view s);

/// Appends j to out in `layout`, the first line at `indent` spaces deep (the text itself
/// starts without indentation). Machine numbers (doubles, counts) are written by nlohmann's
/// shortest round-trip formatting; NaN and infinities as null.
void write_json(std::string& out, const Json& j, JsonLayout layout = JsonLayout::polycone,
                int indent = 0);
/// The same on a stream.
void write_json(std::ostream& out, const Json& j, JsonLayout layout = JsonLayout::polycone);
/// The same as a string.
std::string json_string(const Json& j, JsonLayout layout = JsonLayout::polycone);

}  // namespace polycone::detail
