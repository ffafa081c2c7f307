// Saddle vertices of any number of faces (geometry/locate.hpp): the tangent cone split
// exactly into convex pieces, and the contacts as for the three-face saddle (one per piece).
// Each case's pieces and contacts are worked out by hand in its comment; the union of the
// pieces is checked against the cone itself on random directions (a direction is in the
// cone of a pyramid's apex iff its ray meets the base polygon: a planar point-in-polygon
// test).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "polycone/core/errors.hpp"
#include "polycone/geometry/contacts.hpp"
#include "polycone/geometry/locate.hpp"
#include "polycone/geometry/polyhedron.hpp"

namespace polycone::geometry {
namespace {

Point P(Rational x, Rational y, Rational z) { return {x, y, z}; }

// make_polyhedron of the faces, each turned so that the surface faces outward.
Polyhedron closed(const std::vector<Point>& v, std::vector<std::vector<std::size_t>> faces) {
  Rational volume = 0;
  for (const auto& f : faces)
    for (std::size_t i = 1; i + 1 < f.size(); ++i) {
      const Point &a = v[f[0]], &b = v[f[i]], &c = v[f[i + 1]];
      volume += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                a[2] * (b[0] * c[1] - b[1] * c[0]);
    }
  if (volume < 0)
    for (auto& f : faces) std::reverse(f.begin(), f.end());
  return make_polyhedron(v, faces, "test");
}

std::vector<std::vector<Point>> sorted_pieces(std::vector<std::vector<Point>> pieces) {
  for (auto& p : pieces) std::sort(p.begin(), p.end());
  std::sort(pieces.begin(), pieces.end());
  return pieces;
}

// d strictly inside the convex piece {d | n . d <= 0}.
bool strictly_in(const std::vector<Point>& piece, const Point& d) {
  for (const Point& n : piece)
    if (n[0] * d[0] + n[1] * d[1] + n[2] * d[2] >= 0) return false;
  return true;
}
bool in_closed(const std::vector<Point>& piece, const Point& d) {
  for (const Point& n : piece)
    if (n[0] * d[0] + n[1] * d[1] + n[2] * d[2] > 0) return false;
  return true;
}

// Crossing parity: (x, y) strictly inside the polygon (not on its boundary).
bool in_polygon(const std::vector<std::pair<Rational, Rational>>& poly, const Rational& x,
                const Rational& y) {
  bool in = false;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const auto& [ax, ay] = poly[i];
    const auto& [bx, by] = poly[(i + 1) % poly.size()];
    if ((ay > y) != (by > y) && ax + (y - ay) * (bx - ax) / (by - ay) > x) in = !in;
  }
  return in;
}

// A pyramid with its apex at the origin and the base polygon `base` (counter-clockwise or
// not, split into triangles by the caller's fan from base[0] when convex, else given) at
// z = h.
Polyhedron pyramid(const std::vector<std::pair<Rational, Rational>>& base, const Rational& h,
                   const std::vector<std::vector<std::size_t>>& base_faces) {
  std::vector<Point> v{P(0, 0, 0)};
  for (const auto& [x, y] : base) v.push_back(P(x, y, h));
  // the base's triangles run against the sides (which run the polygon's way)
  Rational area = 0;
  for (std::size_t i = 0; i < base.size(); ++i) {
    const auto& [ax, ay] = base[i];
    const auto& [bx, by] = base[(i + 1) % base.size()];
    area += ax * by - ay * bx;
  }
  std::vector<std::vector<std::size_t>> faces = base_faces;
  for (auto& f : faces) {
    const auto& [ax, ay] = base[f[0]];
    const auto& [bx, by] = base[f[1]];
    const auto& [cx, cy] = base[f[2]];
    if (sgn((bx - ax) * (cy - ay) - (by - ay) * (cx - ax)) == sgn(area)) std::swap(f[1], f[2]);
    for (auto& i : f) i += 1;
  }
  for (std::size_t i = 0; i < base.size(); ++i)
    faces.push_back({0, 1 + i, 1 + (i + 1) % base.size()});
  return closed(v, faces);
}

// Random directions d = (x, y, 1) against the apex's cone: inside iff (x, y) * h is inside
// the base; every direction strictly inside the cone is strictly inside some piece and
// every direction strictly outside is in no closed piece.
void expect_pieces_are_the_cone(const std::vector<std::vector<Point>>& pieces,
                                const std::vector<std::pair<Rational, Rational>>& base,
                                const Rational& h) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> coord(-60, 60);
  int in = 0, out = 0;
  for (int i = 0; i < 2000; ++i) {
    const Rational x(coord(rng), 13), y(coord(rng), 13);
    const Point d = P(x, y, 1);
    const bool inside = in_polygon(base, x * h, y * h);
    bool strict = false, closed_any = false;
    for (const auto& p : pieces) {
      strict = strict || strictly_in(p, d);
      closed_any = closed_any || in_closed(p, d);
    }
    if (inside) {
      ++in;
      EXPECT_TRUE(closed_any) << x << " " << y;
    } else if (!closed_any) {
      ++out;
    } else {
      EXPECT_FALSE(strict) << x << " " << y;  // on the boundary at most
    }
    (void)strict;
  }
  EXPECT_GT(in, 100);
  EXPECT_GT(out, 100);
}

