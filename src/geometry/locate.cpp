#include "polycone/geometry/locate.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "polycone/cone/cone.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "solid.hpp"
#include "vec.hpp"

namespace polycone::geometry {

using namespace detail;

namespace {

// Crossing parity of the horizontal ray from x (x is not on the boundary), with the
// half-open rule on y, so a vertex on the ray counts once: exact, no special cases.
bool inside_polygon(const std::vector<Point2>& v, const Point2& x) {
  bool inside = false;
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& a = v[i];
    const Point2& b = v[(i + 1) % n];
    if ((a[1] > x[1]) != (b[1] > x[1])) {
      const Rational xi = a[0] + (x[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
      if (xi > x[0]) inside = !inside;
    }
  }
  return inside;
}

// x in the closed triangle a, b, c of normal n (x assumed in its plane), seen along the
// axis where n is largest.
bool in_triangle(const Point3& x, const Point3& a, const Point3& b, const Point3& c,
                 const Point3& n) {
  const std::size_t k = drop_axis(n);
  const Point2 X = project(x, k), A = project(a, k), B = project(b, k), C = project(c, k);
  const int s = orientation(A, B, C);
  return orientation(A, B, X) * s >= 0 && orientation(B, C, X) * s >= 0 &&
         orientation(C, A, X) * s >= 0;
}

// x is outside the bounding box of triangle t: comparisons only, before any product.
bool outside_box(const Solid& s, std::size_t t, const Point3& x) {
  const Point3 &a = s.corner(t, 0), &b = s.corner(t, 1), &c = s.corner(t, 2);
  for (std::size_t k = 0; k < 3; ++k) {
    if (x[k] < a[k] && x[k] < b[k] && x[k] < c[k]) return true;
    if (x[k] > a[k] && x[k] > b[k] && x[k] > c[k]) return true;
  }
  return false;
}

// Ray casting with exact arithmetic; a ray that grazes an edge or lies in a plane is
// replaced by the next one of a fixed list, so the answer is deterministic.
bool inside_polyhedron(const Solid& s, const Point3& x) {
  const Polyhedron& p = s.mesh;
  if (s.tree) {
    // outside the tree's box: outside (a box holding the exact one)
    if (!touch(point_box(x), s.tree->bounds())) return false;
  } else {
    // outside the bounding box: outside (comparisons only, before any ray)
    for (std::size_t k = 0; k < 3; ++k) {
      bool below = true, above = true;
      for (const auto& t : p.triangles)
        for (std::size_t i : t) {
          below = below && x[k] < s.vertices[i][k];
          above = above && x[k] > s.vertices[i][k];
        }
      if (below || above) return false;
    }
  }
  static const int dirs[][3] = {{1, 3, 7},   {5, 1, 11},   {13, 17, 1},   {-7, 2, 19},
                                {3, -23, 5}, {29, 31, -2}, {-37, -1, 41}, {43, -47, 53}};
  std::vector<std::size_t> hit;  // the triangles the ray may meet
  for (const auto& d : dirs) {
    const Point3 r{d[0], d[1], d[2]};
    hit.clear();
    if (s.tree) {
      s.tree->visit([&](const Box& b) { return ray_meets_box(x, r, b); },
                    [&](std::size_t t) { hit.push_back(t); });
    } else {
      hit.resize(p.triangles.size());
      for (std::size_t t = 0; t < hit.size(); ++t) hit[t] = t;
    }
    bool degenerate = false, inside = false;
    for (std::size_t k = 0; k < hit.size() && !degenerate; ++k) {
      if ((k & 0xfff) == 0xfff) check_time_limit("locating a point in a polyhedron");
      const std::size_t t = hit[k];
      const Point3& n = s.normal(t);
      const Point3& a = s.corner(t, 0);
      const Rational nr = dot(n, r), na = dot(n, a - x);
      if (nr == 0) {
        if (na == 0) degenerate = true;
        continue;
      }
      const Rational along = na / nr;
      if (along <= 0) continue;
      const Point3 h = x + r * along;
      const Point3& b = s.corner(t, 1);
      const Point3& c = s.corner(t, 2);
      if (!in_triangle(h, a, b, c, n)) continue;
      // on an edge of the triangle: try another ray
      if (collinear(a, b, h) || collinear(b, c, h) || collinear(c, a, h))
        degenerate = true;
      else
        inside = !inside;
    }
    if (!degenerate) return inside;
  }
  throw InputError("internal: no ray found for a point-in-polyhedron test");
}

// The triangle among `among` that runs a -> b.
std::size_t running(const Polyhedron& p, const std::vector<std::size_t>& among, std::size_t a,
                    std::size_t b) {
  for (std::size_t t : among)
    for (std::size_t e = 0; e < 3; ++e)
      if (p.triangles[t][e] == a && p.triangles[t][(e + 1) % 3] == b) return t;
  throw InputError("internal: an edge of a closed surface with one triangle");
}

// Doubles of exact points, for the float prefilters (each only skips work whose exact answer
// it proves: a triangle too far away to matter).
using Approx3 = std::array<double, 3>;
Approx3 approximate(const Point3& p) { return {p[0].get_d(), p[1].get_d(), p[2].get_d()}; }
std::vector<Approx3> approximate(const std::vector<Point3>& points) {
  std::vector<Approx3> out;
  out.reserve(points.size());
  for (const Point3& p : points) out.push_back(approximate(p));
  return out;
}

// A lower bound of the distance from x to the box of a, b, c: each coordinate's double is
// within 2^-52 of its exact value (relative), the gaps shrunk by more than that.
double box_distance_below(const Approx3& x, const Approx3& a, const Approx3& b, const Approx3& c) {
  double sum = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    const double lo = std::min({a[k], b[k], c[k]}), hi = std::max({a[k], b[k], c[k]});
    const double cushion = 1e-15 * (std::abs(lo) + std::abs(hi) + std::abs(x[k])) + 1e-300;
    const double gap = std::max({0.0, lo - x[k], x[k] - hi}) - cushion;
    if (gap > 0) sum += gap * gap;
  }
  if (!std::isfinite(sum)) return 0;
  return std::sqrt(sum * (1 - 1e-14)) * (1 - 1e-14);
}

double segment_distance(const Approx3& x, const Approx3& a, const Approx3& b) {
  double ab2 = 0, t = 0;
  for (std::size_t k = 0; k < 3; ++k)
    ab2 += (b[k] - a[k]) * (b[k] - a[k]), t += (x[k] - a[k]) * (b[k] - a[k]);
  t = ab2 > 0 ? std::clamp(t / ab2, 0.0, 1.0) : 0.0;
  double d2 = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    const double q = a[k] + t * (b[k] - a[k]) - x[k];
    d2 += q * q;
  }
  return std::sqrt(d2);
}

// The distance from x to the triangle a, b, c in doubles: an estimate (nearest_boundary_point
// checks its answer exactly).
double distance_estimate(const Approx3& x, const Approx3& a, const Approx3& b, const Approx3& c) {
  const Approx3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const Approx3 n{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
  const double nn = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
  double best =
      std::min({segment_distance(x, a, b), segment_distance(x, b, c), segment_distance(x, c, a)});
  if (nn > 0) {
    const double h = (n[0] * (x[0] - a[0]) + n[1] * (x[1] - a[1]) + n[2] * (x[2] - a[2])) / nn;
    const Approx3 q{x[0] - h * n[0], x[1] - h * n[1], x[2] - h * n[2]};
    // q inside: the three sub-triangles' normals all along n
    const auto side = [&](const Approx3& p, const Approx3& r) {
      const Approx3 e{r[0] - p[0], r[1] - p[1], r[2] - p[2]},
          f{q[0] - p[0], q[1] - p[1], q[2] - p[2]};
      return n[0] * (e[1] * f[2] - e[2] * f[1]) + n[1] * (e[2] * f[0] - e[0] * f[2]) +
             n[2] * (e[0] * f[1] - e[1] * f[0]);
    };
    if (side(a, b) >= 0 && side(b, c) >= 0 && side(c, a) >= 0)
      best = std::min(best, std::abs(h) * std::sqrt(nn));
  }
  return std::isfinite(best) ? best : std::numeric_limits<double>::infinity();
}

// The closest point of the closed triangle a, b, c to x (exact).
Point3 closest_on_triangle(const Point3& x, const Point3& a, const Point3& b, const Point3& c) {
  const Point3 n = cross(b - a, c - a);
  Point3 q = x - n * (dot(n, x - a) / dot(n, n));
  if (in_triangle(q, a, b, c, n)) return q;
  Point3 best = closest_on_segment(x, a, b);
  for (const Point3& cand : {closest_on_segment(x, b, c), closest_on_segment(x, c, a)}) {
    const Point3 d1 = cand - x, d0 = best - x;
    if (dot(d1, d1) < dot(d0, d0)) best = cand;
  }
  return best;
}

// The candidate nearest to x, the first of equals.
template <std::size_t N>
Vec<N> nearest(const std::vector<Vec<N>>& candidates, const Vec<N>& x) {
  Vec<N> best = candidates.at(0);
  Rational best_d = dot(best - x, best - x);
  for (const Vec<N>& c : candidates) {
    const Rational d = dot(c - x, c - x);
    if (d < best_d) best = c, best_d = d;
  }
  return best;
}

Point2 nearest_boundary_point(const Polygon& poly, const Point2& x) {
  const std::vector<Point2> v = typed<2>(poly.vertices);
  std::vector<Point2> candidates;
  for (std::size_t i = 0; i < v.size(); ++i)
    candidates.push_back(closest_on_segment(x, v[i], v[(i + 1) % v.size()]));
  return nearest(candidates, x);
}

// The first parameter t > 0 where the ray x + t d may meet triangle t of the solid (x not
// on it), or none: a lower bound of the true one when the ray lies in the triangle's plane
// (the nearest crossing of its edges' lines), exact otherwise.
std::optional<Rational> ray_entry(const Solid& s, std::size_t t, const Point3& x, const Point3& d) {
  const Point3& n = s.normal(t);
  const Point3 &a = s.corner(t, 0), &b = s.corner(t, 1), &c = s.corner(t, 2);
  const Rational nd = dot(n, d), na = dot(n, a - x);
  if (nd != 0) {
    const Rational along = na / nd;
    if (along <= 0) return std::nullopt;
    if (!in_triangle(x + d * along, a, b, c, n)) return std::nullopt;
    return along;
  }
  if (na != 0) return std::nullopt;  // a parallel plane
  const std::size_t k = drop_axis(n);
  const Point2 X = project(x, k), D = project(d, k);
  const std::array<Point2, 3> q{project(a, k), project(b, k), project(c, k)};
  std::optional<Rational> best;
  for (std::size_t e = 0; e < 3; ++e) {
    // X + t D on the line q[e] q[e+1]: cross2(q1 - q0, X + t D - q0) = 0
    const Point2 u = q[(e + 1) % 3] - q[e];
    const Rational den = cross2(u, D);
    if (den == 0) continue;
    const Rational along = -cross2(u, X - q[e]) / den;
    if (along > 0 && (!best || along < *best)) best = along;
  }
  return best;
}

// Whether the direction d (off every plane of the faces at x) points into the solid at x:
// the point x + t d, for t below the first meeting of the ray with a triangle not holding
// x, is inside.
bool points_inside(const Solid& s, const Point3& x, const Point3& d,
                   const std::vector<std::size_t>& holding) {
  std::vector<std::size_t> hit;
  if (s.tree) {
    s.tree->visit([&](const Box& b) { return ray_meets_box(x, d, b); },
                  [&](std::size_t t) { hit.push_back(t); });
  } else {
    hit.resize(s.mesh.triangles.size());
    for (std::size_t t = 0; t < hit.size(); ++t) hit[t] = t;
  }
  std::optional<Rational> first;
  for (std::size_t k = 0; k < hit.size(); ++k) {
    if ((k & 0xfff) == 0xfff) check_time_limit("locating a point in a polyhedron");
    const std::size_t t = hit[k];
    if (std::find(holding.begin(), holding.end(), t) != holding.end()) continue;
    const std::optional<Rational> e = ray_entry(s, t, x, d);
    if (e && (!first || *e < *first)) first = e;
  }
  if (!first) return false;  // the ray leaves without meeting the surface: outside
  return inside_polyhedron(s, x + d * (*first / 2));
}

// The convex pieces of a pointed tangent cone at a vertex x (every edge direction in one
// open half-space c . d > 0, the body on the bounded side of its link): the link projected
// onto the plane c . d = 1 is a simple polygon, cut into triangles by ear clipping (exact
// orientations) whose diagonals are then dropped where the union stays convex (Hertel and
// Mehlhorn); each piece is the cone over a convex polygon, its facets the planes through x
// and the polygon's sides (faces of the body, or planes through two edges). None when the
// cone is not of that form.
std::optional<std::vector<std::vector<Point>>> pointed_pieces(
    const Solid& s, const Point3& x, const std::vector<std::size_t>& holding) {
  // The link: the triangles (x, a, b), counter-clockwise from outside, give a -> b.
  std::map<std::size_t, std::size_t> next;
  for (std::size_t t : holding) {
    const auto& tr = s.mesh.triangles[t];
    std::size_t at = 3;
    for (std::size_t i = 0; i < 3; ++i)
      if (s.vertices[tr[i]] == x) at = i;
    if (at == 3) return std::nullopt;  // x inside a triangle's edge
    if (!next.emplace(tr[(at + 1) % 3], tr[(at + 2) % 3]).second) return std::nullopt;
  }
  std::vector<Point3> ring;  // edge directions in link order
  {
    const std::size_t start = next.begin()->first;
    std::size_t v = start;
    do {
      ring.push_back(s.vertices[v] - x);
      const auto it = next.find(v);
      if (it == next.end() || ring.size() > next.size()) return std::nullopt;
      v = it->second;
    } while (v != start);
    if (ring.size() != next.size()) return std::nullopt;
  }
  // A direction c with c . e > 0 for every edge direction e.
  std::vector<Point3> candidates;
  {
    Point3 c1, c2;
    for (std::size_t t : holding) c1 -= s.normal(t);
    for (const Point3& e : ring) {
      Rational m = 0;
      for (const Rational& v : e) m = std::max(m, Rational(abs(v)));
      c2 += e * (1 / m);
    }
    candidates = {c1,
                  c2,
                  Point3{0, 0, 1},
                  Point3{0, 0, -1},
                  Point3{1, 0, 0},
                  Point3{-1, 0, 0},
                  Point3{0, 1, 0},
                  Point3{0, -1, 0}};
  }
  const Point3* c = nullptr;
  for (const Point3& cand : candidates)
    if (std::all_of(ring.begin(), ring.end(),
                    [&](const Point3& e) { return sign_of_dot(cand, e) > 0; })) {
      c = &cand;
      break;
    }
  if (!c) return std::nullopt;
  // The link seen along c: the orientation of three edge directions' central projections
  // onto the plane c . d = 1 is the sign of det(e_a, e_b, e_c) (the projections are positive
  // multiples), on primitive integer directions: no division. The body must be on the
  // bounded side: the link runs clockwise about c (see the cube's corner: e_y -> e_x on the
  // face z = 0, det(c, e_y, e_x) < 0).
  std::vector<Vector> dir;
  dir.reserve(ring.size());
  for (const Point3& e : ring) dir.push_back(primitive_integer_vector(to_point(e)));
  const auto det = [&](std::size_t i, std::size_t j, std::size_t k) {
    const Vector &a = dir[i], &b = dir[j], &cc = dir[k];
    const Integer d = a[0] * (b[1] * cc[2] - b[2] * cc[1]) - a[1] * (b[0] * cc[2] - b[2] * cc[0]) +
                      a[2] * (b[0] * cc[1] - b[1] * cc[0]);
    return sgn(d);
  };
  {
    // The projected polygon's orientation is its turn at a corner of its hull: the corner
    // extreme along u1, then u2 (both across c), compared as (u . e) / (c . e) exactly.
    const Point3 u1 = cross(*c, drop_axis(*c) == 0 ? Point3{0, 1, 0} : Point3{1, 0, 0});
    const Point3 u2 = cross(*c, u1);
    const auto ratio_less = [&](const Point3& u, std::size_t i, std::size_t j) {
      return dot(u, ring[i]) * dot(*c, ring[j]) < dot(u, ring[j]) * dot(*c, ring[i]);
    };
    std::size_t best = 0;
    for (std::size_t i = 1; i < ring.size(); ++i)
      if (ratio_less(u1, best, i) || (!ratio_less(u1, i, best) && ratio_less(u2, best, i)))
        best = i;
    const std::size_t n = ring.size();
    if (det((best + n - 1) % n, best, (best + 1) % n) >= 0)
      return std::nullopt;  // the body outside the link: not pointed
  }
  // counter-clockwise about c: the link reversed
  std::vector<std::size_t> order(ring.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = ring.size() - 1 - i;
  std::vector<Point3> dirs;
  dirs.reserve(order.size());
  for (std::size_t i : order) dirs.push_back(ring[i]);
  {
    std::vector<Vector> reordered;
    reordered.reserve(order.size());
    for (std::size_t i : order) reordered.push_back(dir[i]);
    dir = std::move(reordered);
  }
  std::vector<std::size_t> poly(dirs.size());
  for (std::size_t i = 0; i < poly.size(); ++i) poly[i] = i;
  // Straight vertices dropped (edges within one face).
  for (bool changed = true; changed && poly.size() > 3;) {
    changed = false;
    for (std::size_t i = 0; i < poly.size() && poly.size() > 3; ++i) {
      const std::size_t n = poly.size();
      if (det(poly[(i + n - 1) % n], poly[i], poly[(i + 1) % n]) == 0) {
        poly.erase(poly.begin() + static_cast<long>(i));
        changed = true;
      }
    }
  }
  const auto in_closed = [&](std::size_t p, std::size_t a, std::size_t b, std::size_t cc) {
    return det(a, b, p) >= 0 && det(b, cc, p) >= 0 && det(cc, a, p) >= 0;
  };
  // Ear clipping: triangles of direction indices.
  std::vector<std::size_t> left = poly;
  std::vector<std::array<std::size_t, 3>> tris;
  std::size_t from = 0;  // where the last ear was: the next is usually near
  while (left.size() > 3) {
    check_time_limit("splitting a saddle vertex");
    const std::size_t n = left.size();
    bool clipped = false;
    for (std::size_t step = 0; step < n && !clipped; ++step) {
      const std::size_t i = (from + step) % n;
      const std::size_t a = left[(i + n - 1) % n], b = left[i], cc = left[(i + 1) % n];
      if (det(a, b, cc) <= 0) continue;
      bool empty = true;
      for (std::size_t j = 0; j < n && empty; ++j) {
        const std::size_t v = left[j];
        if (v == a || v == b || v == cc) continue;
        if (det(left[(j + n - 1) % n], v, left[(j + 1) % n]) > 0)
          continue;  // only reflex vertices can lie in an ear
        empty = !in_closed(v, a, b, cc);
      }
      if (!empty) continue;
      tris.push_back({a, b, cc});
      left.erase(left.begin() + static_cast<long>(i));
      from = i == 0 ? 0 : i - 1;
      clipped = true;
    }
    if (!clipped) return std::nullopt;  // not a simple polygon
  }
  tris.push_back({left[0], left[1], left[2]});
  // Hertel-Mehlhorn: merge across a diagonal while both its ends stay convex.
  std::vector<std::vector<std::size_t>> pieces;
  pieces.reserve(tris.size());
  for (const auto& t : tris) pieces.push_back({t[0], t[1], t[2]});
  const auto convex_at = [&](const std::vector<std::size_t>& q) {
    const std::size_t n = q.size();
    for (std::size_t i = 0; i < n; ++i)
      if (det(q[(i + n - 1) % n], q[i], q[(i + 1) % n]) <= 0) return false;
    return true;
  };
  for (bool merged = true; merged;) {
    merged = false;
    check_time_limit("splitting a saddle vertex");
    for (std::size_t p = 0; p < pieces.size() && !merged; ++p)
      for (std::size_t q = p + 1; q < pieces.size() && !merged; ++q) {
        const auto& A = pieces[p];
        const auto& B = pieces[q];
        // a side u -> v of A that B runs v -> u
        for (std::size_t i = 0; i < A.size() && !merged; ++i) {
          const std::size_t u = A[i], v = A[(i + 1) % A.size()];
          for (std::size_t j = 0; j < B.size() && !merged; ++j) {
            if (B[j] != v || B[(j + 1) % B.size()] != u) continue;
            std::vector<std::size_t> m;  // A from v round to u, then B from u round to v
            for (std::size_t r = 1; r <= A.size(); ++r) m.push_back(A[(i + r) % A.size()]);
            for (std::size_t r = 2; r < B.size(); ++r) m.push_back(B[(j + r) % B.size()]);
            if (!convex_at(m)) continue;
            pieces[p] = m;
            pieces.erase(pieces.begin() + static_cast<long>(q));
            merged = true;
          }
        }
      }
  }
  std::vector<std::vector<Point>> out;
  for (const auto& q : pieces) {
    std::vector<Point> normals;
    for (std::size_t i = 0; i < q.size(); ++i) {
      Point3 n = primitive(cross(dirs[q[i]], dirs[q[(i + 1) % q.size()]]));
      if (sign_of_dot(n, dirs[q[(i + 2) % q.size()]]) > 0) n = -n;  // outward of the piece
      normals.push_back(to_point(n));
    }
    out.push_back(std::move(normals));
  }
  return out;
}

// The convex pieces of the tangent cone at a saddle vertex x: the cells of the arrangement
// of the faces' planes through x (the cone's boundary lies on them, so each cell is inside
// it or outside), each labelled by one direction inside it; then a cover of the inside
// cells by the largest convex unions of cells, the prime implicants of the cells' sign
// vectors (a set of planes with a side each, every cell on those sides inside the cone),
// chosen greedily, most cells first. Exact: each piece is an intersection of half-spaces
// bounded by the face planes, and their union is the tangent cone.
std::vector<std::vector<Point>> saddle_pieces(const Solid& s, const Point3& x,
                                              const std::vector<std::size_t>& holding,
                                              const std::vector<Point3>& normals) {
  std::vector<Point3> planes;  // each plane once, by the outward normal of its first face
  for (const Point3& n : normals)
    if (std::find(planes.begin(), planes.end(), n) == planes.end() &&
        std::find(planes.begin(), planes.end(), -n) == planes.end())
      planes.push_back(n);
  const std::size_t k = planes.size();
  // The cells, each as rows r . d <= 0.
  std::vector<Matrix> cells{Matrix{}};
  for (const Point3& p : planes) {
    std::vector<Matrix> next;
    const Vector row = primitive_integer_vector(to_point(p));
    Vector minus = row;
    for (Integer& v : minus) v = -v;
    for (Matrix& c : cells) {
      check_time_limit("splitting a saddle vertex");
      const Cone cone = Cone::from_face(FaceForm{3, c, {}});
      bool above = false, below = false;
      for (const Vector& r : cone.span().rays) {
        const int side = sgn(dot(row, r));
        above = above || side > 0;
        below = below || side < 0;
      }
      for (const Vector& l : cone.span().lines)
        if (sgn(dot(row, l)) != 0) above = below = true;
      if (!(above && below)) {
        next.push_back(std::move(c));
        continue;
      }
      Matrix a = c, b = c;
      a.push_back(row);
      b.push_back(minus);
      next.push_back(std::move(a));
      next.push_back(std::move(b));
    }
    cells = std::move(next);
  }
  // Each cell's sign vector (bit j: below plane j) and whether it is inside the cone.
  std::vector<std::uint32_t> below_mask;
  std::vector<bool> inside;
  for (const Matrix& c : cells) {
    check_time_limit("splitting a saddle vertex");
    const Cone cone = Cone::from_face(FaceForm{3, c, {}});
    Point3 d;  // the rays' sum: inside the pointed cell (the planes have rank 3)
    for (const Vector& r : cone.span().rays)
      for (std::size_t i = 0; i < 3; ++i) d[i] += Rational(r[i]);
    std::uint32_t mask = 0;
    for (std::size_t j = 0; j < k; ++j)
      if (sign_of_dot(planes[j], d) < 0) mask |= std::uint32_t(1) << j;
    below_mask.push_back(mask);
    inside.push_back(points_inside(s, x, d, holding));
  }
  const auto piece_of = [&](std::uint32_t fixed, std::uint32_t below) {
    std::vector<Point> piece;
    for (std::size_t j = 0; j < k; ++j)
      if (fixed >> j & 1) piece.push_back(to_point((below >> j & 1) ? planes[j] : -planes[j]));
    return piece;
  };
  std::vector<std::vector<Point>> out;
  if (k > 10) {  // 3^k candidate unions: too many; the inside cells themselves
    for (std::size_t c = 0; c < cells.size(); ++c)
      if (inside[c]) out.push_back(piece_of((std::uint32_t(1) << k) - 1, below_mask[c]));
    return out;
  }
  // Implicants: (fixed planes, sides) with some cell on those sides and every such cell inside.
  const std::uint32_t all = (std::uint32_t(1) << k) - 1;
  std::set<std::pair<std::uint32_t, std::uint32_t>> implicants;
  for (std::uint32_t fixed = 0; fixed <= all; ++fixed) {
    check_time_limit("splitting a saddle vertex");
    for (std::uint32_t below = fixed;; below = (below - 1) & fixed) {
      bool some = false, every = true;
      for (std::size_t c = 0; c < cells.size() && every; ++c)
        if ((below_mask[c] & fixed) == below) {
          some = true;
          every = inside[c];
        }
      if (some && every) implicants.insert({fixed, below});
      if (below == 0) break;
    }
  }
  struct Prime {
    std::uint32_t fixed, below;
    std::vector<std::size_t> covers;
  };
  std::vector<Prime> primes;
  for (const auto& [fixed, below] : implicants) {
    bool prime = true;
    for (std::size_t j = 0; j < k && prime; ++j)
      if (fixed >> j & 1) {
        const std::uint32_t bit = std::uint32_t(1) << j;
        prime = !implicants.count({fixed & ~bit, below & ~bit});
      }
    if (!prime) continue;
    Prime p{fixed, below, {}};
    for (std::size_t c = 0; c < cells.size(); ++c)
      if ((below_mask[c] & fixed) == below) p.covers.push_back(c);
    primes.push_back(std::move(p));
  }
  // A least cover (of the fewest pieces, then the fewest planes taken on their outer side;
  // the first in the primes' order of equals); past 20 primes, a greedy one.
  std::stable_sort(primes.begin(), primes.end(), [](const Prime& a, const Prime& b) {
    const auto key = [](const Prime& p) {
      return std::make_pair(std::popcount(p.fixed & ~p.below), std::popcount(p.fixed));
    };
    return key(a) < key(b);
  });
  std::vector<std::size_t> inside_cells;
  for (std::size_t c = 0; c < cells.size(); ++c)
    if (inside[c]) inside_cells.push_back(c);
  const auto negations = [&](const Prime& p) {
    return static_cast<std::size_t>(std::popcount(p.fixed & ~p.below));
  };
  const auto covers_all = [&](const std::vector<std::size_t>& chosen) {
    std::vector<bool> covered(cells.size(), false);
    for (std::size_t i : chosen)
      for (std::size_t c : primes[i].covers) covered[c] = true;
    return std::all_of(inside_cells.begin(), inside_cells.end(),
                       [&](std::size_t c) { return covered[c]; });
  };
  std::vector<std::size_t> best;
  if (primes.size() <= 20) {
    std::size_t best_cost = 0;
    for (std::size_t size = 1; size <= primes.size() && best.empty(); ++size) {
      std::vector<std::size_t> pick(size);
      for (std::size_t i = 0; i < size; ++i) pick[i] = i;
      for (;;) {
        check_time_limit("splitting a saddle vertex");
        if (covers_all(pick)) {
          std::size_t cost = 0;
          for (std::size_t i : pick) cost += negations(primes[i]);
          if (best.empty() || cost < best_cost) best = pick, best_cost = cost;
        }
        // the next combination
        std::size_t i = size;
        while (i > 0 && pick[i - 1] == primes.size() - size + i - 1) --i;
        if (i == 0) break;
        ++pick[i - 1];
        for (std::size_t j = i; j < size; ++j) pick[j] = pick[j - 1] + 1;
      }
    }
  } else {
    std::vector<bool> covered(cells.size(), false);
    for (;;) {
      std::size_t pick = primes.size(), pick_new = 0;
      for (std::size_t i = 0; i < primes.size(); ++i) {
        std::size_t fresh = 0;
        for (std::size_t c : primes[i].covers) fresh += covered[c] ? 0 : 1;
        if (fresh > pick_new) pick = i, pick_new = fresh;
      }
      if (pick == primes.size()) break;
      for (std::size_t c : primes[pick].covers) covered[c] = true;
      best.push_back(pick);
    }
  }
  for (std::size_t i : best) out.push_back(piece_of(primes[i].fixed, primes[i].below));
  return out;
}

}  // namespace

namespace detail {

Local locate(const Solid& s, const Point3& x) {
  const Polyhedron& p = s.mesh;
  Local out;
  std::set<std::size_t> faces;
  std::vector<std::size_t> holding;
  std::vector<std::size_t> near;  // the triangles whose boxes hold x
  if (s.tree) {
    s.tree->query(point_box(x), [&](std::size_t t) { near.push_back(t); });
    std::sort(near.begin(), near.end());
  } else {
    near.resize(p.triangles.size());
    for (std::size_t t = 0; t < near.size(); ++t) near[t] = t;
  }
  // doubles first (issue 29): a triangle whose box the point clearly misses in doubles is
  // skipped, as the exact box test would
  if (near.size() > 64 && s.approx.size() != s.vertices.size()) s.approx = approximate(s.vertices);
  const std::vector<Approx3>& v = s.approx;
  const Approx3 xd = approximate(x);
  for (std::size_t t : near) {
    if (v.size() == s.vertices.size()) {
      const auto& tri = p.triangles[t];
      if (box_distance_below(xd, v[tri[0]], v[tri[1]], v[tri[2]]) > 0) continue;
    }
    if (outside_box(s, t, x)) continue;
    const Point3& n = s.normal(t);
    if (sign_of_dot(n, x - s.corner(t, 0)) != 0) continue;
    if (!in_triangle(x, s.corner(t, 0), s.corner(t, 1), s.corner(t, 2), n)) continue;
    faces.insert(p.face_of[t]);
    holding.push_back(t);
  }
  if (faces.empty()) {
    out.where = inside_polyhedron(s, x) ? Local::Where::inside : Local::Where::outside;
    return out;
  }
  std::vector<Point3> normals;
  normals.reserve(faces.size());
  for (std::size_t f : faces) normals.push_back(s.normals[f]);
  if (normals.size() == 1) {
    out.where = Local::Where::face;
    out.pieces = {to_points(normals)};
    return out;
  }
  // Rank of the normals: 2 on an edge, 3 at a vertex.
  bool rank3 = false;
  for (std::size_t i = 0; i < normals.size() && !rank3; ++i)
    for (std::size_t j = i + 1; j < normals.size() && !rank3; ++j)
      for (std::size_t k = j + 1; k < normals.size() && !rank3; ++k)
        rank3 = sign_of_dot(normals[i], cross(normals[j], normals[k])) != 0;
  // The dihedral sign of every mesh edge through x between two faces: (n1 x n2) . (b - a)
  // with a -> b run by the first triangle is > 0 at a convex edge.
  std::vector<std::size_t> face_list(faces.begin(), faces.end());
  auto slot = [&](std::size_t f) {
    return static_cast<std::size_t>(std::find(face_list.begin(), face_list.end(), f) -
                                    face_list.begin());
  };
  std::map<std::pair<std::size_t, std::size_t>, int> pair_sign;  // by slots (i < j)
  int convex = 0, concave = 0;
  for (std::size_t t : holding)
    for (std::size_t e = 0; e < 3; ++e) {
      const std::size_t ia = p.triangles[t][e], ib = p.triangles[t][(e + 1) % 3];
      const Point3 &a = s.vertices[ia], &b = s.vertices[ib];
      if (!on_segment(x, a, b)) continue;
      const std::size_t u = running(p, holding, ib, ia);  // it holds x too, on its edge
      if (p.face_of[u] == p.face_of[t]) continue;
      const int sign = sign_of_dot(cross(s.normal(t), s.normal(u)), b - a);
      (sign > 0 ? convex : concave) += 1;
      const std::size_t i = slot(p.face_of[t]), j = slot(p.face_of[u]);
      pair_sign[{std::min(i, j), std::max(i, j)}] = sign;
    }
  if (!rank3) {
    if (normals.size() != 2)
      throw InputError("a point " + shown(x) + " where " + std::to_string(normals.size()) +
                       " faces meet along one line is not supported");
    out.where = Local::Where::edge;
  } else {
    out.where = Local::Where::vertex;
  }
  if (convex > 0 && concave > 0) {
    // A saddle vertex of three faces is exactly the union of the wedges of its convex edges
    // and the half-spaces of the faces whose edges are both concave (H1 n (H2 u H3), or
    // (H1 n H2) u H3): those are its convex pieces. Other saddles are left unsupported.
    if (normals.size() != 3 || pair_sign.size() != 3) {
      // Any other saddle: split exactly along the planes of its faces (saddle_pieces); one
      // of many faces, pointed, by its link's triangles (pointed_pieces).
      std::optional<std::vector<std::vector<Point>>> pointed;
      if (normals.size() > 8) pointed = pointed_pieces(s, x, holding);
      out.pieces = pointed ? std::move(*pointed) : saddle_pieces(s, x, holding, normals);
      out.mixed = true;
      return out;
    }
    for (const auto& [ij, sign] : pair_sign)
      if (sign > 0)
        out.pieces.push_back({to_point(normals[ij.first]), to_point(normals[ij.second])});
    for (std::size_t f = 0; f < 3; ++f) {
      bool all_concave = true;
      for (const auto& [ij, sign] : pair_sign)
        if ((ij.first == f || ij.second == f) && sign > 0) all_concave = false;
      if (all_concave) out.pieces.push_back({to_point(normals[f])});
    }
    out.saddle = false;
    out.mixed = true;
    return out;
  }
  out.concave = concave > 0;
  if (out.concave)
    for (const Point3& n : normals) out.pieces.push_back({to_point(n)});
  else
    out.pieces = {to_points(normals)};
  return out;
}

Point3 nearest_boundary_point(const Solid& s, const Point3& x) {
  // A float prefilter that decides nothing itself (issue 29: thousands of grasp candidates
  // on meshes of 10^4 triangles): each triangle's distance is bounded below by its box's in
  // doubles, rounding allowed for; only the triangles whose bound is within the least float
  // estimate are projected exactly, and the exact winner is checked to be strictly nearer
  // than every skipped triangle's bound (else every triangle is projected, as before).
  const std::size_t m = s.mesh.triangles.size();
  if (s.approx.size() != s.vertices.size()) s.approx = approximate(s.vertices);
  const std::vector<Approx3>& v = s.approx;
  const Approx3 xd = approximate(x);
  std::vector<double> lower(m);
  std::size_t closest_box = 0;
  for (std::size_t t = 0; t < m; ++t) {
    const auto& tri = s.mesh.triangles[t];
    lower[t] = box_distance_below(xd, v[tri[0]], v[tri[1]], v[tri[2]]);
    if (lower[t] < lower[closest_box]) closest_box = t;
  }
  // the estimate from the nearest box first, then from every box within it
  const auto estimate = [&](std::size_t t) {
    const auto& tri = s.mesh.triangles[t];
    return distance_estimate(xd, v[tri[0]], v[tri[1]], v[tri[2]]);
  };
  double reach = m > 0 ? estimate(closest_box) : std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < m; ++t)
    if (lower[t] <= reach) reach = std::min(reach, estimate(t));
  reach = reach * (1 + 1e-9) + 1e-300;
  std::vector<Point3> candidates;
  double skipped = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < m; ++t) {
    if ((t & 0xfff) == 0xfff) check_time_limit("the nearest boundary point");
    if (std::isfinite(reach) && lower[t] > reach) {
      skipped = std::min(skipped, lower[t]);
      continue;
    }
    candidates.push_back(closest_on_triangle(x, s.corner(t, 0), s.corner(t, 1), s.corner(t, 2)));
  }
  if (!candidates.empty() && candidates.size() < m) {
    Point3 q = nearest(candidates, x);
    const Rational bound(skipped);
    if (bound * bound > dot(q - x, q - x)) return q;
  }
  if (candidates.size() < m) {
    candidates.clear();
    for (std::size_t t = 0; t < m; ++t)
      candidates.push_back(closest_on_triangle(x, s.corner(t, 0), s.corner(t, 1), s.corner(t, 2)));
  }
  return nearest(candidates, x);
}

std::vector<Box> vertex_boxes(const Solid& s) {
  std::vector<Box> out;
  out.reserve(s.vertices.size());
  for (const Point3& v : s.vertices) {
    if ((out.size() & 0xfff) == 0xfff) check_time_limit("boxes of a polyhedron");
    out.push_back(point_box(v));
  }
  return out;
}

std::vector<Box> triangle_boxes(const Solid& s, const std::vector<Box>& vertex_boxes) {
  std::vector<Box> out(s.mesh.triangles.size());
  for (std::size_t t = 0; t < out.size(); ++t)
    for (std::size_t v : s.mesh.triangles[t]) out[t].add(vertex_boxes[v]);
  return out;
}

}  // namespace detail

