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

}  // namespace
}  // namespace polycone::geometry
