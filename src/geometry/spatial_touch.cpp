// The contacts of two closed polyhedral surfaces whose interiors do not meet (touch.hpp).
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "bvh.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/geometry/polyhedron.hpp"
#include "solid.hpp"
#include "touch.hpp"
#include "vec.hpp"

namespace polycone::geometry::detail {

namespace {

struct Edge {
  std::size_t a, b;
  std::size_t owner;  ///< the triangle that runs a -> b (a < b): it holds the edge's pairs
};

// The edges between two different faces (not the diagonals inside a merged face), by
// (a, b), a < b.
std::vector<Edge> real_edges(const Polyhedron& p) {
  struct Run {
    std::size_t a, b, t;
  };
  std::vector<Run> run;
  run.reserve(3 * p.triangles.size());
  for (std::size_t t = 0; t < p.triangles.size(); ++t) {
    if ((t & 0xfff) == 0) check_time_limit("deriving the contacts of two polyhedra");
    for (std::size_t e = 0; e < 3; ++e)
      run.push_back({p.triangles[t][e], p.triangles[t][(e + 1) % 3], t});
  }
  const auto less = [](const Run& x, const Run& y) {
    return x.a < y.a || (x.a == y.a && x.b < y.b);
  };
  std::sort(run.begin(), run.end(), less);
  std::vector<Edge> out;
  for (std::size_t i = 0; i < run.size(); ++i) {
    if ((i & 0xfff) == 0xfff) check_time_limit("deriving the contacts of two polyhedra");
    const Run& r = run[i];
    if (r.a > r.b) continue;
    const auto u = std::lower_bound(run.begin(), run.end(), Run{r.b, r.a, 0}, less);
    if (u == run.end() || u->a != r.b || u->b != r.a)
      throw InputError("internal: an edge of a closed surface with one triangle");
    if (p.face_of[r.t] != p.face_of[u->t]) out.push_back({r.a, r.b, r.t});
  }
  return out;
}

// A solid with its tree, and the boxes of its vertices and triangles.
struct Indexed {
  explicit Indexed(const Polyhedron& p)
      : solid(p),
        vboxes(vertex_boxes(solid)),
        tree(triangle_boxes(solid, vboxes)),
        edges(real_edges(p)) {
    solid.tree = &tree;
    owned.resize(p.triangles.size());
    for (std::size_t e = 0; e < edges.size(); ++e) owned[edges[e].owner].push_back(e);
    on_rim.assign(p.vertices.size(), false);
    for (const Edge& e : edges) on_rim[e.a] = on_rim[e.b] = true;
    offsets.resize(p.face_normals.size());
    approx_normals.resize(p.face_normals.size());
    approx_offsets.resize(p.face_normals.size());
    std::vector<bool> seen(p.face_normals.size());
    for (std::size_t t = 0; t < p.triangles.size(); ++t) {
      const std::size_t f = p.face_of[t];
      if (seen[f]) continue;
      seen[f] = true;
      offsets[f] = dot(solid.normals[f], solid.corner(t, 0));
      for (std::size_t k = 0; k < 3; ++k) approx_normals[f][k] = solid.normals[f][k].get_d();
      approx_offsets[f] = offsets[f].get_d();
    }
    approx_vertices.resize(p.vertices.size());
    for (std::size_t i = 0; i < p.vertices.size(); ++i)
      for (std::size_t k = 0; k < 3; ++k) approx_vertices[i][k] = solid.vertices[i][k].get_d();
  }
  // The side of triangle t's plane that vertex v of `other` is on (side_of_plane), from
  // doubles when their error bound proves it, else exactly. The doubles are within 2u of
  // the exact values relatively (get_d truncates); the sum of three products and the
  // offset, each rounded, is then within 16u of the sum of magnitudes, and 64u leaves a
  // margin.
  int side(std::size_t t, const Indexed& other, std::size_t v) const {
    const std::size_t f = solid.mesh.face_of[t];
    const std::array<double, 3>&n = approx_normals[f], &x = other.approx_vertices[v];
    const double c = approx_offsets[f];
    const double value = n[0] * x[0] + n[1] * x[1] + n[2] * x[2] - c;
    const double size =
        std::fabs(n[0] * x[0]) + std::fabs(n[1] * x[1]) + std::fabs(n[2] * x[2]) + std::fabs(c);
    if (size < 1e300 && size > 1e-290) {
      const double bound = 64 * 1.1102230246251565e-16 * size;
      if (value > bound) return 1;
      if (value < -bound) return -1;
    }
    return side_of_plane(solid.normals[f], offsets[f], other.solid.vertices[v]);
  }
  // The triangle lies inside its face: none of its corners is on the face's rim (so, with no
  // T-junctions, none of its points).
  bool inner(std::size_t t) const {
    const auto& tr = solid.mesh.triangles[t];
    return !on_rim[tr[0]] && !on_rim[tr[1]] && !on_rim[tr[2]];
  }
  // Whether the triangle's side from corner i to corner j is a real edge (on its face's rim).
  bool rim_side(std::size_t t, std::size_t i, std::size_t j) const {
    std::size_t a = solid.mesh.triangles[t][i], b = solid.mesh.triangles[t][j];
    if (a > b) std::swap(a, b);
    const auto it = std::lower_bound(
        edges.begin(), edges.end(), Edge{a, b, 0},
        [](const Edge& x, const Edge& y) { return x.a < y.a || (x.a == y.a && x.b < y.b); });
    return it != edges.end() && it->a == a && it->b == b;
  }
  Box edge_box(std::size_t e) const {
    Box b = vboxes[edges[e].a];
    b.add(vboxes[edges[e].b]);
    return b;
  }
  Solid solid;
  std::vector<Box> vboxes;
  Bvh tree;
  std::vector<Edge> edges;
  std::vector<std::vector<std::size_t>> owned;  ///< by triangle: the edges it holds
  std::vector<bool> on_rim;                     ///< by vertex: on a real edge
  std::vector<Rational> offsets;                ///< by face: n . x on its plane
  std::vector<std::array<double, 3>> approx_normals, approx_vertices;  ///< nearest doubles
  std::vector<double> approx_offsets;
};

using Pairs = std::vector<std::pair<std::size_t, std::size_t>>;

void sort_pairs(Pairs& p) {
  check_time_limit("deriving the contacts of two polyhedra");
  std::sort(p.begin(), p.end());
}

// The triangle's corners projected, counter-clockwise.
std::array<Point2, 3> projected_ccw(const Solid& s, std::size_t t, std::size_t k) {
  std::array<Point2, 3> q{project(s.corner(t, 0), k), project(s.corner(t, 1), k),
                          project(s.corner(t, 2), k)};
  if (orientation(q[0], q[1], q[2]) < 0) std::swap(q[1], q[2]);
  return q;
}

// The part [lo, hi] (parameters along p -> q) of the segment inside the triangle (2-D).
bool clip_segment(const Point2& p, const Point2& q, const std::array<Point2, 3>& tri, Rational& lo,
                  Rational& hi) {
  lo = 0;
  hi = 1;
  for (std::size_t e = 0; e < 3; ++e) {
    const Point2 &c = tri[e], &d = tri[(e + 1) % 3];
    const Rational sp = orient(c, d, p), sq = orient(c, d, q);
    if (sp < 0 && sq < 0) return false;
    if (sp < 0) lo = std::max(lo, Rational(sp / (sp - sq)));
    if (sq < 0) hi = std::min(hi, Rational(sp / (sp - sq)));
  }
  return lo < hi;
}

// `located`: by vertex of inner, its place on outer (for those in outer's box; kept for the
// vertex contacts below).
void check_vertices_outside(const Indexed& inner, const Indexed& outer, bool inner_is_object,
                            const Labels& labels, std::vector<std::optional<Local>>& located) {
  located.assign(inner.solid.vertices.size(), std::nullopt);
  const Box around = outer.tree.bounds();
  for (std::size_t i : used_vertices(inner.solid.mesh)) {
    if ((i & 0xff) == 0) check_time_limit("deriving the contacts of two polyhedra");
    if (!touch(inner.vboxes[i], around)) continue;  // outside the other's box
    const Point3& v = inner.solid.vertices[i];
    located[i] = locate(outer.solid, v);
    if (located[i]->where != Local::Where::inside) continue;
    const Point3 d = nearest_boundary_point(outer.solid, v) - v;
    const std::string depth = shown_distance(dot(d, d));
    overlap(labels, inner_is_object
                        ? labels.object + "'s vertex " + std::to_string(i) + " " + shown(v) +
                              " is " + depth + " deep inside " + labels.other
                        : labels.other + "'s vertex " + std::to_string(i) + " " + shown(v) +
                              " is " + depth + " deep inside " + labels.object);
  }
}

// ---- A float filter: the sign of a 2-D orientation from the doubles nearest the exact
// coordinates (each within 8u of its value relatively, u = 2^-53: get_d truncates, and a
// crossing's quotient rounds three more times), when the error bound proves it (the error is
// below 16 * 8u m^2 + 32u m^2, m the largest magnitude; 1024 u m^2 leaves a wide margin);
// 2 when it cannot tell, and the caller decides exactly.
constexpr double kU = 1.0 / 9007199254740992.0;  // 2^-53

struct D2 {
  double x = 0, y = 0;
};

int filtered_orient2(const D2& p, const D2& q, const D2& r) {
  const double m = std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(q.x), std::fabs(q.y),
                             std::fabs(r.x), std::fabs(r.y)});
  if (!(m < 1e150 && m > 1e-140)) return 2;
  const double det = (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
  const double bound = 1024 * kU * m * m;
  if (det > bound) return 1;
  if (det < -bound) return -1;
  return 2;
}

D2 approx(const Point2& p) { return {p[0].get_d(), p[1].get_d()}; }

// A point of a plane's grid: its projected coordinates times the plane's common denominator
// (integers below 2^62 in magnitude, so that a 2-D orientation is exact in 128 bits).
struct G2 {
  std::int64_t x = 0, y = 0;
  bool on = false;  ///< whether the point has grid coordinates
};

__extension__ typedef __int128 W;            // GCC and Clang
__extension__ typedef unsigned __int128 UW;  // the same

// orient() on the grid, exact: the differences are below 2^63, the products below 2^126.
W grid_det(const G2& p, const G2& q, const G2& r) {
  return W(q.x - p.x) * W(r.y - p.y) - W(q.y - p.y) * W(r.x - p.x);
}

int grid_orient2(const G2& p, const G2& q, const G2& r) {
  const W det = grid_det(p, q, r);
  return det > 0 ? 1 : det < 0 ? -1 : 0;
}

mpz_class to_mpz(W v) {
  const bool negative = v < 0;
  const UW u = negative ? UW(0) - UW(v) : UW(v);
  mpz_class r(static_cast<unsigned long>(u >> 64));
  r <<= 64;
  r += static_cast<unsigned long>(u & ~0ul);
  return negative ? mpz_class(-r) : r;
}

// A projected point exactly, in doubles, and on its plane's grid when it is a vertex. A
// crossing of two grid segments is kept as (hx, hy) / (hw * scale) until its exact point is
// needed (most are only tested against lines, by the filter).
struct Pt2 {
  const Point2& point() const {
    if (!exact) {
      const mpz_class den = hw * *scale;
      p = Point2{Rational(hx, den), Rational(hy, den)};
      p[0].canonicalize();
      p[1].canonicalize();
      exact = true;
    }
    return p;
  }
  mutable Point2 p;
  D2 d;
  G2 g;
  mutable bool exact = true;
  mpz_class hx, hy, hw;
  const mpz_class* scale = nullptr;
};

// The sign of orient(a, b, c): on the grid when all three are on it, else by the filter when
// it can tell, else exactly.
int orient_sign(const Pt2& a, const Pt2& b, const Pt2& c) {
  if (a.g.on && b.g.on && c.g.on) return grid_orient2(a.g, b.g, c.g);
  const int f = filtered_orient2(a.d, b.d, c.d);
  if (f != 2) return f;
  if (a.g.on && b.g.on && !c.exact) {
    // c = (hx, hy) / hw on the grid: orient(a, b, c) hw = (b - a) x ((hx, hy) - a hw)
    const mpz_class det = mpz_class(b.g.x - a.g.x) * (c.hy - c.hw * a.g.y) -
                          mpz_class(b.g.y - a.g.y) * (c.hx - c.hw * a.g.x);
    return sgn(det) * sgn(c.hw);
  }
  return orientation(a.point(), b.point(), c.point());
}

constexpr std::int64_t kGridMax = std::int64_t(1) << 62;

// x * scale on the grid, when it is an integer below kGridMax in magnitude (scale is a
// multiple of x's denominator).
bool to_grid(const Rational& x, const mpz_class& scale, std::int64_t& out) {
  const mpz_class v = x.get_num() * (scale / x.get_den());
  if (!v.fits_slong_p()) return false;
  const long w = v.get_si();
  if (w >= kGridMax || w <= -kGridMax) return false;
  out = w;
  return true;
}

// Face-face patches: coplanar triangles with opposite normals, clipped against each other.
// A vertex of a patch: where it is, and on which sides of the two triangles it lies (bit e:
// the side from corner e to corner e + 1, in the projected counter-clockwise order).
struct PatchVertex {
  Pt2 at;
  unsigned s_sides = 0, t_sides = 0;
};

// The corner of a triangle on both sides of a two-bit mask.
std::size_t corner_of(unsigned sides) { return sides == 3 ? 1 : sides == 6 ? 2 : 0; }

// A triangle seen along the axis its normal drops (drop_axis: the same for either sign of
// the normal): its corners projected counter-clockwise (`order`: their corner indices), in
// doubles too, and which of its sides (bit e: ccw[e] -> ccw[e + 1]) are real edges. Made
// once per triangle, when it first meets a coplanar one.
struct Flat {
  std::array<Pt2, 3> ccw;
  std::array<std::size_t, 3> order{0, 1, 2};
  unsigned rim = 0;
  bool ready = false;
};

// `scale`: the common denominator of the projected corners of every triangle of both on the
// triangle's plane.
const Flat& flat_of(const Indexed& ix, std::vector<Flat>& cache, std::size_t t, std::size_t k,
                    const mpz_class& scale) {
  Flat& f = cache[t];
  if (f.ready) return f;
  const Solid& s = ix.solid;
  for (std::size_t i = 0; i < 3; ++i) {
    Pt2& c = f.ccw[i];
    c.p = project(s.corner(t, i), k);
    c.d = approx(c.p);
    c.g.on = to_grid(c.p[0], scale, c.g.x) && to_grid(c.p[1], scale, c.g.y);
  }
  if (orient_sign(f.ccw[0], f.ccw[1], f.ccw[2]) < 0) {
    std::swap(f.ccw[1], f.ccw[2]);
    std::swap(f.order[1], f.order[2]);
  }
  for (std::size_t e = 0; e < 3; ++e)
    if (ix.rim_side(t, f.order[e], f.order[(e + 1) % 3])) f.rim |= 1u << e;
  f.ready = true;
  return f;
}

// Sutherland-Hodgman: the triangle `mine` clipped by the counter-clockwise triangle `tri`,
// keeping each vertex's sides. The sides of the line by the filter, a crossing exactly.
// A point of the grid or a kept crossing, homogeneous on the grid: (x, y) / w.
struct Homogeneous {
  mpz_class x, y, w;
};

Homogeneous homogeneous(const Pt2& p) {
  if (p.g.on) return {mpz_class(p.g.x), mpz_class(p.g.y), mpz_class(1)};
  return {p.hx, p.hy, p.hw};
}

// orient(c, d, p) w for c, d on the grid and p = (x, y) / w.
mpz_class homogeneous_orient(const G2& c, const G2& d, const Homogeneous& p) {
  return mpz_class(d.x - c.x) * (p.y - p.w * c.y) - mpz_class(d.y - c.y) * (p.x - p.w * c.x);
}

// The point where p -> q crosses the line c -> d (p and q strictly on either side): with
// op = orient(c, d, p) and oq likewise, (q op - p oq) / (op - oq), kept on the grid in
// homogeneous form (P / wp, Q / wq: (Q Op - P Oq) / (Op wq - Oq wp), Op = op wp, Oq = oq wq)
// when c and d are on it and p and q are on it or kept so.
Pt2 crossing(const Pt2& c, const Pt2& d, const Pt2& p, const Pt2& q, const mpz_class& scale) {
  Pt2 x;
  if (c.g.on && d.g.on && (p.g.on || !p.exact) && (q.g.on || !q.exact)) {
    if (p.g.on && q.g.on) {
      const mpz_class op = to_mpz(grid_det(c.g, d.g, p.g)), oq = to_mpz(grid_det(c.g, d.g, q.g));
      x.hx = op * q.g.x - oq * p.g.x;
      x.hy = op * q.g.y - oq * p.g.y;
      x.hw = op - oq;
    } else {
      const Homogeneous hp = homogeneous(p), hq = homogeneous(q);
      const mpz_class op = homogeneous_orient(c.g, d.g, hp), oq = homogeneous_orient(c.g, d.g, hq);
      x.hx = hq.x * op - hp.x * oq;
      x.hy = hq.y * op - hp.y * oq;
      x.hw = op * hq.w - oq * hp.w;
    }
    const double den = x.hw.get_d() * scale.get_d();
    x.d = {x.hx.get_d() / den, x.hy.get_d() / den};
    if (std::isfinite(den) && den != 0 && std::isfinite(x.d.x) && std::isfinite(x.d.y)) {
      x.exact = false;
      x.scale = &scale;
      return x;
    }
  }
  const Point2 &pp = p.point(), &qp = q.point();
  const Rational op = orient(c.point(), d.point(), pp), oq = orient(c.point(), d.point(), qp);
  x.p = pp + (qp - pp) * (op / (op - oq));
  x.d = approx(x.p);
  return x;
}

std::vector<PatchVertex> clip_labeled(const Flat& mine, const Flat& tri, const mpz_class& scale) {
  std::vector<PatchVertex> poly, next;
  poly.reserve(6);
  next.reserve(6);
  for (std::size_t i = 0; i < 3; ++i)
    poly.push_back({mine.ccw[i], (1u << i) | (1u << ((i + 2) % 3)), 0});
  std::array<int, 8> side{};
  for (std::size_t e = 0; e < 3 && !poly.empty(); ++e) {
    const Pt2 &c = tri.ccw[e], &d = tri.ccw[(e + 1) % 3];
    for (std::size_t i = 0; i < poly.size(); ++i) side[i] = orient_sign(c, d, poly[i].at);
    next.clear();
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const std::size_t j = (i + 1) % poly.size();
      const PatchVertex &p = poly[i], &q = poly[j];
      const int sp = side[i], sq = side[j];
      if (sp >= 0) {
        next.push_back(p);
        if (sp == 0) next.back().t_sides |= 1u << e;
      }
      if ((sp > 0 && sq < 0) || (sp < 0 && sq > 0)) {
        next.push_back({crossing(c, d, p.at, q.at, scale), p.s_sides & q.s_sides,
                        (p.t_sides & q.t_sides) | (1u << e)});
      }
    }
    poly.swap(next);
  }
  return poly;
}

