#include "self_intersection.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "bvh.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "solid.hpp"
#include "vec.hpp"

namespace polycone::geometry::detail {

namespace {

// e in the closed sector of the triangle's corner, between e1 and e2 (counter-clockwise
// about n, the angle below a half turn).
bool in_sector(const Point3& e, const Point3& e1, const Point3& e2, const Point3& n) {
  return sign_of_dot(cross(e1, e), n) >= 0 && sign_of_dot(cross(e, e2), n) >= 0;
}

// Closed segments [p, q] and [r, s] of the plane meet.
bool segments_meet(const Point2& p, const Point2& q, const Point2& r, const Point2& s) {
  const int d1 = orientation(p, q, r), d2 = orientation(p, q, s);
  const int d3 = orientation(r, s, p), d4 = orientation(r, s, q);
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  const auto on = [](const Point2& a, const Point2& b, const Point2& x) {
    return on_segment(x, a, b);
  };
  return (d1 == 0 && on(p, q, r)) || (d2 == 0 && on(p, q, s)) || (d3 == 0 && on(r, s, p)) ||
         (d4 == 0 && on(r, s, q));
}

// ---- A float filter: the sign of an orientation from the doubles nearest the exact
// coordinates, when the error bound proves it (each coordinate within 2u of its value, u =
// 2^-53; the bounds below hold with a margin for every rounding of the evaluation); 2 when it
// cannot tell, and the caller decides exactly.
constexpr double kU = 1.0 / 9007199254740992.0;  // 2^-53

using D3 = std::array<double, 3>;

int filtered_orient3(const D3& a, const D3& b, const D3& c, const D3& d) {
  double m = 0;
  for (const D3* p : {&a, &b, &c, &d})
    for (double x : *p) m = std::max(m, std::fabs(x));
  if (!(m < 1e100)) return 2;
  const double bx = b[0] - a[0], by = b[1] - a[1], bz = b[2] - a[2];
  const double cx = c[0] - a[0], cy = c[1] - a[1], cz = c[2] - a[2];
  const double dx = d[0] - a[0], dy = d[1] - a[1], dz = d[2] - a[2];
  const double det = bx * (cy * dz - cz * dy) - by * (cx * dz - cz * dx) + bz * (cx * dy - cy * dx);
  const double bound = 4096 * kU * m * m * m;
  if (det > bound) return 1;
  if (det < -bound) return -1;
  return 2;
}

int filtered_orient2(double px, double py, double qx, double qy, double rx, double ry) {
  const double m = std::max(
      {std::fabs(px), std::fabs(py), std::fabs(qx), std::fabs(qy), std::fabs(rx), std::fabs(ry)});
  if (!(m < 1e150)) return 2;
  const double det = (qx - px) * (ry - py) - (qy - py) * (rx - px);
  const double bound = 256 * kU * m * m;
  if (det > bound) return 1;
  if (det < -bound) return -1;
  return 2;
}

struct Fault {
  std::size_t s = 0, t = 0;
  std::string what;  ///< "intersect at (..)", ...
};

class Checker {
 public:
  Checker(const Polyhedron& p, const std::vector<GridPoint>* grid) : p_(p), s_(p), grid_(grid) {
    approx_.reserve(s_.vertices.size());
    for (const Point3& v : s_.vertices)
      approx_.push_back({v[0].get_d(), v[1].get_d(), v[2].get_d()});
    for (const Point3& n : s_.normals) axis_.push_back(drop_axis(n));
  }
  const Solid& solid() const { return s_; }

