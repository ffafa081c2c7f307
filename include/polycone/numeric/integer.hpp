#pragma once
// Exact scalars: GMP integers and rationals (Debian libgmp-dev), and small helpers.
#include <gmpxx.h>

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "polycone/numeric/products.hpp"  // dot, cross

namespace polycone {

using Integer = mpz_class;
using Rational = mpq_class;

/// A vector of exact integers. Cones are stored with integer vectors only: a rational
/// row is scaled by a positive number, which changes neither a face nor a span vector.
using Vector = std::vector<Integer>;
/// A list of row vectors, all of the same length.
using Matrix = std::vector<Vector>;

/// Exact conversion of a finite double (every double is a dyadic rational).
/// @throws InputError if x is NaN or infinite.
Rational rational_from_double(double x);

/// Limits of the number parser, so that a short text cannot ask for an exact value too
/// large to hold ("1e999999999" would take 415 MB and minutes): the decimal exponent, as
/// written, is at most kMaxDecimalExponent in magnitude, and a number has at most
/// kMaxNumberDigits digits (numerator and denominator together). They are fixed: a value
/// beyond them is far past any meaningful coefficient of a cone or a scene.
inline constexpr long kMaxDecimalExponent = 100000;
inline constexpr std::size_t kMaxNumberDigits = 1000000;

/// Why a text is or is not a number.
enum class NumberStatus {
  ok,
  not_a_number,
  not_finite,             ///< "nan", "inf", "Infinity" (any case, any sign)
  zero_denominator,       ///< "1/0"
  exponent_out_of_range,  ///< |exponent| > kMaxDecimalExponent
  too_many_digits,        ///< more than kMaxNumberDigits digits
};

/// Parses an exact number: an integer "-12", a fraction "-3/4", a decimal "0.125" or
/// "1.5e-3", "1e400" (read as the exact decimal value, so "0.1" is 1/10). Leading zeros are
/// decimal ("08" is 8). Linear time in the number of digits, plus GMP's cost for the value.
/// @returns NumberStatus::ok and sets out, or the reason and leaves out untouched.
NumberStatus parse_rational_status(std::string_view text, Rational& out);

/// The same, true when the status is ok.
bool parse_rational(const std::string& text, Rational& out);

/// A message for a status other than ok, naming the text (shortened past 40 characters)
/// and, for the limits, the limit: "'1e999999' has an exponent out of range, beyond
/// polycone's limit of 100000 in magnitude".
std::string number_fault(NumberStatus status, std::string_view text);

/// sqrt(q) when q >= 0 is the square of a rational (its numerator and denominator perfect
/// squares): true and sets root; else false, root untouched.
bool rational_sqrt(const Rational& q, Rational& root);

/// Scales a rational vector by a positive factor into a primitive integer vector
/// (gcd of entries 1; the zero vector stays zero).
Vector primitive_integer_vector(const std::vector<Rational>& v);

/// Divides an integer vector by the gcd of its entries (the zero vector stays zero).
void make_primitive(Vector& v);

/// "1 -2 3"-style rendering, for messages and tests.
std::string to_string(const Vector& v);

}  // namespace polycone
