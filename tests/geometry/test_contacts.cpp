// Contacts from geometry, each kind planar and spatial, against the rules of CONVENTIONS.md
// 5 worked out by hand; and derived contacts against hand-written scenes, as the same cones.
#include <gtest/gtest.h>

#include <algorithm>

#include "polycone/analysis/analyze.hpp"
#include "polycone/cone/decisions.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/geometry/contacts.hpp"
#include "polycone/geometry/factories.hpp"
#include "polycone/geometry/polygon.hpp"
#include "polycone/geometry/polyhedron.hpp"
#include "polycone/io/mesh_file.hpp"

namespace polycone::geometry {
namespace {

Point P(std::initializer_list<long> xs) {
  Point p;
  for (long x : xs) p.emplace_back(x);
  return p;
}

std::vector<Point> sorted(std::vector<Point> v) {
  std::sort(v.begin(), v.end());
  return v;
}

Geometry planar(const Shape& object) {
  Geometry g;
  g.space = Space::planar;
  g.object = object;
  return g;
}
Geometry spatial(const Shape& object) {
  Geometry g;
  g.space = Space::spatial;
  g.object = object;
  return g;
}

Contact only_finger(Geometry g, const Point& x) {
  g.fingers = {{"F", x}};
  const std::vector<Contact> cs = derive_contacts(g);
  EXPECT_EQ(cs.size(), 1u);
  return cs.at(0);
}

const Shape kL = polygon_shape({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, "L");

TEST(FingerPlanar, FaceConvexVertexConcaveVertex) {
  const Contact face = only_finger(planar(kL), P({1, 0}));
  EXPECT_EQ(face.kind, ContactKind::face);
  EXPECT_EQ(face.normals, std::vector<Point>{P({0, -1})});
  const Contact convex = only_finger(planar(kL), P({2, 0}));
  EXPECT_EQ(convex.kind, ContactKind::convex_vertex);
  EXPECT_EQ(convex.combine, Combine::any);
  EXPECT_EQ(sorted(convex.normals), sorted({P({0, -1}), P({1, 0})}));
  const Contact concave = only_finger(planar(kL), P({1, 1}));
  EXPECT_EQ(concave.kind, ContactKind::concave_vertex);
  EXPECT_EQ(concave.combine, Combine::all);
  EXPECT_EQ(sorted(concave.normals), sorted({P({0, 1}), P({1, 0})}));
}

// The L-bracket of examples/geometry/l_bracket_321.json: its inner edge y in [0, 2] at
// x = 1, z = 1 is concave.
Shape bracket() {
  return polyhedron_shape({{0, 0, 0},
                           {4, 0, 0},
                           {4, 0, 1},
                           {1, 0, 1},
                           {1, 0, 3},
                           {0, 0, 3},
                           {0, 2, 0},
                           {4, 2, 0},
                           {4, 2, 1},
                           {1, 2, 1},
                           {1, 2, 3},
                           {0, 2, 3}},
                          {{0, 1, 2, 3},
                           {0, 3, 4, 5},
                           {6, 9, 8, 7},
                           {6, 11, 10, 9},
                           {0, 6, 7, 1},
                           {1, 7, 8, 2},
                           {2, 8, 9, 3},
                           {3, 9, 10, 4},
                           {4, 10, 11, 5},
                           {5, 11, 6, 0}},
                          "bracket");
}

TEST(FingerSpatial, FaceOnTheDiagonalConvexAndConcaveEdgesAndVertices) {
  const Shape cube = box_shape(Point3{0, 0, 0}, Point3{2, 2, 2}, "cube");
  const Contact diagonal = only_finger(spatial(cube), P({1, 1, 2}));
  EXPECT_EQ(diagonal.kind, ContactKind::face);
  EXPECT_EQ(diagonal.normals, std::vector<Point>{P({0, 0, 1})});
  const Contact edge = only_finger(spatial(cube), P({1, 0, 2}));
  EXPECT_EQ(edge.kind, ContactKind::convex_edge);
  EXPECT_EQ(edge.combine, Combine::any);
  EXPECT_EQ(sorted(edge.normals), sorted({P({0, -1, 0}), P({0, 0, 1})}));
  const Contact corner = only_finger(spatial(cube), P({2, 2, 2}));
  EXPECT_EQ(corner.kind, ContactKind::convex_vertex);
  EXPECT_EQ(sorted(corner.normals), sorted({P({1, 0, 0}), P({0, 1, 0}), P({0, 0, 1})}));
  const Contact inner = only_finger(spatial(bracket()), P({1, 1, 1}));
  EXPECT_EQ(inner.kind, ContactKind::concave_edge);
  EXPECT_EQ(inner.combine, Combine::all);
  EXPECT_EQ(sorted(inner.normals), sorted({P({1, 0, 0}), P({0, 0, 1})}));
}

Shape hole_block() {
  io::MeshData m =
      io::read_mesh_file(std::string(POLYCONE_EXAMPLES_DIR) + "/geometry/hole.obj", "hole.obj");
  io::snap_to_grid(m, Rational(0));
  return Shape{"block", make_polyhedron(m.vertices, m.faces, "hole.obj")};
}

TEST(FingerSpatial, ConcaveVertexAndSaddleOfAHole) {
  // the floor corner of the hole: floor and two walls, every edge concave
  const Contact floor = only_finger(spatial(hole_block()), P({1, 1, 0}));
  EXPECT_EQ(floor.kind, ContactKind::concave_vertex);
  EXPECT_EQ(floor.combine, Combine::all);
  EXPECT_EQ(sorted(floor.normals), sorted({P({0, 0, 1}), P({-1, 0, 0}), P({0, -1, 0})}));
  // the rim corner: top (+z) meets the walls (-x, -y) at convex edges, the walls meet at a
  // concave one: the union of the two wedges, one "any" contact each
  Geometry g = spatial(hole_block());
  g.fingers = {{"F", P({1, 1, 2})}};
  const std::vector<Contact> rim = derive_contacts(g);
  ASSERT_EQ(rim.size(), 2u);
  std::vector<std::vector<Point>> pieces;
  for (const Contact& c : rim) {
    EXPECT_EQ(c.combine, Combine::any);
    pieces.push_back(sorted(c.normals));
  }
  std::sort(pieces.begin(), pieces.end());
  std::vector<std::vector<Point>> expected = {sorted({P({0, 0, 1}), P({-1, 0, 0})}),
                                              sorted({P({0, 0, 1}), P({0, -1, 0})})};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(pieces, expected);
}

std::vector<Contact> with_env(Geometry g, const Shape& env) {
  g.environment = {env};
  return derive_contacts(g);
}

TEST(EnvironmentPlanar, VertexFaceFaceVertexVertexAndPatch) {
  // a triangle standing on its apex on a table: vertex-face, minus the table's normal
  const Shape apex = polygon_shape({{0, 0}, {1, 2}, {-1, 2}}, "apex");
  const Shape table = box_shape(Point2{-5, -1}, Point2{5, 0}, "table");
  std::vector<Contact> cs = with_env(planar(apex), table);
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_EQ(cs[0].kind, ContactKind::vertex_face);
  EXPECT_EQ(cs[0].normals, std::vector<Point>{P({0, -1})});
  EXPECT_EQ(cs[0].with, "table");
  // a box resting on the apex of a fixed triangle: the box's face normal
  const Shape box = box_shape(Point2{-2, 0}, Point2{2, 1}, "box");
  const Shape spike = polygon_shape({{0, 0}, {-1, -2}, {1, -2}}, "spike");
  cs = with_env(planar(box), spike);
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_EQ(cs[0].kind, ContactKind::face);
  EXPECT_EQ(cs[0].normals, std::vector<Point>{P({0, -1})});
  // two diamonds tip to tip: "any" of the separating normals
  const Shape up = polygon_shape({{0, 0}, {1, 1}, {0, 2}, {-1, 1}}, "up");
  const Shape down = polygon_shape({{0, 0}, {-1, -1}, {0, -2}, {1, -1}}, "down");
  cs = with_env(planar(up), down);
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_EQ(cs[0].kind, ContactKind::vertex_vertex);
  EXPECT_EQ(cs[0].combine, Combine::any);
  EXPECT_EQ(sorted(cs[0].normals), sorted({P({-1, -1}), P({1, -1})}));
  // a box on the table: the segment's two ends
  cs = with_env(planar(box), table);
  ASSERT_EQ(cs.size(), 2u);
  for (const Contact& c : cs) {
    EXPECT_EQ(c.kind, ContactKind::patch_corner);
    EXPECT_EQ(c.normals, std::vector<Point>{P({0, -1})});
  }
  EXPECT_EQ(sorted({cs[0].point, cs[1].point}), sorted({P({-2, 0}), P({2, 0})}));
}

TEST(EnvironmentSpatial, VertexFaceEdgeEdgeAndPatches) {
  // a tetrahedron on its apex on a table
  const Shape tet = polyhedron_shape({{0, 0, 0}, {1, 0, 2}, {-1, 1, 2}, {-1, -1, 2}},
                                     {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}}, "tet");
  const Shape table = box_shape(Point3{-5, -5, -1}, Point3{5, 5, 0}, "table");
  std::vector<Contact> cs = with_env(spatial(tet), table);
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_EQ(cs[0].kind, ContactKind::vertex_face);
  EXPECT_EQ(cs[0].normals, std::vector<Point>{P({0, 0, -1})});
  // an inverted roof (ridge along x at the bottom) across a roof (ridge along y at the top):
  // the edges cross at the origin, and the one separating normal is e_x x e_y, into the roof
  const Shape inverted = polyhedron_shape(
      {{-1, 0, 0}, {1, 0, 0}, {-1, -1, 1}, {1, -1, 1}, {-1, 1, 1}, {1, 1, 1}},
      {{0, 1, 3, 2}, {0, 4, 5, 1}, {2, 3, 5, 4}, {0, 2, 4}, {1, 5, 3}}, "inverted roof");
  const Shape roof =
      polyhedron_shape({{0, -1, 0}, {0, 1, 0}, {-1, -1, -1}, {-1, 1, -1}, {1, -1, -1}, {1, 1, -1}},
                       {{0, 2, 3, 1}, {0, 1, 5, 4}, {2, 4, 5, 3}, {0, 4, 2}, {1, 3, 5}}, "roof");
  cs = with_env(spatial(inverted), roof);
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_EQ(cs[0].kind, ContactKind::edge_edge);
  EXPECT_EQ(cs[0].point, P({0, 0, 0}));
  EXPECT_EQ(cs[0].normals, std::vector<Point>{P({0, 0, -1})});
  // an edge of a prism lying on the table: the edge-face patch's two ends
  const Shape prism =
      polyhedron_shape({{-1, 0, 0}, {1, 0, 0}, {-1, -1, 1}, {1, -1, 1}, {-1, 1, 1}, {1, 1, 1}},
                       {{0, 1, 3, 2}, {0, 4, 5, 1}, {2, 3, 5, 4}, {0, 2, 4}, {1, 5, 3}}, "prism");
  cs = with_env(spatial(prism), table);
  ASSERT_EQ(cs.size(), 2u);
  EXPECT_EQ(sorted({cs[0].point, cs[1].point}), sorted({P({-1, 0, 0}), P({1, 0, 0})}));
  for (const Contact& c : cs) EXPECT_EQ(c.kind, ContactKind::patch_corner);
  // a cube corner resting on another cube's corner
  const Shape a = box_shape(Point3{0, 0, 0}, Point3{1, 1, 1}, "a");
  const Shape b = box_shape(Point3{-1, -1, -1}, Point3{0, 0, 0}, "b");
  cs = with_env(spatial(a), b);
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_EQ(cs[0].kind, ContactKind::vertex_vertex);
  EXPECT_EQ(cs[0].combine, Combine::any);
  EXPECT_EQ(sorted(cs[0].normals), sorted({P({-1, 0, 0}), P({0, -1, 0}), P({0, 0, -1})}));
}

TEST(Environment, OverlapIsAnErrorNamingTheShapeAndTheDepth) {
  const Shape box = box_shape(Point2{0, 0}, Point2{4, 2}, "box");
  const Shape table = box_shape(Point2{-9, -1}, Point2{9, 0.5}, "table");
  Geometry g = planar(box);
  g.environment = {table};
  try {
    derive_contacts(g);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "the object and environment[0] ('table') overlap: the object's vertex (0, 0) is 0.5 "
              "deep inside environment[0] ('table')");
  }
}

TEST(Environment, CornersOnTheEdgesOfABodyAroundThemOverlap) {
  // the square's corners lie on the diamond's edges, and its interior inside the diamond:
  // no vertex is strictly inside and no edges cross, but no plane separates them at a corner
  Geometry g = planar(box_shape(Point2{0, 0}, Point2{2, 2}, "square"));
  g.environment = {polygon_shape({{1, -1}, {3, 1}, {1, 3}, {-1, 1}}, "diamond")};
  EXPECT_THROW(derive_contacts(g), InputError);
}

// The analysis' displacement set of each scene, compared piece by piece as cones.
void expect_same_cones(const Scene& a, const Scene& b) {
  const Analysis x = analyze(a), y = analyze(b);
  EXPECT_EQ(x.form_closure.closed, y.form_closure.closed);
  ASSERT_EQ(x.displacement_set.pieces.size(), y.displacement_set.pieces.size());
  for (const auto& p : x.displacement_set.pieces) {
    bool found = false;
    for (const auto& q : y.displacement_set.pieces) found = found || equals(p.cone, q.cone).equal;
    EXPECT_TRUE(found);
  }
  EXPECT_TRUE(equals(x.force_set, y.force_set).equal);
}

TEST(DerivedEqualsHandWritten, Fig5AsItsPolygonAndFourPoints) {
  // eq. (33): P1 (1,1) n (0,1); P2 (-2,0) any of (-1,1), (-1,-1); P3, P4 on y = -1, n (0,-1)
  Scene hand;
  hand.space = Space::planar;
  hand.contacts = {point_contact(Point2{1, 1}, Point2{0, 1}),
                   edge_contact(Point2{-2, 0}, {{-1, 1}, {-1, -1}}, Combine::any),
                   point_contact(Point2{0, -1}, Point2{0, -1}),
                   point_contact(Point2{2, -1}, Point2{0, -1})};
  const Scene derived = scene_of(planar_fingers({{-2, 0}, {-1, 1}, {3, 1}, {3, -1}, {-1, -1}},
                                                {{1, 1}, {-2, 0}, {0, -1}, {2, -1}}));
  expect_same_cones(derived, hand);
  const Analysis a = analyze(derived);
  EXPECT_FALSE(a.form_closure.closed);  // eq. (34)-(36): it may slide along +x only
  ASSERT_EQ(a.displacement_set.pieces.size(), 1u);
  const Matrix along_x = {Vector{1, 0, 0}};
  EXPECT_EQ(a.displacement_set.pieces[0].cone.span().rays, along_x);
}

TEST(DerivedEqualsHandWritten, BlockInAConcaveCornerAndABoxOnATable) {
  // a block in a step: the floor patch (0,0)-(2,0) and the wall patch (0,0)-(0,1)
  Scene hand;
  hand.space = Space::planar;
  hand.contacts = {edge_contact(Point2{0, 0}, {{-1, 0}, {0, -1}}, Combine::all),
                   point_contact(Point2{2, 0}, Point2{0, -1}),
                   point_contact(Point2{0, 1}, Point2{-1, 0})};
  Geometry g = planar(box_shape(Point2{0, 0}, Point2{2, 1}, "block"));
  g.environment = {polygon_shape({{-2, -1}, {4, -1}, {4, 0}, {0, 0}, {0, 2}, {-2, 2}}, "step")};
  expect_same_cones(scene_of(g), hand);
  // a box on a table: four corners, normal -z
  Scene table;
  table.space = Space::spatial;
  for (const Point3& p : {Point3{0, 0, 0}, Point3{2, 0, 0}, Point3{2, 1, 0}, Point3{0, 1, 0}})
    table.contacts.push_back(point_contact(p, Point3{0, 0, -1}));
  Geometry h = spatial(box_shape(Point3{0, 0, 0}, Point3{2, 1, 1}, "box"));
  h.environment = {box_shape(Point3{-5, -5, -1}, Point3{5, 5, 0}, "table")};
  expect_same_cones(scene_of(h), table);
}

TEST(Fingers, InsideOrAwayAreErrorsAndTheToleranceSnaps) {
  Geometry g = planar(box_shape(Point2{0, 0}, Point2{4, 2}, "box"));
  g.fingers = {{"F1", Point{Rational(1), Rational(1, 2)}}};
  EXPECT_THROW(derive_contacts(g), InputError);
  g.fingers = {{"F1", Point{Rational(1), Rational(2) + Rational(1, 1000)}}};
  EXPECT_THROW(derive_contacts(g), InputError);
  g.tolerance = Rational(1, 100);
  const std::vector<Contact> cs = derive_contacts(g);
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_EQ(cs[0].point, P({1, 2}));
  EXPECT_EQ(cs[0].kind, ContactKind::face);
}

// ---- Coplanar faces of many corners (round ends), against a brute force: the patch of two
// faces on one plane is given by the corners of the hull of their intersection, which are
// among the corners of each inside the other and the crossings of their sides.

using Q2 = std::array<Rational, 2>;

// A convex polygon on a circle of radius r about (cx, cy), counter-clockwise, its corners
// exact: ((1 - t^2) / (1 + t^2), 2 t / (1 + t^2)) for t = j / m, j = -m .. m - 1 (the right
// half-circle from -90 degrees), then those turned by 180 degrees (the left).
std::vector<Q2> round_polygon(long m, const Rational& r, const Rational& cx, const Rational& cy) {
  std::vector<Q2> right, out;
  for (long j = -m; j < m; ++j) {
    const Rational t(j, m);
    right.push_back({(1 - t * t) / (1 + t * t), 2 * t / (1 + t * t)});
  }
  for (const Q2& q : right) out.push_back({cx + r * q[0], cy + r * q[1]});
  for (const Q2& q : right) out.push_back({cx - r * q[0], cy - r * q[1]});
  return out;
}

Rational cross2q(const Q2& o, const Q2& a, const Q2& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

bool inside(const std::vector<Q2>& poly, const Q2& x) {  // closed, poly counter-clockwise
  for (std::size_t i = 0; i < poly.size(); ++i)
    if (cross2q(poly[i], poly[(i + 1) % poly.size()], x) < 0) return false;
  return true;
}

// The corners of the hull of p n q, by brute force (Andrew's chain over the candidates).
std::vector<Q2> intersection_corners(const std::vector<Q2>& p, const std::vector<Q2>& q) {
  std::vector<Q2> c;
  for (const Q2& x : p)
    if (inside(q, x)) c.push_back(x);
  for (const Q2& x : q)
    if (inside(p, x)) c.push_back(x);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < q.size(); ++j) {
      const Q2 &a = p[i], &b = p[(i + 1) % p.size()], &u = q[j], &v = q[(j + 1) % q.size()];
      const Rational sa = cross2q(u, v, a), sb = cross2q(u, v, b);
      const Rational su = cross2q(a, b, u), sv = cross2q(a, b, v);
      if (sgn(sa) * sgn(sb) < 0 && sgn(su) * sgn(sv) < 0) {
        const Rational t = sa / (sa - sb);
        c.push_back({a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t});
      }
    }
  std::sort(c.begin(), c.end());
  c.erase(std::unique(c.begin(), c.end()), c.end());
  std::vector<Q2> h(2 * c.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    while (k >= 2 && cross2q(h[k - 2], h[k - 1], c[i]) <= 0) --k;
    h[k++] = c[i];
  }
  for (std::size_t i = c.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross2q(h[k - 2], h[k - 1], c[i]) <= 0) --k;
    h[k++] = c[i];
  }
  h.resize(k - 1);
  return h;
}

