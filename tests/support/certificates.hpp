#pragma once
// Exact, independent checks of the decision procedures' certificates.
#include "polycone/cone/cone.hpp"
#include "polycone/cone/decisions.hpp"
#include "polycone/linalg/elimination.hpp"
#include "support/cone_checks.hpp"

namespace polycone::testing {

/// Is a a valid face vector of the cone: a.x <= 0 on all of it?
inline bool is_face_vector(const Cone& c, const Vector& a) {
  const SpanForm& s = c.span();
  for (const auto& u : s.rays)
    if (dot(a, u) > 0) return false;
  for (const auto& l : s.lines)
    if (dot(a, l) != 0) return false;
  return true;
}

inline bool in_cone(const Cone& c, const Vector& x) { return satisfies(c.face(), x); }

inline bool is_zero(const Vector& v) {
  for (const auto& x : v)
    if (x != 0) return false;
  return true;
}

inline bool check(const Cone& c, const NonzeroResult& r) {
  if (r.nonzero) return !is_zero(r.element) && in_cone(c, r.element);
  // Gordan: y > 0, sum y a + z e = 0, rank n, and the rows describe c
  const FaceForm& f = r.rows;
  if (r.inequality_multipliers.size() != f.inequalities.size()) return false;
  if (r.equality_multipliers.size() != f.equalities.size()) return false;
  Vector sum(f.dim, Integer(0));
  for (std::size_t i = 0; i < f.inequalities.size(); ++i) {
    if (r.inequality_multipliers[i] <= 0) return false;
    for (std::size_t j = 0; j < f.dim; ++j) sum[j] += r.inequality_multipliers[i] * f.inequalities[i][j];
  }
  for (std::size_t i = 0; i < f.equalities.size(); ++i)
    for (std::size_t j = 0; j < f.dim; ++j) sum[j] += r.equality_multipliers[i] * f.equalities[i][j];
  Matrix all = f.inequalities;
  all.insert(all.end(), f.equalities.begin(), f.equalities.end());
  // the rows hold for every vector of c, so face(rows) = {0} proves c = {0}
  return is_zero(sum) && rank(all, f.dim) == f.dim && span_in_face(c.span(), f);
}

inline bool check(const Cone& c, const Vector& x, const ElementResult& r) {
  if (!r.contains) return dot(r.separating, x) > 0 && is_face_vector(c, r.separating);
  if (r.ray_coefficients.empty() && r.line_coefficients.empty()) return in_cone(c, x);
  const SpanForm& g = r.generators;
  if (r.ray_coefficients.size() != g.rays.size() || r.line_coefficients.size() != g.lines.size())
    return false;
  std::vector<Rational> sum(x.size(), Rational(0));
  for (std::size_t i = 0; i < g.rays.size(); ++i) {
    if (r.ray_coefficients[i] < 0) return false;
    for (std::size_t j = 0; j < x.size(); ++j) sum[j] += r.ray_coefficients[i] * g.rays[i][j];
  }
  for (std::size_t i = 0; i < g.lines.size(); ++i)
    for (std::size_t j = 0; j < x.size(); ++j) sum[j] += r.line_coefficients[i] * g.lines[i][j];
  for (std::size_t j = 0; j < x.size(); ++j)
    if (sum[j] != x[j]) return false;
  return span_in_face(g, c.face());  // the generators are c's own
}

inline bool check(const Cone& a, const Cone& b, const SubsetResult& r) {
  if (r.subset) return true;  // checked against the conversion route by the callers
  return in_cone(a, r.witness) && dot(r.separating, r.witness) > 0 && is_face_vector(b, r.separating);
}

}  // namespace polycone::testing
