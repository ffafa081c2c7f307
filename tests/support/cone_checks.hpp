#pragma once
// Exact checks on cone forms used across the tests.
#include "polycone/cone/forms.hpp"
#include "polycone/linalg/elimination.hpp"

namespace polycone::testing {

/// Does the vector satisfy every row of the face form?
inline bool satisfies(const FaceForm& f, const Vector& x) {
  for (const auto& a : f.inequalities)
    if (dot(a, x) > 0) return false;
  for (const auto& e : f.equalities)
    if (dot(e, x) != 0) return false;
  return true;
}

/// span(s) is contained in face(f): every ray satisfies f, every line satisfies it with
/// equality (so does its negative).
inline bool span_in_face(const SpanForm& s, const FaceForm& f) {
  for (const auto& r : s.rays)
    if (!satisfies(f, r)) return false;
  for (const auto& l : s.lines) {
    Vector neg = l;
    for (auto& x : neg) x = -x;
    if (!satisfies(f, l) || !satisfies(f, neg)) return false;
  }
  return true;
}

/// The rank test: r is an extreme ray of face(f) modulo its lineality space of dimension
/// lin_dim iff the rows tight at r have rank dim - lin_dim - 1.
inline bool is_extreme(const FaceForm& f, const Vector& r, std::size_t lin_dim) {
  Matrix tight = f.equalities;
  for (const auto& a : f.inequalities)
    if (dot(a, r) == 0) tight.push_back(a);
  return rank(tight, f.dim) + lin_dim + 1 == f.dim;
}

}  // namespace polycone::testing
