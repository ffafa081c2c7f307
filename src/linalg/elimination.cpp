#include "polycone/linalg/elimination.hpp"

#include <utility>

#include "polycone/core/errors.hpp"

namespace polycone {
namespace {

// Elimination here is fraction-free on integer rows, each row kept primitive (divided by
// the gcd of its entries after every combination), and it touches only the rows with a
// nonzero entry in the pivot column: so a sparse matrix stays cheap (the reduced echelon
// basis of a lineality space of dimension d - 1 has two nonzeros per row), and no rational
// is canonicalized per operation.

void check_lengths(const Matrix& rows, std::size_t dim) {
  for (const auto& r : rows)
    if (r.size() != dim) throw InputError("linalg: a row has the wrong length");
}

// A copy in which the zeros are default-constructed (GMP allocates nothing for them).
Matrix copy_of(const Matrix& rows) {
  Matrix out(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    out[i].resize(rows[i].size());
    for (std::size_t j = 0; j < rows[i].size(); ++j)
      if (sgn(rows[i][j]) != 0) out[i][j] = rows[i][j];
  }
  return out;
}

// x := a x - b y, made primitive. Entries where y is zero are only scaled.
void combine(Vector& x, const Integer& a, const Vector& y, const Integer& b) {
  for (std::size_t j = 0; j < x.size(); ++j) {
    if (sgn(y[j]) == 0) {
      if (sgn(x[j]) != 0) x[j] *= a;
    } else {
      mpz_mul(x[j].get_mpz_t(), x[j].get_mpz_t(), a.get_mpz_t());
      mpz_submul(x[j].get_mpz_t(), b.get_mpz_t(), y[j].get_mpz_t());
    }
  }
  make_primitive(x);
}

/// An echelon form of the rows: rows[0..rank) are independent, primitive, with a positive
/// pivot at pivots[i]. Forward only (`jordan` false): each pivot row is zero before its
/// pivot column (taken from the left) and the rows below it are zero in it. Gauss-Jordan
/// (`jordan` true): every pivot column is zero but in its row; with from_right the columns
/// are taken from the last, so each row is zero past its pivot.
struct Echelon {
  Matrix rows;
  std::vector<std::size_t> pivots;
};

Echelon eliminate(Matrix rows, std::size_t dim, bool jordan, bool from_right) {
  Echelon e;
  std::size_t rank = 0;
  const std::size_t m = rows.size();
  for (std::size_t step = 0; step < dim && rank < m; ++step) {
    const std::size_t c = from_right ? dim - 1 - step : step;
    std::size_t p = rank;
    while (p < m && sgn(rows[p][c]) == 0) ++p;
    if (p == m) continue;
    std::swap(rows[rank], rows[p]);
    const Vector& pivot = rows[rank];
    for (std::size_t i = jordan ? 0 : rank + 1; i < m; ++i) {
      if (i == rank || sgn(rows[i][c]) == 0) continue;
      const Integer e_ic = rows[i][c];
      combine(rows[i], pivot[c], pivot, e_ic);
    }
    e.pivots.push_back(c);
    ++rank;
  }
  rows.resize(rank);
  for (std::size_t i = 0; i < rank; ++i) {
    make_primitive(rows[i]);
    if (sgn(rows[i][e.pivots[i]]) < 0)
      for (auto& x : rows[i]) x = -x;
  }
  e.rows = std::move(rows);
  return e;
}

}  // namespace

std::size_t rank(const Matrix& rows, std::size_t dim) { return rank(copy_of(rows), dim); }

std::size_t rank(Matrix&& rows, std::size_t dim) {
  check_lengths(rows, dim);
  return eliminate(std::move(rows), dim, false, false).pivots.size();
}

Matrix canonical_basis(const Matrix& rows, std::size_t dim) {
  check_lengths(rows, dim);
  // the reduced row echelon form, each row primitive with a positive pivot, in the order
  // of the pivots
  return eliminate(copy_of(rows), dim, true, false).rows;
}

Matrix nullspace(const Matrix& rows, std::size_t dim) {
  check_lengths(rows, dim);
  // With the rows' reduced echelon form taken from the right (row i zero past its pivot
  // column P_i, pivot p_i > 0), the kernel vector of a free column f,
  // v_f = e_f - sum_i (b_i[f] / p_i) e_{P_i}, is nonzero only at f and at the P_i > f, and zero
  // at every other free column: the v_f in the order of f are the kernel's reduced row
  // echelon form, its canonical basis once each is scaled to a primitive integer vector.
  const Echelon e = eliminate(copy_of(rows), dim, true, true);
  std::vector<bool> is_pivot(dim, false);
  for (auto c : e.pivots) is_pivot[c] = true;
  Matrix kernel;
  kernel.reserve(dim - e.pivots.size());
  for (std::size_t f = 0; f < dim; ++f) {
    if (is_pivot[f]) continue;
    Integer lcm = 1;
    for (std::size_t i = 0; i < e.rows.size(); ++i)
      if (sgn(e.rows[i][f]) != 0)
        mpz_lcm(lcm.get_mpz_t(), lcm.get_mpz_t(), e.rows[i][e.pivots[i]].get_mpz_t());
    Vector v(dim);  // zeros, allocating nothing
    v[f] = lcm;
    for (std::size_t i = 0; i < e.rows.size(); ++i) {
      const Vector& b = e.rows[i];
      if (sgn(b[f]) == 0) continue;
      Integer& x = v[e.pivots[i]];
      mpz_divexact(x.get_mpz_t(), lcm.get_mpz_t(), b[e.pivots[i]].get_mpz_t());
      x *= b[f];
      x = -x;
    }
    make_primitive(v);
    kernel.push_back(std::move(v));
  }
  return kernel;
}

OrthogonalReducer::OrthogonalReducer(const Matrix& basis, std::size_t dim)
    : basis_(basis), dim_(dim) {
  check_lengths(basis_, dim_);
  const std::size_t k = basis_.size();
  // Gram matrix G = B B^T and its inverse by Gauss-Jordan on [G | I], over the rationals
  // (k is the number of lines of one cone: small).
  std::vector<std::vector<Rational>> aug(k, std::vector<Rational>(2 * k, Rational(0)));
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = 0; j < k; ++j) aug[i][j] = dot(basis_[i], basis_[j]);
    aug[i][k + i] = 1;
  }
  for (std::size_t col = 0; col < k; ++col) {
    std::size_t p = col;
    while (p < k && aug[p][col] == 0) ++p;
    if (p == k) throw InputError("linalg: basis is not linearly independent");
    std::swap(aug[col], aug[p]);
    const Rational inv = 1 / aug[col][col];
    for (auto& x : aug[col]) x *= inv;
    for (std::size_t i = 0; i < k; ++i) {
      if (i == col || aug[i][col] == 0) continue;
      const Rational f = aug[i][col];
      for (std::size_t j = col; j < 2 * k; ++j) aug[i][j] -= f * aug[col][j];
    }
  }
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
