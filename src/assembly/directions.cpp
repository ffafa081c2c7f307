#include "polycone/assembly/directions.hpp"

#include <algorithm>
#include <string>

#include "polycone/cone/cone.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/linalg/elimination.hpp"

namespace polycone::assembly {

int sign_of_dot(const Vector& a, const Vector& b) { return sgn(dot(a, b)); }

namespace {

void check_cells(std::size_t count, const CellOptions& options) {
  if (count > options.max_cells)
    throw LimitError("the arrangement of directions has more than " +
                     std::to_string(options.max_cells) + " cells (" + option_key("max_cells") +
                     "); raise it");
}

}  // namespace

Matrix distinct_planes(const Matrix& rows) {
  Matrix out;
  for (Vector h : rows) {
    make_primitive(h);
    const auto first = std::find_if(h.begin(), h.end(), [](const Integer& x) { return x != 0; });
    if (first == h.end()) continue;
    if (*first < 0)
      for (Integer& x : h) x = -x;
    out.push_back(h);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

namespace {

// 0 for directions at angles [0, pi), 1 for [pi, 2 pi).
int half(const Vector& v) { return v[1] < 0 || (v[1] == 0 && v[0] < 0) ? 1 : 0; }

bool angle_less(const Vector& a, const Vector& b) {
  const int ha = half(a), hb = half(b);
  if (ha != hb) return ha < hb;
  return cross2(a, b) > 0;
}

std::vector<DirectionCell> planar_cells(const Matrix& planes, const CellOptions& options) {
  std::vector<Vector> critical;
  for (const Vector& h : planes) {
    critical.push_back({-h[1], h[0]});
    critical.push_back({h[1], -h[0]});
  }
  std::sort(critical.begin(), critical.end(), angle_less);
  if (critical.empty()) return {DirectionCell{{1, 0}, 2}};
  check_cells(2 * critical.size(), options);
  std::vector<DirectionCell> out;
  out.reserve(2 * critical.size());
  const std::size_t n = critical.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vector& a = critical[k];
    const Vector& b = critical[(k + 1) % n];
    out.push_back({a, 1});
    Vector mid;
    if (cross2(a, b) > 0)  // an arc shorter than pi: a + b is strictly inside
      mid = {a[0] + b[0], a[1] + b[1]};
    else  // a half circle (one line only): a turned a quarter counter-clockwise
      mid = {-a[1], a[0]};
    make_primitive(mid);
    out.push_back({mid, 2});
  }
  return out;
}

// A cell of the spatial refinement: the relatively open cone {E v = 0, S v < 0}, with the
// span form of its closure {E v = 0, S v <= 0}.
struct Region {
  Matrix equalities;
  Matrix strict;
  Matrix rays;
  Matrix lines;
};

Region make_region(Matrix equalities, Matrix strict, std::size_t dim) {
  const Cone k = Cone::from_face(FaceForm{dim, strict, equalities});
  const SpanForm& s = k.span();
  return Region{std::move(equalities), std::move(strict), s.rays, s.lines};
}

std::vector<DirectionCell> spatial_cells(const Matrix& planes, std::size_t dim,
                                         const CellOptions& options) {
  std::vector<Region> regions;
  {
    Region whole;
    for (std::size_t i = 0; i < dim; ++i) {
      Vector e(dim, 0);
      e[i] = 1;
      whole.lines.push_back(e);
    }
    regions.push_back(std::move(whole));
  }
  // progress (budget.hpp): the planes cut, of all
  const ProgressStage progress("assembly: cells of directions", planes.size());
  for (const Vector& h : planes) {
    progress.add();
    std::vector<Region> next;
    next.reserve(regions.size() * 2);
    for (Region& r : regions) {
      check_time_limit("the arrangement of directions");
      bool split = false, pos = false, neg = false;
      for (const Vector& l : r.lines)
        if (dot(h, l) != 0) split = true;
      for (const Vector& u : r.rays) {
        const int s = sign_of_dot(h, u);
        pos = pos || s > 0;
        neg = neg || s < 0;
      }
      if (!split && !(pos && neg)) {
        next.push_back(std::move(r));
        continue;
      }
      Vector minus_h = h;
      for (Integer& x : minus_h) x = -x;
      Matrix s_neg = r.strict, s_pos = r.strict, e_zero = r.equalities;
      s_neg.push_back(h);
      s_pos.push_back(minus_h);
      e_zero.push_back(h);
      next.push_back(make_region(r.equalities, std::move(s_neg), dim));
      next.push_back(make_region(r.equalities, std::move(s_pos), dim));
      Region zero = make_region(std::move(e_zero), r.strict, dim);
      // The subspace cell cut by h leaves {0} when it was a line: no direction.
      if (!zero.rays.empty() || !zero.lines.empty()) next.push_back(std::move(zero));
      check_cells(next.size(), options);
    }
    regions = std::move(next);
  }
  std::vector<DirectionCell> out;
  for (const Region& r : regions) {
    const std::size_t k = dim - rank(r.equalities, dim);
    if (!r.strict.empty()) {
      Vector sum(dim, 0);
      for (const Vector& u : r.rays)
        for (std::size_t i = 0; i < dim; ++i) sum[i] += u[i];
      make_primitive(sum);
      out.push_back({sum, k});
    } else if (r.lines.size() == 1) {  // a line: two opposite directions
      Vector l = r.lines[0];
      make_primitive(l);
      Vector m = l;
      for (Integer& x : m) x = -x;
      out.push_back({l, 1});
      out.push_back({m, 1});
    } else if (!r.lines.empty()) {  // a plane's circle, or the whole sphere: connected
      Vector l = r.lines[0];
      make_primitive(l);
      out.push_back({l, k});
    }
  }
  std::sort(out.begin(), out.end(), [](const DirectionCell& a, const DirectionCell& b) {
    if (a.dimension != b.dimension) return a.dimension > b.dimension;
    return a.direction < b.direction;
  });
  return out;
}

}  // namespace

std::vector<DirectionCell> direction_cells(std::size_t dim, const Matrix& hyperplanes,
                                           const CellOptions& options) {
  if (dim != 2 && dim != 3)
    throw InputError("direction_cells: directions of R^" + std::to_string(dim) +
                     "; expected R^2 or R^3");
  validate_rows(hyperplanes, dim, "direction_cells: hyperplane");
  const Matrix planes = distinct_planes(hyperplanes);
  return dim == 2 ? planar_cells(planes, options) : spatial_cells(planes, dim, options);
}

}  // namespace polycone::assembly
