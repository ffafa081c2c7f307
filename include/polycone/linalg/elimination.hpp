#pragma once
// Exact linear algebra on integer matrices (rows are vectors), by fraction-free Gaussian
// elimination on integers (each row kept primitive), which touches only the rows with a
// nonzero in the pivot column. For m rows of rank r in R^d: O(m r d) operations on the
// integers, so a sparse basis of a large subspace (d - 1 rows of two nonzeros) is cheap.
#include <cstddef>

#include "polycone/numeric/integer.hpp"

namespace polycone {

/// Rank of the rows. @throws InputError if a row has not `dim` entries.
std::size_t rank(const Matrix& rows, std::size_t dim);
/// The same, eliminating in the given rows (no copy).
std::size_t rank(Matrix&& rows, std::size_t dim);

/// The canonical integer basis of the row space: the reduced row echelon form, each row
/// scaled to a primitive integer vector with a positive pivot. Equal subspaces give equal
/// bases, so this is also a canonical name of a subspace.
Matrix canonical_basis(const Matrix& rows, std::size_t dim);

/// The canonical integer basis of { x | r . x = 0 for every row r } (the kernel): what
/// canonical_basis gives on any basis of it, read off the rows' echelon form.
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
