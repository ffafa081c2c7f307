// NONZERO, ELEMENT, SUBSET and equality: the LP route agrees with the paper's conversion
// route on random cones, degenerate ones included, and every certificate verifies.
#include <gtest/gtest.h>

#include <random>

#include "polycone/cone/decisions.hpp"
#include "polycone/core/errors.hpp"
#include "support/certificates.hpp"
#include "support/random_cones.hpp"

namespace polycone {
namespace {

using testing::RandomConeSpec;

RandomConeSpec spec_for(std::mt19937_64& rng, int k) {
  RandomConeSpec s;
  s.dim = 2 + static_cast<std::size_t>(k % 6);
  s.rows = 1 + rng() % (3 * s.dim);
  s.max_abs = 1 + static_cast<int>(rng() % 3);
  s.degenerate = k % 4 == 0;
  s.in_subspace = k % 5 == 1;
  s.equalities = k % 7 == 2 ? 1 : 0;
  return s;
}

// A random cone held in face form or span form only.
Cone random_cone(std::mt19937_64& rng, int k) {
  const RandomConeSpec s = spec_for(rng, k);
  if (rng() % 2) return Cone::from_face(testing::random_face_form(rng, s));
  return Cone::from_span(testing::random_span_form(rng, s));
}

Vector random_vector(std::mt19937_64& rng, std::size_t n) {
  std::uniform_int_distribution<int> u(-2, 2);
  Vector v(n);
  for (auto& x : v) x = u(rng);
  return v;
}

TEST(Decisions, NonzeroLpAgreesWithConversion) {
  std::mt19937_64 rng(1);
  int zeros = 0;
  for (int k = 0; k < 400; ++k) {
    // many rows make {0} common
    RandomConeSpec s = spec_for(rng, k);
    s.rows = s.dim + rng() % (4 * s.dim);
    const Cone c = Cone::from_face(testing::random_face_form(rng, s));
    const NonzeroResult lp = is_nonzero(c, Method::lp);
    const NonzeroResult conv = is_nonzero(c, Method::conversion);
    ASSERT_EQ(lp.nonzero, conv.nonzero) << "case " << k;
    EXPECT_TRUE(testing::check(c, lp)) << "case " << k;
    EXPECT_TRUE(testing::check(c, conv)) << "case " << k;
    zeros += !lp.nonzero;
  }
  EXPECT_GT(zeros, 40);  // both answers occur often
}

TEST(Decisions, ElementLpAgreesWithConversion) {
  std::mt19937_64 rng(2);
  int inside = 0;
  for (int k = 0; k < 400; ++k) {
    const Cone c = random_cone(rng, k);
    for (int t = 0; t < 3; ++t) {
      Vector x = random_vector(rng, c.ambient_dim());
      if (t == 0 && !c.span().rays.empty()) x = c.span().rays[rng() % c.span().rays.size()];
      const Cone fresh =
          c.has_span_form() ? Cone::from_span(*c.stored_span()) : Cone::from_face(*c.stored_face());
      const ElementResult lp = contains(fresh, x, Method::lp);
      const ElementResult conv = contains(c, x, Method::conversion);
      ASSERT_EQ(lp.contains, conv.contains) << "case " << k;
      EXPECT_TRUE(testing::check(c, x, lp)) << "case " << k;
      EXPECT_TRUE(testing::check(c, x, conv)) << "case " << k;
      inside += lp.contains;
    }
  }
  EXPECT_GT(inside, 200);
}

TEST(Decisions, SubsetAndEqualityLpAgreeWithConversion) {
  std::mt19937_64 rng(3);
  int subsets = 0;
  for (int k = 0; k < 400; ++k) {
    const Cone a = random_cone(rng, k);
    // B: random, or A enlarged by a ray (so A is in B), or A itself in the other form
    Cone b = random_cone(rng, k);
    if (k % 3 == 1) {
      SpanForm s = a.span();
      s.rays.push_back(random_vector(rng, a.ambient_dim()));
      b = Cone::from_span(s);
    } else if (k % 3 == 2) {
      b = a.has_span_form() ? Cone::from_face(a.face()) : Cone::from_span(a.span());
    }
    if (b.ambient_dim() != a.ambient_dim()) continue;
    const SubsetResult lp = is_subset(a, b, Method::lp);
    const SubsetResult conv = is_subset(a, b, Method::conversion);
    ASSERT_EQ(lp.subset, conv.subset) << "case " << k;
    EXPECT_TRUE(testing::check(a, b, lp)) << "case " << k;
    EXPECT_TRUE(testing::check(a, b, conv)) << "case " << k;
    subsets += lp.subset;
    const EqualResult eq = equals(a, b, Method::lp);
    EXPECT_EQ(eq.equal, equals(a, b, Method::conversion).equal);
    // canonical minimal forms decide equality independently
    EXPECT_EQ(eq.equal, a.span().rays == b.span().rays && a.span().lines == b.span().lines);
    if (k % 3 == 2) {
      EXPECT_TRUE(eq.equal);
    }
  }
  EXPECT_GT(subsets, 150);
}

TEST(Decisions, FaceFormSubsetUsesLpWitness) {
  // A = the first quadrant of R^2 (face form); B = the half-plane x <= y... A is not in B.
  const Cone a = Cone::from_face(FaceForm{2, {{-1, 0}, {0, -1}}, {}});
  const Cone b = Cone::from_face(FaceForm{2, {{1, -1}}, {}});
  const SubsetResult r = is_subset(a, b);
  ASSERT_FALSE(r.subset);
  EXPECT_TRUE(testing::check(a, b, r));
  EXPECT_TRUE(is_subset(b, Cone::whole_space(2)).subset);
  EXPECT_TRUE(is_subset(Cone::zero(2), a).subset);
}

TEST(Decisions, BadInput) {
  const Cone a = Cone::from_face(FaceForm{3, {{1, 0, 0}}, {}});
  const Cone b = Cone::from_face(FaceForm{2, {{1, 0}}, {}});
  EXPECT_THROW(is_subset(a, b), InputError);
  EXPECT_THROW(equals(a, b), std::invalid_argument);
  EXPECT_THROW(contains(a, Vector{1, 0}), InputError);
}

}  // namespace
}  // namespace polycone
