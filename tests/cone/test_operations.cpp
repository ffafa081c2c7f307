// The paper's identities (eq. 19, 23, 24, 30) on seeded random cones, checked exactly (the
// polars element-wise on lattice points, decided without the conversion that computed them),
// and the derived operations.
#include <gtest/gtest.h>

#include <optional>
#include <random>
#include <vector>

#include "polycone/cone/cone_union.hpp"
#include "polycone/cone/decisions.hpp"
#include "polycone/cone/operations.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/linalg/elimination.hpp"
#include "support/certificates.hpp"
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

// Membership in the polar X* of a cone, decided on the form the cone was given in (copied
// before anything converted it) and never through the conversion that computed the side
// under test: for given generators, z.u <= 0 and z.l = 0 exactly; for given rows, X* =
// cone(inequalities) + lin(equalities), decided by an LP whose answer is certified exactly
// both ways (testing::certified_member).
struct PolarMembership {
  std::optional<SpanForm> span;
  std::optional<FaceForm> face;
  explicit PolarMembership(const Cone& c) {
    if (c.stored_span())
      span = *c.stored_span();
    else
      face = *c.stored_face();
  }
  bool operator()(const Vector& z) const {
    if (span) return testing::satisfies(FaceForm{span->dim, span->rays, span->lines}, z);
    const std::optional<bool> in =
        testing::certified_member(SpanForm{face->dim, face->inequalities, face->equalities}, z);
    EXPECT_TRUE(in.has_value()) << "the LP's certificate does not check";
    return in.value_or(false);
  }
  // the given vectors: generators of X (then normals of X*'s facets) or rows (X*'s generators)
  Matrix vectors() const {
    Matrix m = span ? span->rays : face->inequalities;
    const Matrix& more = span ? span->lines : face->equalities;
    m.insert(m.end(), more.begin(), more.end());
    return m;
  }
};

// Test points for comparing two descriptions of a cone: random small lattice points, and
// points near (3v + a small perturbation) some of the given vectors, of the computed
// answer's generators and of the sums of two of each, so that both sides of the cones'
// boundaries are sampled.
std::vector<Vector> test_points(std::mt19937_64& rng, std::size_t d, const Matrix& given,
                                const Matrix& answer) {
  std::uniform_int_distribution<int> small(-2, 2), tiny(-1, 1);
  std::vector<Vector> points;
  for (int i = 0; i < 12; ++i) {
    Vector z(d);
    for (auto& x : z) x = small(rng);
    points.push_back(z);
  }
  auto perturbed = [&](const Vector& v) {
    Vector z(d);
    for (std::size_t j = 0; j < d; ++j) z[j] = 3 * v[j] + tiny(rng);
    return z;
  };
  for (const Matrix* near : {&given, &answer})
    for (std::size_t i = 0; i < near->size() && i < 16; ++i) {
      points.push_back(perturbed((*near)[i]));
      Vector sum = (*near)[i];
      const Vector& other = (*near)[rng() % near->size()];
      for (std::size_t j = 0; j < d; ++j) sum[j] += other[j];
      points.push_back(perturbed(sum));
    }
  return points;
}

