#pragma once
// Seeded random spatial grasps with friction, shared by the tests and the benchmarks: k
// fingers on a unit sphere (the normal is the point) or on the box [-1, 1]^3 (the normal is
// the face's), points rounded to 3 decimals, one mu from 0.1 to 0.8 for all fingers.
#include <cmath>
#include <random>

#include "polycone/contact/scene.hpp"

namespace polycone::testing {

inline Rational decimal3(double v) {
  Rational q(static_cast<long>(std::llround(v * 1000)), 1000);
  q.canonicalize();
  return q;
}

inline Scene random_grasp(std::mt19937_64& rng, bool box, std::size_t k) {
  std::normal_distribution<double> g;
  Scene s;
  s.space = Space::spatial;
  const Rational mu(static_cast<long>(1 + rng() % 8), 10);
  for (std::size_t i = 0; i < k; ++i) {
    const double x = g(rng), y = g(rng), z = g(rng);
    const double r = std::sqrt(x * x + y * y + z * z);
    std::vector<Rational> p{decimal3(x / r), decimal3(y / r), decimal3(z / r)};
    Contact c;
    if (box) {  // pushed out to the face of the largest coordinate, inside its border
      std::size_t a = 0;
      for (std::size_t j = 1; j < 3; ++j)
        if (abs(p[j]) > abs(p[a])) a = j;
      const Rational side = p[a] > 0 ? 1 : -1;
      for (std::size_t j = 0; j < 3; ++j) p[j] = j == a ? side : p[j] / abs(p[a]) * Rational(9, 10);
      std::vector<Rational> n{0, 0, 0};
      n[a] = side;
      c.normals = {n};
    } else {
      c.normals = {p};
    }
    c.point = p;
    c.friction = mu;
    s.contacts.push_back(c);
  }
  return s;
}

}  // namespace polycone::testing
