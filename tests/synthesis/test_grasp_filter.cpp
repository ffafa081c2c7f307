// The float filter of grasp synthesis (issue 29) against exact answers: positive spanning
// against is_form_closed (and a conversion) on random and degenerate rows, where the filter
// must defer on the boundary; Nguyen's antipodal pair at mu (1 +- 1e-9) under rational
// rotations; the line test against is_form_closed on degenerate spatial subsets; the
// quality's upper bound never below the exact epsilon; the filter's quick stage alone on
// degenerate rows and on both sides of a rotated boundary; its "yes" check alone on true
// dependencies, on claims wrong by a hair (zero and negative coefficients, rank deficits,
// forged inverses, extreme scales) and on random claims, against a rational oracle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numeric>
#include <random>

#include "polycone/analysis/form_closure_test.hpp"
#include "polycone/analysis/quality.hpp"
#include "polycone/cone/cone.hpp"
#include "polycone/synthesis/grasp_filter.hpp"

namespace polycone::synthesis {
namespace {

Vector ints(std::initializer_list<long> v) {
  Vector out;
  for (long x : v) out.emplace_back(x);
  return out;
}

FilterVerdict verdict(const Matrix& rows, std::size_t d) {
  return positively_spans_filtered(float_rows(rows, d));
}

// Positive spanning by conversion: face{rows} = {0} (another path than is_form_closed).
bool spans_by_conversion(const Matrix& rows, std::size_t d) {
  const Cone cone = Cone::from_face(FaceForm{d, rows, {}});
  return cone.span().rays.empty() && cone.span().lines.empty();
}

TEST(GraspFilter, AgreesWithTheExactTestOnRandomRows) {
  std::mt19937 rng(2901);
  std::size_t decided = 0, unknown = 0, yes = 0, no = 0, trials = 0;
  for (std::size_t d : {3U, 6U}) {
    for (int trial = 0; trial < (d == 3 ? 40000 : 10000); ++trial) {
      // small entries make exact dependencies and boundary cases common
      const int span = trial % 3 == 0 ? 1 : (trial % 3 == 1 ? 3 : 1000);
      std::uniform_int_distribution<int> entry(-span, span);
      std::uniform_int_distribution<std::size_t> count(d, 3 * d);
      Matrix rows(count(rng), Vector(d));
      for (auto& r : rows)
        for (auto& x : r) x = entry(rng);
      if (trial % 5 == 0)  // a row and its negative: a line in the cone
        rows.push_back(Vector(rows[0].begin(), rows[0].end())), rows.back()[0] = -rows[0][0];
      ++trials;
      const bool exact = is_form_closed(rows, d);
      const FilterVerdict v = verdict(rows, d);
      if (v == FilterVerdict::unknown) {
        ++unknown;
        continue;
      }
      ++decided;
      (v == FilterVerdict::yes ? yes : no)++;
      ASSERT_EQ(v == FilterVerdict::yes, exact) << "d " << d << " trial " << trial;
      if (trial % 50 == 0) {
        ASSERT_EQ(spans_by_conversion(rows, d), exact);
      }
    }
  }
  // 50,000 more with d + 1 rows (the exact test's fast minimal case), both dimensions: 10^5
  // row sets in all (issue 29)
  for (int trial = 0; trial < 50000; ++trial) {
    const std::size_t d = trial % 2 == 0 ? 3 : 6;
    const int span = trial % 4 == 0 ? 1 : (trial % 4 == 1 ? 2 : 1000);
    std::uniform_int_distribution<int> entry(-span, span);
    Matrix rows(d + 1, Vector(d));
    for (auto& r : rows)
      for (auto& x : r) x = entry(rng);
    ++trials;
    const bool exact = is_form_closed(rows, d);
    const FilterVerdict v = verdict(rows, d);
    if (v == FilterVerdict::unknown) {
      ++unknown;
      continue;
    }
    ++decided;
    (v == FilterVerdict::yes ? yes : no)++;
    ASSERT_EQ(v == FilterVerdict::yes, exact) << "d " << d << " minimal trial " << trial;
  }
  EXPECT_EQ(trials, 100000U);
  // the filter settles most of them, both ways
  EXPECT_GT(decided, trials * 8 / 10);
  EXPECT_GT(yes, 1000U);
  EXPECT_GT(no, 1000U);
  EXPECT_GT(unknown, 0U);
  std::cout << trials << " row sets: " << yes << " spanning and " << no
            << " not, decided by the filter; " << unknown << " left to the exact test\n";
}

TEST(GraspFilter, DefersOnTheBoundary) {
  // +-e1, +-e2, e3: not spanning, but no strict separation (u = -e3 is tight on four rows)
  const Matrix open = {ints({1, 0, 0}), ints({-1, 0, 0}), ints({0, 1, 0}), ints({0, -1, 0}),
                       ints({0, 0, 1})};
  EXPECT_FALSE(is_form_closed(open, 3));
  EXPECT_EQ(verdict(open, 3), FilterVerdict::unknown);
  // +-e1, +-e2 twice: a positive dependency, but rank 2
  const Matrix flat = {ints({1, 0, 0}),  ints({-1, 0, 0}), ints({0, 1, 0}),
                       ints({0, -1, 0}), ints({1, 1, 0}),  ints({-1, -1, 0})};
  EXPECT_EQ(verdict(flat, 3), FilterVerdict::unknown);
  // the octahedron's directions span, the simplex's corners {e1, e2, e3, -(e1+e2+e3)} too
  const Matrix octa = {ints({1, 0, 0}),  ints({-1, 0, 0}), ints({0, 1, 0}),
                       ints({0, -1, 0}), ints({0, 0, 1}),  ints({0, 0, -1})};
  EXPECT_EQ(verdict(octa, 3), FilterVerdict::yes);
  const Matrix simplex = {ints({1, 0, 0}), ints({0, 1, 0}), ints({0, 0, 1}), ints({-1, -1, -1})};
  EXPECT_EQ(verdict(simplex, 3), FilterVerdict::yes);
  // one corner moved off: {e1, e2, e3, -(e1 + e2)} miss the half-space z < 0
  const Matrix miss = {ints({1, 0, 0}), ints({0, 1, 0}), ints({0, 0, 1}), ints({-1, -1, 0})};
  EXPECT_NE(verdict(miss, 3), FilterVerdict::yes);
  // too few rows never span
  EXPECT_EQ(verdict({ints({1, 0, 0}), ints({-1, 0, 0}), ints({0, 1, 0})}, 3), FilterVerdict::no);
  // numbers past double range: unknown, never a guess
  Vector huge = ints({1, 0, 0});
  mpz_ui_pow_ui(huge[0].get_mpz_t(), 10, 400);
  EXPECT_EQ(verdict({huge, ints({-1, 0, 0}), ints({0, 1, 0}), ints({0, -1, 0}), ints({0, 0, 1}),
                     ints({0, 0, -1})},
                    3),
            FilterVerdict::unknown);
}

// Two planar fingers with friction mu at (0, 0) pressing along +y and at (1/2, 1) along -y:
// the segment between them makes tan = 1/2 with the normals, so they hold exactly when
// mu > 1/2 (Nguyen). Their wrench rows [f; x cross f] for the cone edges n +- mu t, rotated.
Matrix nguyen_rows(const Rational& mu, const Rational& c, const Rational& s) {
  const auto rot = [&](const Rational& x, const Rational& y) {
    return std::vector<Rational>{c * x - s * y, s * x + c * y};
  };
  Matrix rows;
  const std::vector<std::vector<Rational>> points = {rot(0, 0), rot(Rational(1, 2), 1)};
  const std::vector<std::vector<Rational>> normals = {rot(0, 1), rot(0, -1)};
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& n = normals[k];
    const std::vector<Rational> t = {-n[1], n[0]};
    for (int sign : {1, -1}) {
      const std::vector<Rational> f = {n[0] + sign * mu * t[0], n[1] + sign * mu * t[1]};
      const auto& x = points[k];
      rows.push_back(primitive_integer_vector({f[0], f[1], x[0] * f[1] - x[1] * f[0]}));
    }
  }
  return rows;
}

TEST(GraspFilter, NguyensPairNearTheBoundary) {
  const Rational half(1, 2), tiny(1, 1000000000);
  const std::vector<std::pair<Rational, Rational>> rotations = {
      {1, 0},
      {Rational(3, 5), Rational(4, 5)},
      {Rational(5, 13), Rational(-12, 13)},
      {Rational(-8, 17), Rational(15, 17)},
      {Rational(20, 29), Rational(21, 29)}};
  std::size_t settled = 0;
  for (const auto& [c, s] : rotations)
    for (const Rational& mu :
         std::vector<Rational>{half * (1 + tiny), half * (1 - tiny), half, half * 2, half / 2}) {
      const Matrix rows = nguyen_rows(mu, c, s);
      const bool holds = mu > half;
      ASSERT_EQ(is_form_closed(rows, 3), holds);
      const FilterVerdict v = verdict(rows, 3);
      if (v != FilterVerdict::unknown) {
        ++settled;
        EXPECT_EQ(v == FilterVerdict::yes, holds) << "mu " << mu << " rotation " << c << " " << s;
      }
      if (mu == half) {
        EXPECT_NE(v, FilterVerdict::yes);  // on the boundary: exactly open
      }
    }
  EXPECT_GE(settled, rotations.size() * 2);  // mu = 1 and 1/4 at least
}

// A rational rotation of R^d: Givens rotations by Pythagorean angles on the coordinate
// pairs (0, 1), (1, 2), ..., applied to v.
std::vector<Rational> rotate(std::vector<Rational> v) {
  const Rational c[] = {Rational(3, 5), Rational(5, 13), Rational(-8, 17), Rational(20, 29),
                        Rational(7, 25)};
  const Rational s[] = {Rational(4, 5), Rational(-12, 13), Rational(15, 17), Rational(21, 29),
                        Rational(24, 25)};
  for (std::size_t i = 0; i + 1 < v.size(); ++i) {
    const Rational a = v[i], b = v[i + 1];
    v[i] = c[i % 5] * a - s[i % 5] * b;
    v[i + 1] = s[i % 5] * a + c[i % 5] * b;
  }
  return v;
}

// The quick stage alone (positively_spans_quick) against the exact test: random rows with
// small entries (exact dependencies, rank deficits, rows on a hyperplane), and row sets on
// a known side of the boundary, rotated by a rational rotation: +-b_i for a basis b_i of the
// hyperplane n^perp (they positively span it), rows strictly on the side n . x < 0, and one
// row eps n + c (c in the hyperplane). eps > 0: they positively span R^d (the hyperplane
// and both sides); eps <= 0: every row lies in the closed half-space n . x <= 0, and since
// +-b_i lie on its boundary no direction strictly separates them: the quick test must
// answer unknown there, never a "no" it cannot certify. eps = +-1e-9 is near the boundary,
// +-1e-27 past what the doubles resolve (their rounding may put the row on either side).
TEST(GraspFilter, QuickTestAgreesWithTheExactTest) {
  std::mt19937 rng(2905);
  std::size_t yes = 0, no = 0, unknown = 0, trials = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const std::size_t d = trial % 2 == 0 ? 3 : 6;
    const int span = trial % 3 == 0 ? 1 : (trial % 3 == 1 ? 3 : 1000);
    std::uniform_int_distribution<int> entry(-span, span);
    std::uniform_int_distribution<std::size_t> count(d + 1, 4 * d);
    Matrix rows(count(rng), Vector(d));
    for (auto& r : rows)
      for (auto& x : r) x = entry(rng);
    if (trial % 7 == 0)  // every row on the hyperplane x_0 = 0
      for (auto& r : rows) r[0] = 0;
    if (trial % 5 == 0) rows.push_back(rows[0]);  // a repeated row
    ++trials;
    const FilterVerdict v = positively_spans_quick(float_rows(rows, d));
    if (v == FilterVerdict::unknown) {
      ++unknown;
      continue;
    }
    (v == FilterVerdict::yes ? yes : no)++;
    ASSERT_EQ(v == FilterVerdict::yes, is_form_closed(rows, d)) << "d " << d << " trial " << trial;
  }
  EXPECT_GT(yes, 1000U);
  EXPECT_GT(no, 1000U);
  EXPECT_GT(yes + no, trials * 7 / 10);  // it settles most; the LP the rest
  std::size_t near_yes = 0, boundary = 0;
  const Rational tiny(1, 1000000000);
  std::uniform_int_distribution<int> small(-3, 3);
  for (int trial = 0; trial < 800; ++trial) {
    const std::size_t d = trial % 2 == 0 ? 3 : 6;
    // below 1e-16 the doubles cannot tell the side: only the bounds keep the answer right
    const Rational eps = std::vector<Rational>{tiny,
                                               -tiny,
                                               0,
                                               Rational(1, 1000),
                                               Rational(-1, 1000),
                                               1,
                                               tiny * tiny * tiny,
                                               -tiny * tiny * tiny}[trial % 8];
    // coordinates before the rotation: the last one is n's
    const auto row = [&](const std::vector<Rational>& v) {
      return primitive_integer_vector(rotate(v));
    };
    Matrix rows;
    for (std::size_t i = 0; i + 1 < d; ++i)
      for (int sign : {1, -1}) {
        std::vector<Rational> b(d, 0);
        b[i] = sign;
        rows.push_back(row(b));
      }
    for (int k = 0; k < 1 + trial % 3; ++k) {
      std::vector<Rational> v(d);
      for (std::size_t i = 0; i + 1 < d; ++i) v[i] = Rational(small(rng), 2);
      v[d - 1] = -1 - (trial + k) % 2;
      rows.push_back(row(v));
    }
    std::vector<Rational> last(d);
    for (std::size_t i = 0; i + 1 < d; ++i) last[i] = Rational(small(rng), 4);
    last[d - 1] = eps;
    rows.push_back(row(last));
    std::shuffle(rows.begin(), rows.end(), rng);
    const bool spans = eps > 0;
    ASSERT_EQ(is_form_closed(rows, d), spans) << "trial " << trial;
    const FilterVerdict v = positively_spans_quick(float_rows(rows, d));
    if (spans) {
      EXPECT_NE(v, FilterVerdict::no) << "trial " << trial;
      near_yes += v == FilterVerdict::yes && eps == tiny ? 1 : 0;
    } else {
      EXPECT_EQ(v, FilterVerdict::unknown) << "trial " << trial;
      ++boundary;
    }
  }
  EXPECT_EQ(boundary, 400U);
  EXPECT_GT(near_yes, 50U);  // certified at a distance 1e-9 from the boundary
  // Nguyen's pair (above) through the quick stage alone
  for (const Rational& mu :
       std::vector<Rational>{Rational(1, 2) * (1 + tiny), Rational(1, 2) * (1 - tiny),
                             Rational(1, 2), Rational(1), Rational(1, 4)}) {
    const Matrix rows = nguyen_rows(mu, Rational(20, 29), Rational(21, 29));
    const FilterVerdict v = positively_spans_quick(float_rows(rows, 3));
    if (v != FilterVerdict::unknown) {
      EXPECT_EQ(v == FilterVerdict::yes, mu > Rational(1, 2)) << "mu " << mu;
    }
    if (mu == Rational(1, 2)) {
      EXPECT_EQ(v, FilterVerdict::unknown);  // exactly on the boundary
    }
  }
  std::cout << trials << " random row sets: " << yes << " spanning and " << no
            << " not, by the quick test; " << unknown << " left; " << near_yes
            << " certified at 1e-9 from the boundary\n";
}

