#pragma once
// Closed meshes with known volumes for the convex decomposition's tests and benchmark
// (tests/geometry/test_convex_pieces.cpp, bench/decomposition): boxes with round blind and
// through holes, prisms over simple polygons (L, U, a staircase, a filleted bracket), star-
// shaped and noisy spheres; every coordinate an exact rational.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <stdexcept>
#include <vector>

#include "polycone/geometry/kernel.hpp"
#include "polycone/geometry/polygon.hpp"
#include "polycone/geometry/polyhedron.hpp"
#include "polycone/geometry/shape.hpp"

namespace polycone::geometry::families {

using kernel::Point2;
using kernel::Point3;
using Faces = std::vector<std::vector<std::size_t>>;

struct Mesh {
  std::vector<Point> v;
  Faces f;
};

// A canonical rational a / b.
inline Rational Q(long a, long b) {
  Rational r(a, b);
  r.canonicalize();
  return r;
}

inline Point R3(const Rational& x, const Rational& y, const Rational& z) { return {x, y, z}; }

// A rational point near (cos t, sin t) * r, on a grid of 1/10^6.
inline Point2 circle_point(double t, double r) {
  return {Q(std::lround(r * std::cos(t) * 1e6), 1000000),
          Q(std::lround(r * std::sin(t) * 1e6), 1000000)};
}

// Twice the signed area of a polygon (shoelace).
inline Rational twice_area(const std::vector<Point2>& p) {
  Rational a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) a += cross2(p[i], p[(i + 1) % p.size()]);
  return a;
}

// The prism over a simple counter-clockwise polygon, z in [z0, z1]; the caps triangulated
// (ear clipping) unless `whole_caps`, when each cap is one (maybe non-convex) face.
inline Mesh prism(const std::vector<Point2>& poly, const Rational& z0, const Rational& z1,
                  bool whole_caps = false, std::size_t layers = 1) {
  Mesh m;
  const std::size_t n = poly.size();
  for (const Point2& p : poly) m.v.push_back(R3(p[0], p[1], z0));
  for (const Point2& p : poly) m.v.push_back(R3(p[0], p[1], z1));
  const std::size_t mid = m.v.size();
  for (std::size_t l = 1; l < layers; ++l)
    for (const Point2& p : poly)
      m.v.push_back(
          R3(p[0], p[1], z0 + (z1 - z0) * Q(static_cast<long>(l), static_cast<long>(layers))));
  auto ring = [&](std::size_t l) { return l == 0 ? 0 : l == layers ? n : mid + (l - 1) * n; };
  for (std::size_t l = 0; l < layers; ++l)
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = (i + 1) % n, a = ring(l), b = ring(l + 1);
      m.f.push_back({a + i, a + j, b + j, b + i});
    }
  if (whole_caps) {
    std::vector<std::size_t> bottom, top;
    for (std::size_t i = 0; i < n; ++i) {
      bottom.push_back(n - 1 - i);
      top.push_back(n + i);
    }
    m.f.push_back(bottom);
    m.f.push_back(top);
    return m;
  }
  Polygon pg;
  for (const Point2& p : poly) pg.vertices.push_back({p[0], p[1]});
  for (const auto& t : triangulate(pg)) {
    m.f.push_back({t[2], t[1], t[0]});
    m.f.push_back({n + t[0], n + t[1], n + t[2]});
  }
  return m;
}

