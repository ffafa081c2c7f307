#pragma once
// Seeded random frictionless scenes for the contact-mode tests and benchmarks: k contacts on
// the faces of the box [-2, 2]^n with the faces' normals (many degeneracies: parallel and
// coplanar contacts), or at integer points in [-3, 3]^n with integer normals pointing into a
// lower half space (a body resting on bumps, so the cones are rarely {0}). The kind is drawn
// per scene.
#include <random>

#include "polycone/contact/scene.hpp"

namespace polycone::testing {

inline Rational small_integer(std::mt19937_64& rng, int lo, int hi) {
  return Rational(lo + static_cast<long>(rng() % static_cast<unsigned long>(hi - lo + 1)));
}

inline Scene random_contact_scene(std::mt19937_64& rng, Space space, std::size_t k) {
  Scene s;
  s.space = space;
  const std::size_t n = point_dim(space);
  const bool box = rng() % 2 == 0;
  for (std::size_t i = 0; i < k; ++i) {
    Contact c;
    c.point.resize(n);
    std::vector<Rational> normal(n, Rational(0));
    if (box) {
      const std::size_t axis = rng() % n;
      const Rational side = rng() % 2 ? 1 : -1;
      for (std::size_t j = 0; j < n; ++j)
        c.point[j] = j == axis ? 2 * side : small_integer(rng, -2, 2);
      normal[axis] = side;
    } else {
      for (std::size_t j = 0; j < n; ++j) {
        c.point[j] = small_integer(rng, -3, 3);
        normal[j] = small_integer(rng, -2, 2);
      }
      normal[n - 1] = small_integer(rng, -3, -1);
    }
    c.normals = {normal};
    s.contacts.push_back(c);
  }
  return s;
}

}  // namespace polycone::testing
