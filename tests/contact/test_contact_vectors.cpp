// The contact module's maps (CONVENTIONS.md 2; Hirai and Asada, eq. 4-6): the contact vector
// d = [n; x cross n] and the wrench direction [f; x cross f], checked against the cross
// product worked out by hand on each coordinate and against their defining property (d . dq
// is the normal velocity of the body's point x under the twist dq = [v; w]: n . (v + w x x));
// the friction cones' edges, checked exactly against the Coulomb cone they bracket.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "polycone/contact/friction.hpp"
#include "polycone/contact/scene.hpp"
#include "polycone/numeric/integer.hpp"

namespace polycone {
namespace {

using Q = std::vector<Rational>;

Rational q(long n, long d = 1) {
  Rational r(n, d);
  r.canonicalize();
  return r;
}

// The vector as rationals, and whether `v` is a positive multiple of `w` (primitive).
bool positive_multiple(const Vector& v, const Q& w) {
  if (v.size() != w.size()) return false;
  std::optional<Rational> ratio;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Rational vi(v[i]);
    if (w[i] == 0) {
      if (vi != 0) return false;
      continue;
    }
    const Rational r = vi / w[i];
    if (r <= 0 || (ratio && *ratio != r)) return false;
    ratio = r;
  }
  return ratio.has_value();
}

bool primitive(const Vector& v) {
  Integer g = 0;
  for (const auto& x : v) g = gcd(g, Integer(abs(x)));
  return g == 1;
}

TEST(ContactVector, PlanarByHand) {
  // x = (2, 1), n = (0, 1): x cross n = 2 * 1 - 1 * 0 = 2, so d = (0, 1, 2).
  const Vector d = contact_vector(Space::planar, {q(2), q(1)}, {q(0), q(1)});
  EXPECT_EQ(d, (Vector{0, 1, 2}));
  // Rationals are scaled to a primitive integer vector: x = (1/2, -1/3), n = (3/4, 1/4):
  // x cross n = 1/2 * 1/4 - (-1/3) * 3/4 = 1/8 + 1/4 = 3/8, d ~ (3/4, 1/4, 3/8) ~ (6, 2, 3).
  const Vector e = contact_vector(Space::planar, {q(1, 2), q(-1, 3)}, {q(3, 4), q(1, 4)});
  EXPECT_EQ(e, (Vector{6, 2, 3}));
}

TEST(ContactVector, SpatialByHand) {
  // x = (1, 2, 3), n = (0, 0, 1): x cross n = (2 * 1 - 3 * 0, 3 * 0 - 1 * 1, 1 * 0 - 2 * 0)
  // = (2, -1, 0).
  const Vector d = contact_vector(Space::spatial, {q(1), q(2), q(3)}, {q(0), q(0), q(1)});
  EXPECT_EQ(d, (Vector{0, 0, 1, 2, -1, 0}));
  // The same force as a wrench direction: [f; x cross f] with f = (0, 0, 2) is a positive
  // multiple of (0, 0, 2, 4, -2, 0), primitive (0, 0, 1, 2, -1, 0).
  EXPECT_EQ(wrench_direction(Space::spatial, {q(1), q(2), q(3)}, {q(0), q(0), q(2)}), d);
}

// d . [v; w] = n . (v + w x x) for random rational x, n and integer twists: the defining
// property of the contact vector (the normal velocity of the point x).
TEST(ContactVector, IsTheNormalVelocity) {
  std::mt19937 rng(27);
  std::uniform_int_distribution<int> small(-6, 6);
  std::uniform_int_distribution<int> den(1, 5);
  for (int trial = 0; trial < 300; ++trial) {
    const bool spatial = trial % 2 == 1;
    const std::size_t k = spatial ? 3 : 2;
    Q x(k), n(k);
    for (std::size_t i = 0; i < k; ++i) x[i] = q(small(rng), den(rng));
    do {
      for (std::size_t i = 0; i < k; ++i) n[i] = q(small(rng), den(rng));
    } while (n == Q(k, q(0)));
    const Space space = spatial ? Space::spatial : Space::planar;
    const Vector d = contact_vector(space, x, n);
    ASSERT_TRUE(primitive(d));
    // a twist: v, then w (planar: one angular speed)
    Q v(k), w(spatial ? 3 : 1);
    for (auto& c : v) c = q(small(rng));
    for (auto& c : w) c = q(small(rng));
    // point velocity v + w x x
    Q vel = v;
    if (spatial) {
      vel[0] += w[1] * x[2] - w[2] * x[1];
      vel[1] += w[2] * x[0] - w[0] * x[2];
      vel[2] += w[0] * x[1] - w[1] * x[0];
    } else {
      vel[0] += -w[0] * x[1];
      vel[1] += w[0] * x[0];
    }
    Rational normal_speed = 0;
    for (std::size_t i = 0; i < k; ++i) normal_speed += n[i] * vel[i];
    Q twist = v;
    twist.insert(twist.end(), w.begin(), w.end());
    Rational dq = 0;
    for (std::size_t i = 0; i < d.size(); ++i) dq += Rational(d[i]) * twist[i];
    // d is a positive multiple of [n; x cross n]: the signs agree, and both vanish together
    EXPECT_EQ(sgn(dq), sgn(normal_speed)) << "trial " << trial;
    // and the whole vector is that multiple
    Q expected = n;
    if (spatial) {
      expected.push_back(x[1] * n[2] - x[2] * n[1]);
      expected.push_back(x[2] * n[0] - x[0] * n[2]);
      expected.push_back(x[0] * n[1] - x[1] * n[0]);
    } else {
      expected.push_back(x[0] * n[1] - x[1] * n[0]);
    }
    EXPECT_TRUE(positive_multiple(d, expected)) << "trial " << trial;
  }
}

TEST(FrictionEdges, PlanarAreExact) {
  // n = (0, 1), mu = 1/2: the edges are n +- mu n_perp = (+-1/2, 1), on the cone's boundary.
  const auto edges = friction_edges(Space::planar, {q(0), q(1)}, q(1, 2), 2);
  ASSERT_EQ(edges.size(), 2u);
  for (const auto& e : edges) {
    ASSERT_EQ(e.size(), 2u);
    EXPECT_EQ(abs(e[0] / e[1]), q(1, 2));  // |f_t| / f_n = mu exactly
    EXPECT_GT(e[1], 0);
  }
  EXPECT_NE(edges[0], edges[1]);
  // mu = 0: the normal alone
  EXPECT_EQ(friction_edges(Space::planar, {q(0), q(1)}, q(0), 2).size(), 1u);
}

TEST(FrictionEdges, SpatialPyramidsBracketTheCone) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> small(-5, 5);
  for (int trial = 0; trial < 40; ++trial) {
    Q n(3);
    do {
      for (auto& c : n) c = q(small(rng), 1 + trial % 3);
    } while (n == Q(3, q(0)));
    const Rational mu = q(1 + trial % 4, 4);
    const std::size_t edges = 3 + trial % 6;
    // inscribed: every edge exactly inside K
    const auto inner = friction_edges(Space::spatial, n, mu, edges);
    EXPECT_EQ(inner.size(), edges);
    for (const auto& e : inner) EXPECT_TRUE(in_coulomb_cone(e, n, mu)) << "trial " << trial;
    // circumscribed: every edge outside or on K, and K's axis n inside all of its faces
    const Matrix outer = circumscribed_friction_edges(n, mu, edges);
    EXPECT_EQ(outer.size(), edges);
    for (const auto& e : outer) {
      ASSERT_TRUE(primitive(e));
      Q f;
      for (const auto& c : e) f.push_back(Rational(c));
      // an edge of a pyramid that holds K lies on or outside K: strictly inside it would
      // leave part of K's boundary outside the pyramid
      Rational fn = 0, ff = 0, nn = 0;
      for (std::size_t i = 0; i < 3; ++i) fn += f[i] * n[i], ff += f[i] * f[i], nn += n[i] * n[i];
      EXPECT_GT(fn, 0);
      EXPECT_GE(ff * nn - fn * fn, mu * mu * fn * fn) << "trial " << trial;
    }
  }
}

}  // namespace
}  // namespace polycone
