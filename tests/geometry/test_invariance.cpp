// Invariance under exact rigid motions of the whole scene (object, fingers, environment):
// the verdicts do not change, and the displacement set is mapped by the motion's adjoint,
// dtheta' = R dtheta, dx' = R dx + t x (R dtheta). Rotations are rational (Pythagorean
// triples in the plane, the Euler-Rodrigues matrix of an integer quaternion in space), so
// the comparison is exact.
#include <gtest/gtest.h>

#include "polycone/analysis/analyze.hpp"
#include "polycone/cone/decisions.hpp"
#include "polycone/geometry/contacts.hpp"
#include "polycone/geometry/factories.hpp"
#include "polycone/geometry/polyhedron.hpp"
#include "polycone/geometry/pose.hpp"
#include "polycone/io/mesh_file.hpp"

namespace polycone::geometry {
namespace {

Pose planar_motion() {
  // the 3-4-5 triangle's rotation, and a translation with a non-integer entry
  Pose p;
  p.translation = {Rational(7, 3), Rational(-2)};
  p.rotation = {Point{Rational(3, 5), Rational(-4, 5)}, Point{Rational(4, 5), Rational(3, 5)}};
  return p;
}

Pose spatial_motion() {
  // Euler-Rodrigues: q = (a, b, c, d) = (1, 1, 2, 3), |q|^2 = 15
  const long a = 1, b = 1, c = 2, d = 3;
  const Rational s(1, a * a + b * b + c * c + d * d);
  Pose p;
  p.translation = {Rational(1, 2), Rational(-3), Rational(5, 7)};
  p.rotation = {
      Point{s * (a * a + b * b - c * c - d * d), s * 2 * (b * c - a * d), s * 2 * (b * d + a * c)},
      Point{s * 2 * (b * c + a * d), s * (a * a - b * b + c * c - d * d), s * 2 * (c * d - a * b)},
      Point{s * 2 * (b * d - a * c), s * 2 * (c * d + a * b), s * (a * a - b * b - c * c + d * d)}};
  return p;
}

Geometry moved(const Geometry& g, const Pose& pose) {
  Geometry out = g;
  if (out.object) out.object = posed(*out.object, pose);
  for (Shape& s : out.environment) s = posed(s, pose);
  for (Finger& f : out.fingers) f.point = apply_pose(pose, f.point);
  return out;
}

// The adjoint of the motion on a twist [dx; dtheta].
Vector adjoint(const Pose& pose, const Vector& dq) {
  std::vector<Rational> q(dq.begin(), dq.end());
  std::vector<Rational> out;
  if (dq.size() == 3) {
    const Point v = rotate(pose, {q[0], q[1]});
    const Rational w = q[2];
    out = {v[0] + w * pose.translation[1], v[1] - w * pose.translation[0], w};
  } else {
    const Point v = rotate(pose, {q[0], q[1], q[2]});
    const Point w = rotate(pose, {q[3], q[4], q[5]});
    const Point& t = pose.translation;
    const Point txw = {t[1] * w[2] - t[2] * w[1], t[2] * w[0] - t[0] * w[2],
                       t[0] * w[1] - t[1] * w[0]};
    out = {v[0] + txw[0], v[1] + txw[1], v[2] + txw[2], w[0], w[1], w[2]};
  }
  return primitive_integer_vector(out);
}

void expect_invariant(const Geometry& g, const Pose& pose) {
  check_pose(pose, g.space == Space::planar ? 2 : 3, "motion");
  const Scene before = scene_of(g), after = scene_of(moved(g, pose));
  EXPECT_EQ(before.contacts.size(), after.contacts.size());
  const Analysis a = analyze(before), b = analyze(after);
  EXPECT_EQ(a.form_closure.closed, b.form_closure.closed);
  EXPECT_EQ(a.accessible, b.accessible);
  ASSERT_EQ(a.displacement_set.pieces.size(), b.displacement_set.pieces.size());
  for (const auto& piece : a.displacement_set.pieces) {
    SpanForm mapped{piece.cone.ambient_dim(), {}, {}};
    for (const Vector& r : piece.cone.span().rays) mapped.rays.push_back(adjoint(pose, r));
    for (const Vector& l : piece.cone.span().lines) mapped.lines.push_back(adjoint(pose, l));
    const Cone image = Cone::from_span(mapped);
    bool found = false;
    for (const auto& other : b.displacement_set.pieces)
      found = found || equals(image, other.cone).equal;
    EXPECT_TRUE(found)
        << "a piece of A, moved by the adjoint, is not a piece of the moved scene's A";
  }
}

Geometry with_env(Geometry g, std::vector<Shape> env) {
  g.environment = std::move(env);
  return g;
}

TEST(Invariance, PlanarScenes) {
  expect_invariant(planar_fingers({{-2, 0}, {-1, 1}, {3, 1}, {3, -1}, {-1, -1}},
                                  {{1, 1}, {-2, 0}, {0, -1}, {2, -1}}),
                   planar_motion());
  Geometry peg;
  peg.space = Space::planar;
  peg.object = box_shape(Point2{-1, 0}, Point2{1, 3}, "peg");
  expect_invariant(
      with_env(peg, {polygon_shape(
                        {{-3, -1}, {3, -1}, {3, 2}, {1, 2}, {1, 0}, {-1, 0}, {-1, 2}, {-3, 2}},
                        "slot")}),
      planar_motion());
  Geometry dovetail;
  dovetail.space = Space::planar;
  dovetail.object = polygon_shape({{-2, 0}, {2, 0}, {1, 2}, {-1, 2}}, "dovetail");
  expect_invariant(
      with_env(dovetail, {polygon_shape(
                             {{-4, -1}, {4, -1}, {4, 2}, {1, 2}, {2, 0}, {-2, 0}, {-1, 2}, {-4, 2}},
                             "slot")}),
      planar_motion());
}

TEST(Invariance, SpatialScenes) {
  Geometry corner;
  corner.space = Space::spatial;
  corner.object = box_shape(Point3{0, 0, 0}, Point3{1, 1, 1}, "box");
  expect_invariant(with_env(corner, {box_shape(Point3{-5, -5, -1}, Point3{5, 5, 0}, "floor"),
                                     box_shape(Point3{-1, -5, 0}, Point3{0, 5, 5}, "wall x"),
                                     box_shape(Point3{0, -1, 0}, Point3{5, 0, 5}, "wall y")}),
                   spatial_motion());
  auto mesh = [](const char* name) {
    io::MeshData m =
        io::read_mesh_file(std::string(POLYCONE_EXAMPLES_DIR) + "/geometry/" + name, name);
    io::snap_to_grid(m, Rational(0));
    return Shape{name, make_polyhedron(m.vertices, m.faces, name)};
  };
  Geometry peg;
  peg.space = Space::spatial;
  peg.object = mesh("peg.obj");
  expect_invariant(with_env(peg, {mesh("hole.obj")}), spatial_motion());
  const Shape cube = box_shape(Point3{0, 0, 0}, Point3{2, 2, 2}, "cube");
  expect_invariant(
      spatial_fingers(
          cube, {{1, 1, 0}, {2, 1, 1}, {1, 2, 2}, {0, 0, 1}, {2, 2, 2}, {1, 0, 1}, {0, 1, 2}}),
      spatial_motion());
}

}  // namespace
}  // namespace polycone::geometry
