#include "canonical.hpp"

#include <algorithm>

#include "polycone/linalg/elimination.hpp"

namespace polycone::detail {

bool lex_less(const Vector& a, const Vector& b) {
  return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end());
}

namespace {

void reduce_and_sort(Matrix& vs, const Matrix& basis, std::size_t dim) {
  const OrthogonalReducer reduce(basis, dim);
  Matrix out;
  out.reserve(vs.size());
  for (auto& v : vs) {
    Vector r = basis.empty() ? std::move(v) : reduce(v);
    if (basis.empty()) make_primitive(r);
    if (std::any_of(r.begin(), r.end(), [](const Integer& x) { return x != 0; }))
      out.push_back(std::move(r));
  }
  std::sort(out.begin(), out.end(), lex_less);
  out.erase(std::unique(out.begin(), out.end()), out.end());
  vs = std::move(out);
}

}  // namespace

SpanForm canonical_span(std::size_t dim, Matrix rays, const Matrix& lines) {
  SpanForm s;
  s.dim = dim;
  s.lines = canonical_basis(lines, dim);
  reduce_and_sort(rays, s.lines, dim);
  s.rays = std::move(rays);
  return s;
}

FaceForm canonical_face(std::size_t dim, Matrix facets, const Matrix& equalities) {
  FaceForm f;
  f.dim = dim;
  f.equalities = canonical_basis(equalities, dim);
  reduce_and_sort(facets, f.equalities, dim);
  f.inequalities = std::move(facets);
  return f;
}

}  // namespace polycone::detail