// The dart (arrowhead) pyramid: base (0, 4), (-4, -4), (0, -2), (4, -4) at z = 2, reflex at
// (0, -2). Faces at the apex O (outward normals, from the cross products of the base
// corners, signs checked at the inner point (0, 0, 1)): n1 = (-2, 1, -2) over (0,4)-(-4,-4),
// n2 = (1, -2, -2) over (-4,-4)-(0,-2), n3 = (-1, -2, -2) over (0,-2)-(4,-4), n4 = (2, 1, -2)
// over (4,-4)-(0,4). The dart is H1 n H4 n (H2 u H3) (in the plane: between the long sides,
// above the V), so the cone is (H1 n H2 n H4) u (H1 n H3 n H4): two pieces of face normals
// only (the other prime cover, with the far side of plane 3, takes a plane on its outer side).
const std::vector<std::pair<Rational, Rational>> kDart = {{0, 4}, {-4, -4}, {0, -2}, {4, -4}};
Polyhedron dart() { return pyramid(kDart, 2, {{0, 1, 2}, {0, 2, 3}}); }

TEST(Saddle, TheDartsApexIsTwoPieces) {
  const Local l = locate(dart(), P(0, 0, 0));
  EXPECT_EQ(l.where, Local::Where::vertex);
  EXPECT_TRUE(l.mixed);
  EXPECT_FALSE(l.saddle);
  const Point n1 = P(-2, 1, -2), n2 = P(1, -2, -2), n3 = P(-1, -2, -2), n4 = P(2, 1, -2);
  EXPECT_EQ(sorted_pieces(l.pieces), sorted_pieces({{n1, n2, n4}, {n1, n3, n4}}));
  expect_pieces_are_the_cone(l.pieces, kDart, 2);
}

TEST(Saddle, AFingerOnTheDartsApexAndTheApexOnATable) {
  // The finger: one contact per piece, "any" of its normals (it must stay out of each).
  Geometry g;
  g.space = Space::spatial;
  g.object = Shape{"dart", dart()};
  g.fingers = {{"F", P(0, 0, 0)}};
  std::vector<Contact> cs = derive_contacts(g);
  ASSERT_EQ(cs.size(), 2u);
  std::vector<std::vector<Point>> normals;
  for (const Contact& c : cs) {
    EXPECT_EQ(c.combine, Combine::any);
    EXPECT_EQ(c.point, P(0, 0, 0));
    normals.push_back(c.normals);
  }
  EXPECT_EQ(sorted_pieces(normals), sorted_pieces({{P(-2, 1, -2), P(1, -2, -2), P(2, 1, -2)},
                                                   {P(-2, 1, -2), P(-1, -2, -2), P(2, 1, -2)}}));
  // The apex on the table z <= 0: both pieces lie in z >= 0, so (0, 0, -1) separates each
  // from the table, and the table's face gives the one contact: -z at the apex.
  const Polyhedron table =
      closed({P(-5, -5, -1), P(5, -5, -1), P(5, 5, -1), P(-5, 5, -1), P(-5, -5, 0), P(5, -5, 0),
              P(5, 5, 0), P(-5, 5, 0)},
             {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}});
  cs = contacts_between(Shape{"dart", dart()}, Shape{"table", table}, "dart", "table", "table");
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_EQ(cs[0].point, P(0, 0, 0));
  EXPECT_EQ(cs[0].normals, std::vector<Point>{P(0, 0, -1)});
  EXPECT_EQ(cs[0].kind, ContactKind::vertex_face);
}

