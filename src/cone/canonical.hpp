#pragma once
// Canonical minimal forms (internal): see polycone/cone/conversion.hpp for the contract.
#include "polycone/cone/forms.hpp"

namespace polycone::detail {

/// Given the extreme rays (one per extreme ray, any scaling, any representative modulo
/// the lineality space) and any basis of the lineality space, returns the canonical form:
/// RREF integer basis of the lines; rays reduced orthogonally modulo the lines, primitive,
/// deduplicated and sorted.
SpanForm canonical_span(std::size_t dim, Matrix rays, const Matrix& lines);
FaceForm canonical_face(std::size_t dim, Matrix facets, const Matrix& equalities);

/// Lexicographic order on integer vectors (the canonical order of rays and rows).
bool lex_less(const Vector& a, const Vector& b);

}  // namespace polycone::detail