// The quick stage's "yes" check alone (detail::certifies_unit_dependency). A claim is the
// rows, a basis of d of them and an approximate inverse R of M (column i = row basis[i]);
// it is true when the exact scaled rows v_k = w_k / s_k (s_k the double of the row's largest
// entry, as float_rows documents) have M invertible and lambda_B = M^-1 (-sum_N v_k) > 0.
// The oracle solves that in rationals; is_form_closed checks the conclusion.

// v_k = w_k / s_k, exactly
std::vector<std::vector<Rational>> exact_scaled(const Matrix& rows) {
  std::vector<std::vector<Rational>> out;
  for (const Vector& w : rows) {
    double big = 0;
    for (const Integer& x : w) big = std::max(big, std::abs(x.get_d()));
    const Rational s = rational_from_double(big);
    std::vector<Rational> v;
    for (const Integer& x : w) v.push_back(Rational(x) / s);
    out.push_back(std::move(v));
  }
  return out;
}

// The claim's exact lambda_B, by Gauss-Jordan in rationals; empty when M is singular.
std::vector<Rational> exact_lambda(const Matrix& rows, const std::vector<std::size_t>& basis) {
  const auto v = exact_scaled(rows);
  const std::size_t d = basis.size();
  std::vector<std::vector<Rational>> a(d, std::vector<Rational>(d + 1, 0));  // [M | b]
  for (std::size_t i = 0; i < d; ++i)
    for (std::size_t j = 0; j < d; ++j) a[j][i] = v[basis[i]][j];
  for (std::size_t k = 0; k < v.size(); ++k)
    if (std::find(basis.begin(), basis.end(), k) == basis.end())
      for (std::size_t j = 0; j < d; ++j) a[j][d] -= v[k][j];
  for (std::size_t c = 0; c < d; ++c) {
    std::size_t p = c;
    while (p < d && a[p][c] == 0) ++p;
    if (p == d) return {};
    std::swap(a[p], a[c]);
    for (std::size_t i = 0; i < d; ++i) {
      if (i == c || a[i][c] == 0) continue;
      const Rational f = a[i][c] / a[c][c];
      for (std::size_t j = c; j <= d; ++j) a[i][j] -= f * a[c][j];
    }
  }
  std::vector<Rational> lambda(d);
  for (std::size_t i = 0; i < d; ++i) lambda[i] = a[i][d] / a[i][i];
  return lambda;
}