// Whether the clipped polygon (convex, counter-clockwise or degenerate) has zero area: each
// triangle of its fan from the first vertex is >= 0, so one proven > 0 says no.
bool zero_area(const std::vector<PatchVertex>& patch) {
  for (std::size_t i = 1; i + 1 < patch.size(); ++i)
    if (orient_sign(patch[0].at, patch[i].at, patch[i + 1].at) == 1) return false;
  Rational area = 0;
  for (std::size_t i = 0; i < patch.size(); ++i)
    area += cross2(patch[i].at.point(), patch[(i + 1) % patch.size()].at.point());
  return area == 0;
}

// ---- Face against face. Two convex faces on one plane are clipped once, as polygons: the
// fans of a round floor and of a peg's round end meet in about n^2 triangle pairs of
// positive area, their faces in one polygon of at most 2n corners.

// A face's rim as one convex loop, counter-clockwise as projected (flat_of's sense), on the
// plane's grid; `convex` false when the rim is not one convex loop (a face with a hole, a
// notch, a rim that meets itself): its pairs are then clipped triangle by triangle.
struct FaceLoop {
  bool ready = false, convex = false;
  std::vector<Pt2> ccw;
};

std::vector<std::vector<std::size_t>> face_triangles(const Polyhedron& p) {
  std::vector<std::vector<std::size_t>> out(p.face_normals.size());
  for (std::size_t t = 0; t < p.triangles.size(); ++t) out[p.face_of[t]].push_back(t);
  return out;
}

