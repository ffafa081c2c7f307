#pragma once
// Exact linear algebra on integer matrices (rows are vectors), by Gaussian elimination over
// the rationals. Sizes here are the dimension of the cone (tens), so clarity beats speed.
#include <cstddef>

#include "polycone/numeric/integer.hpp"

namespace polycone {

/// Rank of the rows.
std::size_t rank(const Matrix& rows, std::size_t dim);

/// The canonical integer basis of the row space: the reduced row echelon form, each row
/// scaled to a primitive integer vector with a positive pivot. Equal subspaces give equal
/// bases, so this is also a canonical name of a subspace.
Matrix canonical_basis(const Matrix& rows, std::size_t dim);

/// A canonical integer basis of { x | r . x = 0 for every row r } (the kernel), obtained
/// as canonical_basis of the kernel vectors read off the reduced row echelon form.
Matrix nullspace(const Matrix& rows, std::size_t dim);

/// The orthogonal projection of v onto the complement of span(basis), scaled to a
/// primitive integer vector (by a positive factor, so a ray stays the same ray modulo the
/// span). `basis` must be linearly independent.
Vector reduce_orthogonal(const Vector& v, const Matrix& basis);

/// Projector helper for many vectors against one basis: precomputes the Gram inverse.
class OrthogonalReducer {
 public:
  OrthogonalReducer(const Matrix& basis, std::size_t dim);
  Vector operator()(const Vector& v) const;

 private:
  Matrix basis_;
  std::vector<std::vector<Rational>> gram_inverse_;
  std::size_t dim_;
};

}  // namespace polycone