// The box [-2, 2]^2 x [0, 2] with a hole through its top, the n-gon of radius 1 about the
// z axis, down to z = bottom (0: a through hole). The top (and, for a through hole, the
// bottom) is triangulated between the hole and the square by a zipper in angle.
inline Mesh holed_box(std::size_t n, const Rational& bottom, std::vector<Point2>* hole = nullptr,
                      std::size_t layers = 1) {
  const double pi = std::acos(-1.0);
  std::vector<Point2> in;
  for (std::size_t i = 0; i < n; ++i) in.push_back(circle_point(2 * pi * (i + 0.5) / n, 1));
  if (hole) *hole = in;
  // The outer ring: the square's corners and the hole's points pushed out radially.
  struct Out {
    double angle;
    Point2 p;
  };
  std::vector<Out> out;
  for (const Point2& p : in) {
    const Rational m = std::max(abs(p[0]), abs(p[1]));
    out.push_back({std::atan2(p[1].get_d(), p[0].get_d()), p * (Rational(2) / m)});
  }
  for (int sx : {-1, 1})
    for (int sy : {-1, 1}) out.push_back({std::atan2(sy, sx), Point2{2 * sx, 2 * sy}});
  std::sort(out.begin(), out.end(), [](const Out& a, const Out& b) { return a.angle < b.angle; });
  std::vector<double> in_angle;
  for (const Point2& p : in) in_angle.push_back(std::atan2(p[1].get_d(), p[0].get_d()));
  Mesh m;
  const Rational top = 2;
  const bool through = bottom == 0;
  // vertices: inner top ring, inner bottom ring, outer top ring, outer bottom ring
  for (const Point2& p : in) m.v.push_back(R3(p[0], p[1], top));
  for (const Point2& p : in) m.v.push_back(R3(p[0], p[1], bottom));
  const std::size_t o = m.v.size(), k = out.size();
  for (const Out& q : out) m.v.push_back(R3(q.p[0], q.p[1], top));
  for (const Out& q : out) m.v.push_back(R3(q.p[0], q.p[1], 0));
  // the walls in `layers` bands: ring l of the hole (outer wall) from the top (l = 0) to
  // the bottom (l = layers), the intermediate rings after the others
  const std::size_t mid = m.v.size();
  for (std::size_t l = 1; l < layers; ++l)
    for (const Point2& p : in)
      m.v.push_back(R3(p[0], p[1],
                       top - (top - bottom) * Q(static_cast<long>(l), static_cast<long>(layers))));
  const std::size_t mid_out = m.v.size();
  for (std::size_t l = 1; l < layers; ++l)
    for (const Out& q : out)
      m.v.push_back(
          R3(q.p[0], q.p[1], top - top * Q(static_cast<long>(l), static_cast<long>(layers))));
  auto ring_in = [&](std::size_t l) { return l == 0 ? 0 : l == layers ? n : mid + (l - 1) * n; };
  auto ring_out = [&](std::size_t l) {
    return l == 0 ? o : l == layers ? o + k : mid_out + (l - 1) * k;
  };
  for (std::size_t l = 0; l < layers; ++l) {
    const std::size_t a = ring_in(l), b = ring_in(l + 1), c = ring_out(l), d = ring_out(l + 1);
    // the hole's wall, facing the axis (outward of the solid)
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = (i + 1) % n;
      m.f.push_back({a + i, a + j, b + j, b + i});
    }
    // the outer wall
    for (std::size_t i = 0; i < k; ++i) {
      const std::size_t j = (i + 1) % k;
      m.f.push_back({c + i, d + i, d + j, c + j});
    }
  }
  // the annulus between the rings, counter-clockwise seen from above, at height `inner`
  // offset a (top: 0, bottom: n) and outer offset b; flipped for the bottom
  auto annulus = [&](std::size_t a, std::size_t b, bool up) {
    // start at the first inner point after the first outer angle
    std::size_t i = 0, j = 0, done_i = 0, done_j = 0;
    auto angle_in = [&](std::size_t c) {  // unwrapped past out[0]
      double t = in_angle[c];
      while (t < out[0].angle) t += 2 * pi;
      return t;
    };
    for (std::size_t c = 0; c < n; ++c)
      if (angle_in(c) < angle_in(i)) i = c;
    auto angle_out = [&](std::size_t c) { return out[c].angle; };
    std::size_t start_i = i;
    // triangle (inner i, outer j, outer j+1) or (inner i, outer j, inner i+1)
    while (done_i < n || done_j < k) {
      const std::size_t ni = (i + 1) % n, nj = (j + 1) % k;
      const double ai = done_i < n ? angle_in(ni) + (ni == start_i ? 2 * pi : 0) : 1e300;
      const double aj = done_j < k ? (nj == 0 ? angle_out(0) + 2 * pi : angle_out(nj)) : 1e300;
      std::vector<std::size_t> t;
      if (aj <= ai) {
        t = {a + i, b + j, b + nj};
        j = nj;
        ++done_j;
      } else {
        t = {a + i, b + j, a + ni};
        i = ni;
        ++done_i;
      }
      // (inner, outer, next) turns counter-clockwise seen from above
      if (!up) std::reverse(t.begin(), t.end());
      m.f.push_back(t);
    }
  };
  annulus(0, o, true);
  if (through) {
    annulus(n, o + k, false);
  } else {
    // the hole's floor at z = bottom, facing up; the box's bottom square, facing down
    Polygon pg;
    for (const Point2& p : in) pg.vertices.push_back({p[0], p[1]});
    for (const auto& t : triangulate(pg)) m.f.push_back({n + t[0], n + t[1], n + t[2]});
    // the square with the ring's points on its sides, by ear clipping (no triangle
    // degenerate)
    Polygon sq;
    for (std::size_t i = 0; i < k; ++i) sq.vertices.push_back({out[i].p[0], out[i].p[1]});
    for (const auto& t : triangulate(sq)) m.f.push_back({o + k + t[2], o + k + t[1], o + k + t[0]});
  }
  return m;
}

inline Polyhedron build(const Mesh& m) { return make_polyhedron(m.v, m.f, "mesh"); }