  // The fault of triangles s and t, if they meet beyond their common vertices and edges.
  std::optional<std::string> fault(std::size_t s, std::size_t t) const {
    const auto& ts = p_.triangles[s];
    const auto& tt = p_.triangles[t];
    std::size_t shared = 0, si = 0, ti = 0;
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j)
        if (ts[i] == tt[j]) ++shared, si = i, ti = j;
    if (shared == 3) return "lie on each other";
    if (shared == 2) {
      if (p_.face_of[s] == p_.face_of[t]) return std::nullopt;
      if (s_.normal(s) != -s_.normal(t)) return std::nullopt;  // the planes differ
      std::size_t a = ts[0], b = ts[1];
      for (std::size_t i = 0; i < 3; ++i)
        if (std::find(tt.begin(), tt.end(), ts[i]) == tt.end())
          a = ts[(i + 1) % 3], b = ts[(i + 2) % 3];
      return "fold onto each other along edge " + std::to_string(std::min(a, b)) + "-" +
             std::to_string(std::max(a, b));
    }
    // The float filter first: the corners of one (but the common one) strictly on one side
    // of the other's plane.
    const bool same_face = p_.face_of[s] == p_.face_of[t];
    if (!same_face && (one_side(s, t) || one_side(t, s))) return std::nullopt;
    if (shared == 0) {
      if (same_face && separated_in_plane(s, t)) return std::nullopt;
      return apart(s, t);
    }
    // one common vertex v: they meet beyond it when a direction from v is in both corners
    if (same_face) {
      const std::size_t k = axis_[p_.face_of[s]];
      const std::size_t v = ts[si];
      const std::size_t a1 = ts[(si + 1) % 3], b1 = ts[(si + 2) % 3];
      const std::size_t a2 = tt[(ti + 1) % 3], b2 = tt[(ti + 2) % 3];
      const int turn = orient2(v, a1, b1, k);  // both corners turn this way, one face
      const auto in = [&](std::size_t e, std::size_t e1, std::size_t e2) {
        return orient2(v, e1, e, k) * turn >= 0 && orient2(v, e, e2, k) * turn >= 0;
      };
      if (!(in(a2, a1, b1) || in(b2, a1, b1) || in(a1, a2, b2) || in(b1, a2, b2)))
        return std::nullopt;
      return "overlap at their common vertex " + std::to_string(v);
    }
    if (grid_) {
      if (!meet_at_vertex(ts[si], ts[(si + 1) % 3], ts[(si + 2) % 3], tt[(ti + 1) % 3],
                          tt[(ti + 2) % 3]))
        return std::nullopt;
      return "overlap at their common vertex " + std::to_string(ts[si]);
    }
    const Point3& v = s_.vertices[ts[si]];
    const Point3 e1 = s_.vertices[ts[(si + 1) % 3]] - v, e2 = s_.vertices[ts[(si + 2) % 3]] - v;
    const Point3 f1 = s_.vertices[tt[(ti + 1) % 3]] - v, f2 = s_.vertices[tt[(ti + 2) % 3]] - v;
    const Point3 &n = s_.normal(s), &m = s_.normal(t);
    const Point3 u = cross(n, m);
    bool meet = false;
    if (is_zero(u)) {  // one plane: the corners overlap iff a side of one is in the other
      meet = in_sector(f1, e1, e2, n) || in_sector(f2, e1, e2, n) || in_sector(e1, f1, f2, m) ||
             in_sector(e2, f1, f2, m);
    } else {  // their common line through v, either way
      meet = (in_sector(u, e1, e2, n) && in_sector(u, f1, f2, m)) ||
             (in_sector(-u, e1, e2, n) && in_sector(-u, f1, f2, m));
    }
    if (!meet) return std::nullopt;
    return "overlap at their common vertex " + std::to_string(ts[si]);
  }

 private:
  // The corners of t that are not corners of s lie strictly on one side of s's plane, as the
  // float filter proves.
  bool one_side(std::size_t s, std::size_t t) const {
    const auto& ts = p_.triangles[s];
    int side = 0;
    for (std::size_t q : p_.triangles[t]) {
      if (q == ts[0] || q == ts[1] || q == ts[2]) continue;
      const int o = filtered_orient3(approx_[ts[0]], approx_[ts[1]], approx_[ts[2]], approx_[q]);
      if (o == 2 || (side != 0 && o != side)) return false;
      side = o;
    }
    return side != 0;
  }

