#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "polycone/linalg/elimination.hpp"

namespace polycone {
namespace {

TEST(Elimination, RankAndNullspace) {
  const Matrix a{{1, 2, 3}, {2, 4, 6}, {0, 1, 1}};
  EXPECT_EQ(rank(a, 3), 2u);
  const Matrix k = nullspace(a, 3);
  ASSERT_EQ(k.size(), 1u);
  for (const auto& r : a) EXPECT_EQ(dot(r, k[0]), 0);
  EXPECT_EQ(nullspace({}, 2).size(), 2u);
  EXPECT_EQ(rank({}, 4), 0u);
}

TEST(Elimination, CanonicalBasisNamesTheSubspace) {
  // two different bases of the same plane give the same canonical basis
  const Matrix b1{{1, 1, 0}, {0, 1, 1}};
  const Matrix b2{{1, 2, 1}, {-1, 0, 1}, {0, 2, 2}};
  EXPECT_EQ(canonical_basis(b1, 3), canonical_basis(b2, 3));
  EXPECT_EQ(canonical_basis(b1, 3), (Matrix{{1, 0, -1}, {0, 1, 1}}));
}

TEST(Elimination, OrthogonalReduction) {
  const Matrix lines{{1, -1, 0}};
  EXPECT_EQ(reduce_orthogonal(Vector{-1, 0, 0}, lines), (Vector{-1, -1, 0}));
  EXPECT_EQ(reduce_orthogonal(Vector{2, 4, 6}, {}), (Vector{1, 2, 3}));
}

TEST(Elimination, OrthogonalReductionOnSeveralLines) {
  // the projection off a plane in R^4: orthogonal to both basis rows, and v minus a
  // positive multiple of it lies in the plane
  const Matrix basis{{1, 0, 2, -1}, {0, 1, 1, 3}};
  const Vector v{3, -2, 5, 7};
  const Vector r = reduce_orthogonal(v, basis);
  for (const auto& b : basis) EXPECT_EQ(dot(r, b), 0);
  Matrix with_v = basis;
  with_v.push_back(v);
  with_v.push_back(r);
  EXPECT_EQ(rank(with_v, 4), 3u);
  // by hand: G = [[6,-1],[-1,11]], Bv = [6, 24], c = G^-1 Bv = [18, 30]/13,
  // v - B^T c = [21, -56, -1, 19]/13
  EXPECT_EQ(r, (Vector{21, -56, -1, 19}));
}

// The oracle: reduced row echelon form over the rationals (the textbook algorithm, the
// library's own before it eliminated fraction-free on integers), scaled row by row to
// primitive integers; and the kernel read off it.
std::vector<std::vector<Rational>> rational_rref(const Matrix& rows, std::size_t dim,
                                                 std::vector<std::size_t>& pivots) {
  std::vector<std::vector<Rational>> a;
  for (const auto& r : rows) a.emplace_back(r.begin(), r.end());
  pivots.clear();
  std::size_t row = 0;
  for (std::size_t col = 0; col < dim && row < a.size(); ++col) {
    std::size_t p = row;
    while (p < a.size() && a[p][col] == 0) ++p;
    if (p == a.size()) continue;
    std::swap(a[row], a[p]);
    const Rational inv = 1 / a[row][col];
    for (auto& x : a[row]) x *= inv;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (i == row || a[i][col] == 0) continue;
      const Rational f = a[i][col];
      for (std::size_t j = 0; j < dim; ++j) a[i][j] -= f * a[row][j];
    }
    pivots.push_back(col);
    ++row;
  }
  a.resize(row);
  return a;
}

Matrix oracle_basis(const Matrix& rows, std::size_t dim) {
  std::vector<std::size_t> pivots;
  Matrix out;
  for (const auto& r : rational_rref(rows, dim, pivots)) out.push_back(primitive_integer_vector(r));
  return out;
}

Matrix oracle_kernel(const Matrix& rows, std::size_t dim) {
  std::vector<std::size_t> pivots;
  const auto q = rational_rref(rows, dim, pivots);
  std::vector<bool> is_pivot(dim, false);
  for (auto c : pivots) is_pivot[c] = true;
  Matrix kernel;
  for (std::size_t f = 0; f < dim; ++f) {
    if (is_pivot[f]) continue;
    std::vector<Rational> v(dim, Rational(0));
    v[f] = 1;
    for (std::size_t i = 0; i < pivots.size(); ++i) v[pivots[i]] = -q[i][f];
    kernel.push_back(primitive_integer_vector(v));
  }
  return oracle_basis(kernel, dim);
}

TEST(Elimination, AgreesWithRationalGaussJordan) {
  // seeded random matrices: dense and sparse, full and deficient rank, wide and tall
  std::mt19937_64 rng(99);
  for (int k = 0; k < 500; ++k) {
    const std::size_t dim = 1 + rng() % 12, m = rng() % 14;
    const int max_abs = k % 4 == 0 ? 100000 : 3;
    std::uniform_int_distribution<int> u(-max_abs, max_abs);
    Matrix rows(m, Vector(dim));
    for (auto& r : rows)
      for (auto& x : r) x = rng() % 3 == 0 ? 0 : u(rng);
    if (m > 2 && k % 3 == 0) {  // a dependent row
      for (std::size_t j = 0; j < dim; ++j) rows[m - 1][j] = 2 * rows[0][j] - rows[1][j];
    }
    SCOPED_TRACE(::testing::Message() << "case " << k);
    const Matrix basis = oracle_basis(rows, dim);
    ASSERT_EQ(rank(rows, dim), basis.size());
    ASSERT_EQ(canonical_basis(rows, dim), basis);
    ASSERT_EQ(nullspace(rows, dim), oracle_kernel(rows, dim));
  }
}

TEST(Elimination, LargeSparseSubspace) {
  // the lineality space of one half-space in R^400: 399 rows of two nonzeros
  std::mt19937_64 rng(400);
  Vector a(400);
  for (auto& x : a) x = static_cast<long>(rng() % 19) - 9;
  a[399] = 7;
  const Matrix kernel = nullspace({a}, 400);
  ASSERT_EQ(kernel.size(), 399u);
  for (const auto& v : kernel) {
    ASSERT_EQ(dot(v, a), 0);
    ASSERT_LE(std::count_if(v.begin(), v.end(), [](const Integer& x) { return x != 0; }), 2);
  }
  EXPECT_EQ(canonical_basis(kernel, 400), kernel);
  Matrix with_a = kernel;
  with_a.push_back(a);
  EXPECT_EQ(rank(with_a, 400), 400u);
}

}  // namespace
}  // namespace polycone