Local locate(const Polygon& poly, const Point& at) {
  Local out;
  const std::vector<Point2> v = typed<2>(poly.vertices);
  const Point2 x = to_point2(at);
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (v[i] != x) continue;
    const Point2& prev = v[(i + n - 1) % n];
    const Point2& next = v[(i + 1) % n];
    out.where = Local::Where::vertex;
    const Point n1 = to_point(outward_normal(prev, v[i])),
                n2 = to_point(outward_normal(v[i], next));
    out.concave = orientation(prev, v[i], next) < 0;
    if (out.concave)
      out.pieces = {{n1}, {n2}};
    else
      out.pieces = {{n1, n2}};
    return out;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (on_segment(x, v[i], v[(i + 1) % n])) {
      out.where = Local::Where::face;
      out.pieces = {{to_point(outward_normal(v[i], v[(i + 1) % n]))}};
      return out;
    }
  out.where = inside_polygon(v, x) ? Local::Where::inside : Local::Where::outside;
  return out;
}

Local locate(const Polyhedron& p, const Point& x) { return locate(Solid(p), to_point3(x)); }

Local locate(const Shape& shape, const Point& x) {
  return std::visit([&](const auto& body) { return locate(body, x); }, shape.body);
}

Point nearest_boundary_point(const Shape& shape, const Point& x) {
  if (const auto* poly = std::get_if<Polygon>(&shape.body))
    return to_point(nearest_boundary_point(*poly, to_point2(x)));
  return to_point(nearest_boundary_point(Solid(std::get<Polyhedron>(shape.body)), to_point3(x)));
}

Rational squared_boundary_distance(const Shape& shape, const Point& x) {
  const Point d = sub(nearest_boundary_point(shape, x), x);
  return dot(d, d);
}

const char* finger_kind(const Local& l) {
  switch (l.where) {
    case Local::Where::face:
      return "face";
    case Local::Where::edge:
      return l.concave ? "concave-edge" : "convex-edge";
    case Local::Where::vertex:
      return l.concave ? "concave-vertex" : "convex-vertex";  // mixed: per piece
    default:
      return "";
  }
}

}  // namespace polycone::geometry
