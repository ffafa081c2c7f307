#pragma once
// The geometric kernel: exact points of the plane (Point2) and of space (Point3), typed by
// their dimension so that a planar computation cannot take a spatial point, and the exact
// predicates the geometry module decides with (orientation, collinearity, coplanarity, the
// side of a plane, segments, projections of a plane onto a coordinate plane).
//
// Everything is exact (Rational arithmetic); no answer depends on rounding. The dot and cross
// products are numeric's (polycone/numeric/products.hpp) and work on these points as on any
// vector. Shapes keep the dynamic geometry::Point (shape.hpp), shared by both dimensions and
// by contacts and the file formats; to_point2(), to_point3() and to_point() convert.
//
// Not to be confused with factories.hpp's geometry::Point2 and Point3, which are double
// arrays for building scenes from plain numbers.
#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "polycone/geometry/shape.hpp"
#include "polycone/numeric/integer.hpp"

namespace polycone::geometry::kernel {

/// An exact point or direction of R^N: N rationals. Value-initialized: the origin.
template <std::size_t N>
class Vec {
  static_assert(N == 2 || N == 3, "the plane or space");

 public:
  Vec() = default;
  /// From N numbers (anything a Rational is made from).
  template <class... T>
  requires(sizeof...(T) == N && (std::is_constructible_v<Rational, T> && ...)) Vec(const T&... c)
      : c_{Rational(c)...} {}

  static constexpr std::size_t size() { return N; }
  const Rational& operator[](std::size_t i) const { return c_[i]; }
  Rational& operator[](std::size_t i) { return c_[i]; }
  auto begin() const { return c_.begin(); }
  auto end() const { return c_.end(); }
  auto begin() { return c_.begin(); }
  auto end() { return c_.end(); }

  friend bool operator==(const Vec& a, const Vec& b) { return a.c_ == b.c_; }
  /// Lexicographic, as std::vector<Rational> compares.
  friend bool operator<(const Vec& a, const Vec& b) { return a.c_ < b.c_; }

  Vec& operator+=(const Vec& b) {
    for (std::size_t i = 0; i < N; ++i) c_[i] += b.c_[i];
    return *this;
  }
  Vec& operator-=(const Vec& b) {
    for (std::size_t i = 0; i < N; ++i) c_[i] -= b.c_[i];
    return *this;
  }
  Vec& operator*=(const Rational& s) {
    for (Rational& x : c_) x *= s;
    return *this;
  }
  // Each result is written once into fresh coordinates (GMP works best without aliasing).
  friend Vec operator+(const Vec& a, const Vec& b) {
    Vec r;
    for (std::size_t i = 0; i < N; ++i) r.c_[i] = a.c_[i] + b.c_[i];
    return r;
  }
  friend Vec operator-(const Vec& a, const Vec& b) {
    Vec r;
    for (std::size_t i = 0; i < N; ++i) r.c_[i] = a.c_[i] - b.c_[i];
    return r;
  }
  friend Vec operator*(const Vec& a, const Rational& s) {
    Vec r;
    for (std::size_t i = 0; i < N; ++i) r.c_[i] = a.c_[i] * s;
    return r;
  }
  friend Vec operator*(const Rational& s, const Vec& a) { return a * s; }
  friend Vec operator-(const Vec& a) {
    Vec r;
    for (std::size_t i = 0; i < N; ++i) r.c_[i] = -a.c_[i];
    return r;
  }

 private:
  std::array<Rational, N> c_;
};

using Point2 = Vec<2>;
using Point3 = Vec<3>;

// ---- Conversions to and from the dynamic Point of shapes, contacts and files.

/// The typed point of a dynamic one. @throws std::invalid_argument unless p has N
/// coordinates (callers check sizes on input; this is a programming error).
template <std::size_t N>
Vec<N> typed(const Point& p) {
  if (p.size() != N)
    throw std::invalid_argument("geometry::kernel: a point of " + std::to_string(p.size()) +
                                " coordinates where " + std::to_string(N) + " are expected");
  Vec<N> v;
  for (std::size_t i = 0; i < N; ++i) v[i] = p[i];
  return v;
}
inline Point2 to_point2(const Point& p) { return typed<2>(p); }
inline Point3 to_point3(const Point& p) { return typed<3>(p); }
/// Every point of a list, typed.
template <std::size_t N>
std::vector<Vec<N>> typed(const std::vector<Point>& ps) {
  std::vector<Vec<N>> out;
  out.reserve(ps.size());
  for (const Point& p : ps) out.push_back(typed<N>(p));
  return out;
}
/// The dynamic point.
template <std::size_t N>
Point to_point(const Vec<N>& v) {
  return Point(v.begin(), v.end());
}
template <std::size_t N>
std::vector<Point> to_points(const std::vector<Vec<N>>& vs) {
  std::vector<Point> out;
  out.reserve(vs.size());
  for (const Vec<N>& v : vs) out.push_back(to_point(v));
  return out;
}

// ---- Vectors: these take the typed points and the dynamic Point alike.

/// A vector of Rationals: Point2, Point3 or Point.
template <class V>
concept RationalVector = Coordinates<V> && std::is_same_v<CoordinateOf<V>, Rational>;

template <RationalVector V>
bool is_zero(const V& v) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (v[i] != 0) return false;
  return true;
}
/// The positive multiple of v that is a primitive integer vector (zero stays zero).
template <RationalVector V>
V primitive(const V& v) {
  Vector w;
  if constexpr (std::is_same_v<V, Point>)
    w = primitive_integer_vector(v);
  else
    w = primitive_integer_vector(Point(v.begin(), v.end()));
  V r = v;
  for (std::size_t i = 0; i < v.size(); ++i) r[i] = w[i];
  return r;
}
/// a and b point the same way (positive multiples of each other; both zero counts too).
template <RationalVector V>
bool same_direction(const V& a, const V& b) {
  return primitive(a) == primitive(b);
}
/// The sign of a . b: 1, 0 or -1.
template <RationalVector V>
int sign_of_dot(const V& a, const V& b) {
  return sgn(dot(a, b));
}
/// The outward normal of the edge a -> b of a counter-clockwise polygon: (b - a) turned
/// clockwise, primitive.
inline Point2 outward_normal(const Point2& a, const Point2& b) {
  return primitive(Point2{b[1] - a[1], a[0] - b[0]});
}