bool all_positive(const std::vector<Rational>& lambda) {
  return !lambda.empty() &&
         std::all_of(lambda.begin(), lambda.end(), [](const Rational& l) { return l > 0; });
}

// M~ (row-major, column i = rounded row basis[i]) and its inverse in doubles (Gauss-Jordan
// with partial pivoting; empty when a pivot is 0).
std::vector<double> basis_matrix(const FloatRows& w, const std::vector<std::size_t>& basis) {
  const std::size_t d = w.dim;
  std::vector<double> m(d * d);
  for (std::size_t i = 0; i < d; ++i)
    for (std::size_t j = 0; j < d; ++j) m[j * d + i] = w.values[basis[i] * d + j];
  return m;
}

std::vector<double> inverse(std::vector<double> m, std::size_t d) {
  std::vector<double> r(d * d, 0);
  for (std::size_t i = 0; i < d; ++i) r[i * d + i] = 1;
  for (std::size_t c = 0; c < d; ++c) {
    std::size_t p = c;
    for (std::size_t i = c + 1; i < d; ++i)
      if (std::abs(m[i * d + c]) > std::abs(m[p * d + c])) p = i;
    if (m[p * d + c] == 0) return {};
    for (std::size_t j = 0; j < d; ++j) {
      std::swap(m[p * d + j], m[c * d + j]);
      std::swap(r[p * d + j], r[c * d + j]);
    }
    const double piv = m[c * d + c];
    for (std::size_t j = 0; j < d; ++j) m[c * d + j] /= piv, r[c * d + j] /= piv;
    for (std::size_t i = 0; i < d; ++i) {
      const double f = m[i * d + c];
      if (i == c || f == 0) continue;
      for (std::size_t j = 0; j < d; ++j)
        m[i * d + j] -= f * m[c * d + j], r[i * d + j] -= f * r[c * d + j];
    }
  }
  return r;
}

