#pragma once
// Test-only oracles for assemblies, written apart from the library's way (which spans the
// cone of the Minkowski differences):
// - sweep_hits(): does convex P, translated by t v for some t >= 0, meet the interior of
//   convex Q? By the separating axis theorem: the interiors of two convex bodies are disjoint
//   iff some axis separates their projections (planar: the edge normals; spatial: the face
//   normals and the cross products of edge directions). Along an axis n, P + t v projects
//   to [pmin + t s, pmax + t s] with s = n . v, so the overlap on every axis is an open
//   interval of t, intersected exactly.
// - random_tiling(): a box cut by random lines into convex pieces that touch along edges.
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <random>
#include <string>
#include <variant>
#include <vector>

#include "polycone/assembly/assembly.hpp"
#include "polycone/geometry/polygon.hpp"
#include "polycone/geometry/polyhedron.hpp"

namespace polycone::testing_assembly {

using geometry::Point;

inline Rational dotq(const Point& a, const Point& b) {
  Rational s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

inline Point minus(const Point& a, const Point& b) {
  Point r(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) r[i] = a[i] - b[i];
  return r;
}

inline Point crossq(const Point& a, const Point& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

/// A convex body as its vertices and the candidate separating axes of its own.
struct Convex {
  std::vector<Point> vertices;
  std::vector<Point> edges;  ///< edge directions (spatial, each once), or edge vectors (planar)
  std::vector<Point> faces;  ///< face normals (spatial, each once), edge normals (planar)
};

inline Convex convex_polygon(const std::vector<Point>& v) {
  Convex c;
  c.vertices = v;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Point e = minus(v[(i + 1) % v.size()], v[i]);
    c.edges.push_back(e);
    c.faces.push_back({e[1], -e[0]});
  }
  return c;
}

// The direction of v up to sign and scale, for dropping repeated axes.
inline Vector axis_key(const Point& v) {
  Vector w = primitive_integer_vector(v);
  const auto first = std::find_if(w.begin(), w.end(), [](const Integer& x) { return x != 0; });
  if (first != w.end() && *first < 0)
    for (Integer& x : w) x = -x;
  return w;
}

inline void add_axis(std::vector<Point>& axes, std::vector<Vector>& keys, const Point& v) {
  const Vector k = axis_key(v);
  if (std::find(keys.begin(), keys.end(), k) != keys.end()) return;
  keys.push_back(k);
  axes.push_back(v);
}

inline Convex convex_polyhedron(const geometry::Polyhedron& p) {
  Convex c;
  std::vector<Vector> face_keys, edge_keys;
  for (std::size_t i : geometry::used_vertices(p)) c.vertices.push_back(p.vertices[i]);
  for (const auto& t : p.triangles) {
    const Point& a = p.vertices[t[0]];
    const Point& b = p.vertices[t[1]];
    const Point& d = p.vertices[t[2]];
    add_axis(c.faces, face_keys, crossq(minus(b, a), minus(d, a)));
    add_axis(c.edges, edge_keys, minus(b, a));
    add_axis(c.edges, edge_keys, minus(d, b));
    add_axis(c.edges, edge_keys, minus(a, d));
  }
  return c;
}

/// Does P + t v meet the interior of Q for some t >= 0?
inline bool sweep_hits(const Convex& p, const Convex& q, const Point& v) {
  std::vector<Point> axes = p.faces;
  axes.insert(axes.end(), q.faces.begin(), q.faces.end());
  if (v.size() == 3)
    for (const Point& e : p.edges)
      for (const Point& f : q.edges) {
        const Point n = crossq(e, f);
        if (n[0] != 0 || n[1] != 0 || n[2] != 0) axes.push_back(n);
      }
  Rational lo = 0;             // t >= 0 (an overlap at rest counts), and t > every a
  std::optional<Rational> hi;  // t < every b; none: +infinity
  for (const Point& n : axes) {
    Rational pmin = dotq(n, p.vertices[0]), pmax = pmin, qmin = dotq(n, q.vertices[0]), qmax = qmin;
    for (const Point& x : p.vertices) {
      const Rational d = dotq(n, x);
      pmin = std::min(pmin, d);
      pmax = std::max(pmax, d);
    }
    for (const Point& x : q.vertices) {
      const Rational d = dotq(n, x);
      qmin = std::min(qmin, d);
      qmax = std::max(qmax, d);
    }
    const Rational s = dotq(n, v);
    // Need pmax + t s > qmin and pmin + t s < qmax.
    if (s == 0) {
      if (!(pmax > qmin && pmin < qmax)) return false;
      continue;
    }
    Rational a = (qmin - pmax) / s, b = (qmax - pmin) / s;  // s > 0: a < t < b
    if (s < 0) std::swap(a, b);                             // s < 0: the same, swapped
    lo = std::max(lo, a);
    if (!hi || b < *hi) hi = b;
  }
  // Some t with lo <= t (or lo < t) and t < hi: the same condition, lo < hi.
  return !hi || lo < *hi;
}

/// The convex pieces of a part, for the oracle: each polygon's triangles, each polyhedron
/// whole (so a nonconvex polyhedron must be given to the oracle as convex `shapes`).
inline std::vector<Convex> pieces_of(const assembly::Part& part) {
  std::vector<Convex> out;
  for (const geometry::Shape& s : part.shapes) {
    if (const auto* poly = std::get_if<geometry::Polygon>(&s.body)) {
      for (const auto& t : geometry::triangulate(*poly))
        out.push_back(
            convex_polygon({poly->vertices[t[0]], poly->vertices[t[1]], poly->vertices[t[2]]}));
    } else {
      out.push_back(convex_polyhedron(std::get<geometry::Polyhedron>(s.body)));
    }
  }
  return out;
}

/// Part `mover` translated along v to infinity meets the interior of part `other`.
inline bool part_sweep_hits(const assembly::Assembly& a, std::size_t mover, std::size_t other,
                            const Vector& v) {
  Point d;
  for (const Integer& x : v) d.emplace_back(x);
  for (const Convex& p : pieces_of(a.parts[mover]))
    for (const Convex& q : pieces_of(a.parts[other]))
      if (sweep_hits(p, q, d)) return true;
  return false;
}

/// Boxes of a 3 x 3 x 2 grid of unit cells, some cells merged along x, some left empty: they
/// touch along faces, edges and corners.
inline assembly::Assembly random_boxes(std::mt19937& rng) {
  assembly::Assembly a;
  a.space = Space::spatial;
  std::bernoulli_distribution keep(0.7), wide(0.3);
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 3; ++x) {
        if (!keep(rng)) continue;
        const int x1 = (x < 2 && wide(rng)) ? x + 2 : x + 1;
        assembly::Part p;
        p.name = "b" + std::to_string(a.parts.size());
        p.shapes.push_back({p.name, geometry::box_polyhedron(
                                        {Rational(x), Rational(y), Rational(z)},
                                        {Rational(x1), Rational(y + 1), Rational(z + 1)}, p.name)});
        a.parts.push_back(std::move(p));
        if (x1 == x + 2) ++x;
      }
  return a;
}

/// A convex prism over the counter-clockwise polygon `base` (x, y), from z0 to z1.
inline geometry::Polyhedron prism(const std::vector<Point>& base, const Rational& z0,
                                  const Rational& z1, const std::string& where) {
  std::vector<Point> v;
  const std::size_t m = base.size();
  for (const Rational& z : {z0, z1})
    for (const Point& b : base) v.push_back({b[0], b[1], z});
  std::vector<std::vector<std::size_t>> faces;
  std::vector<std::size_t> bottom, top;
  for (std::size_t i = 0; i < m; ++i) {
    bottom.push_back(m - 1 - i);
    top.push_back(m + i);
    const std::size_t j = (i + 1) % m;
    faces.push_back({i, j, m + j, m + i});
  }
  faces.push_back(bottom);
  faces.push_back(top);
  return geometry::make_polyhedron(v, faces, where);
}

/// n points on the circle of radius 1 about the origin, counter-clockwise, at angles near
/// -pi + (k + 1/2) 2 pi / n: the rational points ((1 - t^2) / (1 + t^2), 2 t / (1 + t^2))
/// for t near tan(angle / 2) (so the polygon is strictly convex, exactly).
inline std::vector<Point> round_polygon(int n) {
  std::vector<Point> out;
  const double pi = 3.14159265358979323846;
  for (int k = 0; k < n; ++k) {
    const double angle = -pi + (k + 0.5) * 2 * pi / n;
    Rational t(static_cast<long>(std::lround(std::tan(angle / 2) * 1000)), 1000);
    t.canonicalize();
    const Rational t2 = t * t;
    const Rational x = (1 - t2) / (1 + t2), y = 2 * t / (1 + t2);
    out.push_back({x, y});
  }
  return out;
}

/// A round peg (the prism over round_polygon(n), z from `peg_low` to 2) in a hole of the
/// same polygon through a block [-2, 2]^2 x [0, 1], fixed, given as convex pieces: for each
/// edge of the hole, the prism over the region between the edge and the block's side along
/// the rays from the axis through its ends (a corner of the square included), and, for a
/// blind hole, a slab [-2, 2]^2 x [-1, 0] under it. The peg's side touches every piece of
/// the ring along a face, its bottom the slab (blind) or nothing (through, peg_low = 0).
inline assembly::Assembly round_peg(int n, bool blind) {
  const std::vector<Point> hole = round_polygon(n);
  assembly::Assembly a;
  a.space = Space::spatial;
  assembly::Part block;
  block.name = "block";
  block.fixed = true;
  if (blind)
    block.shapes.push_back(
        {"slab", geometry::box_polyhedron({Rational(-2), Rational(-2), Rational(-1)},
                                          {Rational(2), Rational(2), Rational(0)}, "slab")});
  // The point where the ray from the origin through p leaves the square [-2, 2]^2.
  const auto out_to_square = [](const Point& p) {
    const Rational ax = abs(p[0]), ay = abs(p[1]);
    const Rational m = ax < ay ? ay : ax;
    return Point{p[0] * 2 / m, p[1] * 2 / m};
  };
  const std::vector<Point> corners{{Rational(2), Rational(2)},
                                   {Rational(-2), Rational(2)},
                                   {Rational(-2), Rational(-2)},
                                   {Rational(2), Rational(-2)}};
  const auto cross = [](const Point& u, const Point& w) -> Rational {
    return u[0] * w[1] - u[1] * w[0];
  };
  for (int k = 0; k < n; ++k) {
    const Point& p = hole[k];
    const Point& q = hole[(k + 1) % n];
    std::vector<Point> region{p, out_to_square(p)};
    for (const Point& c : corners)
      if (cross(p, c) > 0 && cross(c, q) > 0) region.push_back(c);
    region.push_back(out_to_square(q));
    region.push_back(q);
    const std::string name = "ring " + std::to_string(k);
    block.shapes.push_back({name, prism(region, Rational(0), Rational(1), name)});
  }
  assembly::Part peg;
  peg.name = "peg";
  peg.shapes.push_back({"peg", prism(hole, Rational(blind ? 0 : -1), Rational(2), "peg")});
  a.parts = {block, peg};
  return a;
}

/// A box [0, 12] x [0, 8] cut by `lines` random lines into convex polygons, which tile it:
/// neighbours touch along edges. Each line goes through a random lattice point with a random
/// small integer direction.
inline assembly::Assembly random_tiling(std::mt19937& rng, int lines) {
  std::uniform_int_distribution<int> px(1, 11), py(1, 7), dir(-4, 4);
  std::vector<std::vector<Point>> pieces{{{Rational(0), Rational(0)},
                                          {Rational(12), Rational(0)},
                                          {Rational(12), Rational(8)},
                                          {Rational(0), Rational(8)}}};
  for (int k = 0; k < lines; ++k) {
    const int x0 = px(rng);
    const int y0 = py(rng);
    int dx = dir(rng);
    const int dy = dir(rng);
    if (dx == 0 && dy == 0) dx = 1;
    // The line's normal n = (-dy, dx), offset c = n . (x0, y0): split by n . x <= c.
    const Point n{Rational(-dy), Rational(dx)};
    const Rational c = n[0] * x0 + n[1] * y0;
    std::vector<std::vector<Point>> next;
    for (const auto& poly : pieces) {
      std::vector<Point> below, above;
      for (std::size_t i = 0; i < poly.size(); ++i) {
        const Point& p = poly[i];
        const Point& q = poly[(i + 1) % poly.size()];
        const Rational sp = dotq(n, p) - c, sq = dotq(n, q) - c;
        if (sp <= 0) below.push_back(p);
        if (sp >= 0) above.push_back(p);
        if ((sp < 0 && sq > 0) || (sp > 0 && sq < 0)) {
          const Rational t = sp / (sp - sq);
          const Point x{p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])};
          below.push_back(x);
          above.push_back(x);
        }
      }
      for (auto* part : {&below, &above})
        if (part->size() >= 3 && geometry::twice_signed_area(*part) != 0) next.push_back(*part);
    }
    pieces = std::move(next);
  }
  assembly::Assembly a;
  a.space = Space::planar;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    assembly::Part part;
    part.name = "p" + std::to_string(i);
    part.shapes.push_back({part.name, geometry::make_polygon(pieces[i], part.name)});
    a.parts.push_back(std::move(part));
  }
  return a;
}

}  // namespace polycone::testing_assembly