const FaceLoop& loop_of(const Indexed& ix, const std::vector<std::size_t>& triangles, FaceLoop& f,
                        std::size_t k, const mpz_class& scale) {
  if (f.ready) return f;
  f.ready = true;
  const Polyhedron& m = ix.solid.mesh;
  std::vector<std::pair<std::size_t, std::size_t>> next;  // the rim's sides a -> b, by a
  for (std::size_t t : triangles)
    for (std::size_t e = 0; e < 3; ++e)
      if (ix.rim_side(t, e, (e + 1) % 3))
        next.emplace_back(m.triangles[t][e], m.triangles[t][(e + 1) % 3]);
  std::sort(next.begin(), next.end());
  if (next.size() < 3) return f;
  for (std::size_t i = 1; i < next.size(); ++i)
    if (next[i].first == next[i - 1].first) return f;  // the rim meets itself
  std::vector<std::size_t> order;
  order.reserve(next.size());
  const std::size_t start = next[0].first;
  std::size_t v = start;
  for (std::size_t i = 0; i < next.size(); ++i) {
    if (i > 0 && v == start) return f;  // more than one loop
    order.push_back(v);
    const auto it =
        std::lower_bound(next.begin(), next.end(), std::pair<std::size_t, std::size_t>{v, 0});
    if (it == next.end() || it->first != v) return f;
    v = it->second;
  }
  if (v != start) return f;
  std::vector<Pt2> ccw(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    Pt2& c = ccw[i];
    c.p = project(ix.solid.vertices[order[i]], k);
    c.d = approx(c.p);
    c.g.on = to_grid(c.p[0], scale, c.g.x) && to_grid(c.p[1], scale, c.g.y);
  }
  // Convex: no two turns of opposite signs (a simple loop, as the rim of a mesh without
  // self-intersections is, then winds once).
  bool left = false, right = false;
  const std::size_t n = ccw.size();
  for (std::size_t i = 0; i < n && !(left && right); ++i) {
    const int turn = orient_sign(ccw[i], ccw[(i + 1) % n], ccw[(i + 2) % n]);
    left = left || turn > 0;
    right = right || turn < 0;
  }
  if (left == right) return f;  // both, or a loop with no turn
  if (right) std::reverse(ccw.begin(), ccw.end());
  f.ccw = std::move(ccw);
  f.convex = true;
  return f;
}

