// The paper's identities (eq. 19, 23, 24, 30) on seeded random cones, checked exactly, and
// the derived operations.
#include "polycone/cone/operations.hpp"

#include <gtest/gtest.h>

#include <random>

#include "polycone/cone/cone_union.hpp"
#include "polycone/cone/decisions.hpp"
#include "polycone/errors.hpp"
#include "polycone/linalg/elimination.hpp"
#include "support/cone_checks.hpp"
#include "support/random_cones.hpp"

namespace polycone {
namespace {

using testing::RandomConeSpec;

Cone random_cone(std::mt19937_64& rng, std::size_t dim, int k) {
  RandomConeSpec s;
  s.dim = dim;
  s.rows = 1 + rng() % (2 * dim + 2);
  s.max_abs = 2;
  s.degenerate = k % 5 == 0;
  s.in_subspace = k % 4 == 1;
  if (rng() % 2) return Cone::from_face(testing::random_face_form(rng, s));
  return Cone::from_span(testing::random_span_form(rng, s));
}

// Equality of cones by their canonical minimal span forms.
void expect_same(const Cone& x, const Cone& y, int k) {
  EXPECT_EQ(x.span().rays, y.span().rays) << "case " << k;
  EXPECT_EQ(x.span().lines, y.span().lines) << "case " << k;
}

TEST(Identities, PolarOfPolar) {
  std::mt19937_64 rng(10);
  for (int k = 0; k < 200; ++k) {
    const Cone a = random_cone(rng, 2 + k % 6, k);
    // (A*)* computed through both conversions: the polar's minimal face form read back
    const Cone p = Cone::from_face(a.polar().face());
    expect_same(p.polar(), a, k);
  }
}

TEST(Identities, PolarOfIntersectionIsSumOfPolars) {
  std::mt19937_64 rng(11);
  for (int k = 0; k < 200; ++k) {
    const std::size_t d = 2 + k % 6;
    const Cone a = random_cone(rng, d, k), b = random_cone(rng, d, k + 1);
    expect_same(intersection(a, b).polar(), convex_sum(a.polar(), b.polar()), k);  // eq. (23)
  }
}

TEST(Identities, PolarOfSumIsIntersectionOfPolars) {
  std::mt19937_64 rng(12);
  for (int k = 0; k < 200; ++k) {
    const std::size_t d = 2 + k % 6;
    const Cone a = random_cone(rng, d, k), b = random_cone(rng, d, k + 2);
    expect_same(convex_sum(a, b).polar(), intersection(a.polar(), b.polar()), k);  // eq. (24)
  }
}

TEST(Identities, PolarOfUnionIsPolarOfSum) {
  std::mt19937_64 rng(13);
  for (int k = 0; k < 200; ++k) {
    const std::size_t d = 2 + k % 6;
    const Cone x = random_cone(rng, d, k), y = random_cone(rng, d, k + 3);
    const ConeUnion u(d, {x, y});
    const Cone polar_union = u.polar();  // eq. (30)
    expect_same(polar_union, convex_sum(x, y).polar(), k);
    // independently: a vector is in (X u Y)* iff it is in X* and in Y*
    expect_same(polar_union, intersection(x.polar(), y.polar()), k);
  }
}

TEST(Operations, DimensionLinealityPointedInterior) {
  // the wedge {x3 = 0, x1 >= 0} in R^3: dimension 2, lineality the x2 axis
  const Cone w = Cone::from_face(FaceForm{3, {{-1, 0, 0}}, {{0, 0, 1}}});
  EXPECT_EQ(dimension(w), 2u);
  EXPECT_EQ(lineality_space(w), (Matrix{{0, 1, 0}}));
  EXPECT_FALSE(is_pointed(w));
  const Cone q = Cone::from_span(SpanForm{3, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {}});
  EXPECT_TRUE(is_pointed(q));
  EXPECT_EQ(dimension(q), 3u);
  EXPECT_EQ(relative_interior_point(q), (Vector{1, 1, 1}));
  EXPECT_TRUE(lineality_space(Cone::zero(4)).empty());
  EXPECT_EQ(dimension(Cone::whole_space(4)), 4u);
}

TEST(Operations, RelativeInteriorPointIsInside) {
  std::mt19937_64 rng(14);
  for (int k = 0; k < 150; ++k) {
    const Cone c = random_cone(rng, 2 + k % 6, k);
    const Vector p = relative_interior_point(c);
    const FaceForm& f = c.face();
    ASSERT_TRUE(testing::satisfies(f, p));
    // strictly inside every facet, unless the cone is a subspace (then p = 0)
    for (const auto& a : f.inequalities) EXPECT_LT(dot(a, p), 0) << "case " << k;
  }
}

TEST(Operations, ProjectionEliminatesVariables) {
  // the cone over a square in (x, y, t) projected on (x, t): a 2-D cone with rays (+-1, 1)
  const Cone c = Cone::from_span(SpanForm{3, {{1, 1, 1}, {1, -1, 1}, {-1, 1, 1}, {-1, -1, 1}}, {}});
  const Cone p = projection(c, {0, 2});
  EXPECT_EQ(p.ambient_dim(), 2u);
  EXPECT_EQ(p.span().rays, (Matrix{{-1, 1}, {1, 1}}));
  // a face-form cone: the projection of the positive orthant of R^3 on two axes
  const Cone o = Cone::from_face(FaceForm{3, {{-1, 0, 0}, {0, -1, 0}, {0, 0, -1}}, {}});
  EXPECT_EQ(projection(o, {2, 0}).face().inequalities.size(), 2u);
  EXPECT_THROW(projection(o, {3}), InputError);
  EXPECT_THROW(projection(o, {1, 1}), InputError);
}

TEST(Operations, MismatchedDimensions) {
  const Cone a = Cone::whole_space(2), b = Cone::zero(3);
  EXPECT_THROW(intersection(a, b), InputError);
  EXPECT_THROW(convex_sum(a, b), InputError);
  EXPECT_THROW(ConeUnion(2, {a, b}), InputError);
}

TEST(PaperFig5, ForceSetIsHalfSpaceFxNonPositive) {
  // Hirai & Asada, Fig. 5: A = A1 u A2 with both pieces span{[1,0,0]}, and
  // F = (A1 + A2)* = face{[1,0,0]} (eq. 34).
  const Vector d11{0, 1, 1}, d22{-1, 1, -2}, d23{-1, -1, 2}, d34{0, -1, 0}, d44{0, -1, -2};
  const Cone a1 = Cone::from_face(FaceForm{3, {d11, d22, d34, d44}, {}});
  const Cone a2 = Cone::from_face(FaceForm{3, {d11, d23, d34, d44}, {}});
  const Cone x_axis = Cone::from_span(SpanForm{3, {{1, 0, 0}}, {}});
  EXPECT_TRUE(equals(a1, x_axis).equal);
  EXPECT_TRUE(equals(a2, x_axis).equal);
  const Cone f = convex_sum(a1, a2).polar();
  EXPECT_EQ(f.face().inequalities, (Matrix{{1, 0, 0}}));
  EXPECT_TRUE(f.face().equalities.empty());
  // eq. (36): F = span{d11, d34, d44, [-1,0,0]}
  const Cone f36 = Cone::from_span(SpanForm{3, {d11, d34, d44, {-1, 0, 0}}, {}});
  EXPECT_TRUE(equals(f, f36).equal);
  const ConeUnion a(3, {a1, a2});
  EXPECT_EQ(a.simplified().pieces().size(), 1u);  // the two equal pieces are one
  EXPECT_FALSE(a.is_zero().zero);
}

}  // namespace
}  // namespace polycone
