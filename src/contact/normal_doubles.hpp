#pragma once
// Internal to the contact module: a normal's direction in doubles, whatever its size.
#include <vector>

#include "polycone/numeric/integer.hpp"

namespace polycone::detail {

/// n itself when its largest entry is within about [2^lo, 2^hi] in magnitude, else n divided
/// by that entry's magnitude (exactly): the same direction, its largest entry 1, so that
/// doubles of it and of its squares neither overflow (past 2^511, a normal of 1e154) nor
/// vanish, and every such multiple of a normal (1e200 n, 1e-200 n) gives the same edges as
/// a normal with largest entry 1. Within the window nothing changes, so the friction edges
/// of ordinary normals are what they were.
inline std::vector<Rational> sized_for_doubles(const std::vector<Rational>& n, long lo, long hi) {
  Rational top = 0;
  for (const Rational& x : n)
    if (abs(x) > top) top = abs(x);
  if (sgn(top) == 0) return n;
  // floor(log2 top), within 1: the sizes of its numerator and denominator in bits
  const long e = static_cast<long>(mpz_sizeinbase(top.get_num_mpz_t(), 2)) -
                 static_cast<long>(mpz_sizeinbase(top.get_den_mpz_t(), 2));
  if (e >= lo && e <= hi) return n;
  std::vector<Rational> out = n;
  for (Rational& x : out) x /= top;
  return out;
}

}  // namespace polycone::detail