// The convex polygon f n g (Sutherland-Hodgman, f clipped by each side's line of g): its
// corners. Each working corner keeps the line its next side lies on (two points of f or
// g), so that every crossing is made from the two loops' own corners, never from earlier
// crossings; `made` holds the crossings.
std::vector<const Pt2*> clip_faces(const FaceLoop& f, const FaceLoop& g, const mpz_class& scale,
                                   std::deque<Pt2>& made) {
  struct Corner {
    const Pt2* at;
    const Pt2 *a, *b;  ///< the line of the side from this corner to the next
  };
  std::vector<Corner> poly, next;
  const std::size_t n = f.ccw.size(), m = g.ccw.size();
  poly.reserve(n + m);
  next.reserve(n + m);
  for (std::size_t i = 0; i < n; ++i) poly.push_back({&f.ccw[i], &f.ccw[i], &f.ccw[(i + 1) % n]});
  std::vector<int> side;
  for (std::size_t j = 0; j < m && !poly.empty(); ++j) {
    if ((j & 0x3f) == 0x3f) check_time_limit("deriving the contacts of two polyhedra");
    const Pt2 &c = g.ccw[j], &d = g.ccw[(j + 1) % m];
    side.resize(poly.size());
    bool inside = true;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      side[i] = orient_sign(c, d, *poly[i].at);
      inside = inside && side[i] >= 0;
    }
    if (inside) continue;
    next.clear();
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const std::size_t i1 = (i + 1) % poly.size();
      const Corner& p = poly[i];
      const int sp = side[i], sq = side[i1];
      if (sp > 0 || (sp == 0 && sq >= 0)) next.push_back(p);
      if (sp == 0 && sq < 0) next.push_back({p.at, &c, &d});  // on to the line, along it
      if ((sp > 0 && sq < 0) || (sp < 0 && sq > 0)) {
        made.push_back(crossing(c, d, *p.a, *p.b, scale));
        if (sp > 0)
          next.push_back({&made.back(), &c, &d});  // leaving: along the line
        else
          next.push_back({&made.back(), p.a, p.b});  // entering: along p's side
      }
    }
    poly.swap(next);
  }
  std::vector<const Pt2*> out;
  out.reserve(poly.size());
  for (const Corner& c : poly) out.push_back(c.at);
  return out;
}

