#pragma once
// Exact vector helpers for the geometry module (internal).
#include <cstddef>
#include <string>
#include <vector>

#include "polycone/geometry/shape.hpp"

namespace polycone::geometry::detail {

inline Point sub(const Point& a, const Point& b) {
  Point r(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) r[i] = a[i] - b[i];
  return r;
}
inline Point add(const Point& a, const Point& b) {
  Point r(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) r[i] = a[i] + b[i];
  return r;
}
inline Point scaled(const Point& a, const Rational& s) {
  Point r(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) r[i] = a[i] * s;
  return r;
}
inline Point negated(const Point& a) { return scaled(a, Rational(-1)); }
inline Rational dot(const Point& a, const Point& b) {
  Rational s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}
inline Point cross(const Point& a, const Point& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
/// The plane's z of a x b.
inline Rational cross2(const Point& a, const Point& b) { return a[0] * b[1] - a[1] * b[0]; }
/// cross2(b - o, c - o): > 0 when o, b, c turn counter-clockwise.
inline Rational orient2(const Point& o, const Point& b, const Point& c) {
  return cross2(sub(b, o), sub(c, o));
}
/// (b - a) x (c - a) . (d - a): > 0 when d is on the side the triangle a, b, c faces.
inline Rational orient3(const Point& a, const Point& b, const Point& c, const Point& d) {
  return dot(cross(sub(b, a), sub(c, a)), sub(d, a));
}
inline bool is_zero(const Point& a) {
  for (const Rational& x : a)
    if (x != 0) return false;
  return true;
}
/// The positive multiple of v that is a primitive integer vector.
inline Point primitive(const Point& v) {
  const Vector w = primitive_integer_vector(v);
  Point r;
  for (const Integer& x : w) r.emplace_back(x);
  return r;
}
/// a and b point the same way (positive multiples).
inline bool same_direction(const Point& a, const Point& b) { return primitive(a) == primitive(b); }
/// a, b, c on one line (3-D or 2-D).
inline bool collinear(const Point& a, const Point& b, const Point& c) {
  if (a.size() == 2) return orient2(a, b, c) == 0;
  return is_zero(cross(sub(b, a), sub(c, a)));
}
/// x on the closed segment [a, b] (a != b).
inline bool on_segment(const Point& x, const Point& a, const Point& b) {
  if (!collinear(a, b, x)) return false;
  const Point ab = sub(b, a);
  const Rational t = dot(sub(x, a), ab);
  return t >= 0 && t <= dot(ab, ab);
}
/// The exact squared distance from x to the segment [a, b].
inline Rational squared_distance_to_segment(const Point& x, const Point& a, const Point& b) {
  const Point ab = sub(b, a);
  Rational t = dot(sub(x, a), ab) / dot(ab, ab);
  if (t < 0) t = 0;
  if (t > 1) t = 1;
  const Point d = sub(x, add(a, scaled(ab, t)));
  return dot(d, d);
}
/// The closest point of [a, b] to x.
inline Point closest_on_segment(const Point& x, const Point& a, const Point& b) {
  const Point ab = sub(b, a);
  Rational t = dot(sub(x, a), ab) / dot(ab, ab);
  if (t < 0) t = 0;
  if (t > 1) t = 1;
  return add(a, scaled(ab, t));
}
/// "(1, 3/2)", for messages.
inline std::string shown(const Point& p) {
  std::string s = "(";
  for (std::size_t i = 0; i < p.size(); ++i) s += (i ? ", " : "") + p[i].get_str();
  return s + ")";
}
/// A distance for messages: the square root of an exact squared distance, in decimals.
std::string shown_distance(const Rational& squared);

}  // namespace polycone::geometry::detail