// Each entry times (1 + rel u), u uniform in [-1, 1].
std::vector<double> jitter(std::vector<double> r, double rel, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  for (double& x : r) x *= 1 + rel * u(rng);
  return r;
}

// Inverses a dishonest claim might bring along with `basis`: the float inverse, jittered,
// times -1 and 3, and two forged so that R b~ (b~ = -sum_N r~_k) comes out positive: by far
// and by a hair.
std::vector<std::vector<double>> claimed_inverses(const FloatRows& w,
                                                  const std::vector<std::size_t>& basis,
                                                  std::mt19937& rng) {
  const std::size_t d = w.dim, m = w.rows();
  std::vector<double> r = inverse(basis_matrix(w, basis), d);
  if (r.empty()) r = inverse(jitter(basis_matrix(w, basis), 1e-12, rng), d);
  if (r.empty()) return {};
  std::vector<std::vector<double>> out = {r, jitter(r, 1e-9, rng)};
  for (double f : {-1.0, 3.0}) {
    out.push_back(r);
    for (double& x : out.back()) x *= f;
  }
  std::vector<double> b(d, 0);
  for (std::size_t k = 0; k < m; ++k)
    if (std::find(basis.begin(), basis.end(), k) == basis.end())
      for (std::size_t j = 0; j < d; ++j) b[j] -= w.values[k * d + j];
  double bb = 0, xmax = 0;
  for (double x : b) bb += x * x;
  std::vector<double> x(d, 0);
  for (std::size_t i = 0; i < d; ++i) {
    for (std::size_t j = 0; j < d; ++j) x[i] += r[i * d + j] * b[j];
    xmax = std::max(xmax, std::abs(x[i]));
  }
  if (!(bb > 0)) return out;
  for (double margin : {1.0, 1e-13 * xmax}) {
    std::vector<double> forged = r;  // R + (t - R b~) b~^T / (b~ . b~), t = |x| + margin
    for (std::size_t i = 0; i < d; ++i)
      for (std::size_t j = 0; j < d; ++j)
        forged[i * d + j] += (std::abs(x[i]) + margin - x[i]) * b[j] / bb;
    out.push_back(std::move(forged));
  }
  return out;
}

// Rows from rational coordinates, permuted by `perm` and rationally rotated (rotate above),
// as primitive integers.
struct RowMaker {
  std::vector<std::size_t> perm;
  Vector operator()(const std::vector<Rational>& v) const {
    std::vector<Rational> p(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) p[perm[i]] = v[i];
    return primitive_integer_vector(rotate(p));
  }
};

// Every entry times a power of 2 that puts the largest near 2^1015 (double's range ends at
// 2^1024).
void near_overflow(Matrix& rows) {
  std::size_t bits = 0;
  for (const Vector& r : rows)
    for (const Integer& x : r) bits = std::max(bits, mpz_sizeinbase(x.get_mpz_t(), 2));
  if (bits >= 1015) return;
  for (Vector& r : rows)
    for (Integer& x : r) x <<= static_cast<mp_bitcnt_t>(1015 - bits);
}

Rational power10(int e) {
  Rational q = 1;
  for (int i = 0; i < e; ++i) q /= 10;
  return q;
}

std::vector<Rational> unit(std::size_t d, std::size_t i, int sign = 1) {
  std::vector<Rational> v(d, 0);
  v[i] = sign;
  return v;
}

