#pragma once
// Exact scalars: GMP integers and rationals (Debian libgmp-dev), and small helpers.
#include <gmpxx.h>

#include <string>
#include <vector>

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

/// Parses an exact number: an integer "-12", a fraction "-3/4", a decimal "0.125" or "1.5e-3" (read as the exact decimal value, so "0.1" is 1/10).
/// @returns false (leaving out untouched) when text is not such a number, including
/// "nan", "inf" and a zero denominator.
bool parse_rational(const std::string& text, Rational& out);

/// Scales a rational vector by a positive factor into a primitive integer vector
/// (gcd of entries 1; the zero vector stays zero).
Vector primitive_integer_vector(const std::vector<Rational>& v);

/// Divides an integer vector by the gcd of its entries (the zero vector stays zero).
void make_primitive(Vector& v);

/// Dot product.
Integer dot(const Vector& a, const Vector& b);

/// "1 -2 3"-style rendering, for messages and tests.
std::string to_string(const Vector& v);

}  // namespace polycone
