#include "polycone/linalg/elimination.hpp"

#include <utility>

#include "polycone/errors.hpp"

namespace polycone {
namespace {

using QMatrix = std::vector<std::vector<Rational>>;

QMatrix to_rational(const Matrix& rows, std::size_t dim) {
  QMatrix q;
  q.reserve(rows.size());
  for (const auto& r : rows) {
    if (r.size() != dim) throw InputError("linalg: a row has the wrong length");
    q.emplace_back(r.begin(), r.end());
  }
  return q;
}

// Reduced row echelon form in place, with pivots sought in the first `dim` columns and
// the row operations applied to whole rows (an augmented [G | I] is reduced with dim = k,
// its right block going along); returns the pivot columns. Zero rows are removed.
std::vector<std::size_t> rref(QMatrix& a, std::size_t dim) {
  std::vector<std::size_t> pivots;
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
      for (std::size_t j = col; j < a[i].size(); ++j) a[i][j] -= f * a[row][j];
    }
    pivots.push_back(col);
    ++row;
  }
  a.resize(row);
  return pivots;
}

}  // namespace

std::size_t rank(const Matrix& rows, std::size_t dim) {
  QMatrix q = to_rational(rows, dim);
  return rref(q, dim).size();
}

Matrix canonical_basis(const Matrix& rows, std::size_t dim) {
  QMatrix q = to_rational(rows, dim);
  rref(q, dim);
  Matrix out;
  out.reserve(q.size());
  for (const auto& r : q) out.push_back(primitive_integer_vector(r));  // pivot 1 > 0 stays
  return out;
}

Matrix nullspace(const Matrix& rows, std::size_t dim) {
  QMatrix q = to_rational(rows, dim);
  const std::vector<std::size_t> pivots = rref(q, dim);
  std::vector<bool> is_pivot(dim, false);
  for (auto c : pivots) is_pivot[c] = true;
  Matrix kernel;
  for (std::size_t free = 0; free < dim; ++free) {
    if (is_pivot[free]) continue;
    std::vector<Rational> v(dim, Rational(0));
    v[free] = 1;
    for (std::size_t i = 0; i < pivots.size(); ++i) v[pivots[i]] = -q[i][free];
    kernel.push_back(primitive_integer_vector(v));
  }
  return canonical_basis(kernel, dim);
}

OrthogonalReducer::OrthogonalReducer(const Matrix& basis, std::size_t dim)
    : basis_(basis), dim_(dim) {
  const std::size_t k = basis_.size();
  // Gram matrix G = B B^T and its inverse by Gauss-Jordan on [G | I].
  QMatrix aug(k, std::vector<Rational>(2 * k, Rational(0)));
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = 0; j < k; ++j) aug[i][j] = dot(basis_[i], basis_[j]);
    aug[i][k + i] = 1;
  }
  const std::vector<std::size_t> piv = rref(aug, k);
  if (piv.size() != k) throw InputError("linalg: basis is not linearly independent");
  gram_inverse_.assign(k, std::vector<Rational>(k));
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = 0; j < k; ++j) gram_inverse_[i][j] = aug[i][k + j];
}

Vector OrthogonalReducer::operator()(const Vector& v) const {
  const std::size_t k = basis_.size();
  if (k == 0) {
    Vector out = v;
    make_primitive(out);
    return out;
  }
  // c = G^{-1} B v ; result = v - B^T c
  std::vector<Rational> bv(k);
  for (std::size_t i = 0; i < k; ++i) bv[i] = dot(basis_[i], v);
  std::vector<Rational> c(k, Rational(0));
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = 0; j < k; ++j) c[i] += gram_inverse_[i][j] * bv[j];
  std::vector<Rational> r(dim_);
  for (std::size_t j = 0; j < dim_; ++j) {
    Rational s = v[j];
    for (std::size_t i = 0; i < k; ++i) s -= c[i] * basis_[i][j];
    r[j] = s;
  }
  return primitive_integer_vector(r);
}

Vector reduce_orthogonal(const Vector& v, const Matrix& basis) {
  return OrthogonalReducer(basis, v.size())(v);
}

}  // namespace polycone
