#pragma once
// The dot and cross products, once for the whole library: over any vector that has size()
// and operator[] (Vector, std::vector<Rational>, the geometry kernel's Point2 and Point3,
// std::array, the pictures' points), in any field whose arithmetic is the operators
// (Integer, Rational, double) or is passed in (the quadratic tower's Surds, whose sums and
// products go through the tower: `dot(u, v, tower)`).
//
// The products are evaluated as written: dot(a, b) = a0 b0 + a1 b1 + ... from the left,
// cross2(a, b) = a0 b1 - a1 b0, so that double results are the same bits as the
// hand-written formulas they replace.
#include <gmpxx.h>

#include <concepts>
#include <cstddef>
#include <type_traits>
#include <utility>
#include <vector>

namespace polycone {

/// A vector of coordinates: v.size() and v[i].
template <class V>
concept Coordinates = requires(const V& v, std::size_t i) {
  v[i];
  { v.size() } -> std::convertible_to<std::size_t>;
};

/// The type of a vector's coordinates.
template <Coordinates V>
using CoordinateOf = std::remove_cvref_t<decltype(std::declval<const V&>()[0])>;

/// The field arithmetic of the operators +, - and * (the default of the products).
struct Operators {
  template <class T>
  T add(const T& a, const T& b) const {
    return a + b;
  }
  template <class T>
  T sub(const T& a, const T& b) const {
    return a - b;
  }
  template <class T>
  T mul(const T& a, const T& b) const {
    return a * b;
  }
};

/// a . b over the first a.size() coordinates (b at least as long); 0 for empty vectors.
template <Coordinates A, Coordinates B, class Field = Operators>
CoordinateOf<A> dot(const A& a, const B& b, const Field& field = {}) {
  using T = CoordinateOf<A>;
  const std::size_t n = a.size();
  if (n == 0) return T(0);
  if constexpr (std::is_same_v<Field, Operators>) {
    T s = a[0] * b[0];
    for (std::size_t i = 1; i < n; ++i) s += a[i] * b[i];
    return s;
  } else {
    T s = field.mul(a[0], b[0]);
    for (std::size_t i = 1; i < n; ++i) s = field.add(s, field.mul(a[i], b[i]));
    return s;
  }
}

/// Integer vectors: a . b over the common length (GMP's fused multiply-add). Defined in
/// src/numeric/integer.cpp.
mpz_class dot(const std::vector<mpz_class>& a, const std::vector<mpz_class>& b);

/// a x b of two 3-vectors, of a's type (A{x, y, z}).
template <Coordinates A, class Field = Operators>
A cross(const A& a, const A& b, const Field& field = {}) {
  if constexpr (std::is_same_v<Field, Operators>)
    return A{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  else
    return A{field.sub(field.mul(a[1], b[2]), field.mul(a[2], b[1])),
             field.sub(field.mul(a[2], b[0]), field.mul(a[0], b[2])),
             field.sub(field.mul(a[0], b[1]), field.mul(a[1], b[0]))};
}

/// The z of a x b for two plane vectors: a0 b1 - a1 b0 (> 0 when b is counter-clockwise of
/// a).
template <Coordinates A, Coordinates B, class Field = Operators>
CoordinateOf<A> cross2(const A& a, const B& b, const Field& field = {}) {
  if constexpr (std::is_same_v<Field, Operators>)
    return a[0] * b[1] - a[1] * b[0];
  else
    return field.sub(field.mul(a[0], b[1]), field.mul(a[1], b[0]));
}

}  // namespace polycone
