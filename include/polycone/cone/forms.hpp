#pragma once
// The two forms of a polyhedral convex cone (Hirai & Asada, section 3; CONVENTIONS.md 1).
#include <cstddef>

#include "polycone/numeric/integer.hpp"

namespace polycone {

/// Face form face{a_1..a_m} with equalities: { x | a_i . x <= 0, e_j . x = 0 } (eq. 16-17).
/// No rows at all is the whole space R^dim.
struct FaceForm {
  std::size_t dim = 0;
  Matrix inequalities;  ///< rows a_i, each of length dim
  Matrix equalities;    ///< rows e_j, each of length dim
};

/// Span form span{u_1..u_k} + lin{l_1..l_r} (eq. 14-15). No vectors at all is {0}.
struct SpanForm {
  std::size_t dim = 0;
  Matrix rays;   ///< u_i, nonnegative combinations
  Matrix lines;  ///< l_j, any combinations
};

/// Checks that every row has length dim.
/// @throws InputError naming the first offending row.
void validate(const FaceForm& f);
void validate(const SpanForm& s);
/// Checks that every row has `dim` entries. @throws InputError "what[i]: expected ..."
void validate_rows(const Matrix& rows, std::size_t dim, const char* what);

}  // namespace polycone
