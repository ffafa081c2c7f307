#include "polycone/geometry/polygon.hpp"

#include <algorithm>
#include <string>

#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/geometry/kernel.hpp"
#include "polycone/numeric/sqrt.hpp"
#include "vec.hpp"

namespace polycone::geometry {

namespace detail {

std::string shown_distance(const Rational& squared) { return decimal_sqrt(squared); }

}  // namespace detail

using namespace detail;

namespace {

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw InputError(where + ": " + what);
}

// The closed segments [a, b] and [c, d] meet; sets `at` to a common point.
bool segments_meet(const Point2& a, const Point2& b, const Point2& c, const Point2& d, Point2& at) {
  const Rational d1 = orient(a, b, c), d2 = orient(a, b, d);
  const Rational d3 = orient(c, d, a), d4 = orient(c, d, b);
  if (sgn(d1) * sgn(d2) < 0 && sgn(d3) * sgn(d4) < 0) {
    at = c + (d - c) * (d1 / (d1 - d2));
    return true;
  }
  for (const Point2* p : {&c, &d})
    if (on_segment(*p, a, b)) return at = *p, true;
  for (const Point2* p : {&a, &b})
    if (on_segment(*p, c, d)) return at = *p, true;
  return false;
}

Rational twice_area(const std::vector<Point2>& v) {
  Rational s = 0;
  for (std::size_t i = 0; i < v.size(); ++i) s += cross2(v[i], v[(i + 1) % v.size()]);
  return s;
}

}  // namespace

Rational twice_signed_area(const std::vector<Point>& v) { return twice_area(typed<2>(v)); }

std::vector<std::size_t> convex_hull_corners(const std::vector<Point>& input) {
  for (std::size_t i = 0; i < input.size(); ++i)
    if (input[i].size() != 2)
      throw InputError("convex_hull: point " + std::to_string(i) + " has " +
                       std::to_string(input[i].size()) + " coordinates, expected 2");
  const std::vector<Point2> points = typed<2>(input);
  std::vector<std::size_t> idx(points.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
    return points[a] < points[b] || (points[a] == points[b] && a < b);
  });
  idx.erase(std::unique(idx.begin(), idx.end(),
                        [&](std::size_t a, std::size_t b) { return points[a] == points[b]; }),
            idx.end());
  if (idx.size() < 3) return idx;
  // Andrew's monotone chain: the lower hull left to right, then the upper hull back; a
  // point that does not turn left (orient2 <= 0) is not a corner.
  auto turn = [&](std::size_t o, std::size_t a, std::size_t b) {
    return orientation(points[o], points[a], points[b]);
  };
  std::vector<std::size_t> h(2 * idx.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < idx.size(); ++i) {
    while (k >= 2 && turn(h[k - 2], h[k - 1], idx[i]) <= 0) --k;
    h[k++] = idx[i];
  }
  for (std::size_t i = idx.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && turn(h[k - 2], h[k - 1], idx[i]) <= 0) --k;
    h[k++] = idx[i];
  }
  h.resize(k - 1);  // the last point is the first again
  return h;
}

std::vector<Point> convex_hull(const std::vector<Point>& points) {
  std::vector<Point> out;
  for (std::size_t i : convex_hull_corners(points)) out.push_back(points[i]);
  return out;
}

Point area_centroid(const std::vector<Point>& input) {
  for (std::size_t i = 0; i < input.size(); ++i)
    if (input[i].size() != 2)
      throw InputError("area_centroid: vertex " + std::to_string(i) + " has " +
                       std::to_string(input[i].size()) + " coordinates, expected 2");
  if (input.empty()) return {Rational(0), Rational(0)};
  const std::vector<Point2> v = typed<2>(input);
  // The triangles (0, a, b) over the edges: twice their signed areas c, their centroids
  // (a + b) / 3, weighted by c.
  Rational area2 = 0, cx = 0, cy = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Point2& a = v[i];
    const Point2& b = v[(i + 1) % v.size()];
    const Rational c = cross2(a, b);
    area2 += c;
    cx += (a[0] + b[0]) * c;
    cy += (a[1] + b[1]) * c;
  }
  if (sgn(area2) != 0) return {cx / (3 * area2), cy / (3 * area2)};
  Rational sx = 0, sy = 0;
  for (const Point2& p : v) sx += p[0], sy += p[1];
  return {sx / Rational(v.size()), sy / Rational(v.size())};
}

Polygon make_polygon(std::vector<Point> input, const std::string& where) {
  const std::size_t n = input.size();
  if (n < 3) fail(where, "a polygon needs at least 3 vertices, got " + std::to_string(n));
  for (std::size_t i = 0; i < n; ++i)
    if (input[i].size() != 2)
      fail(where + "[" + std::to_string(i) + "]",
           "expected 2 numbers, got " + std::to_string(input[i].size()));
  std::vector<Point2> v = typed<2>(input);
  for (std::size_t i = 0; i < n; ++i) {
    check_time_limit("checking a polygon");
    for (std::size_t j = i + 1; j < n; ++j)
      if (v[i] == v[j])
        fail(where, "vertices " + std::to_string(i) + " and " + std::to_string(j) +
                        " are the same point " + shown(v[i]));
  }
  // Edge i runs from v[i] to v[i+1]. Adjacent edges may only share their common vertex;
  // other edges may not meet at all.
  for (std::size_t i = 0; i < n; ++i) {
    check_time_limit("checking a polygon");
    const Point2& a = v[i];
    const Point2& b = v[(i + 1) % n];
    const Point2& c = v[(i + 2) % n];
    if (collinear(a, b, c) && sign_of_dot(b - a, c - b) < 0)
      fail(where, "edges " + std::to_string(i) + " and " + std::to_string((i + 1) % n) +
                      " fold back on each other at " + shown(b) + " (the polygon is not simple)");
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through vertex 0
      Point2 at;
      if (segments_meet(a, b, v[j], v[(j + 1) % n], at))
        fail(where, "edges " + std::to_string(i) + " and " + std::to_string(j) + " meet at " +
                        shown(at) + " (the polygon is not simple)");
    }
  }
  if (twice_area(v) < 0) std::reverse(v.begin(), v.end());
  Polygon p;
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& prev = v[(i + n - 1) % n];
    const Point2& next = v[(i + 1) % n];
    if (!collinear(prev, v[i], next)) p.vertices.push_back(to_point(v[i]));
  }
  return p;
}

Polygon box_polygon(const Point& lo, const Point& hi, const std::string& where) {
  if (lo.size() != 2 || hi.size() != 2) fail(where, "a planar box is [[xmin, ymin], [xmax, ymax]]");
  for (std::size_t i = 0; i < 2; ++i)
    if (!(lo[i] < hi[i]))
      fail(where, "the box's min " + shown(lo) + " must be below its max " + shown(hi) +
                      " in every coordinate");
  return Polygon{{lo, {hi[0], lo[1]}, hi, {lo[0], hi[1]}}};
}

}  // namespace polycone::geometry
