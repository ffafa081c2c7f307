#include <gtest/gtest.h>

#include "polycone/cone/cone_union.hpp"
#include "polycone/cone/operations.hpp"

namespace polycone {
namespace {

Cone ray(Vector v) { return Cone::from_span(SpanForm{v.size(), {std::move(v)}, {}}); }

TEST(ConeUnion, ContainsAndZero) {
  const ConeUnion u(2, {ray({1, 0}), ray({0, 1})});
  EXPECT_TRUE(u.contains({2, 0}));
  EXPECT_TRUE(u.contains({0, 3}));
  EXPECT_FALSE(u.contains({1, 1}));  // in the hull, not in the union
  EXPECT_TRUE(convex_sum(u.pieces()[0], u.pieces()[1]).has_span_form());
  EXPECT_FALSE(u.is_zero().zero);
  EXPECT_EQ(u.is_zero().nonzero_piece, 0u);
  const ConeUnion z(
      2, {Cone::zero(2), Cone::from_face(FaceForm{2, {{1, 0}, {-1, 0}, {0, 1}, {0, -1}}, {}})});
  EXPECT_TRUE(z.is_zero().zero);
  EXPECT_TRUE(ConeUnion(3).is_zero().zero);
}

TEST(ConeUnion, IntersectionDistributes) {
  const ConeUnion u(2, {ray({1, 0}), ray({-1, 0})});
  const Cone upper = Cone::from_face(FaceForm{2, {{-1, 0}}, {}});  // x >= 0
  const ConeUnion v = u.intersected(upper);
  ASSERT_EQ(v.pieces().size(), 2u);
  EXPECT_FALSE(is_nonzero(v.pieces()[1]).nonzero);
  EXPECT_EQ(v.simplified().pieces().size(), 1u);
}

TEST(ConeUnion, SimplifyDropsZeroAndContainedPieces) {
  const Cone quadrant = Cone::from_span(SpanForm{2, {{1, 0}, {0, 1}}, {}});
  const ConeUnion u(2, {ray({1, 1}), Cone::zero(2), quadrant, ray({-1, 0}), quadrant});
  const ConeUnion s = u.simplified();
  ASSERT_EQ(s.pieces().size(), 2u);
  EXPECT_TRUE(equals(s.pieces()[0], quadrant).equal);
  EXPECT_TRUE(equals(s.pieces()[1], ray({-1, 0})).equal);
}

TEST(ConeUnion, PolarAndHull) {
  const ConeUnion u(2, {ray({1, 0}), ray({0, 1})});
  // (X u Y)* = {y | y1 <= 0, y2 <= 0}
  EXPECT_EQ(u.polar().span().rays, (Matrix{{-1, 0}, {0, -1}}));
  EXPECT_EQ(u.convex_hull().face().inequalities.size(), 2u);
  EXPECT_EQ(ConeUnion(2).polar().span().lines.size(), 2u);  // empty union: polar R^2
}

}  // namespace
}  // namespace polycone
