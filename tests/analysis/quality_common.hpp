#pragma once
// Shared by the quality tests: seeded random grasps (planar and spatial, with and without
// friction, soft fingers and "any" contacts) and rigid motions with rational rotations.
#include <cmath>
#include <random>
#include <vector>

#include "polycone/analysis/quality.hpp"
#include "polycone/contact/scene.hpp"
#include "support/random_grasps.hpp"

namespace polycone::testing {

using Q = std::vector<Rational>;

// A grasp and the frame its quality is measured in.
struct FramedGrasp {
  Scene scene;
  QualityFrame frame;
};

// epsilon_quality of the grasp in its frame.
inline GraspQuality quality_of(const FramedGrasp& g, QualityOptions options = {}) {
  options.frame = g.frame;
  return epsilon_quality(g.scene, options);
}

// A rational in [-1, 1] with denominator 1000.
inline Rational unit_decimal(std::mt19937_64& rng) {
  Rational r(static_cast<long>(rng() % 2001) - 1000, 1000);
  r.canonicalize();
  return r;
}

inline Rational fraction(long p, long q) {
  Rational r(p, q);
  r.canonicalize();
  return r;
}

// k fingers on the unit circle (planar) with the outward normal (the point itself: its
// length is irrational in general, which the quality rounds), or on the square [-1, 1]^2
// with the side's normal; mu from {0, 1/10, ..., 8/10}; sometimes a finger on a corner of
// the square ("any" of the two sides' normals); a random centroid near the origin.
inline FramedGrasp random_planar_grasp(std::mt19937_64& rng, std::size_t k) {
  Scene s;
  s.space = Space::planar;
  const bool square = rng() % 2 == 0;
  const Rational mu = fraction(static_cast<long>(rng() % 9), 10);
  for (std::size_t i = 0; i < k; ++i) {
    Contact c;
    if (square && rng() % 6 == 0) {  // a corner
      const Rational sx = rng() % 2 ? 1 : -1, sy = rng() % 2 ? 1 : -1;
      c.point = {sx, sy};
      c.normals = {{sx, 0}, {0, sy}};
      c.combine = Combine::any;
    } else if (square) {
      const std::size_t axis = rng() % 2;
      const Rational side = rng() % 2 ? 1 : -1;
      c.point = {unit_decimal(rng) * Rational(9, 10), unit_decimal(rng) * Rational(9, 10)};
      c.point[axis] = side;
      Q n{0, 0};
      n[axis] = side;
      c.normals = {n};
    } else {
      const double t = 2 * M_PI * static_cast<double>(rng() % 100000) / 100000.0;
      c.point = {decimal3(std::cos(t)), decimal3(std::sin(t))};
      c.normals = {c.point};
    }
    if (mu > 0) c.friction = mu;
    s.contacts.push_back(c);
  }
  QualityFrame frame;
  frame.centroid = Q{unit_decimal(rng) / 5, unit_decimal(rng) / 5};
  return {s, frame};
}

// Spatial: random_grasp() (sphere or box, with friction), here with friction_edges edges, or
// frictionless (mu dropped), or with soft fingers of torsion 1/10 to 1/2.
inline FramedGrasp random_spatial_grasp(std::mt19937_64& rng, std::size_t k, bool friction,
                                        bool soft, std::size_t edges) {
  Scene s = random_grasp(rng, rng() % 2 == 0, k);
  s.friction_edges = edges;
  for (auto& c : s.contacts) {
    if (!friction) c.friction.reset();
    if (soft) {
      c.soft = true;
      c.torsion = fraction(static_cast<long>(1 + rng() % 5), 10);
    }
  }
  QualityFrame frame;
  frame.centroid = Q{unit_decimal(rng) / 5, unit_decimal(rng) / 5, unit_decimal(rng) / 5};
  return {s, frame};
}

// A rigid motion x -> R x + t with R exactly orthogonal and rational.
struct Motion {
  std::vector<Q> rotation;
  Q translation;
  Q apply(const Q& x) const {
    Q y(x.size(), Rational(0));
    for (std::size_t i = 0; i < x.size(); ++i)
      for (std::size_t j = 0; j < x.size(); ++j) y[i] += rotation[i][j] * x[j];
    for (std::size_t i = 0; i < x.size(); ++i) y[i] += translation[i];
    return y;
  }
  Q turn(const Q& v) const {
    Q y(v.size(), Rational(0));
    for (std::size_t i = 0; i < v.size(); ++i)
      for (std::size_t j = 0; j < v.size(); ++j) y[i] += rotation[i][j] * v[j];
    return y;
  }
};

// The rotation of the Pythagorean triple (3, 4, 5) and a translation.
inline Motion planar_motion() {
  return {{{fraction(3, 5), fraction(-4, 5)}, {fraction(4, 5), fraction(3, 5)}},
          {fraction(7, 3), fraction(-5, 2)}};
}

// The rotation of the quaternion (1, 2, 3, 4) / sqrt(30), exactly rational, and a translation.
inline Motion spatial_motion() {
  const long a = 1, b = 2, c = 3, d = 4, n = a * a + b * b + c * c + d * d;
  auto q = [&](long v) { return fraction(v, n); };
  return {{{q(a * a + b * b - c * c - d * d), q(2 * (b * c - a * d)), q(2 * (b * d + a * c))},
           {q(2 * (b * c + a * d)), q(a * a - b * b + c * c - d * d), q(2 * (c * d - a * b))},
           {q(2 * (b * d - a * c)), q(2 * (c * d + a * b)), q(a * a - b * b - c * c + d * d)}},
          {fraction(3, 2), fraction(-1, 7), Rational(5)}};
}

inline FramedGrasp moved(const FramedGrasp& g, const Motion& m) {
  FramedGrasp out = g;
  for (auto& c : out.scene.contacts) {
    c.point = m.apply(c.point);
    for (auto& n : c.normals) n = m.turn(n);
  }
  if (out.frame.centroid) out.frame.centroid = m.apply(*out.frame.centroid);
  for (auto& v : out.frame.vertices) v = m.apply(v);
  return out;
}

}  // namespace polycone::testing
