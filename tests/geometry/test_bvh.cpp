// The bounding-volume hierarchy (src/geometry/bvh.hpp) against a brute force, and the
// self-intersection check (src/geometry/self_intersection.hpp) on hand-made cases.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <random>
#include <set>
#include <string>
#include <utility>

#include "geometry/bvh.hpp"
#include "geometry/self_intersection.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/geometry/polyhedron.hpp"

namespace polycone::geometry::detail {
namespace {

using kernel::Point3;
using Tri = std::array<Point3, 3>;

// Random triangles in [0, 8]^3 with coordinates in sixteenths, sides up to 2: many
// touching boxes (shared coordinates), some exactly.
std::vector<Tri> soup(std::mt19937_64& rng, int n) {
  std::uniform_int_distribution<int> at(0, 128), near(-32, 32);
  std::vector<Tri> out;
  for (int i = 0; i < n; ++i) {
    Tri t;
    const Point3 c{Rational(at(rng), 16), Rational(at(rng), 16), Rational(at(rng), 16)};
    for (Point3& p : t)
      p = c + Point3{Rational(near(rng), 16), Rational(near(rng), 16), Rational(near(rng), 16)};
    out.push_back(t);
  }
  return out;
}

// The exact boxes of the two triangles share a point.
bool exact_touch(const Tri& a, const Tri& b) {
  for (std::size_t k = 0; k < 3; ++k) {
    Rational alo = a[0][k], ahi = a[0][k], blo = b[0][k], bhi = b[0][k];
    for (const Point3& p : a) alo = std::min(alo, p[k]), ahi = std::max(ahi, p[k]);
    for (const Point3& p : b) blo = std::min(blo, p[k]), bhi = std::max(bhi, p[k]);
    if (ahi < blo || bhi < alo) return false;
  }
  return true;
}

Box box_of(const Tri& t) {
  Box b;
  for (const Point3& p : t) b.add(point_box(p));
  return b;
}

TEST(Bvh, PairsHoldEveryTouchingPairOfTheBruteForce) {
  std::mt19937_64 rng(28);
  for (int round = 0; round < 5; ++round) {
    const std::vector<Tri> a = soup(rng, 300), b = soup(rng, 250);
    std::vector<Box> ba, bb;
    for (const Tri& t : a) ba.push_back(box_of(t));
    for (const Tri& t : b) bb.push_back(box_of(t));
    const Bvh ta(ba), tb(bb);
    std::set<std::pair<std::size_t, std::size_t>> got, self;
    ta.pairs(tb, [&](std::size_t i, std::size_t j) { EXPECT_TRUE(got.insert({i, j}).second); });
    ta.self_pairs([&](std::size_t i, std::size_t j) {
      EXPECT_NE(i, j);
      EXPECT_TRUE(self.insert({std::min(i, j), std::max(i, j)}).second);  // once each
    });
    std::size_t touching = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      for (std::size_t j = 0; j < b.size(); ++j)
        if (exact_touch(a[i], b[j])) {
          ++touching;
          EXPECT_TRUE(got.count({i, j})) << i << " " << j;
        }
      for (std::size_t j = i + 1; j < a.size(); ++j)
        if (exact_touch(a[i], a[j])) {
          EXPECT_TRUE(self.count({i, j})) << i << " " << j;
        }
      // a point query at a corner finds the triangle
      std::vector<std::size_t> found;
      ta.query(point_box(a[i][1]), [&](std::size_t k) { found.push_back(k); });
      EXPECT_NE(std::find(found.begin(), found.end(), i), found.end());
    }
    EXPECT_GT(touching, 100u);
    // the outward rounding keeps the tree's pairs close to the exact ones
    EXPECT_LT(got.size(), 2 * touching);
  }
}

TEST(Bvh, RaysAgainstBoxesFromOutside) {
  // A ray from outside the box meets it iff it meets one of its six closed faces at t > 0.
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> c(-8, 8);
  int hits = 0, misses = 0;
  for (int i = 0; i < 3000; ++i) {
    Box b;
    b.lo[0] = -1, b.lo[1] = -2, b.lo[2] = 0.5;
    b.hi[0] = 2, b.hi[1] = 1, b.hi[2] = 3;
    const Point3 x{Rational(c(rng), 2), Rational(c(rng), 2), Rational(c(rng), 2)};
    const Point3 r{Rational(c(rng)), Rational(c(rng)), Rational(c(rng))};
    bool outside = false;
    for (int k = 0; k < 3; ++k)
      outside = outside || x[static_cast<std::size_t>(k)] < Rational(b.lo[k]) ||
                x[static_cast<std::size_t>(k)] > Rational(b.hi[k]);
    if (!outside || is_zero(r)) continue;
    bool meets = false;
    for (int k = 0; k < 3 && !meets; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      if (r[kk] == 0) continue;
      for (double face : {b.lo[k], b.hi[k]}) {
        const Rational t = (Rational(face) - x[kk]) / r[kk];
        if (t <= 0) continue;
        bool in = true;
        for (int m = 0; m < 3; ++m) {
          const auto mm = static_cast<std::size_t>(m);
          const Rational y = x[mm] + r[mm] * t;
          in = in && (m == k || (y >= Rational(b.lo[m]) && y <= Rational(b.hi[m])));
        }
        meets = meets || in;
      }
    }
    (meets ? hits : misses) += 1;
    EXPECT_EQ(ray_meets_box(x, r, b), meets) << shown(x) << " " << shown(r);
  }
  EXPECT_GT(hits, 200);
  EXPECT_GT(misses, 200);
}

// A surface given by its triangles only (the check reads triangles, faces, normals and
// source faces): each triangle its own face, normals from the corners' order.
Polyhedron triangles(const std::vector<Point>& v,
                     const std::vector<std::array<std::size_t, 3>>& ts) {
  Polyhedron p;
  p.vertices = v;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    p.triangles.push_back(ts[i]);
    p.face_of.push_back(i);
    p.source_face.push_back(10 + i);
    const Point3 a = kernel::to_point3(v[ts[i][0]]), b = kernel::to_point3(v[ts[i][1]]),
                 c = kernel::to_point3(v[ts[i][2]]);
    p.face_normals.push_back(kernel::to_point(kernel::primitive(cross(b - a, c - a))));
  }
  return p;
}