// The planes of the triangles, numbered: a triangle's plane is its face's normal (exactly
// as given) with the offset of its first corner. plane_a[s]: the number of a's triangle s;
// for b's triangle t, same_b[t] is the number of a's plane (n, c) equal to t's, opposite_b[t]
// that of (-n, -c), or -1 when a has none.
struct Planes {
  std::vector<long> plane_a, same_b, opposite_b;
  std::size_t count = 0;  ///< a's planes
};

Planes number_planes(const Solid& a, const Solid& b) {
  using Key = std::array<Rational, 4>;
  std::map<Key, long> ids;
  Planes p;
  p.plane_a.resize(a.mesh.triangles.size());
  for (std::size_t s = 0; s < a.mesh.triangles.size(); ++s) {
    if ((s & 0xfff) == 0xfff) check_time_limit("deriving the contacts of two polyhedra");
    const Point3& n = a.normal(s);
    const Key key{n[0], n[1], n[2], dot(n, a.corner(s, 0))};
    p.plane_a[s] = ids.try_emplace(key, static_cast<long>(ids.size())).first->second;
  }
  p.same_b.assign(b.mesh.triangles.size(), -1);
  p.opposite_b.assign(b.mesh.triangles.size(), -1);
  for (std::size_t t = 0; t < b.mesh.triangles.size(); ++t) {
    if ((t & 0xfff) == 0xfff) check_time_limit("deriving the contacts of two polyhedra");
    const Point3& n = b.normal(t);
    Key key{n[0], n[1], n[2], dot(n, b.corner(t, 0))};
    if (const auto it = ids.find(key); it != ids.end()) p.same_b[t] = it->second;
    for (Rational& x : key) x = -x;
    if (const auto it = ids.find(key); it != ids.end()) p.opposite_b[t] = it->second;
  }
  p.count = ids.size();
  return p;
}