// ---- Orientation.

/// Twice the signed area of the triangle a, b, c: cross2(b - a, c - a), > 0 when a, b, c
/// turn counter-clockwise.
inline Rational orient(const Point2& a, const Point2& b, const Point2& c) {
  return cross2(b - a, c - a);
}
/// Six times the signed volume of the tetrahedron a, b, c, d: (b - a) x (c - a) . (d - a),
/// > 0 when d is on the side the triangle a, b, c faces (counter-clockwise seen from d).
inline Rational orient(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  return dot(cross(b - a, c - a), d - a);
}
/// The sign of orient(): 1 counter-clockwise, 0 collinear, -1 clockwise.
inline int orientation(const Point2& a, const Point2& b, const Point2& c) {
  return sgn(orient(a, b, c));
}
/// The sign of orient(): 1, 0 (coplanar) or -1.
inline int orientation(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  return sgn(orient(a, b, c, d));
}
inline bool collinear(const Point2& a, const Point2& b, const Point2& c) {
  return orient(a, b, c) == 0;
}
inline bool collinear(const Point3& a, const Point3& b, const Point3& c) {
  return is_zero(cross(b - a, c - a));
}
inline bool coplanar(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  return orient(a, b, c, d) == 0;
}
/// The side of the plane n . x = c that x is on: 1 above (where n points), 0 on, -1 below.
inline int side_of_plane(const Point3& n, const Rational& c, const Point3& x) {
  return sgn(dot(n, x) - c);
}
/// p in the closed triangle a, b, c, which turns counter-clockwise.
inline bool in_closed_triangle(const Point2& p, const Point2& a, const Point2& b, const Point2& c) {
  return orient(a, b, p) >= 0 && orient(b, c, p) >= 0 && orient(c, a, p) >= 0;
}

// ---- Segments.

/// x on the closed segment [a, b] (a != b).
template <std::size_t N>
bool on_segment(const Vec<N>& x, const Vec<N>& a, const Vec<N>& b) {
  if (!collinear(a, b, x)) return false;
  const Vec<N> ab = b - a;
  const Rational t = dot(x - a, ab);
  return t >= 0 && t <= dot(ab, ab);
}
/// The closest point of the segment [a, b] (a != b) to x, exact.
template <std::size_t N>
Vec<N> closest_on_segment(const Vec<N>& x, const Vec<N>& a, const Vec<N>& b) {
  const Vec<N> ab = b - a;
  Rational t = dot(x - a, ab) / dot(ab, ab);
  if (t < 0) t = 0;
  if (t > 1) t = 1;
  return a + ab * t;
}
/// The exact squared distance from x to the segment [a, b] (a != b).
template <std::size_t N>
Rational squared_distance_to_segment(const Vec<N>& x, const Vec<N>& a, const Vec<N>& b) {
  const Vec<N> d = x - closest_on_segment(x, a, b);
  return dot(d, d);
}

// ---- A plane seen along a coordinate axis.

/// The axis k where the normal n of a plane is largest in magnitude (the first of equals):
/// dropping it projects the plane onto a coordinate plane one to one, so that nothing
/// collapses (orientation is kept or flipped as a whole, by the sign of n[k] and by k).
inline std::size_t drop_axis(const Point3& n) {
  std::size_t k = 0;
  for (std::size_t i = 1; i < 3; ++i)
    if (abs(n[i]) > abs(n[k])) k = i;
  return k;
}
/// p with coordinate k dropped.
inline Point2 project(const Point3& p, std::size_t k) {
  return k == 0 ? Point2{p[1], p[2]} : k == 1 ? Point2{p[0], p[2]} : Point2{p[0], p[1]};
}
/// The point of the plane n . y = c (n[k] != 0) that projects to q.
inline Point3 lift(const Point2& q, std::size_t k, const Point3& n, const Rational& c) {
  Point3 p;
  for (std::size_t i = 0, j = 0; i < 3; ++i)
    if (i != k) p[i] = q[j++];
  Rational s = c;
  for (std::size_t i = 0; i < 3; ++i)
    if (i != k) s -= n[i] * p[i];
  p[k] = s / n[k];
  return p;
}

// ---- Messages.

/// "(1, 3/2)", for messages.
template <RationalVector V>
std::string shown(const V& p) {
  std::string s = "(";
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (i) s += ", ";
    s += p[i].get_str();
  }
  return s + ")";
}

}  // namespace polycone::geometry::kernel