std::string fault(const Polyhedron& p) {
  try {
    check_self_intersections(p, "m");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

Point P(Rational x, Rational y, Rational z) { return {x, y, z}; }

TEST(SelfIntersection, HandMadePairs) {
  // sharing an edge, at a right angle: only the edge in common
  EXPECT_EQ(
      fault(triangles({P(0, 0, 0), P(1, 0, 0), P(0, 1, 0), P(0, 0, 1)}, {{0, 1, 2}, {1, 0, 3}})),
      "");
  // sharing the edge 0-1 and folded flat onto each other (opposite normals, one side)
  EXPECT_EQ(
      fault(triangles({P(0, 0, 0), P(2, 0, 0), P(1, 1, 0), P(1, 2, 0)}, {{0, 1, 2}, {1, 0, 3}})),
      "m: faces 10 and 11 fold onto each other along edge 0-1: the surface intersects itself");
  // sharing vertex 0, crossing planes whose common line runs inside both corners: (1,1,1)
  // direction from the origin is in both (x + y, z) corners
  EXPECT_EQ(fault(triangles({P(0, 0, 0), P(2, 0, 2), P(0, 2, 2), P(2, 2, 0), P(1, 1, 3)},
                            {{0, 1, 2}, {0, 3, 4}})),
            "m: faces 10 and 11 overlap at their common vertex 0: the surface intersects itself");
  // sharing vertex 0 only, in one plane, side by side: fine; overlapping: a fault
  EXPECT_EQ(fault(triangles({P(0, 0, 0), P(2, 0, 0), P(0, 2, 0), P(-2, 0, 0), P(0, -2, 0)},
                            {{0, 1, 2}, {0, 3, 4}})),
            "");
  EXPECT_EQ(fault(triangles({P(0, 0, 0), P(2, 0, 0), P(0, 2, 0), P(2, 1, 0), P(1, 2, 0)},
                            {{0, 1, 2}, {0, 3, 4}})),
            "m: faces 10 and 11 overlap at their common vertex 0: the surface intersects itself");
  // no common vertex: apart; touching at a point (a corner on the other's face) is a fault
  EXPECT_EQ(
      fault(triangles({P(0, 0, 0), P(2, 0, 0), P(0, 2, 0), P(0, 0, 1), P(1, 0, 1), P(0, 1, 1)},
                      {{0, 1, 2}, {3, 4, 5}})),
      "");
  EXPECT_EQ(
      fault(triangles({P(0, 0, 0), P(4, 0, 0), P(0, 4, 0), P(1, 1, 0), P(1, 1, 2), P(2, 1, 2)},
                      {{0, 1, 2}, {3, 4, 5}})),
      "m: faces 10 and 11 intersect at (1, 1, 0): the surface intersects itself");
  // crossing through each other
  EXPECT_EQ(
      fault(triangles({P(0, 0, 0), P(4, 0, 0), P(0, 4, 0), P(1, 1, -1), P(1, 1, 1), P(2, 2, 1)},
                      {{0, 1, 2}, {3, 4, 5}}))
          .find("m: faces 10 and 11 intersect at"),
      0u);
}

TEST(SelfIntersection, ClosedMeshesPassAndTwoTetrahedraDoNot) {
  // a finely triangulated box: every pair of its 1,200 triangles decided, none meets
  std::vector<Point> v;
  std::vector<std::vector<std::size_t>> f;
  const int n = 10;
  std::map<std::array<int, 3>, std::size_t> id;
  const auto at = [&](std::array<int, 3> g) {
    auto [it, fresh] = id.try_emplace(g, v.size());
    if (fresh) v.push_back(P(g[0], g[1], g[2]));
    return it->second;
  };
  for (int a = 0; a < 3; ++a)
    for (int s : {0, n})
      for (int u = 0; u < n; ++u)
        for (int w = 0; w < n; ++w) {
          std::array<std::size_t, 4> q;
          const int uv[4][2] = {{u, w}, {u + 1, w}, {u + 1, w + 1}, {u, w + 1}};
          for (int i = 0; i < 4; ++i) {
            std::array<int, 3> g;
            g[a] = s;
            g[(a + 1) % 3] = uv[i][0];
            g[(a + 2) % 3] = uv[i][1];
            q[i] = at(g);
          }
          if (s == 0) std::swap(q[1], q[3]);
          f.push_back({q[0], q[1], q[2]});
          f.push_back({q[0], q[2], q[3]});
        }
  EXPECT_NO_THROW(make_polyhedron(v, f, "box"));
  // tests/cli_geometry/bad/self_intersecting.obj: the second tetrahedron's apex pokes up
  // through the first's face 0 (its sides, faces 5-7, cross it)
  const std::vector<Point> t = {P(0, 0, 0), P(4, 0, 0),    P(0, 4, 0),  P(0, 0, 4),
                                P(1, 1, 1), P(-1, -1, -2), P(3, 0, -2), P(0, 3, -2)};
  const std::vector<std::vector<std::size_t>> tf = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3},
                                                    {5, 7, 6}, {4, 5, 6}, {4, 6, 7}, {4, 7, 5}};
  try {
    make_polyhedron(t, tf, "tets");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find("tets: faces 0 and 5 intersect at "), 0u) << e.what();
  }
  // apart (the second moved down by 2): no error
  std::vector<Point> apart = t;
  for (std::size_t i = 4; i < 8; ++i) apart[i][2] -= 2;
  EXPECT_NO_THROW(make_polyhedron(apart, tf, "tets"));
}

}  // namespace
}  // namespace polycone::geometry::detail
