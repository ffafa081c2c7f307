// The exact interior-overlap test (geometry/overlap.hpp) and its use in contacts_between():
// two shapes whose interiors meet are refused with a point inside both, every touching pair
// is accepted. Oracle: unions of unit cubes (voxels) at offsets in halves, whose interiors
// meet iff two of their cubes do (the cubes' interiors meet iff every coordinate differs by
// less than 1): a closed form, independent of the meshes, the pieces and the LP.
#include <gtest/gtest.h>

#include <array>
#include <map>
#include <random>
#include <set>
#include <string>

#include "polycone/core/errors.hpp"
#include "polycone/geometry/contacts.hpp"
#include "polycone/geometry/convex_pieces.hpp"
#include "polycone/geometry/factories.hpp"
#include "polycone/geometry/locate.hpp"
#include "polycone/geometry/overlap.hpp"
#include "polycone/geometry/polyhedron.hpp"

namespace polycone::geometry {
namespace {

using Cell = std::array<int, 3>;

// The surface of a union of unit cubes [c, c + 1] (c in `cells`) moved by `shift`: every
// square between a cube and an empty cell, counter-clockwise from outside.
Polyhedron voxels(const std::set<Cell>& cells, const Point& shift) {
  std::map<Cell, std::size_t> index;
  std::vector<Point> vertices;
  const auto vertex = [&](const Cell& g) {
    auto [it, fresh] = index.try_emplace(g, vertices.size());
    if (fresh) {
      Point p(3);
      for (std::size_t k = 0; k < 3; ++k) p[k] = Rational(g[k]) + shift[k];
      vertices.push_back(p);
    }
    return it->second;
  };
  std::vector<std::vector<std::size_t>> faces;
  for (const Cell& c : cells)
    for (int a = 0; a < 3; ++a)
      for (int s = 0; s < 2; ++s) {
        Cell n = c;
        n[a] += s ? 1 : -1;
        if (cells.count(n)) continue;
        const int b = (a + 1) % 3, d = (a + 2) % 3;
        const int uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        std::vector<std::size_t> f;
        for (const auto& q : uv) {
          Cell g = c;
          g[a] += s;
          g[b] += q[0];
          g[d] += q[1];
          f.push_back(vertex(g));
        }
        if (!s) std::swap(f[1], f[3]);
        faces.push_back(f);
      }
  return make_polyhedron(vertices, faces, "voxels");
}

// The interiors of the two unions (cells moved by the shifts) meet.
bool voxels_meet(const std::set<Cell>& a, const Point& sa, const std::set<Cell>& b,
                 const Point& sb) {
  for (const Cell& p : a)
    for (const Cell& q : b) {
      bool meet = true;
      for (std::size_t k = 0; k < 3; ++k) {
        const Rational d = (Rational(p[k]) + sa[k]) - (Rational(q[k]) + sb[k]);
        meet = meet && abs(d) < 1;
      }
      if (meet) return true;
    }
  return false;
}

std::string overlap_message(const Shape& a, const Shape& b) {
  try {
    contacts_between(a, b, "A", "B", "B");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Overlap, RandomVoxelUnionsAgainstTheClosedForm) {
  std::mt19937_64 rng(20281);
  std::uniform_int_distribution<int> coin(0, 1), half(-4, 4), count(1, 4);
  int overlaps = 0, touches = 0, tried = 0;
  for (int round = 0; round < 700; ++round) {
    std::set<Cell> ca, cb;
    for (std::set<Cell>* c : {&ca, &cb}) {
      c->insert({0, 0, 0});
      const int n = count(rng);
      while (static_cast<int>(c->size()) < n) {  // grow by a face-neighbour
        Cell g = *std::next(c->begin(), static_cast<long>(rng() % c->size()));
        g[rng() % 3] += coin(rng) ? 1 : -1;
        c->insert(g);
      }
    }
    const Point sa{Rational(0), Rational(0), Rational(0)};
    const Point sb{Rational(half(rng), 2), Rational(half(rng), 2), Rational(half(rng), 2)};
    Polyhedron pa, pb;
    try {
      pa = voxels(ca, sa);
      pb = voxels(cb, sb);
    } catch (const InputError&) {
      continue;  // cubes meeting along an edge only: not a manifold surface
    }
    ++tried;
    const Shape a{"A", pa}, b{"B", pb};
    const bool meet = voxels_meet(ca, sa, cb, sb);
    const std::string message = overlap_message(a, b);
    SCOPED_TRACE("round " + std::to_string(round) + ": " + message);
    if (meet) {
      ++overlaps;
      EXPECT_NE(message.find("A and B overlap"), std::string::npos);
    } else {
      ++touches;
      EXPECT_EQ(message, "");
    }
    // the pieces' test alone: a point inside both, or none
    const std::optional<Point> x = interior_overlap(convex_pieces(a), convex_pieces(b));
    EXPECT_EQ(x.has_value(), meet);
    if (x) {
      EXPECT_EQ(locate(a, *x).where, Local::Where::inside);
      EXPECT_EQ(locate(b, *x).where, Local::Where::inside);
    }
  }
  EXPECT_GT(tried, 200);
  EXPECT_GT(overlaps, 50);
  EXPECT_GT(touches, 50);
}

TEST(Overlap, TwoPiecesTouchingOrNot) {
  // the unit cube and the cube shifted by (1, 1/2, 0): a common face part, no overlap;
  // shifted by (1/2, 1/2, 1/2): the point (3/4, 3/4, 3/4) region is inside both
  const auto cube = [](const Point3& lo) {
    ConvexPiece p;
    for (int i = 0; i < 8; ++i)
      p.vertices.push_back({lo[0] + (i & 1), lo[1] + ((i >> 1) & 1), lo[2] + ((i >> 2) & 1)});
    for (std::size_t k = 0; k < 3; ++k) {
      Point n(3, Rational(0));
      n[k] = 1;
      p.normals.push_back(n);
      p.offsets.push_back(lo[k] + 1);
      n[k] = -1;
      p.normals.push_back(n);
      p.offsets.push_back(-lo[k]);
    }
    return p;
  };
  const ConvexPiece a = cube(Point3{0, 0, 0});
  EXPECT_FALSE(interior_meeting_point(a, cube(Point3{1, 0.5, 0})));
  EXPECT_FALSE(interior_meeting_point(a, cube(Point3{1, 1, 1})));  // a common corner
  const std::optional<Point> x = interior_meeting_point(a, cube(Point3{0.5, 0.5, 0.5}));
  ASSERT_TRUE(x);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_GT((*x)[k], Rational(1, 2));
    EXPECT_LT((*x)[k], 1);
  }
}

TEST(Overlap, ACubeInASquareHoleOfItsSizeTurnedSlightly) {
  // A plate [-3, 3]^2 x [0, 1] with the hole [-1, 1]^2, as four boxes' union (one mesh),
  // and the cube [-1, 1]^2 x [-1, 2] turned about z by the rational rotation
  // (cos, sin) = (99/101, 20/101): its corners, at radius sqrt 2 turned by 11.4 degrees,
  // lie outside the hole's square, inside the plate. Unturned, it fills the hole and only
  // touches the plate (four face patches).
  std::set<Cell> ring;
  for (int i = -3; i < 3; ++i)
    for (int j = -3; j < 3; ++j)
      if (!(i >= -1 && i < 1 && j >= -1 && j < 1)) ring.insert({i, j, 0});
  const Shape plate{"plate", voxels(ring, {Rational(0), Rational(0), Rational(0)})};
  const Shape straight = box_shape(Point3{-1, -1, -1}, Point3{1, 1, 2}, "cube");
  EXPECT_EQ(overlap_message(straight, plate), "");
  const Rational c(99, 101), s(20, 101);
  std::vector<Point> v;
  for (int i = 0; i < 8; ++i) {
    const Rational x = (i & 1) ? 1 : -1, y = (i & 2) ? 1 : -1, z = (i & 4) ? 2 : -1;
    v.push_back({c * x - s * y, s * x + c * y, z});
  }
  const Shape turned{
      "turned",
      make_polyhedron(
          v, {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}},
          "turned")};
  EXPECT_NE(overlap_message(turned, plate).find("A and B overlap"), std::string::npos);
}

}  // namespace
}  // namespace polycone::geometry