Matrix joined(Matrix a, const Matrix& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// The same cone given in the other form than it was given in (m: its given form): its
// minimal form, computed.
Cone in_other_form(const Cone& c, const PolarMembership& m) {
  return m.span ? Cone::from_face(c.face()) : Cone::from_span(c.span());
}

// How many test points fell inside and outside; both sides must get at least a twentieth.
struct Sides {
  int inside = 0, outside = 0;
  void check_both_sides() const {
    ::testing::Test::RecordProperty("inside", inside);
    ::testing::Test::RecordProperty("outside", outside);
    EXPECT_GT(20 * inside, inside + outside);
    EXPECT_GT(20 * outside, inside + outside);
  }
};

// `answer` (a computed polar) holds z exactly when z is in both A* and B*, decided on the
// forms A and B were given in, at points near both sides of every boundary.
void expect_intersection_of_polars(const Cone& answer, const PolarMembership& in_a,
                                   const PolarMembership& in_b, std::mt19937_64& rng, std::size_t d,
                                   int k, Sides& sides) {
  const Matrix given = joined(in_a.vectors(), in_b.vectors());
  const Matrix vectors = joined(answer.span().rays, answer.span().lines);
  for (const Vector& z : test_points(rng, d, given, vectors)) {
    const bool in_both = in_a(z) && in_b(z);
    EXPECT_EQ(testing::satisfies(answer.face(), z), in_both) << "case " << k << " " << to_string(z);
    (in_both ? sides.inside : sides.outside) += 1;
  }
}

TEST(Identities, PolarOfIntersectionIsSumOfPolars) {
  std::mt19937_64 rng(11);
  Sides sides;
  for (int k = 0; k < 200; ++k) {
    const std::size_t d = 2 + k % 6;
    const Cone a = random_cone(rng, d, k), b = random_cone(rng, d, k + 1);
    const PolarMembership in_a(a), in_b(b);
    const Cone lhs = intersection(a, b).polar();
    // eq. (23) with the right side through the other forms: other rows, the same cone
    expect_same(lhs, convex_sum(in_other_form(a, in_a).polar(), in_other_form(b, in_b).polar()), k);
    // and element-wise: z is in A* + B* iff it is a nonnegative combination of generators
    // of A* and of B* (A's rows, or the rows computed for A alone, likewise B), by a
    // certified LP; lhs by its face form (the conversion of the intersection's rows)
    const FaceForm& fa = a.stored_face() ? *a.stored_face() : a.face();
    const FaceForm& fb = b.stored_face() ? *b.stored_face() : b.face();
    const SpanForm sum_of_polars{d, joined(fa.inequalities, fb.inequalities),
                                 joined(fa.equalities, fb.equalities)};
    const Matrix given = joined(in_a.vectors(), in_b.vectors());
    const Matrix answer = joined(lhs.span().rays, lhs.span().lines);
    for (const Vector& z : test_points(rng, d, given, answer)) {
      const std::optional<bool> in_sum = testing::certified_member(sum_of_polars, z);
      ASSERT_TRUE(in_sum.has_value()) << "case " << k;
      EXPECT_EQ(testing::satisfies(lhs.face(), z), *in_sum) << "case " << k << " " << to_string(z);
      (*in_sum ? sides.inside : sides.outside) += 1;
    }
  }
  sides.check_both_sides();
}

TEST(Identities, PolarOfSumIsIntersectionOfPolars) {
  std::mt19937_64 rng(12);
  Sides sides;
  for (int k = 0; k < 200; ++k) {
    const std::size_t d = 2 + k % 6;
    const Cone a = random_cone(rng, d, k), b = random_cone(rng, d, k + 2);
    const PolarMembership in_a(a), in_b(b);
    const Cone lhs = convex_sum(a, b).polar();
    // eq. (24) with the right side through the other forms
    expect_same(lhs, intersection(in_other_form(a, in_a).polar(), in_other_form(b, in_b).polar()),
                k);
    // element-wise: z in A* n B* iff in A* and in B*, each decided on its given form
    expect_intersection_of_polars(lhs, in_a, in_b, rng, d, k, sides);
  }
  sides.check_both_sides();
}

TEST(Identities, PolarOfUnionIsIntersectionOfPolars) {
  std::mt19937_64 rng(13);
  Sides sides;
  for (int k = 0; k < 200; ++k) {
    const std::size_t d = 2 + k % 6;
    const Cone x = random_cone(rng, d, k), y = random_cone(rng, d, k + 3);
    const PolarMembership in_x(x), in_y(y);
    const ConeUnion u(d, {x, y});
    // eq. (30): a vector is in (X u Y)* iff it is in X* and in Y*, decided on the given
    // forms, not through the convex hull that u.polar() converts
    expect_intersection_of_polars(u.polar(), in_x, in_y, rng, d, k, sides);
  }
  sides.check_both_sides();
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
