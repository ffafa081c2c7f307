// The Cone value type: lazy minimal forms, the polar as a swap, and the special cones.
#include <gtest/gtest.h>

#include "polycone/cone/cone.hpp"
#include "polycone/core/errors.hpp"
#include "support/cone_checks.hpp"

namespace polycone {
namespace {

TEST(Cone, ZeroConeAndWholeSpace) {
  for (std::size_t d : {1u, 2u, 3u, 6u}) {
    const Cone z = Cone::zero(d);
    EXPECT_TRUE(z.span().rays.empty());
    EXPECT_TRUE(z.span().lines.empty());
    EXPECT_EQ(z.face().equalities.size(), d);  // {0}: d independent equalities
    EXPECT_TRUE(z.face().inequalities.empty());
    const Cone w = Cone::whole_space(d);
    EXPECT_EQ(w.span().lines.size(), d);
    EXPECT_TRUE(w.span().rays.empty());
    // polars of each other
    EXPECT_EQ(z.polar().span().lines.size(), d);
    EXPECT_TRUE(w.polar().span().lines.empty() && w.polar().span().rays.empty());
  }
}

TEST(Cone, FaceFormWithAllSignsIsZero) {
  // x <= 0 and x >= 0 in every coordinate: {0}
  const Cone c = Cone::from_face(
      FaceForm{3, {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}, {}});
  EXPECT_TRUE(c.span().rays.empty());
  EXPECT_TRUE(c.span().lines.empty());
  EXPECT_EQ(c.face().equalities.size(), 3u);
}

TEST(Cone, HalfSpaceHasLinesAndOneRay) {
  const Cone c = Cone::from_face(FaceForm{3, {{1, 1, 0}}, {}});
  const SpanForm& s = c.span();
  ASSERT_EQ(s.lines.size(), 2u);
  ASSERT_EQ(s.rays.size(), 1u);
  // the ray is reduced orthogonally to the lines: it is the inward normal -(1,1,0)
  EXPECT_EQ(s.rays[0], (Vector{-1, -1, 0}));
}

TEST(Cone, RedundantSpanFormIsMinimized) {
  // a square cone given with redundant and duplicate generators
  const Cone c = Cone::from_span(SpanForm{
      3,
      {{1, 0, 1}, {0, 1, 1}, {1, 1, 3}, {2, 2, 6}, {-1, 0, 1}, {0, -1, 1}, {1, 0, 1}, {0, 0, 1}},
      {}});
  EXPECT_EQ(c.span().rays.size(), 4u);
  EXPECT_EQ(c.face().inequalities.size(), 4u);
  EXPECT_TRUE(c.ok());
}

TEST(Cone, PolarSwapsFormsWithoutComputing) {
  const Cone c = Cone::from_face(FaceForm{2, {{1, 0}, {0, 1}}, {}});
  const Cone p = c.polar();
  EXPECT_TRUE(p.has_span_form());
  EXPECT_FALSE(p.has_face_form());
  EXPECT_EQ(p.span().rays.size(), 2u);
  EXPECT_TRUE(p.ok());
}

TEST(Cone, WrongRowLengthIsAnInputError) {
  EXPECT_THROW(Cone::from_face(FaceForm{3, {{1, 0}}, {}}), InputError);
  EXPECT_THROW(Cone::from_span(SpanForm{2, {}, {{1, 0, 0}}}), std::invalid_argument);
}

TEST(Cone, PaperFig5PiecesAreTheXAxisRay) {
  // Hirai & Asada, Fig. 5: A1 = face{d11, d22, d34, d44} = span{[1,0,0]}, and the same
  // for A2 with d23 in place of d22.
  const Vector d11{0, 1, 1}, d22{-1, 1, -2}, d23{-1, -1, 2}, d34{0, -1, 0}, d44{0, -1, -2};
  for (const auto& d2 : {d22, d23}) {
    const Cone a = Cone::from_face(FaceForm{3, {d11, d2, d34, d44}, {}});
    ASSERT_EQ(a.span().rays.size(), 1u);
    EXPECT_EQ(a.span().rays[0], (Vector{1, 0, 0}));
    EXPECT_TRUE(a.span().lines.empty());
  }
}

}  // namespace
}  // namespace polycone