// (a) True dependencies of full rank, built with known coefficients: +-b_i (b_i a rotated
// basis, the + rows the claim's basis) and rows -sum_i c_i b_i, c_i in {0..3}: lambda_i =
// 1 + s_i sum_e c_ei / s_e >= 1. Certified with the float inverse and with a jittered one;
// also near double's overflow (the entries times 2^k up to about 2^1015) and with subnormal parts
// (+-(2^1023 e_i + e_{i+1}), scaled to e_i + 2^-1023 e_{i+1}: lambda = 1).
TEST(GraspFilter, UnitDependencyCheckCertifiesTrueDependencies) {
  std::mt19937 rng(2911);
  std::uniform_int_distribution<int> coef(0, 3);
  std::size_t certified = 0;
  for (int trial = 0; trial < 240; ++trial) {
    const std::size_t d = trial % 3 == 0 ? 3 : 6;
    RowMaker row{std::vector<std::size_t>(d)};
    std::iota(row.perm.begin(), row.perm.end(), 0);
    std::shuffle(row.perm.begin(), row.perm.end(), rng);
    Matrix rows;
    std::vector<char> plus;
    for (std::size_t i = 0; i < d; ++i)
      for (int sign : {1, -1}) rows.push_back(row(unit(d, i, sign))), plus.push_back(sign > 0);
    for (int e = 0; e < trial % 4; ++e) {
      std::vector<Rational> v(d);
      for (auto& x : v) x = -coef(rng);
      v[static_cast<std::size_t>(e) % d] -= 1;
      rows.push_back(row(v)), plus.push_back(0);
    }
    if (trial % 4 == 1) near_overflow(rows);
    // shuffled, the basis the + rows in the order of their b_i
    std::vector<std::size_t> order(rows.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    Matrix shuffled(rows.size());
    std::vector<std::size_t> basis(d);
    for (std::size_t k = 0; k < rows.size(); ++k) {
      shuffled[order[k]] = rows[k];
      if (plus[k]) basis[k / 2] = order[k];
    }
    const FloatRows w = float_rows(shuffled, d);
    ASSERT_TRUE(w.finite);
    const std::vector<Rational> lambda = exact_lambda(shuffled, basis);
    ASSERT_EQ(lambda.size(), d);
    for (const Rational& l : lambda) ASSERT_GE(l, 1);  // the closed form's bound
    const std::vector<double> r = inverse(basis_matrix(w, basis), d);
    ASSERT_FALSE(r.empty());
    EXPECT_TRUE(detail::certifies_unit_dependency(w, basis, r)) << "trial " << trial;
    EXPECT_TRUE(detail::certifies_unit_dependency(w, basis, jitter(r, 1e-7, rng)))
        << "trial " << trial;
    ++certified;
  }
  for (std::size_t d : {3U, 6U}) {
    Integer big = 1;
    big <<= 1023U;
    Matrix rows;
    std::vector<std::size_t> basis;
    for (std::size_t i = 0; i < d; ++i)
      for (int sign : {1, -1}) {
        Vector v(d, 0);
        v[i] = big * sign, v[(i + 1) % d] = sign;
        if (sign > 0) basis.push_back(rows.size());
        rows.push_back(v);
      }
    const FloatRows w = float_rows(rows, d);
    ASSERT_TRUE(w.finite);
    ASSERT_EQ(w.values[1], std::ldexp(1.0, -1023));  // a subnormal entry
    EXPECT_EQ(exact_lambda(rows, basis), std::vector<Rational>(d, 1));
    EXPECT_TRUE(detail::certifies_unit_dependency(w, basis, inverse(basis_matrix(w, basis), d)));
    // one row past double range: the rows are as true, but the check never guesses
    for (Integer& x : rows[0]) x <<= 200U;
    EXPECT_FALSE(detail::certifies_unit_dependency(float_rows(rows, d), basis,
                                                   inverse(basis_matrix(w, basis), d)));
  }
  EXPECT_EQ(certified, 240U);
}

// (b) Wrong claims, each with every inverse of claimed_inverses (honest, jittered, negated,
// tripled, forged positive): in rotated coordinates with H = {x_{d-1} = 0} and n = e_{d-1},
// - a zero or negative coefficient: +-b_i spanning H, n, rows of H, and one row c + eps n,
//   eps in {0, 1e-30, 1e-20, 1e-17, 1e-15, 1e-12, 1e-300} (the sum off by eps relative),
//   the basis b_i and n: lambda_n = -eps s_n / s_c <= 0, and all rows lie in n . x >= 0;
// - rank d - 1: the same rows without n, the basis b_i and a row of H (M is singular, M~
//   only by rounding or not at all: a jittered inverse of it looks valid);
// - a basis holding a row and its negative;
// - near overflow (the integers times 2^k up to about 2^1015) and with subnormal scaled entries
// (unrotated,
//   2^1023 e_i, the rows' n parts 1 or 3).
// None may be certified; the oracle confirms each claim is wrong.
TEST(GraspFilter, UnitDependencyCheckRejectsWrongClaims) {
  std::mt19937 rng(2912);
  std::uniform_int_distribution<int> small(-3, 3);
  const std::vector<Rational> epsilons = {0,           power10(30), power10(20), power10(17),
                                          power10(15), power10(12), power10(300)};
  std::size_t claims = 0;
  for (int trial = 0; trial < 210; ++trial) {
    const std::size_t d = trial % 3 == 0 ? 3 : 6;
    RowMaker row{std::vector<std::size_t>(d)};
    std::iota(row.perm.begin(), row.perm.end(), 0);
    std::shuffle(row.perm.begin(), row.perm.end(), rng);
    const Rational& eps = epsilons[static_cast<std::size_t>(trial) % epsilons.size()];
    const int kind = trial % 3;  // 0, 1: a zero or negative coefficient; 2: rank d - 1
    Matrix rows;
    std::vector<std::size_t> basis;
    for (std::size_t i = 0; i + 1 < d; ++i) {
      basis.push_back(rows.size());
      rows.push_back(row(unit(d, i)));
      rows.push_back(row(unit(d, i, -1)));
    }
    if (kind != 2) basis.push_back(rows.size()), rows.push_back(row(unit(d, d - 1)));
    for (int e = 0; e < 1 + trial % 2; ++e) {
      std::vector<Rational> v(d, 0);
      for (std::size_t i = 0; i + 1 < d; ++i) v[i] = Rational(small(rng), 2);
      v[e % (d - 1)] += 1;
      if (std::all_of(v.begin(), v.end(), [](const Rational& x) { return x == 0; })) v[0] = 1;
      if (kind == 2 && e == 0) basis.push_back(rows.size());
      rows.push_back(row(v));
    }
    if (kind != 2) {
      std::vector<Rational> c(d, 0);
      for (std::size_t i = 0; i + 1 < d; ++i) c[i] = Rational(small(rng), 4);
      c[d - 1] = eps;
      rows.push_back(row(c));
    }
    if (trial % 5 == 1) near_overflow(rows);
    const FloatRows w = float_rows(rows, d);
    ASSERT_TRUE(w.finite) << "trial " << trial;
    const std::vector<Rational> lambda = exact_lambda(rows, basis);
    if (kind == 2) {
      ASSERT_TRUE(lambda.empty()) << "trial " << trial;
    } else {
      ASSERT_EQ(lambda.size(), d);
      ASSERT_LE(lambda.back(), 0) << "trial " << trial;
      ASSERT_EQ(lambda.back() == 0, eps == 0);
    }
    ASSERT_FALSE(is_form_closed(rows, d)) << "trial " << trial;
    for (const auto& r : claimed_inverses(w, basis, rng)) {
      EXPECT_FALSE(detail::certifies_unit_dependency(w, basis, r)) << "trial " << trial;
      ++claims;
    }
    // the same rows with a basis holding b_0 and -b_0 (rows 0 and 1)
    std::vector<std::size_t> twin = basis;
    twin[1] = 1;
    ASSERT_TRUE(exact_lambda(rows, twin).empty());
    for (const auto& r : claimed_inverses(w, twin, rng)) {
      EXPECT_FALSE(detail::certifies_unit_dependency(w, twin, r)) << "trial " << trial;
      ++claims;
    }
  }
  // subnormal scaled parts: +-2^1023 e_i (i < d - 1), n = 2^1023 e_{d-1} + e_0, and
  // -2^1023 e_0 + t e_{d-1}: scaled, t 2^-1023 along n, lambda_n = -t 2^-1023 <= 0
  for (std::size_t d : {3U, 6U})
    for (int t : {0, 1, 3}) {
      Integer big = 1;
      big <<= 1023U;
      Matrix rows;
      std::vector<std::size_t> basis;
      for (std::size_t i = 0; i + 1 < d; ++i)
        for (int sign : {1, -1}) {
          if (sign > 0) basis.push_back(rows.size());
          rows.push_back(Vector(d, 0));
          rows.back()[i] = big * sign;
        }
      basis.push_back(rows.size());
      rows.push_back(Vector(d, 0));
      rows.back()[d - 1] = big, rows.back()[0] = 1;
      rows.push_back(Vector(d, 0));
      rows.back()[0] = -big, rows.back()[d - 1] = t;
      const FloatRows w = float_rows(rows, d);
      ASSERT_TRUE(w.finite);
      const std::vector<Rational> lambda = exact_lambda(rows, basis);
      ASSERT_EQ(lambda.size(), d);
      ASSERT_LE(lambda.back(), 0);
      ASSERT_FALSE(is_form_closed(rows, d));
      for (const auto& r : claimed_inverses(w, basis, rng)) {
        EXPECT_FALSE(detail::certifies_unit_dependency(w, basis, r)) << "d " << d << " t " << t;
        ++claims;
      }
    }
  // rows the doubles get wrong: get_d truncates 2^54 + 3 to 2^54. With B = 2^56 (each
  // row's largest entry, so s_k = B), K rows (+-B carrier, n part 2^54 + 3): 1/4 + 3 2^-56,
  // rounded 1/4; K rows (+-B, n part -2^54): -1/4; two (+-B, n part -6): -12 2^-56; every
  // row -2^15 off its carrier (b_i = -sum_N v_i > 0, small). The basis e_i, n, with M = R =
  // I: the rounded rows say lambda_n = 12 2^-56 > 0, the exact ones (12 - 3K) 2^-56 <= 0
  // for K = 4 and 6; only the bound of the rows' rounding (beta) stands in the way.
  for (std::size_t d : {3U, 6U})
    for (int k : {4, 6}) {
      Integer big = 1;
      big <<= 56U;
      Matrix rows;
      std::vector<std::size_t> basis;
      for (std::size_t i = 0; i < d; ++i) {
        basis.push_back(rows.size());
        rows.push_back(Vector(d, 0));
        rows.back()[i] = 1;
      }
      const auto add = [&](std::size_t carrier, const Integer& c, long n_part) {
        rows.push_back(Vector(d, Integer(-(1L << 15))));
        rows.back()[carrier] = c;
        rows.back()[d - 1] = n_part;
      };
      const Integer over = (Integer(1) << 54U) + 3;
      for (int j = 0; j < k; ++j) {
        add(static_cast<std::size_t>(j / 2) % (d - 1), j % 2 == 0 ? big : Integer(-big), 0);
        rows.back()[d - 1] = over;
        add(static_cast<std::size_t>(j / 2) % (d - 1), j % 2 == 0 ? big : Integer(-big), 0);
        rows.back()[d - 1] = -(Integer(1) << 54U);
      }
      add(d - 2, big, -6);
      add(d - 2, -big, -6);
      const FloatRows w = float_rows(rows, d);
      ASSERT_TRUE(w.finite);
      ASSERT_EQ(w.values[(d + 1) * d - 1], 0.25);  // the first such row's n part, rounded
      double bn = 0;
      for (std::size_t r = d; r < rows.size(); ++r) bn -= w.values[r * d + d - 1];
      ASSERT_EQ(bn, 12 * std::ldexp(1.0, -56));  // lambda_n > 0 in the rounded rows
      const std::vector<Rational> lambda = exact_lambda(rows, basis);
      ASSERT_EQ(lambda.size(), d);
      ASSERT_EQ(lambda.back(), Rational(12 - 3 * k) / Rational(Integer(1) << 56U));
      for (std::size_t i = 0; i + 1 < d; ++i) ASSERT_GT(lambda[i], 0);
      std::vector<double> identity(d * d, 0);
      for (std::size_t i = 0; i < d; ++i) identity[i * d + i] = 1;
      EXPECT_FALSE(detail::certifies_unit_dependency(w, basis, identity))
          << "d " << d << " K " << k;
      ++claims;
    }
  EXPECT_GT(claims, 2000U);
}

// (c) Random claims: rows with small entries (basis any d of them), rows -sum_i c_ki b_i +
// noise over a random basis b_i, and +-b_i rotated with random extra rows; the float inverse,
// jittered on every fourth. Every certified claim is true by the oracle and its rows
// positively span (is_form_closed); the check certifies 9 in 10 of the claims true by a
// margin (lambda's least entry at least 1e-3 of its largest).
TEST(GraspFilter, UnitDependencyCheckAgreesWithTheExactTests) {
  std::mt19937 rng(2913);
  std::size_t certified = 0, rejected = 0, true_by_margin = 0, certified_by_margin = 0;
  for (int trial = 0; trial < 6000; ++trial) {
    const std::size_t d = trial % 2 == 0 ? 3 : 6;
    const int family = trial % 3;
    Matrix rows;
    std::vector<std::size_t> basis;
    if (family == 0) {
      const int span = trial % 4 == 0 ? 1 : (trial % 4 == 1 ? 3 : 1000);
      std::uniform_int_distribution<int> entry(-span, span);
      std::uniform_int_distribution<std::size_t> count(d + 1, 4 * d);
      rows.assign(count(rng), Vector(d));
      for (auto& r : rows)
        for (auto& x : r) x = entry(rng);
      std::vector<std::size_t> all(rows.size());
      std::iota(all.begin(), all.end(), 0);
      std::shuffle(all.begin(), all.end(), rng);
      basis.assign(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(d));
    } else if (family == 1) {
      std::uniform_int_distribution<int> entry(-5, 5), coef(0, 3), noise(-1, 1);
      Matrix b(d, Vector(d));
      for (auto& r : b)
        for (auto& x : r) x = entry(rng);
      for (std::size_t i = 0; i < d; ++i) basis.push_back(rows.size()), rows.push_back(b[i]);
      for (std::size_t e = 0; e < 1 + static_cast<std::size_t>(trial) % (2 * d); ++e) {
        Vector v(d, 0);
        for (std::size_t i = 0; i < d; ++i) {
          const int c = coef(rng);
          for (std::size_t j = 0; j < d; ++j) v[j] -= c * b[i][j];
        }
        if (trial % 5 < 2)
          for (auto& x : v) x += noise(rng);
        rows.push_back(v);
      }
    } else {
      RowMaker row{std::vector<std::size_t>(d)};
      std::iota(row.perm.begin(), row.perm.end(), 0);
      std::shuffle(row.perm.begin(), row.perm.end(), rng);
      std::uniform_int_distribution<int> entry(-4, 4);
      for (std::size_t i = 0; i < d; ++i) {
        basis.push_back(rows.size());
        rows.push_back(row(unit(d, i)));
        rows.push_back(row(unit(d, i, -1)));
      }
      for (std::size_t e = 0; e < 1 + static_cast<std::size_t>(trial) % d; ++e) {
        std::vector<Rational> v(d);
        for (auto& x : v) x = Rational(entry(rng), 4);
        rows.push_back(row(v));
      }
    }
    const FloatRows w = float_rows(rows, d);
    if (!w.finite) continue;  // a zero row
    std::vector<double> r = inverse(basis_matrix(w, basis), d);
    if (r.empty()) r.assign(d * d, 0);
    if (trial % 4 == 3) r = jitter(r, 1e-9, rng);
    const bool cert = detail::certifies_unit_dependency(w, basis, r);
    const std::vector<Rational> lambda = exact_lambda(rows, basis);
    if (cert) {
      ++certified;
      ASSERT_TRUE(all_positive(lambda)) << "trial " << trial;
      ASSERT_TRUE(is_form_closed(rows, d)) << "trial " << trial;
    } else {
      ++rejected;
    }
    if (all_positive(lambda)) {
      const Rational lo = *std::min_element(lambda.begin(), lambda.end());
      const Rational hi = *std::max_element(lambda.begin(), lambda.end());
      if (lo * 1000 >= hi) ++true_by_margin, certified_by_margin += cert ? 1 : 0;
    }
  }
  EXPECT_GT(certified, 1000U);
  EXPECT_GT(rejected, 1000U);
  EXPECT_GE(certified_by_margin * 10, true_by_margin * 9);
  std::cout << certified << " claims certified, " << rejected << " not; " << certified_by_margin
            << " of the " << true_by_margin << " true by a margin certified\n";
}

// [f; x cross f] for each force f at the point x: one spatial point contact's wrench rows.
Matrix contact_rows(const std::vector<Rational>& x, const std::vector<std::vector<Rational>>& fs) {
  Matrix rows;
  for (const auto& f : fs)
    rows.push_back(
        primitive_integer_vector({f[0], f[1], f[2], x[1] * f[2] - x[2] * f[1],
                                  x[2] * f[0] - x[0] * f[2], x[0] * f[1] - x[1] * f[0]}));
  return rows;
}

std::vector<Rational> plus(const std::vector<Rational>& a, const std::vector<Rational>& b,
                           const Rational& t = 1) {
  return {a[0] + t * b[0], a[1] + t * b[1], a[2] + t * b[2]};
}

std::vector<Rational> cross3(const std::vector<Rational>& a, const std::vector<Rational>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// The line test (a closed half-space from the line through two contacts) against
// is_form_closed on 3-contact spatial subsets, generic and near-degenerate: the third
// contact's forces exactly in the plane of the three points, some in it and the rest on one
// side or on both, collinear and coincident points, points the doubles of a float mesh (as
// the mug's, where these subsets went to the exact test), and 2 and 4 contacts. A "no" is
// always right, the degenerate ones are certified, and many of them are ones the LP filter
// leaves to the exact test.
TEST(GraspFilter, LineTestAgreesWithTheExactTest) {
  std::mt19937 rng(2904);
  std::uniform_int_distribution<int> small(-6, 6);
  std::uniform_real_distribution<double> real(-4, 4);
  std::size_t no = 0, closed = 0, filter_unknown = 0, in_plane = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int mode = trial % 6;  // 0 generic, 1 in the plane, 2 plane + one side, 3 both
                                 // sides, 4 collinear or coincident, 5 two or four contacts
    const bool mesh = trial % 2 == 1;
    const auto point = [&] {
      if (mesh)
        return std::vector<Rational>{rational_from_double(real(rng)),
                                     rational_from_double(real(rng)),
                                     rational_from_double(real(rng))};
      return std::vector<Rational>{Rational(small(rng), 4), Rational(small(rng), 4),
                                   Rational(small(rng), 4)};
    };
    const std::size_t count = mode == 5 ? (trial % 4 == 1 ? 2 : 4) : 3;
    std::vector<std::vector<Rational>> x;
    for (std::size_t k = 0; k < count; ++k) x.push_back(point());
    if (mode == 4)  // on the line through the first two, or on the first
      x[2] =
          plus(x[0], plus(x[1], x[0], -1), trial % 4 == 0 ? Rational(0) : Rational(small(rng), 3));
    // four pyramid edges about a normal n (a zero component, as a mug's wall, every other
    // time): n +- t1 / 2, n +- t2 / 2
    const auto pyramid = [&](const std::vector<Rational>& n) {
      std::vector<Rational> t1 = cross3(n, {Rational(1), Rational(2), Rational(3)});
      if (t1[0] == 0 && t1[1] == 0 && t1[2] == 0)
        t1 = cross3(n, {Rational(0), Rational(1), Rational(0)});
      const std::vector<Rational> t2 = cross3(n, t1);
      const Rational a = Rational(1, 2);
      return std::vector<std::vector<Rational>>{plus(n, t1, a), plus(n, t1, -a), plus(n, t2, a),
                                                plus(n, t2, -a)};
    };
    std::vector<Matrix> rows;
    for (std::size_t k = 0; k < count; ++k) {
      std::vector<Rational> n{Rational(small(rng)), Rational(small(rng)),
                              trial % 3 == 0 ? Rational(0) : Rational(small(rng))};
      if (n[0] == 0 && n[1] == 0 && n[2] == 0) n[0] = 1;
      if (mesh) {  // the normal from float coordinates too
        for (auto& c : n) c = rational_from_double(c.get_d() + real(rng) / 64);
      }
      std::vector<std::vector<Rational>> fs = pyramid(n);
      if (k == 2 && mode >= 1 && mode <= 3) {
        // forces in the plane of the three points, or pushed off it along its normal
        const auto e1 = plus(x[1], x[0], -1), e2 = plus(x[2], x[0], -1);
        const auto normal = cross3(e1, e2);
        fs.clear();
        for (int j = 0; j < 4; ++j) {
          auto f = plus(e1, e2, Rational(small(rng), 5));
          if (j % 2 == 0) f = plus(f, e1, Rational(small(rng), 7));
          const Rational off = mode == 1   ? Rational(0)
                               : mode == 2 ? (j < 2 ? Rational(0) : Rational(1 + j, 3))
                                           : (j < 2 ? Rational(1, 3) : Rational(-1, 3));
          fs.push_back(plus(f, normal, off));
        }
      }
      rows.push_back(contact_rows(x[k], fs));
    }
    Matrix all;
    std::vector<PointRows> pr;
    for (std::size_t k = 0; k < count; ++k) {
      all.insert(all.end(), rows[k].begin(), rows[k].end());
      pr.push_back(point_rows(rows[k], x[k]));
      ASSERT_TRUE(pr.back().usable);
    }
    std::vector<const PointRows*> ptrs;
    for (const PointRows& p : pr) ptrs.push_back(&p);
    const FilterVerdict v = line_test(ptrs);
    ASSERT_NE(v, FilterVerdict::yes);
    const bool exact = is_form_closed(all, 6);
    closed += exact ? 1 : 0;
    if (v != FilterVerdict::no) continue;
    ++no;
    ASSERT_FALSE(exact) << "trial " << trial << " mode " << mode;
    if (positively_spans_filtered(float_rows(all, 6)) == FilterVerdict::unknown) ++filter_unknown;
    const bool distinct = x[0] != x[1];
    if ((mode == 1 || mode == 2) && distinct) ++in_plane;
  }
  EXPECT_GT(closed, 50U);  // closing subsets too, every one left undecided by the test
  EXPECT_GT(no, 1000U);
  EXPECT_GT(filter_unknown, 400U);  // the boundary cases that went to the exact test
  EXPECT_EQ(in_plane, 1000U);       // every in-plane (mode 1, 2) subset certified
  std::cout << no << " of 3000 certified by the line test (" << filter_unknown
            << " the LP filter leaves to the exact test); " << closed << " close\n";
}

// point_rows() takes only rows [f; x cross f] at its point: a moment off by one, a row of
// another point or a torsion (a soft finger's) make it unusable, and the line test unknown.
TEST(GraspFilter, LineTestOnlyOnPointRows) {
  const std::vector<Rational> x{Rational(1, 3), Rational(-2), Rational(5, 7)};
  const std::vector<std::vector<Rational>> fs = {{Rational(1), Rational(0), Rational(2)},
                                                 {Rational(-1), Rational(1), Rational(2)}};
  Matrix rows = contact_rows(x, fs);
  EXPECT_TRUE(point_rows(rows, x).usable);
  Matrix off = rows;
  off[1][4] += 1;
  EXPECT_FALSE(point_rows(off, x).usable);
  EXPECT_FALSE(point_rows(rows, {Rational(1, 3), Rational(-2), Rational(5, 8)}).usable);
  const Vector torsion = ints({0, 0, 0, 1, 0, 2});  // a pure moment along the normal
  Matrix soft = rows;
  soft.push_back(torsion);
  EXPECT_FALSE(point_rows(soft, x).usable);
  // two usable contacts at distinct points: every wrench has no moment about their line
  const std::vector<Rational> y{Rational(2), Rational(1), Rational(0)};
  const PointRows a = point_rows(rows, x), b = point_rows(contact_rows(y, fs), y),
                  bad = point_rows(off, x);
  EXPECT_EQ(line_test({&a, &b}), FilterVerdict::no);
  EXPECT_EQ(line_test({&bad, &b}), FilterVerdict::unknown);
  EXPECT_EQ(line_test({&a, &a}), FilterVerdict::unknown);  // one point: no line
}

// The unit wrenches of planar frictionless contacts, as epsilon_quality measures them, in
// doubles: [n^; (x - c) x n^ / rho].
TEST(GraspFilter, TheQualityBoundIsNeverBelowTheExactEpsilon) {
  std::mt19937 rng(2902);
  std::uniform_int_distribution<int> coord(-20, 20);
  std::size_t checked = 0, tight = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Scene s;
    s.space = Space::planar;
    std::vector<double> points;
    for (int k = 0; k < 5; ++k) {
      Contact c;
      c.point = {Rational(coord(rng), 4), Rational(coord(rng), 4)};
      // normals of rational length (Pythagorean), so the exact epsilon is the true one
      const int trip[][2] = {{3, 4}, {5, 12}, {8, 15}, {1, 0}, {0, 1}};
      const auto& t = trip[rng() % 5];
      const int sx = rng() % 2 ? 1 : -1, sy = rng() % 2 ? 1 : -1;
      c.normals = {{Rational(sx * t[0]), Rational(sy * t[1])}};
      const double len = std::hypot(t[0], t[1]);
      const double nx = sx * t[0] / len, ny = sy * t[1] / len;
      const double x = c.point[0].get_d(), y = c.point[1].get_d();
      s.contacts.push_back(c);
      points.insert(points.end(), {nx, ny, x * ny - y * nx});  // rho = 1, centroid 0
    }
    QualityOptions q;
    q.frame.centroid = std::vector<Rational>{0, 0};
    q.frame.torque_scale = Rational(1);
    const GraspQuality exact = epsilon_quality(s, q);
    if (!exact.closed) continue;
    ++checked;
    const EpsilonBound b = epsilon_upper_bound(points, 3, 1e-11);
    const double quick = epsilon_directions_bound(points, 3, 1e-11, exact.weakest_direction);
    const double local = epsilon_local_bound(points, 3, 1e-11, {1, 0, 0});
    ASSERT_TRUE(std::isfinite(b.upper));
    EXPECT_GE(Rational(local) * Rational(local), exact.epsilon_squared);
    EXPECT_GE(Rational(b.upper) * Rational(b.upper), exact.epsilon_squared);
    EXPECT_GE(Rational(quick) * Rational(quick), exact.epsilon_squared);
    if (b.upper < exact.epsilon * (1 + 1e-9)) ++tight;
  }
  EXPECT_GT(checked, 20U);
  EXPECT_GE(tight * 10, checked * 8);  // the float hull mostly finds the weakest facet
}

}  // namespace
}  // namespace polycone::synthesis
