#pragma once
// Exact vector helpers for the geometry module (internal): the arithmetic of the dynamic
// Point, for the code where the dimension is not known at compile time (contacts, poses).
// The typed points and every predicate are the kernel's (polycone/geometry/kernel.hpp),
// which this header brings into the module's detail namespace; dot and cross are
// numeric's (polycone/numeric/products.hpp).
#include <cstddef>
#include <string>
#include <vector>

#include "polycone/geometry/kernel.hpp"
#include "polycone/geometry/shape.hpp"

namespace polycone::geometry::detail {

using namespace kernel;  // the module's own kernel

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
inline Point negated(const Point& a) {
  Point r(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) r[i] = -a[i];
  return r;
}
/// A distance for messages: the square root of an exact squared distance, in decimals.
std::string shown_distance(const Rational& squared);

}  // namespace polycone::geometry::detail
