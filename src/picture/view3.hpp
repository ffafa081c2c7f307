#pragma once
// Internal: the 3-D vectors and the one orthographic view of the spatial pictures
// (spatial_picture.cpp, polytope_picture.cpp), in doubles; the products are the library's
// (numeric/products.hpp).
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "polycone/numeric/integer.hpp"
#include "polycone/numeric/products.hpp"

namespace polycone::picture::detail {

using V3 = std::array<double, 3>;

/// The first three coordinates as doubles, the missing ones 0.
inline V3 v3(const std::vector<Rational>& x) {
  return {x.size() > 0 ? x[0].get_d() : 0, x.size() > 1 ? x[1].get_d() : 0,
          x.size() > 2 ? x[2].get_d() : 0};
}
inline V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline V3 unit3(const V3& a) {
  const double n = std::sqrt(dot(a, a));
  return n > 0 ? V3{a[0] / n, a[1] / n, a[2] / n} : V3{0, 0, 0};
}

/// The view: screen right and up, and `toward` the eye (depth), seen from azimuth -55
/// degrees and elevation 25 with z up.
struct View3 {
  V3 right, up, toward;
};
inline View3 standard_view() {
  const double az = -55 * std::numbers::pi / 180, el = 25 * std::numbers::pi / 180;
  View3 v;
  v.toward = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
  v.right = unit3(cross(V3{0, 0, 1}, v.toward));
  v.up = cross(v.toward, v.right);
  return v;
}

}  // namespace polycone::picture::detail