// A rational rotation: the unit quaternion (a, b, c, d) / |q| gives a rational matrix.
inline Mesh rotated(const Mesh& m, long a, long b, long c, long d) {
  const Rational q = a * a + b * b + c * c + d * d;
  const Rational r[3][3] = {
      {a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c)},
      {2 * (b * c + a * d), a * a - b * b + c * c - d * d, 2 * (c * d - a * b)},
      {2 * (b * d - a * c), 2 * (c * d + a * b), a * a - b * b - c * c + d * d}};
  Mesh out = m;
  for (Point& x : out.v) {
    Point y(3);
    for (std::size_t i = 0; i < 3; ++i)
      y[i] = (r[i][0] * x[0] + r[i][1] * x[1] + r[i][2] * x[2]) / q;
    x = y;
  }
  return out;
}

// A star-shaped mesh: a latitude-longitude sphere whose vertex k is at radius r_k.
inline Mesh star(std::size_t rings, std::size_t segments, const std::vector<Rational>& radius) {
  const double pi = std::acos(-1.0);
  Mesh m;
  std::vector<Point3> dir;
  dir.push_back({0, 0, -1});
  for (std::size_t i = 1; i < rings; ++i) {
    const double phi = -pi / 2 + pi * static_cast<double>(i) / static_cast<double>(rings);
    for (std::size_t j = 0; j < segments; ++j) {
      const Point2 c = circle_point(2 * pi * static_cast<double>(j) / static_cast<double>(segments),
                                    std::cos(phi));
      dir.push_back({c[0], c[1], Q(std::lround(std::sin(phi) * 1e6), 1000000)});
    }
  }
  dir.push_back({0, 0, 1});
  for (std::size_t i = 0; i < dir.size(); ++i) {
    const Point3 x = dir[i] * radius[i % radius.size()];
    m.v.push_back(kernel::to_point(x));
  }
  auto at = [&](std::size_t i, std::size_t j) { return 1 + (i - 1) * segments + j % segments; };
  const std::size_t top = dir.size() - 1;
  for (std::size_t j = 0; j < segments; ++j) m.f.push_back({0, at(1, j + 1), at(1, j)});
  for (std::size_t i = 1; i + 1 < rings; ++i)
    for (std::size_t j = 0; j < segments; ++j) {
      m.f.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      m.f.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    }
  for (std::size_t j = 0; j < segments; ++j)
    m.f.push_back({top, at(rings - 1, j), at(rings - 1, j + 1)});
  // every triangle seen counter-clockwise from the centre: then any positive radii give a
  // simple closed surface, star-shaped about the origin
  for (const auto& f : m.f)
    if (dot(dir[f[0]], cross(dir[f[1]], dir[f[2]])) <= 0)
      throw std::logic_error("star: a triangle not seen counter-clockwise from the centre");
  return m;
}

inline std::vector<Rational> random_radii(std::size_t n, long lo, long hi, long den,
                                          unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<long> u(lo, hi);
  std::vector<Rational> r;
  for (std::size_t i = 0; i < n; ++i) r.push_back(Q(u(rng), den));
  return r;
}

inline std::vector<Point2> L_polygon() { return {{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {0, 3}}; }
inline std::vector<Point2> U_polygon() {
  return {{0, 0}, {5, 0}, {5, 4}, {4, 4}, {4, 1}, {1, 1}, {1, 4}, {0, 4}};
}

// An L bracket's profile, its inner corner filleted by a concave quarter circle of
// `fillet` segments (radius 1/2) and its outer corner by a convex one (radius 1).
inline std::vector<Point2> bracket_polygon(std::size_t fillet) {
  const double pi = std::acos(-1.0);
  std::vector<Point2> p;
  for (std::size_t i = 0; i <= fillet; ++i) {  // the outer corner about (1, 1): (0, 1) to (1, 0)
    const double t = pi + pi / 2 * static_cast<double>(i) / static_cast<double>(fillet);
    const Point2 c = circle_point(t, 1);
    p.push_back({c[0] + 1, c[1] + 1});
  }
  p.push_back({6, 0});
  p.push_back({6, 1});
  for (std::size_t i = 0; i <= fillet; ++i) {  // the inner corner about (3/2, 3/2)
    const double t = 3 * pi / 2 - pi / 2 * static_cast<double>(i) / static_cast<double>(fillet);
    const Point2 c = circle_point(t, 0.5);
    p.push_back({c[0] + Q(3, 2), c[1] + Q(3, 2)});
  }
  p.push_back({1, 6});
  p.push_back({0, 6});
  return p;
}

inline std::vector<Point2> staircase(std::size_t steps) {
  std::vector<Point2> p{{0, 0}, {static_cast<long>(steps), 0}};
  for (std::size_t i = steps; i > 0; --i) {
    p.push_back({static_cast<long>(i), static_cast<long>(steps - i + 1)});
    p.push_back({static_cast<long>(i - 1), static_cast<long>(steps - i + 1)});
  }
  p.pop_back();
  p.push_back({0, static_cast<long>(steps)});
  return p;
}

}  // namespace polycone::geometry::families