// Whether a side's line of one triangle has the other on it or beyond (orient <= 0 for its
// three corners): then their interiors are disjoint, and any patch has zero area. For two
// triangles of positive area the converse holds too (separating axes).
bool interiors_apart(const Flat& x, const Flat& y) {
  for (int side = 0; side < 2; ++side) {
    const Flat& p = side == 0 ? x : y;
    const Flat& q = side == 0 ? y : x;
    for (std::size_t e = 0; e < 3; ++e) {
      const std::size_t f = (e + 1) % 3;
      if (orient_sign(p.ccw[e], p.ccw[f], q.ccw[0]) <= 0 &&
          orient_sign(p.ccw[e], p.ccw[f], q.ccw[1]) <= 0 &&
          orient_sign(p.ccw[e], p.ccw[f], q.ccw[2]) <= 0)
        return true;
    }
  }
  return false;
}

void face_patches(const Indexed& ia, const Indexed& ib, const Pairs& tri_pairs, Collector& out,
                  const Labels& labels) {
  const Solid &a = ia.solid, &b = ib.solid;
  const Planes planes = number_planes(a, b);
  const std::vector<std::vector<std::size_t>> tris_a = face_triangles(a.mesh),
                                              tris_b = face_triangles(b.mesh);
  // The planes' common denominators, over the faces of both in coplanar pairs.
  std::vector<mpz_class> scale(planes.count, 1);
  {
    std::vector<bool> seen_a(a.mesh.triangles.size()), seen_b(b.mesh.triangles.size());
    const auto add = [&scale](const Solid& x, std::size_t t, long id) {
      const std::size_t k = drop_axis(x.normal(t));
      mpz_class& l = scale[static_cast<std::size_t>(id)];
      for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = 0; j < 3; ++j)
          if (j != k) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), x.corner(t, i)[j].get_den_mpz_t());
    };
    // Every triangle of a face in a coplanar pair, so that the faces' loops are on the grid.
    std::vector<bool> face_seen_a(a.mesh.face_normals.size()),
        face_seen_b(b.mesh.face_normals.size());
    const auto add_face = [&add](const Solid& x, const std::vector<std::size_t>& triangles,
                                 std::vector<bool>& seen, long id) {
      for (std::size_t u : triangles)
        if (!seen[u]) {
          add(x, u, id);
          seen[u] = true;
        }
    };
    std::size_t pre = 0;
    for (const auto& [s, t] : tri_pairs) {
      if ((++pre & 0xfff) == 0) check_time_limit("deriving the contacts of two polyhedra");
      const long id = planes.plane_a[s];
      if (id != planes.opposite_b[t] && id != planes.same_b[t]) continue;
      if (const std::size_t fa = a.mesh.face_of[s]; !face_seen_a[fa]) {
        face_seen_a[fa] = true;
        add_face(a, tris_a[fa], seen_a, id);
      }
      if (const std::size_t fb = b.mesh.face_of[t]; !face_seen_b[fb]) {
        face_seen_b[fb] = true;
        add_face(b, tris_b[fb], seen_b, id);
      }
    }
  }
  std::vector<Flat> flat_a(a.mesh.triangles.size()), flat_b(b.mesh.triangles.size());
  std::vector<FaceLoop> loops_a(tris_a.size()), loops_b(tris_b.size());
  std::set<std::pair<std::size_t, std::size_t>> faces_done;  // convex pairs clipped whole
  std::deque<Pt2> made;
  std::size_t step = 0;
  for (const auto& [s, t] : tri_pairs) {
    if ((++step & 0xff) == 0) check_time_limit("deriving the contacts of two polyhedra");
    const bool opposite = planes.plane_a[s] == planes.opposite_b[t];
    const bool same = planes.plane_a[s] == planes.same_b[t];
    if (!opposite && !same) continue;  // not on one plane with equal or opposite normals
    const Point3& na = a.normal(s);
    const std::size_t k = drop_axis(na);
    const mpz_class& grid = scale[static_cast<std::size_t>(planes.plane_a[s])];
    const Flat& mine = flat_of(ia, flat_a, s, k, grid);
    const Flat& theirs = flat_of(ib, flat_b, t, k, grid);
    // Most coplanar pairs meet in a point or a side at most (the fans of two round faces
    // all share their centre): a side's line with the other triangle on or beyond it proves
    // the patch has no area, without clipping.
    const std::size_t fa = a.mesh.face_of[s], fb = b.mesh.face_of[t];
    const bool whole = loop_of(ia, tris_a[fa], loops_a[fa], k, grid).convex &&
                       loop_of(ib, tris_b[fb], loops_b[fb], k, grid).convex;
    if (whole && faces_done.count({fa, fb}) > 0) continue;
    if (interiors_apart(mine, theirs)) continue;
    const Rational ca = dot(na, a.corner(s, 0));
    if (whole) {
      // The first pair of the two faces with a patch of positive area (where the pairs'
      // patches would place the group): the faces' patch, whole. Its corners are those of
      // the pairs' patches' hull (the rest lie on its sides or inside).
      const std::vector<PatchVertex> patch = clip_labeled(mine, theirs, grid);
      if (patch.size() < 3 || zero_area(patch)) continue;
      faces_done.insert({fa, fb});
      if (same)
        overlap(labels, "a face of each lies on the plane " + shown(na) + " . x = " + ca.get_str() +
                            " with both bodies on the same side");
      made.clear();
      const std::vector<const Pt2*> corners = clip_faces(loops_a[fa], loops_b[fb], grid, made);
      for (std::size_t i = 0; i < corners.size(); ++i) {
        const Point x = to_point(lift(corners[i]->point(), k, na, ca));
        if (i == 0) out.add_group(x, to_point(na));
        out.add_single(x, to_point(na), "patch-corner");
      }
      continue;
    }
    if (opposite && ia.inner(s) && ib.inner(t)) {
      // Both inside their faces: no patch corner of the hull, only the group's place, found
      // once.
      if (!out.has_group(to_point(na), ca)) out.add_group(to_point(a.corner(s, 0)), to_point(na));
      continue;
    }
    const std::vector<PatchVertex> patch = clip_labeled(mine, theirs, grid);
    if (patch.size() < 3 || zero_area(patch)) continue;
    if (same)
      overlap(labels, "a face of each lies on the plane " + shown(na) + " . x = " + ca.get_str() +
                          " with both bodies on the same side");
    // A point inside both faces (on no real edge of either) is inside the patches' union, so
    // no corner of its hull: only the others are written (the group keeps its place).
    const std::array<std::size_t, 3>&os = mine.order, &ot = theirs.order;
    const unsigned rim_s = mine.rim, rim_t = theirs.rim;
    const auto &corners_s = a.mesh.triangles[s], &corners_t = b.mesh.triangles[t];
    const auto on_rim = [&](const PatchVertex& v) {
      if ((v.s_sides & rim_s) || (v.t_sides & rim_t)) return true;
      if (std::popcount(v.s_sides) == 2 && ia.on_rim[corners_s[os[corner_of(v.s_sides)]]])
        return true;
      return std::popcount(v.t_sides) == 2 && ib.on_rim[corners_t[ot[corner_of(v.t_sides)]]];
    };
    bool first = true;
    for (const PatchVertex& v : patch) {
      if (!on_rim(v)) continue;
      const Point x = to_point(lift(v.at.point(), k, na, ca));
      if (first) out.add_group(x, to_point(na));
      first = false;
      out.add_single(x, to_point(na), "patch-corner");
    }
    if (first) out.add_group(to_point(lift(patch[0].at.point(), k, na, ca)), to_point(na));
  }
}

