// Conversions of cones with a large lineality space (issue 10): few rows in a high
// dimension. Time-insensitive checks: the answer against cddlib (GMP) or a closed form,
// and the dimension the double description ran in (the lineality space is projected out
// first, so the method never holds d - r lines of d entries).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "polycone/cone/cone.hpp"
#include "polycone/cone/conversion.hpp"
#include "polycone/cone/operations.hpp"
#include "polycone/linalg/elimination.hpp"
#include "support/cdd_oracle.hpp"
#include "support/cone_checks.hpp"

namespace polycone {
namespace {

Matrix random_rows(std::mt19937_64& rng, std::size_t m, std::size_t d, int max_abs) {
  std::uniform_int_distribution<int> u(-max_abs, max_abs);
  Matrix rows(m, Vector(d));
  for (auto& r : rows)
    for (auto& x : r) x = u(rng);
  return rows;
}

// Rows drawn from a random subspace of dimension k (so of rank <= k).
Matrix rows_in_subspace(std::mt19937_64& rng, std::size_t m, std::size_t d, std::size_t k) {
  const Matrix basis = random_rows(rng, k, d, 3);
  std::uniform_int_distribution<int> u(-2, 2);
  Matrix rows(m, Vector(d, Integer(0)));
  for (auto& r : rows)
    for (const auto& b : basis) {
      const int c = u(rng);
      for (std::size_t j = 0; j < d; ++j) r[j] += c * b[j];
    }
  return rows;
}

// The vectors modulo the kernel L of `rows`: v -> (a . v for a in rows), primitive (a
// positive multiple of a ray modulo L is the same ray). Injective on R^d / L.
std::set<Vector> modulo_kernel(const Matrix& vectors, const Matrix& rows) {
  std::set<Vector> out;
  for (const auto& v : vectors) {
    Vector image;
    for (const auto& a : rows) image.push_back(dot(a, v));
    make_primitive(image);
    out.insert(image);
  }
  return out;
}

Matrix all_rows(const FaceForm& f) {
  Matrix rows = f.inequalities;
  rows.insert(rows.end(), f.equalities.begin(), f.equalities.end());
  return rows;
}

// Ours and cddlib's span forms of f are the same cone: the same lineality space (by its
// canonical basis) and the same extreme rays modulo it; ours is canonical.
void expect_same_as_cddlib(const FaceForm& f, const SpanForm& ours) {
  const SpanForm cdd = testing::cdd_span_form(f);
  EXPECT_EQ(canonical_basis(cdd.lines, f.dim), ours.lines);
  EXPECT_EQ(ours.rays.size(), cdd.rays.size());
  EXPECT_EQ(modulo_kernel(ours.rays, all_rows(f)), modulo_kernel(cdd.rays, all_rows(f)));
  EXPECT_TRUE(testing::span_in_face(ours, f));
  for (const auto& r : ours.rays)
    for (const auto& l : ours.lines) ASSERT_EQ(dot(r, l), 0);
}

ConversionOptions dd_only() {
  ConversionOptions o;
  o.method = ConversionMethod::double_description;
  return o;
}

TEST(HighLineality, FewRowsInHighDimensionAgreeWithCddlib) {
  std::mt19937_64 rng(200);
  for (auto [d, m] : {std::pair<std::size_t, std::size_t>{200, 10}, {120, 6}, {61, 30}, {40, 1}}) {
    SCOPED_TRACE(::testing::Message() << m << " rows in R^" << d);
    const FaceForm f{d, random_rows(rng, m, d, 9), {}};
    ConversionStats st;
    const SpanForm ours = to_span_form(f, {}, &st);
    // the closed form of independent rows (small cases), else the lineality space projected
    // out; the double description alone projects it out, with the same answer
    EXPECT_TRUE(st.simplicial || st.double_description_dim == m);
    ConversionStats dd_st;
    EXPECT_EQ(to_span_form(f, dd_only(), &dd_st).rays, ours.rays);
    EXPECT_EQ(dd_st.double_description_dim, m);
    EXPECT_EQ(ours.lines.size(), d - m);
    EXPECT_EQ(ours.rays.size(), m);
    expect_same_as_cddlib(f, ours);
    ConversionOptions gmp;
    gmp.gmp_only = true;
    const SpanForm slow = to_span_form(f, gmp);
    EXPECT_EQ(slow.rays, ours.rays);
    EXPECT_EQ(slow.lines, ours.lines);
  }
}

TEST(HighLineality, FewRaysInHighDimensionAgreeWithCddlib) {
  // span -> face: the polar has the large lineality space; the face form has d - m
  // equalities and m facets
  std::mt19937_64 rng(201);
  for (auto [d, m] : {std::pair<std::size_t, std::size_t>{200, 10}, {50, 4}}) {
    SCOPED_TRACE(::testing::Message() << m << " rays in R^" << d);
    const SpanForm s{d, random_rows(rng, m, d, 9), {}};
    ConversionStats st;
    const FaceForm ours = to_face_form(s, {}, &st);
    EXPECT_TRUE(st.simplicial || st.double_description_dim == m);
    ConversionStats dd_st;
    EXPECT_EQ(to_face_form(s, dd_only(), &dd_st).inequalities, ours.inequalities);
    EXPECT_EQ(dd_st.double_description_dim, m);
    const FaceForm cdd = testing::cdd_face_form(s);
    EXPECT_EQ(canonical_basis(cdd.equalities, d), ours.equalities);
    EXPECT_EQ(ours.equalities.size(), d - m);
    EXPECT_EQ(modulo_kernel(ours.inequalities, s.rays), modulo_kernel(cdd.inequalities, s.rays));
    EXPECT_TRUE(testing::span_in_face(s, ours));
  }
}

TEST(HighLineality, RankDeficientRowsAgreeWithCddlib) {
  // many rows (not projected out) of small rank: the canonical form still comes from the
  // rows' echelon form; and around the thresholds 2m = d and 2 (d - r) = d
  std::mt19937_64 rng(202);
  struct Case {
    std::size_t d, m, rank;
  };
  for (const Case c : {Case{60, 36, 5}, Case{30, 16, 4}, Case{20, 10, 10}, Case{21, 10, 10},
                       Case{20, 9, 9}, Case{12, 30, 5}, Case{16, 7, 3}}) {
    SCOPED_TRACE(::testing::Message() << c.m << " rows of rank " << c.rank << " in R^" << c.d);
    FaceForm f{c.d, rows_in_subspace(rng, c.m, c.d, c.rank), {}};
    if (c.d == 16) f.equalities = rows_in_subspace(rng, 2, c.d, c.rank);
    const SpanForm ours = to_span_form(f);
    EXPECT_EQ(ours.lines.size(), c.d - rank(all_rows(f), c.d));
    expect_same_as_cddlib(f, ours);
  }
}

TEST(HighLineality, OneHalfSpaceInR1999) {
  // face{a} = {x | a.x <= 0}: the ray -a (primitive) modulo the lineality space a^perp,
  // whose canonical basis is its reduced row echelon form; and back
  std::mt19937_64 rng(1999);
  const std::size_t d = 1999;
  const FaceForm f{d, random_rows(rng, 1, d, 9), {}};
  const Vector& a = f.inequalities[0];
  ConversionStats st;
  const SpanForm s = to_span_form(f, {}, &st);
  EXPECT_TRUE(st.simplicial);  // one row: independent, in closed form
  ConversionStats dd_st;
  const SpanForm by_dd = to_span_form(f, dd_only(), &dd_st);
  EXPECT_EQ(dd_st.double_description_dim, 1u);  // the double description projects L out
  EXPECT_EQ(by_dd.rays, s.rays);
  EXPECT_EQ(by_dd.lines, s.lines);
  Vector minus_a = a;
  for (auto& x : minus_a) x = -x;
  make_primitive(minus_a);
  EXPECT_EQ(s.rays, Matrix{minus_a});
  ASSERT_EQ(s.lines.size(), d - 1);
  // reduced row echelon: each line's first nonzero is positive, in increasing columns, and
  // zero in every other line; every line is orthogonal to a
  std::vector<std::size_t> leads;
  for (const auto& l : s.lines) {
    ASSERT_EQ(dot(l, a), 0);
    const auto lead = static_cast<std::size_t>(
        std::find_if(l.begin(), l.end(), [](const Integer& x) { return x != 0; }) - l.begin());
    ASSERT_LT(lead, d);
    ASSERT_GT(l[lead], 0);
    if (!leads.empty()) {
      ASSERT_GT(lead, leads.back());
    }
    leads.push_back(lead);
  }
  for (std::size_t i = 0; i < s.lines.size(); ++i)
    for (std::size_t j : {std::size_t(0), s.lines.size() / 2, s.lines.size() - 1})
      if (j != i) {
        ASSERT_EQ(s.lines[j][leads[i]], 0);
      }
  EXPECT_EQ(nullspace(f.inequalities, d), s.lines);
  // what `polycone info` asks: both forms, the dimension and the lineality space
  const Cone c = Cone::from_face(f);
  EXPECT_EQ(c.span().lines.size(), d - 1);
  Vector primitive_a = a;
  make_primitive(primitive_a);
  EXPECT_EQ(c.face().inequalities, Matrix{primitive_a});
  EXPECT_TRUE(c.face().equalities.empty());
  EXPECT_EQ(dimension(c), d);
  EXPECT_EQ(lineality_space(c), s.lines);
}

}  // namespace
}  // namespace polycone
