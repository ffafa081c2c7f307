// The planar readings of analysis/planar.hpp (instantaneous centres, forces through a
// point, couples), on answers worked by hand.
#include <gtest/gtest.h>

#include "polycone/analysis/planar.hpp"
#include "polycone/cone/decisions.hpp"
#include "polycone/contact/scene.hpp"
#include "polycone/core/errors.hpp"

namespace polycone {
namespace {

PlanarPoint pt(Rational x, Rational y) { return {x, y}; }

Cone span_of(Matrix rays, Matrix lines = {}) {
  const std::size_t d = rays.empty() ? lines.front().size() : rays.front().size();
  return Cone::from_span(SpanForm{d, std::move(rays), std::move(lines)});
}

bool same(const Cone& a, const Cone& b) { return equals(a, b).equal; }

TEST(InstantaneousCentre, RotationAboutAKnownPoint) {
  // About c = (2, -1) with dtheta = 1, a point p moves by dtheta (-(p_y - c_y), p_x - c_x);
  // at the origin that is (-1, -2): dq = (-1, -2, 1).
  EXPECT_EQ(instantaneous_centre({-1, -2, 1}), pt(2, -1));
  // the same centre turning the other way, three times as fast
  EXPECT_EQ(instantaneous_centre({3, 6, -3}), pt(2, -1));
  // the origin: a turn in place
  EXPECT_EQ(instantaneous_centre({0, 0, 5}), pt(0, 0));
}

TEST(InstantaneousCentre, RationalCentreIsCanonical) {
  // dq = (1, 1, -2): c = (-1 / -2, 1 / -2) = (1/2, -1/2), denominators positive
  const auto c = instantaneous_centre({1, 1, -2});
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ((*c)[0], Rational(1, 2));
  EXPECT_EQ((*c)[1], Rational(-1, 2));
  EXPECT_GT((*c)[0].get_den(), 0);
  EXPECT_GT((*c)[1].get_den(), 0);
  EXPECT_EQ((*c)[1].get_str(), "-1/2");
}

TEST(InstantaneousCentre, TranslationHasItsCentreAtInfinity) {
  EXPECT_FALSE(instantaneous_centre({1, 2, 0}).has_value());
  EXPECT_FALSE(instantaneous_centre({0, 0, 0}).has_value());
}

TEST(InstantaneousCentre, RejectsSpatialTwists) {
  EXPECT_THROW(instantaneous_centre({1, 0, 0, 0, 0, 1}), InputError);
}

TEST(ForcesThrough, OneForceIsBalancedOnItsLineOfActionOnly) {
  // F = span{(0, 1, 0)}: the force (0, 1) along the line x = 0 (moment 0 about the origin)
  const Cone f = span_of({{0, 1, 0}});
  const Cone up = span_of({{0, 1}});
  EXPECT_TRUE(same(forces_through(f, pt(0, 0)), up));
  EXPECT_TRUE(same(forces_through(f, pt(0, Rational(5, 2))), up));  // on the line too
  // off the line: (f, (1, 0) x f) = (f_x, f_y, f_y) is in F only for f = 0
  EXPECT_TRUE(same(forces_through(f, pt(1, 0)), Cone::zero(2)));
}

TEST(ForcesThrough, HalfSpaceOfMomentsGivesAHalfPlaneOfForces) {
  // F = {p | p_m <= 0} (clockwise moments). Through the origin every force has moment 0;
  // through (1, 0) the moment is f_y, so the forces are {f | f_y <= 0}; through (0, 1) it is
  // -f_x, so {f | f_x >= 0}.
  const Cone f = Cone::from_face(FaceForm{3, {{0, 0, 1}}, {}});
  EXPECT_TRUE(same(forces_through(f, pt(0, 0)), span_of({}, {{1, 0}, {0, 1}})));
  EXPECT_TRUE(same(forces_through(f, pt(1, 0)), span_of({{0, -1}}, {{1, 0}})));
  EXPECT_TRUE(same(forces_through(f, pt(0, 1)), span_of({{1, 0}}, {{0, 1}})));
}

TEST(ForcesThrough, TwoFingersPinchingAcrossALine) {
  // Forces (1, 0) at (0, 0) and (-1, 0) at (2, 0): wrenches (1, 0, 0) and (-1, 0, 0), so F is
  // the line of forces along y = 0. Through (1, 0) both senses; through (1, 1) none.
  const Cone f = span_of({{1, 0, 0}, {-1, 0, 0}});
  EXPECT_TRUE(same(forces_through(f, pt(1, 0)), span_of({}, {{1, 0}})));
  EXPECT_TRUE(same(forces_through(f, pt(1, 1)), Cone::zero(2)));
}

TEST(ForcesThrough, RejectsOtherDimensions) {
  EXPECT_THROW(forces_through(span_of({{1, 0}}), pt(0, 0)), InputError);
}

TEST(HoldsCouple, KnownForceCones) {
  // the force (0, 1) at (0, 0) and (0, -1) at (1, 0): wrenches (0, 1, 0) and (0, -1, -1),
  // whose sum (0, 0, -1) is a clockwise couple; a counter-clockwise one would need
  // a (0, 1, 0) + b (0, -1, -1) = (0, 0, 1), so a = b = -1 < 0: not held.
  const Cone pair = span_of({{0, 1, 0}, {0, -1, -1}});
  EXPECT_TRUE(holds_couple(pair, -1));
  EXPECT_FALSE(holds_couple(pair, 1));
  // both couples: a line of moments
  const Cone both = span_of({}, {{0, 0, 1}});
  EXPECT_TRUE(holds_couple(both, 1));
  EXPECT_TRUE(holds_couple(both, -1));
  // forces through the origin only: no couple
  const Cone forces = span_of({{1, 0, 0}, {0, 1, 0}});
  EXPECT_FALSE(holds_couple(forces, 1));
  EXPECT_FALSE(holds_couple(forces, -1));
  // all of R^3 and {0}
  EXPECT_TRUE(holds_couple(span_of({}, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}), 1));
  EXPECT_FALSE(holds_couple(Cone::zero(3), -1));
}

TEST(HoldsCouple, RejectsBadArguments) {
  EXPECT_THROW(holds_couple(span_of({{0, 0, 1}}), 0), InputError);
  EXPECT_THROW(holds_couple(span_of({{0, 1}}), 1), InputError);
}

TEST(WrenchDirection, IsAPrimitivePositiveMultipleOfTheWrench) {
  // f = (3/2, 0) at (1, 2): m = 1 * 0 - 2 * 3/2 = -3, so [3/2, 0, -3] = 3/2 [1, 0, -2]
  EXPECT_EQ(wrench_direction(Space::planar, {1, 2}, {Rational(3, 2), 0}), (Vector{1, 0, -2}));
  // f = (0, 0, 2) at (1, 0, 0): x cross f = (0, -2, 0), so [0, 0, 2, 0, -2, 0] = 2 [0, 0, 1, 0, -1,
  // 0]
  EXPECT_EQ(wrench_direction(Space::spatial, {1, 0, 0}, {0, 0, 2}), (Vector{0, 0, 1, 0, -1, 0}));
  // a normal's contact vector is the same map
  EXPECT_EQ(contact_vector(Space::planar, {1, 2}, {Rational(3, 2), 0}), (Vector{1, 0, -2}));
}

}  // namespace
}  // namespace polycone
