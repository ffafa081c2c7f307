#pragma once
// Exact, independent checks of the decision procedures' certificates.
#include <optional>
#include <vector>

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
    for (std::size_t j = 0; j < f.dim; ++j)
      sum[j] += r.inequality_multipliers[i] * f.inequalities[i][j];
  }
  for (std::size_t i = 0; i < f.equalities.size(); ++i)
    for (std::size_t j = 0; j < f.dim; ++j)
      sum[j] += r.equality_multipliers[i] * f.equalities[i][j];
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

/// Is z in span(s) = cone(rays) + lin(lines)? Decided by the library's LP (contains,
/// Method::lp) and certified here exactly both ways: "yes" by coefficients y_i >= 0 on the
/// rays and z_j on the lines that sum to z, "no" by a vector a with a.z > 0, a.u <= 0 on
/// every ray and a.l = 0 on every line. nullopt when the certificate does not check, so a
/// wrong LP answer cannot pass.
inline std::optional<bool> certified_member(const SpanForm& s, const Vector& z) {
  const ElementResult e = contains(Cone::from_span(s), z, Method::lp);
  if (!e.contains) {
    if (dot(e.separating, z) <= 0) return std::nullopt;
    for (const auto& u : s.rays)
      if (dot(e.separating, u) > 0) return std::nullopt;
    for (const auto& l : s.lines)
      if (dot(e.separating, l) != 0) return std::nullopt;
    return false;
  }
  if (e.ray_coefficients.size() != s.rays.size() || e.line_coefficients.size() != s.lines.size())
    return std::nullopt;
  std::vector<Rational> sum(s.dim, Rational(0));
  for (std::size_t i = 0; i < s.rays.size(); ++i) {
    if (e.ray_coefficients[i] < 0) return std::nullopt;
    for (std::size_t j = 0; j < s.dim; ++j) sum[j] += e.ray_coefficients[i] * s.rays[i][j];
  }
  for (std::size_t i = 0; i < s.lines.size(); ++i)
    for (std::size_t j = 0; j < s.dim; ++j) sum[j] += e.line_coefficients[i] * s.lines[i][j];
  for (std::size_t j = 0; j < s.dim; ++j)
    if (sum[j] != z[j]) return std::nullopt;
  return true;
}

/// Is `target` a nonnegative combination of s's rays plus any combination of its lines,
/// with a certificate that checks?
inline bool is_nonnegative_combination(const SpanForm& s, const Vector& target) {
  return certified_member(s, target).value_or(false);
}

/// The library gives no certificate for "A is a subset of B"; this checks the answer
/// exactly, on every form A stores (so on the given one, whatever was computed since). On a
/// span form: each generator of A satisfies B's rows (each line with equality). On a face
/// form {a.x <= 0, e.x = 0}, by Farkas: every inequality of B, and every equality of B with
/// both signs, is a nonnegative combination of A's inequalities plus any combination of its
/// equalities, so it holds on all of A. B's rows are its stored face form, else its
/// computed one.
inline bool check_subset(const Cone& a, const Cone& b) {
  const FaceForm& fb = b.stored_face() ? *b.stored_face() : b.face();
  if (const SpanForm* sa = a.stored_span())
    if (!span_in_face(*sa, fb)) return false;
  if (const FaceForm* fa = a.stored_face()) {
    const SpanForm polar_a{fa->dim, fa->inequalities, fa->equalities};
    for (const auto& row : fb.inequalities)
      if (!is_nonnegative_combination(polar_a, row)) return false;
    for (const auto& row : fb.equalities) {
      Vector neg = row;
      for (auto& x : neg) x = -x;
      if (!is_nonnegative_combination(polar_a, row) || !is_nonnegative_combination(polar_a, neg))
        return false;
    }
  }
  return true;
}

inline bool check(const Cone& a, const Cone& b, const SubsetResult& r) {
  if (r.subset) return check_subset(a, b);
  return in_cone(a, r.witness) && dot(r.separating, r.witness) > 0 &&
         is_face_vector(b, r.separating);
}

}  // namespace polycone::testing
