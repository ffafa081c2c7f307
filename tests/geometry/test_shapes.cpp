// Shapes: polygons and polyhedra in canonical form, poses checked exactly, local forms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>

#include "polycone/core/errors.hpp"
#include "polycone/geometry/factories.hpp"
#include "polycone/geometry/locate.hpp"
#include "polycone/geometry/polygon.hpp"
#include "polycone/geometry/polyhedron.hpp"
#include "polycone/geometry/pose.hpp"

namespace polycone::geometry {
namespace {

Point P(std::initializer_list<long> xs) {
  Point p;
  for (long x : xs) p.emplace_back(x);
  return p;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Polygon, ClockwiseInputIsTurnedCounterClockwiseAndStraightVerticesDropped) {
  // clockwise square with a straight vertex at (1, 0)
  const Polygon p = make_polygon({P({0, 0}), P({0, 2}), P({2, 2}), P({2, 0}), P({1, 0})}, "p");
  ASSERT_EQ(p.vertices.size(), 4u);
  EXPECT_GT(twice_signed_area(p.vertices), 0);
  EXPECT_EQ(twice_signed_area(p.vertices), 8);
}

TEST(Polygon, FaultsNameTheVertices) {
  EXPECT_EQ(error_of([] {
              make_polygon({P({0, 0}), P({1, 1})}, "obj");
            }),
            "obj: a polygon needs at least 3 vertices, got 2");
  EXPECT_EQ(error_of([] {
              make_polygon({P({0, 0}), P({1, 0}), P({0, 0}), P({0, 1})}, "obj");
            }),
            "obj: vertices 0 and 2 are the same point (0, 0)");
  EXPECT_EQ(error_of([] {
              make_polygon({P({0, 0}), P({2, 2}), P({2, 0}), P({0, 2})}, "obj");
            }),
            "obj: edges 0 and 2 meet at (1, 1) (the polygon is not simple)");
  // a spike that folds back along itself
  EXPECT_NE(error_of([] {
              make_polygon({P({0, 0}), P({2, 0}), P({1, 0}), P({0, 1})}, "obj");
            }).find("not simple"),
            std::string::npos);
}

TEST(Polyhedron, TriangulatedBoxMergesIntoSixOutwardFaces) {
  const Polyhedron b = box_polyhedron(P({0, 0, 0}), P({2, 1, 1}), "box");
  EXPECT_EQ(b.triangles.size(), 12u);
  ASSERT_EQ(b.face_normals.size(), 6u);
  // every face normal points away from the centre (1, 1/2, 1/2)
  for (std::size_t t = 0; t < b.triangles.size(); ++t) {
    const Point& n = b.face_normals[b.face_of[t]];
    const Point& v = b.vertices[b.triangles[t][0]];
    const Rational s =
        n[0] * (v[0] - 1) + n[1] * (v[1] - Rational(1, 2)) + n[2] * (v[2] - Rational(1, 2));
    EXPECT_GT(s, 0);
  }
}

TEST(Polyhedron, InwardTetrahedronIsTurnedOutward) {
  const std::vector<Point> v = {P({0, 0, 0}), P({1, 0, 0}), P({0, 1, 0}), P({0, 0, 1})};
  // all four faces listed clockwise seen from outside
  const Polyhedron t = make_polyhedron(v, {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}}, "tet");
  ASSERT_EQ(t.face_normals.size(), 4u);
  // outward: the face x + y + z = 1 has normal (1, 1, 1), the others -e_i
  auto has = [&](const Point& n) {
    return std::find(t.face_normals.begin(), t.face_normals.end(), n) != t.face_normals.end();
  };
  EXPECT_TRUE(has(P({1, 1, 1})));
  EXPECT_TRUE(has(P({0, 0, -1})));
  EXPECT_TRUE(has(P({-1, 0, 0})));
  EXPECT_EQ(locate(t, P({0, 0, 0})).where, Local::Where::vertex);
  const Local f = locate(t, Point{Rational(1, 3), Rational(1, 3), Rational(1, 3)});
  ASSERT_EQ(f.where, Local::Where::face);
  EXPECT_EQ(f.pieces[0][0], P({1, 1, 1}));
}

TEST(Polyhedron, FaultsNameFaceAndEdge) {
  const std::vector<Point> v = {P({0, 0, 0}), P({1, 0, 0}), P({0, 1, 0}), P({0, 0, 1})};
  EXPECT_EQ(error_of([&] {
              make_polyhedron(v, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {0, 1, 2}}, "m");
            }),
            "m: edge 0-1 is shared by 3 faces (0, 1, 4): the surface is not manifold");
  EXPECT_EQ(error_of([&] {
              make_polyhedron(v, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 3, 2}}, "m");
            }),
            "m: faces 0 and 3 run edge 1-2 the same way: the surface is not consistently oriented");
  EXPECT_EQ(error_of([&] {
              make_polyhedron(v, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 0}}, "m");
            }).substr(0, 30),
            "m: edge 0-1 is shared by 3 fac");
  EXPECT_EQ(error_of([&] {
              make_polyhedron(v, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 7}}, "m");
            }),
            "m: face 3: vertex index 7 is out of range (there are 4 vertices)");
}