// The prism over a counter-clockwise polygon between heights z0 < z1, its ends one face each.
Shape prism(const std::vector<Q2>& poly, long z0, long z1, const std::string& name) {
  std::vector<Point> v;
  const std::size_t n = poly.size();
  for (const Q2& q : poly) v.push_back({q[0], q[1], Rational(z0)});
  for (const Q2& q : poly) v.push_back({q[0], q[1], Rational(z1)});
  std::vector<std::vector<std::size_t>> faces;
  std::vector<std::size_t> bottom, top;
  for (std::size_t i = 0; i < n; ++i) {
    bottom.push_back(n - 1 - i);
    top.push_back(n + i);
    faces.push_back({i, (i + 1) % n, n + (i + 1) % n, n + i});
  }
  faces.push_back(bottom);
  faces.push_back(top);
  return Shape{name, make_polyhedron(v, faces, name)};
}

TEST(EnvironmentSpatial, RoundEndsOnRoundTopsGiveTheirIntersectionsCorners) {
  struct Case {
    std::vector<Q2> object, table;
  };
  const std::vector<Case> cases = {
      // two discs of 32 and 28 corners, off centre: a lens
      {round_polygon(16, 5, 0, 0), round_polygon(14, 4, Rational(3, 2), Rational(1, 3))},
      // a small disc well inside a big one: the small disc's corners
      {round_polygon(12, 2, Rational(1, 2), 0), round_polygon(20, 7, 0, 0)},
      // equal discs, one turned (other corners): their common part
      {round_polygon(9, 3, 0, 0), round_polygon(10, 3, Rational(1, 7), 0)},
  };
  for (const Case& c : cases) {
    const Shape object = prism(c.object, 0, 1, "object");
    const Shape table = prism(c.table, -1, 0, "table");
    std::vector<Point> expected;
    for (const Q2& x : intersection_corners(c.object, c.table))
      expected.push_back({x[0], x[1], Rational(0)});
    std::vector<Point> got;
    for (const Contact& k : with_env(spatial(object), table)) {
      EXPECT_EQ(k.normals, std::vector<Point>{P({0, 0, -1})});
      got.push_back(k.point);
    }
    EXPECT_EQ(sorted(got), sorted(expected));
  }
}

}  // namespace
}  // namespace polycone::geometry
