#include "polycone/cone/operations.hpp"

#include <string>

#include "polycone/core/errors.hpp"
#include "polycone/linalg/elimination.hpp"

namespace polycone {
namespace {

void same_dimension(const Cone& a, const Cone& b, const char* what) {
  if (a.ambient_dim() != b.ambient_dim())
    throw InputError(std::string(what) + ": the cones live in R^" +
                     std::to_string(a.ambient_dim()) + " and R^" + std::to_string(b.ambient_dim()));
}

// A face form of the cone: the stored one if any, else the minimal one (computed).
const FaceForm& some_face(const Cone& c) { return c.stored_face() ? *c.stored_face() : c.face(); }
const SpanForm& some_span(const Cone& c) { return c.stored_span() ? *c.stored_span() : c.span(); }

void append(Matrix& to, const Matrix& from) { to.insert(to.end(), from.begin(), from.end()); }

}  // namespace

Cone intersection(const Cone& a, const Cone& b) {
  same_dimension(a, b, "intersection");
  const FaceForm& fa = some_face(a);
  const FaceForm& fb = some_face(b);
  FaceForm f = fa;  // eq. (21)
  append(f.inequalities, fb.inequalities);
  append(f.equalities, fb.equalities);
  return Cone::from_face(std::move(f));
}

Cone convex_sum(const Cone& a, const Cone& b) {
  same_dimension(a, b, "convex sum");
  const SpanForm& sa = some_span(a);
  const SpanForm& sb = some_span(b);
  SpanForm s = sa;  // eq. (22)
  append(s.rays, sb.rays);
  append(s.lines, sb.lines);
  return Cone::from_span(std::move(s));
}

std::size_t dimension(const Cone& c) {
  // the minimal span form's rays are orthogonal to its lines: the ranks add up
  if (c.has_minimal_span()) return c.span().lines.size() + rank(c.span().rays, c.ambient_dim());
  const SpanForm& s = some_span(c);
  Matrix all = s.rays;
  append(all, s.lines);
  return rank(std::move(all), c.ambient_dim());
}

Matrix lineality_space(const Cone& c) {
  // the minimal span form's lines are the canonical basis already; else the kernel of the
  // face form's rows costs no conversion
  if (c.has_minimal_span()) return c.span().lines;
  if (const FaceForm* f = c.stored_face()) {
    Matrix rows = f->inequalities;
    append(rows, f->equalities);
    return nullspace(rows, c.ambient_dim());
  }
  return c.span().lines;
}

bool is_pointed(const Cone& c) { return lineality_space(c).empty(); }

Vector relative_interior_point(const Cone& c) {
  const SpanForm& s = some_span(c);
  Vector sum(c.ambient_dim(), Integer(0));
  // the sum of all generators of a cone lies in its relative interior
  for (const auto& r : s.rays)
    for (std::size_t j = 0; j < sum.size(); ++j) sum[j] += r[j];
  make_primitive(sum);
  return sum;
}

Cone projection(const Cone& c, const std::vector<std::size_t>& coordinates) {
  std::vector<bool> seen(c.ambient_dim(), false);
  for (auto k : coordinates) {
    if (k >= c.ambient_dim())
      throw InputError("projection: coordinate " + std::to_string(k) + " is out of range for R^" +
                       std::to_string(c.ambient_dim()));
    if (seen[k]) throw InputError("projection: coordinate " + std::to_string(k) + " is repeated");
    seen[k] = true;
  }
  const SpanForm& s = some_span(c);
  auto pick = [&](const Matrix& m) {
    Matrix out;
    out.reserve(m.size());
    for (const auto& v : m) {
      Vector p;
      p.reserve(coordinates.size());
      for (auto k : coordinates) p.push_back(v[k]);
      out.push_back(std::move(p));
    }
    return out;
  };
  return Cone::from_span(SpanForm{coordinates.size(), pick(s.rays), pick(s.lines)});
}

}  // namespace polycone
