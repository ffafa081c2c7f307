#pragma once
// Exact arithmetic in a tower of quadratic fields Q(sqrt r1)(sqrt r2)...(sqrt rk), for the
// fixture poses (synthesis/fixture.hpp): a part touching three locator circles sits at a
// rotation (cos, sin) with cos = (A C - B sqrt D) / (A^2 + B^2), where A, B, C lie in the
// field of the locator edges' lengths (R > 0) or in Q (R = 0).
//
// An element of level n is a vector of 2^n rationals: its lower half a and upper half b
// (elements of level n - 1) stand for a + b sqrt(r_n). Sums, differences and products are
// exact; the sign is exact too, by the classical rule: sign(a + b sqrt r) is the common sign
// of a and b when they agree, else sign(a) times the sign of the norm a^2 - b^2 r (both
// computed one level down). That rule needs no canonical form, so a radicand may be any
// positive element, even a square of the field below.
//
// sign() first tries a floating-point filter: the double value of x with a rigorous bound on
// its error (each coefficient and each root is known to a few units in the last place, and
// the sum of 2^n terms loses at most 2^n more); only when |value| is within that bound, or a
// number is out of the doubles' normal range, does it decide exactly. Products use
// Karatsuba's three half-products.
//
// Rational radicands (the edges' squared lengths) are adjoined canonically (adjoin_sqrt):
// a square of a rational, or a rational times a square of the product of earlier rational
// radicands, gives no new level. Then a field of rational radicands has the basis of the
// products of distinct roots, and an element is rational exactly when its coefficients past
// the first are 0 (is_rational), so rational poses are recognised and written exactly.
#include <cstddef>
#include <vector>

#include "polycone/numeric/integer.hpp"

namespace polycone::detail {

using Surd = std::vector<Rational>;

class QuadraticTower {
 public:
  /// Coefficients of an element of the whole tower.
  std::size_t size() const { return std::size_t(1) << radicands_.size(); }
  std::size_t levels() const { return radicands_.size(); }

  Surd constant(const Rational& q) const;
  /// An element of a lower level, padded to the whole tower.
  Surd lift(Surd x) const;
  /// sqrt(r) for a rational r >= 0, adjoining a root only where the field lacks it.
  Surd adjoin_sqrt(const Rational& r);
  /// sqrt(r) for an element r > 0 of the tower: always a new level.
  Surd adjoin_sqrt(const Surd& r);

  Surd add(const Surd& x, const Surd& y) const;
  Surd sub(const Surd& x, const Surd& y) const;
  Surd mul(const Surd& x, const Surd& y) const;
  Surd scale(const Surd& x, const Rational& q) const;
  int sign(const Surd& x) const;
  /// sign(a b - c d) from doubles where their error bounds settle it, else 2 (then the
  /// caller decides exactly).
  int filtered_difference_sign(const Surd& a, const Surd& b, const Surd& c, const Surd& d) const;
  /// sign(x^2 + y^2 - c) the same way, else 2.
  int filtered_norm_sign(const Surd& x, const Surd& y, const Rational& c) const;
  /// x is a rational: every coefficient but the first is 0 (exact with rational radicands;
  /// else an element may be rational without this saying so).
  static bool is_rational(const Surd& x);
  double value(const Surd& x) const;

 private:
  void mul_into(const Rational* x, const Rational* y, std::size_t level, Rational* out) const;
  int sign_at(const Rational* x, std::size_t level) const;
  /// A bound on |value(x) - x| (false where the doubles cannot give one).
  bool value_bound(const Surd& x, double& bound) const;
  /// The sign from doubles where their error bound settles it, else 2.
  int filtered_sign(const Surd& x) const;

  /// Radicand i has 2^i coefficients (an element of level i).
  std::vector<Surd> radicands_;
  /// The double value of each level's basis root sqrt(r_i), and a bound on its relative
  /// error (infinite where the radicand's double is not known well enough).
  std::vector<double> roots_;
  std::vector<double> root_errors_;
  bool rational_radicands_ = true;
};

}  // namespace polycone::detail