TEST(Pose, RationalRotationIsAcceptedAndReflectionRefused) {
  const auto pose_of = [](Point t, Point r0, Point r1) {
    Pose p;
    p.translation = std::move(t);
    p.rotation = {std::move(r0), std::move(r1)};
    return p;
  };
  const Pose pose =
      pose_of(P({1, 2}), {Rational(3, 5), Rational(-4, 5)}, {Rational(4, 5), Rational(3, 5)});
  EXPECT_NO_THROW(check_pose(pose, 2, "pose"));
  EXPECT_EQ(apply_pose(pose, P({5, 0})), P({4, 6}));
  const Pose mirror =
      pose_of(P({0, 0}), {Rational(3, 5), Rational(4, 5)}, {Rational(4, 5), Rational(-3, 5)});
  EXPECT_EQ(error_of([&] { check_pose(mirror, 2, "pose"); }),
            "pose.rotation: determinant -1, not 1: a reflection is not a rigid motion");
  const Pose shear = pose_of(P({0, 0}), {Rational(1), Rational(1)}, {Rational(0), Rational(1)});
  EXPECT_EQ(error_of([&] { check_pose(shear, 2, "pose"); }),
            "pose.rotation: not a rotation: row 0 . row 0 = 2, not 1 (the matrix must be exactly "
            "orthogonal)");
}

TEST(Locate, PolygonConvexAndReflexVertices) {
  // an L: reflex vertex at (1, 1)
  const Polygon l =
      make_polygon({P({0, 0}), P({2, 0}), P({2, 1}), P({1, 1}), P({1, 2}), P({0, 2})}, "L");
  const Local reflex = locate(l, P({1, 1}));
  EXPECT_EQ(reflex.where, Local::Where::vertex);
  EXPECT_TRUE(reflex.concave);
  EXPECT_EQ(reflex.pieces.size(), 2u);
  const Local convex = locate(l, P({2, 0}));
  EXPECT_FALSE(convex.concave);
  ASSERT_EQ(convex.pieces.size(), 1u);
  EXPECT_EQ(convex.pieces[0].size(), 2u);
  EXPECT_EQ(locate(l, P({1, 0})).where, Local::Where::face);
  EXPECT_EQ(locate(l, Point{Rational(1, 2), Rational(3, 2)}).where, Local::Where::inside);
  EXPECT_EQ(locate(l, Point{Rational(3, 2), Rational(3, 2)}).where, Local::Where::outside);
}

TEST(Locate, PointOnATriangulatedFacesDiagonalIsOnTheFace) {
  const Polyhedron b = box_polyhedron(P({0, 0, 0}), P({2, 2, 2}), "box");
  // (1, 1, 2) is on a diagonal of the top square, whichever diagonal splits it
  for (const Point& x : {P({1, 1, 2}), P({1, 1, 0}), P({0, 1, 1}), P({2, 1, 1})}) {
    const Local l = locate(b, x);
    EXPECT_EQ(l.where, Local::Where::face) << x[0] << " " << x[1] << " " << x[2];
  }
  const Local edge = locate(b, P({1, 0, 0}));
  EXPECT_EQ(edge.where, Local::Where::edge);
  EXPECT_FALSE(edge.concave);
  const Local corner = locate(b, P({2, 2, 2}));
  EXPECT_EQ(corner.where, Local::Where::vertex);
  ASSERT_EQ(corner.pieces.size(), 1u);
  EXPECT_EQ(corner.pieces[0].size(), 3u);
  EXPECT_EQ(locate(b, P({1, 1, 1})).where, Local::Where::inside);
  EXPECT_EQ(locate(b, P({3, 1, 1})).where, Local::Where::outside);
}

TEST(Factories, DoublesAreReadExactly) {
  const Contact c = point_contact(Point2{0.1, 1.5}, Point2{0, 1}, "P");
  EXPECT_EQ(c.point[0], rational_from_double(0.1));  // the double nearest 0.1, not 1/10
  EXPECT_EQ(c.point[1], Rational(3, 2));
  EXPECT_THROW(exact(Point2{std::nan(""), 0}), InputError);
}

}  // namespace
}  // namespace polycone::geometry