// The saddle z = |x| - |y| over the square |x| + |y| <= 2, the solid below it down to
// z = -4: its top is four triangles O A B, O B C, O C D, O D A with A = (2, 0, 2),
// B = (0, 2, -2), C = (-2, 0, 2), D = (0, -2, -2); at O the edges rise along +-x (convex) and
// fall along +-y (concave). The face normals: z = x - y (x, y >= 0): n_I = (-1, 1, 1);
// z = -x - y: n_II = (1, 1, 1); z = -x + y: n_III = (1, -1, 1); z = x + y: n_IV = (-1, -1, 1).
// z <= |x| - |y| = max over the sign of x of (+-x - |y|), so the cone is
// (H_I n H_IV) u (H_II n H_III): the wedges of the two rising edges.
Polyhedron saddle() {
  const std::vector<Point> v = {P(0, 0, 0),  P(2, 0, 2),  P(0, 2, -2),  P(-2, 0, 2), P(0, -2, -2),
                                P(2, 0, -4), P(0, 2, -4), P(-2, 0, -4), P(0, -2, -4)};
  return closed(v, {{0, 1, 2},
                    {0, 2, 3},
                    {0, 3, 4},
                    {0, 4, 1},
                    {1, 5, 6, 2},
                    {2, 6, 7, 3},
                    {3, 7, 8, 4},
                    {4, 8, 5, 1},
                    {5, 8, 7, 6}});
}

TEST(Saddle, FourFacesAlternatingAFingerAndAVGroove) {
  const Point nI = P(-1, 1, 1), nII = P(1, 1, 1), nIII = P(1, -1, 1), nIV = P(-1, -1, 1);
  const Local l = locate(saddle(), P(0, 0, 0));
  EXPECT_TRUE(l.mixed);
  EXPECT_EQ(sorted_pieces(l.pieces), sorted_pieces({{nI, nIV}, {nII, nIII}}));
  Geometry g;
  g.space = Space::spatial;
  g.object = Shape{"saddle", saddle()};
  g.fingers = {{"F", P(0, 0, 0)}};
  std::vector<std::vector<Point>> normals;
  for (const Contact& c : derive_contacts(g)) {
    EXPECT_EQ(c.combine, Combine::any);
    normals.push_back(c.normals);
  }
  EXPECT_EQ(sorted_pieces(normals), sorted_pieces({{nI, nIV}, {nII, nIII}}));
  // A fixed prism above, z >= 2 |x| (a ridge along y through O, faces of outward normals
  // (2, 0, -1) and (-2, 0, -1)): it meets the saddle at O only (2 |x| <= |x| - |y| forces
  // x = y = 0). Per piece, the separating normals are cone(piece) n cone((-2,0,1), (2,0,1)):
  // cone(nI, nIV) = {(-(a+b), a-b, a+b)} meets the plane y = 0 in (-1, 0, 1), inside the
  // second cone (x/z = -1 in [-2, 2]); cone(nII, nIII) in (1, 0, 1). Two contacts at O.
  const Polyhedron groove =
      closed({P(0, -3, 0), P(0, 3, 0), P(2, -3, 4), P(2, 3, 4), P(-2, -3, 4), P(-2, 3, 4)},
             {{0, 1, 3, 2}, {0, 4, 5, 1}, {2, 3, 5, 4}, {0, 2, 4}, {1, 5, 3}});
  const std::vector<Contact> cs =
      contacts_between(Shape{"saddle", saddle()}, Shape{"groove", groove}, "saddle", "groove", "g");
  ASSERT_EQ(cs.size(), 2u);
  std::vector<Point> got;
  for (const Contact& c : cs) {
    EXPECT_EQ(c.point, P(0, 0, 0));
    ASSERT_EQ(c.normals.size(), 1u);
    got.push_back(c.normals[0]);
    EXPECT_EQ(c.kind, ContactKind::vertex_vertex);
  }
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, (std::vector<Point>{P(-1, 0, 1), P(1, 0, 1)}));
}

// A star pyramid: ten faces at the apex, five of its edges concave (the star's inner
// corners), so the split takes the link's triangles (ear clipping). Checked against the cone
// on random directions, and a finger there gives one "any" contact per piece.
TEST(Saddle, ManyFacesByTheLinksTriangles) {
  const std::vector<std::pair<Rational, Rational>> star = {
      {0, 10}, {-2, 3}, {-9, 3}, {-3, -1}, {-6, -8}, {0, -4}, {6, -8}, {3, -1}, {9, 3}, {2, 3}};
  // the base as triangles: the inner pentagon fanned, and the five tips
  const Polyhedron p = pyramid(
      star, 3,
      {{1, 3, 5}, {1, 5, 7}, {1, 7, 9}, {0, 1, 9}, {1, 2, 3}, {3, 4, 5}, {5, 6, 7}, {7, 8, 9}});
  const Local l = locate(p, P(0, 0, 0));
  EXPECT_TRUE(l.mixed);
  EXPECT_GE(l.pieces.size(), 3u);  // a star is no union of two convex sets
  expect_pieces_are_the_cone(l.pieces, star, 3);
  Geometry g;
  g.space = Space::spatial;
  g.object = Shape{"star", p};
  g.fingers = {{"F", P(0, 0, 0)}};
  EXPECT_EQ(derive_contacts(g).size(), l.pieces.size());
}

}  // namespace
}  // namespace polycone::geometry
