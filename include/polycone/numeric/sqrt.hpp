#pragma once
// Square roots of exact rationals, near enough for sizes: tolerances, grids, lengths in
// messages. Never through a double of the square, which overflows past about 1e154 and
// underflows below 1e-154.
#include <string>

#include "polycone/numeric/integer.hpp"

namespace polycone {

/// A rational near sqrt(q) for q >= 0, for sizes (tolerances, lengths shown in messages):
/// exact when q is the square of a rational, else within a relative 2^-50. No double
/// overflows or underflows whatever q's size (1e-400 or 1e400), and scaling q by 100^k
/// scales the answer by exactly 10^k, so a size derived from a scene follows the scene when
/// it is scaled by a power of ten. @throws InputError if q < 0.
Rational approximate_sqrt(const Rational& q);

/// sqrt(q) for q >= 0 as a decimal of 6 significant digits, as printf's "%.6g" writes a
/// double ("0.25", "1e-05", "1.41421e+200"), for any q, however large or small.
std::string decimal_sqrt(const Rational& q);

}  // namespace polycone