  // The difference of grid vertices b - a (below 2^37 in magnitude).
  std::array<Wide, 3> diff(std::size_t b, std::size_t a) const {
    const GridPoint &gb = (*grid_)[b], &ga = (*grid_)[a];
    return {Wide(gb[0] - ga[0]), Wide(gb[1] - ga[1]), Wide(gb[2] - ga[2])};
  }
  // Component k of x cross y (below 2^75).
  static Wide cross_at(const std::array<Wide, 3>& x, const std::array<Wide, 3>& y, std::size_t k) {
    const std::size_t i = (k + 1) % 3, j = (k + 2) % 3;
    return x[i] * y[j] - x[j] * y[i];
  }
  static int sign(Wide x) { return x > 0 ? 1 : x < 0 ? -1 : 0; }
  // The sign of x . (y cross z), exact (below 2^114).
  static int det_sign(const std::array<Wide, 3>& x, const std::array<Wide, 3>& y,
                      const std::array<Wide, 3>& z) {
    return sign(x[0] * cross_at(y, z, 0) + x[1] * cross_at(y, z, 1) + x[2] * cross_at(y, z, 2));
  }

  // fault()'s test for two triangles of different faces with one common vertex v, corners
  // (v, a1, b1) and (v, a2, b2), in integers. With e = a1 - v, e' = b1 - v, f = a2 - v,
  // f' = b2 - v and the normals n ~ e x e', m ~ f x f': when the planes differ (u = n x m
  // not zero), e x u . n = (e . m)|n|^2 since e . n = 0 (and likewise for the others), so the
  // sector tests along +-u are signs of e . m, e' . m, f . n and f' . n; in one plane, the
  // sector tests are signs of cross products' components along an axis where n is not zero.
  bool meet_at_vertex(std::size_t v, std::size_t a1, std::size_t b1, std::size_t a2,
                      std::size_t b2) const {
    const auto e1 = diff(a1, v), e2 = diff(b1, v), f1 = diff(a2, v), f2 = diff(b2, v);
    const int sf1 = det_sign(e1, e2, f1), sf2 = det_sign(e1, e2, f2);  // f . n
    if (sf1 != 0 || sf2 != 0) {  // the planes differ: their common line through v
      const int se1 = det_sign(f1, f2, e1), se2 = det_sign(f1, f2, e2);  // e . m
      return (se1 >= 0 && se2 <= 0 && sf1 <= 0 && sf2 >= 0) ||
             (se1 <= 0 && se2 >= 0 && sf1 >= 0 && sf2 <= 0);
    }
    std::size_t k = 0;  // an axis along which n is not zero
    while (cross_at(e1, e2, k) == 0) ++k;
    const int ns = sign(cross_at(e1, e2, k)), ms = sign(cross_at(f1, f2, k));
    const auto in = [k](const std::array<Wide, 3>& x, const std::array<Wide, 3>& x1,
                        const std::array<Wide, 3>& x2, int turn) {
      return sign(cross_at(x1, x, k)) * turn >= 0 && sign(cross_at(x, x2, k)) * turn >= 0;
    };
    return in(f1, e1, e2, ns) || in(f2, e1, e2, ns) || in(e1, f1, f2, ms) || in(e2, f1, f2, ms);
  }

  // The side of triangle s's plane that vertex q is on (the sign of n . q - offset), in
  // integers.
  int grid_side(std::size_t s, std::size_t q) const {
    const auto& a = p_.triangles[s];
    return det_sign(diff(a[1], a[0]), diff(a[2], a[0]), diff(q, a[0]));
  }

  // The sign of the orientation of the projected vertices (axis k dropped): filtered, else
  // exact.
  int orient2(std::size_t a, std::size_t b, std::size_t c, std::size_t k) const {
    const std::size_t i = k == 0 ? 1 : 0, j = k == 2 ? 1 : 2;
    const int f = filtered_orient2(approx_[a][i], approx_[a][j], approx_[b][i], approx_[b][j],
                                   approx_[c][i], approx_[c][j]);
    if (f != 2) return f;
    if (grid_) {  // exact in integers: differences below 2^37, products below 2^74
      const GridPoint &ga = (*grid_)[a], &gb = (*grid_)[b], &gc = (*grid_)[c];
      const Wide det =
          Wide(gb[i] - ga[i]) * (gc[j] - ga[j]) - Wide(gb[j] - ga[j]) * (gc[i] - ga[i]);
      return det > 0 ? 1 : det < 0 ? -1 : 0;
    }
    const Point3 &pa = s_.vertices[a], &pb = s_.vertices[b], &pc = s_.vertices[c];
    return sgn((pb[i] - pa[i]) * (pc[j] - pa[j]) - (pb[j] - pa[j]) * (pc[i] - pa[i]));
  }