// Edge-face patches: an edge of one lying on a face of the other. `a_edges` of polyhedron
// `e` lie on faces of `f`; the normal is `sign` times the face's normal.
void edge_patches(const Indexed& ie, const Pairs& edge_tris, const Indexed& fi, int sign,
                  Collector& out) {
  const Solid& f = fi.solid;
  std::size_t step = 0;
  for (const auto& [ei, t] : edge_tris) {
    if ((++step & 0xff) == 0) check_time_limit("deriving the contacts of two polyhedra");
    const Edge& ed = ie.edges[ei];
    if (fi.side(t, ie, ed.a) != 0 || fi.side(t, ie, ed.b) != 0) continue;
    const Point3 &p = ie.solid.vertices[ed.a], &q = ie.solid.vertices[ed.b];
    const Point3& n = f.normal(t);
    const std::size_t k = drop_axis(n);
    Rational lo, hi;
    const Point2 p2 = project(p, k), q2 = project(q, k);
    std::array<std::size_t, 3> o{0, 1, 2};
    std::array<Point2, 3> tri{project(f.corner(t, 0), k), project(f.corner(t, 1), k),
                              project(f.corner(t, 2), k)};
    if (orientation(tri[0], tri[1], tri[2]) < 0) {
      std::swap(tri[1], tri[2]);
      std::swap(o[1], o[2]);
    }
    if (!clip_segment(p2, q2, tri, lo, hi)) continue;
    // Along the face's rim (a real edge of f) it is an edge-edge contact, which the
    // vertices at its ends give; only a segment through the face's interior is a patch. Its
    // middle strictly inside the triangle is on the face (no other face of a surface without
    // self-intersections holds it), on a side that is a real edge it is not (the triangle
    // across holds it too); else the point is located.
    const Rational mid = (lo + hi) / 2;
    const Point2 m2 = p2 + (q2 - p2) * mid;
    bool strictly_inside = true, on_real_edge = false;
    for (std::size_t e = 0; e < 3 && !on_real_edge; ++e) {
      const int side = orientation(tri[e], tri[(e + 1) % 3], m2);
      if (side > 0) continue;
      strictly_inside = false;
      on_real_edge = side == 0 && fi.rim_side(t, o[e], o[(e + 1) % 3]);
    }
    if (on_real_edge) continue;
    if (!strictly_inside && locate(f, p + (q - p) * mid).where != Local::Where::face) continue;
    const Point normal = to_point(sign > 0 ? n : -n);
    out.add_single(to_point(p + (q - p) * lo), normal, "patch-corner");
    out.add_single(to_point(p + (q - p) * hi), normal, "patch-corner");
  }
}