  // Two triangles of one face with no common vertex: some side's line has the other's three
  // corners strictly outside (closed convex polygons are disjoint iff so).
  bool separated_in_plane(std::size_t s, std::size_t t) const {
    const std::size_t k = axis_[p_.face_of[s]];
    for (const auto& [x, y] : {std::pair{s, t}, std::pair{t, s}}) {
      const auto& a = p_.triangles[x];
      const auto& b = p_.triangles[y];
      const int turn = orient2(a[0], a[1], a[2], k);
      for (std::size_t e = 0; e < 3; ++e) {
        bool out = true;
        for (std::size_t q = 0; q < 3 && out; ++q)
          out = orient2(a[e], a[(e + 1) % 3], b[q], k) * turn < 0;
        if (out) return true;
      }
    }
    return false;
  }

  // Triangles without a common vertex: the closed triangles meet?
  std::optional<std::string> apart(std::size_t s, std::size_t t) const {
    const Point3& n = s_.normal(s);
    const Point3& m = s_.normal(t);
    if (grid_) {  // the signs in integers first: most pairs end there
      for (const auto& [x, y] : {std::pair{s, t}, std::pair{t, s}}) {
        int pos = 0, neg = 0;
        for (std::size_t q : p_.triangles[y]) {
          const int side = grid_side(x, q);
          pos += side > 0, neg += side < 0;
        }
        if (pos == 3 || neg == 3) return std::nullopt;
        if (pos == 0 && neg == 0) return coplanar(s, t);
      }
    }
    std::array<Rational, 3> dt, ds;  // t's corners against s's plane, s's against t's
    const Rational offset_s = offset(s), offset_t = offset(t);
    int pos = 0, neg = 0;
    for (std::size_t i = 0; i < 3; ++i) {
      dt[i] = dot(n, s_.corner(t, i)) - offset_s;
      pos += sgn(dt[i]) > 0, neg += sgn(dt[i]) < 0;
    }
    if (pos == 3 || neg == 3) return std::nullopt;
    if (pos == 0 && neg == 0) return coplanar(s, t);
    pos = neg = 0;
    for (std::size_t i = 0; i < 3; ++i) {
      ds[i] = dot(m, s_.corner(s, i)) - offset_t;
      pos += sgn(ds[i]) > 0, neg += sgn(ds[i]) < 0;
    }
    if (pos == 3 || neg == 3) return std::nullopt;
    // Both meet the common line of the planes (direction u) in a segment: their extents
    // along u overlap iff the triangles meet.
    const Point3 u = cross(n, m);
    const auto extent = [&](std::size_t tri, const std::array<Rational, 3>& d) {
      std::optional<std::pair<Rational, Point3>> lo, hi;
      const auto take = [&](const Point3& x) {
        const Rational a = dot(u, x);
        if (!lo || a < lo->first) lo = {a, x};
        if (!hi || a > hi->first) hi = {a, x};
      };
      for (std::size_t i = 0; i < 3; ++i) {
        const std::size_t j = (i + 1) % 3;
        const Point3 &x = s_.corner(tri, i), &y = s_.corner(tri, j);
        if (d[i] == 0) take(x);
        if (sgn(d[i]) * sgn(d[j]) < 0) take(x + (y - x) * (d[i] / (d[i] - d[j])));
      }
      return std::make_pair(*lo, *hi);
    };
    const auto [slo, shi] = extent(s, ds);
    const auto [tlo, thi] = extent(t, dt);
    if (shi.first < tlo.first || thi.first < slo.first) return std::nullopt;
    return "intersect at " + shown(slo.first < tlo.first ? tlo.second : slo.second);
  }