// An edge of `e` through the interior of a face of `f` (its ends strictly on either side of
// the face's plane, the crossing point inside the face): the interiors meet.
void check_piercing(const Indexed& ie, const Pairs& edge_tris, const Indexed& fi,
                    const std::string& whose, const Labels& labels) {
  const Solid& f = fi.solid;
  std::size_t step = 0;
  for (const auto& [ei, t] : edge_tris) {
    if ((++step & 0xff) == 0) check_time_limit("deriving the contacts of two polyhedra");
    const Edge& ed = ie.edges[ei];
    if (fi.side(t, ie, ed.a) * fi.side(t, ie, ed.b) >= 0) continue;  // not through the plane
    const Point3 &p = ie.solid.vertices[ed.a], &q = ie.solid.vertices[ed.b];
    const Point3& n = f.normal(t);
    const Rational c = dot(n, f.corner(t, 0));
    const Rational sp = dot(n, p) - c, sq = dot(n, q) - c;
    if (!(sgn(sp) * sgn(sq) < 0)) continue;
    const Point3 h = p + (q - p) * (sp / (sp - sq));
    const std::size_t k = drop_axis(n);
    const std::array<Point2, 3> tri = projected_ccw(f, t, k);
    const Point2 hq = project(h, k);
    if (orientation(tri[0], tri[1], hq) < 0 || orientation(tri[1], tri[2], hq) < 0 ||
        orientation(tri[2], tri[0], hq) < 0)
      continue;
    if (locate(f, h).where != Local::Where::face) continue;  // on an edge: edge-edge
    const Rational depth2 = std::min(sp * sp, sq * sq) / dot(n, n);
    overlap(labels, whose + " edge " + std::to_string(ed.a) + "-" + std::to_string(ed.b) +
                        " passes through a face at " + shown(h) + ", " + shown_distance(depth2) +
                        " deep");
  }
}

}  // namespace

void spatial_touch(const Polyhedron& pa, const Polyhedron& pb, Collector& out,
                   const Labels& labels) {
  const Indexed ia(pa), ib(pb);
  const Solid &a = ia.solid, &b = ib.solid;
  // The candidate pairs, in the order of the triangles, edges and vertices (the order the
  // contacts and the messages come in does not depend on the tree).
  Pairs tri_pairs, a_edge_tris, b_edge_tris, edge_pairs;
  ia.tree.pairs(ib.tree, [&](std::size_t s, std::size_t t) { tri_pairs.emplace_back(s, t); });
  sort_pairs(tri_pairs);
  std::size_t step = 0;
  for (const auto& [s, t] : tri_pairs) {
    if ((++step & 0xfff) == 0) check_time_limit("deriving the contacts of two polyhedra");
    for (std::size_t e : ia.owned[s])
      if (touch(ia.edge_box(e), ib.tree.box(t))) a_edge_tris.emplace_back(e, t);
    for (std::size_t e : ib.owned[t])
      if (touch(ib.edge_box(e), ia.tree.box(s))) b_edge_tris.emplace_back(e, s);
    for (std::size_t e : ia.owned[s]) {
      const Box be = ia.edge_box(e);
      for (std::size_t f : ib.owned[t])
        if (touch(be, ib.edge_box(f))) edge_pairs.emplace_back(e, f);
    }
  }
  sort_pairs(a_edge_tris);
  sort_pairs(b_edge_tris);
  sort_pairs(edge_pairs);
  std::vector<std::optional<Local>> a_on_b, b_on_a;
  check_vertices_outside(ia, ib, true, labels, a_on_b);
  check_vertices_outside(ib, ia, false, labels, b_on_a);
  check_piercing(ia, a_edge_tris, ib, labels.object + "'s", labels);
  check_piercing(ib, b_edge_tris, ia, labels.other + "'s", labels);
  face_patches(ia, ib, tri_pairs, out, labels);
  edge_patches(ia, a_edge_tris, ib, -1, out);
  edge_patches(ib, b_edge_tris, ia, +1, out);
  // Vertices on the other's boundary.
  for (std::size_t i : used_vertices(pa)) {
    if ((i & 0xff) == 0) check_time_limit("deriving the contacts of two polyhedra");
    if (!a_on_b[i]) continue;  // outside b's box
    const Point3& v = a.vertices[i];
    const Local& lb = *a_on_b[i];
    if (lb.on_boundary()) resolve(out, to_point(v), locate(a, v), lb, labels);
  }
  for (std::size_t i : used_vertices(pb)) {
    if ((i & 0xff) == 0) check_time_limit("deriving the contacts of two polyhedra");
    if (!b_on_a[i]) continue;  // outside a's box
    const Point3& v = b.vertices[i];
    const Local& la = *b_on_a[i];
    if (la.on_boundary()) resolve(out, to_point(v), la, locate(b, v), labels);
  }
  // Edges crossing at a point inside both.
  step = 0;
  for (const auto& [ei, fi] : edge_pairs) {
    if ((++step & 0xff) == 0) check_time_limit("deriving the contacts of two polyhedra");
    const Edge &e = ia.edges[ei], &f = ib.edges[fi];
    const Point3 &p = a.vertices[e.a], &q = a.vertices[e.b];
    const Point3 &r = b.vertices[f.a], &s = b.vertices[f.b];
    if (!coplanar(p, q, r, s)) continue;
    const Point3 u = q - p, w = s - r;
    const Point3 uw = cross(u, w);
    if (is_zero(uw)) continue;  // parallel: their ends are vertex contacts
    // p + t u = r + m w: t = ((r - p) x w) . (u x w) / |u x w|^2
    const Rational uu = dot(uw, uw);
    const Rational tt = dot(cross(r - p, w), uw) / uu;
    const Rational mm = dot(cross(r - p, u), uw) / uu;
    if (!(tt > 0 && tt < 1 && mm > 0 && mm < 1)) continue;
    const Point3 x = p + u * tt;
    resolve(out, to_point(x), locate(a, x), locate(b, x), labels);
  }
}

}  // namespace polycone::geometry::detail