  std::optional<std::string> coplanar(std::size_t s, std::size_t t) const {
    const std::size_t k = drop_axis(s_.normal(s));
    std::array<Point3, 3> A{s_.corner(s, 0), s_.corner(s, 1), s_.corner(s, 2)};
    std::array<Point3, 3> B{s_.corner(t, 0), s_.corner(t, 1), s_.corner(t, 2)};
    std::array<Point2, 3> a, b;
    for (std::size_t i = 0; i < 3; ++i) {
      a[i] = project(A[i], k);
      b[i] = project(B[i], k);
    }
    if (orientation(a[0], a[1], a[2]) < 0) std::swap(a[1], a[2]), std::swap(A[1], A[2]);
    if (orientation(b[0], b[1], b[2]) < 0) std::swap(b[1], b[2]), std::swap(B[1], B[2]);
    for (std::size_t i = 0; i < 3; ++i) {
      if (in_closed_triangle(b[i], a[0], a[1], a[2])) return "intersect at " + shown(B[i]);
      if (in_closed_triangle(a[i], b[0], b[1], b[2])) return "intersect at " + shown(A[i]);
    }
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j)
        if (segments_meet(a[i], a[(i + 1) % 3], b[j], b[(j + 1) % 3]))
          return "overlap in the plane " + shown(s_.normal(s)) + " . x = " + offset(s).get_str();
    return std::nullopt;
  }

  // The offset of triangle t's plane: normal . x = offset.
  Rational offset(std::size_t t) const { return dot(s_.normal(t), s_.corner(t, 0)); }

  const Polyhedron& p_;
  Solid s_;
  const std::vector<GridPoint>* grid_;  ///< integer_grid(p.vertices), if any
  std::vector<D3> approx_;              ///< the vertices in doubles (nearest below in magnitude)
  std::vector<std::size_t> axis_;       ///< by face: drop_axis of its normal
};

}  // namespace

std::optional<std::vector<GridPoint>> integer_grid(const std::vector<Point>& vertices) {
  Integer d = 1;
  for (const Point& v : vertices)
    for (const Rational& x : v)
      if (!mpz_divisible_p(d.get_mpz_t(), x.get_den_mpz_t())) {
        mpz_lcm(d.get_mpz_t(), d.get_mpz_t(), x.get_den_mpz_t());
        if (mpz_sizeinbase(d.get_mpz_t(), 2) > 62) return std::nullopt;
      }
  std::vector<GridPoint> out(vertices.size());
  Integer q, z;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    if (vertices[i].size() != 3) return std::nullopt;
    for (std::size_t k = 0; k < 3; ++k) {
      const Rational& x = vertices[i][k];
      mpz_divexact(q.get_mpz_t(), d.get_mpz_t(), x.get_den_mpz_t());
      mpz_mul(z.get_mpz_t(), q.get_mpz_t(), x.get_num_mpz_t());
      if (mpz_sizeinbase(z.get_mpz_t(), 2) > 36) return std::nullopt;  // |z| >= 2^36 possible
      out[i][k] = mpz_get_si(z.get_mpz_t());
      if (out[i][k] >= kGridLimit || out[i][k] <= -kGridLimit) return std::nullopt;
    }
  }
  return out;
}

void check_self_intersections(const Polyhedron& p, const std::string& where) {
  const std::optional<std::vector<GridPoint>> grid = integer_grid(p.vertices);
  check_self_intersections(p, where, grid ? &*grid : nullptr);
}

void check_self_intersections(const Polyhedron& p, const std::string& where,
                              const std::vector<GridPoint>* grid) {
  const Checker check(p, grid);
  const Bvh tree(triangle_boxes(check.solid(), vertex_boxes(check.solid())));
  std::optional<Fault> first;
  std::size_t step = 0;
  tree.self_pairs([&](std::size_t s, std::size_t t) {
    if ((++step & 0xff) == 0) check_time_limit("checking a polyhedron for self-intersections");
    if (s > t) std::swap(s, t);
    if (first && std::make_pair(s, t) > std::make_pair(first->s, first->t)) return;
    if (auto what = check.fault(s, t)) first = Fault{s, t, std::move(*what)};
  });
  if (!first) return;
  throw InputError(where + ": faces " + std::to_string(p.source_face[first->s]) + " and " +
                   std::to_string(p.source_face[first->t]) + " " + first->what +
                   ": the surface intersects itself");
}

}  // namespace polycone::geometry::detail
