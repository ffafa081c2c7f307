// The contacts of two closed polyhedral surfaces whose interiors do not meet (touch.hpp).
#include <algorithm>
#include <map>

#include "polycone/core/errors.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/geometry/polyhedron.hpp"
#include "touch.hpp"
#include "vec.hpp"

namespace polycone::geometry::detail {

namespace {

struct Edge {
  std::size_t a, b;
};

// The edges between two different faces (not the diagonals inside a merged face).
std::vector<Edge> real_edges(const Polyhedron& p) {
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> run;
  for (std::size_t t = 0; t < p.triangles.size(); ++t) {
    if ((t & 0xfff) == 0) check_time_limit("deriving the contacts of two polyhedra");
    for (std::size_t e = 0; e < 3; ++e) run[{p.triangles[t][e], p.triangles[t][(e + 1) % 3]}] = t;
  }
  std::vector<Edge> out;
  std::size_t step = 0;
  for (const auto& [ab, t] : run) {
    if ((++step & 0xfff) == 0) check_time_limit("deriving the contacts of two polyhedra");
    if (ab.first > ab.second) continue;
    const std::size_t u = run.at({ab.second, ab.first});
    if (p.face_of[t] != p.face_of[u]) out.push_back({ab.first, ab.second});
  }
  return out;
}

std::size_t drop_axis(const Point& n) {
  std::size_t k = 0;
  for (std::size_t i = 1; i < 3; ++i)
    if (abs(n[i]) > abs(n[k])) k = i;
  return k;
}
Point project(const Point& p, std::size_t k) {
  Point q;
  for (std::size_t i = 0; i < 3; ++i)
    if (i != k) q.push_back(p[i]);
  return q;
}
// The point of the plane n . y = c above the 2-D point q.
Point lift(const Point& q, std::size_t k, const Point& n, const Rational& c) {
  Point p(3);
  for (std::size_t i = 0, j = 0; i < 3; ++i)
    if (i != k) p[i] = q[j++];
  Rational s = c;
  for (std::size_t i = 0; i < 3; ++i)
    if (i != k) s -= n[i] * p[i];
  p[k] = s / n[k];
  return p;
}

// The triangle's corners projected, counter-clockwise.
std::vector<Point> projected_ccw(const Polyhedron& p, std::size_t t, std::size_t k) {
  std::vector<Point> q;
  for (std::size_t i : p.triangles[t]) q.push_back(project(p.vertices[i], k));
  if (orient2(q[0], q[1], q[2]) < 0) std::swap(q[1], q[2]);
  return q;
}

// Sutherland-Hodgman: the convex polygon `poly` clipped by the counter-clockwise triangle.
std::vector<Point> clip(std::vector<Point> poly, const std::vector<Point>& tri) {
  for (std::size_t e = 0; e < 3 && !poly.empty(); ++e) {
    const Point &c = tri[e], &d = tri[(e + 1) % 3];
    std::vector<Point> next;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Point &p = poly[i], &q = poly[(i + 1) % poly.size()];
      const Rational sp = orient2(c, d, p), sq = orient2(c, d, q);
      if (sp >= 0) next.push_back(p);
      if ((sp > 0 && sq < 0) || (sp < 0 && sq > 0))
        next.push_back(add(p, scaled(sub(q, p), sp / (sp - sq))));
    }
    poly.swap(next);
  }
  return poly;
}

Rational twice_area(const std::vector<Point>& poly) {
  Rational s = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) s += cross2(poly[i], poly[(i + 1) % poly.size()]);
  return s;
}

// The part [lo, hi] (parameters along p -> q) of the segment inside the triangle (2-D).
bool clip_segment(const Point& p, const Point& q, const std::vector<Point>& tri, Rational& lo,
                  Rational& hi) {
  lo = 0;
  hi = 1;
  for (std::size_t e = 0; e < 3; ++e) {
    const Point &c = tri[e], &d = tri[(e + 1) % 3];
    const Rational sp = orient2(c, d, p), sq = orient2(c, d, q);
    if (sp < 0 && sq < 0) return false;
    if (sp < 0) lo = std::max(lo, Rational(sp / (sp - sq)));
    if (sq < 0) hi = std::min(hi, Rational(sp / (sp - sq)));
  }
  return lo < hi;
}

void check_vertices_outside(const Polyhedron& inner, const Polyhedron& outer, bool inner_is_object,
                            const Labels& labels) {
  const Shape outer_shape{"", outer};
  for (std::size_t i : used_vertices(inner)) {
    check_time_limit("deriving the contacts of two polyhedra");
    const Point& v = inner.vertices[i];
    if (locate(outer, v).where != Local::Where::inside) continue;
    const std::string depth = shown_distance(squared_boundary_distance(outer_shape, v));
    overlap(labels, inner_is_object
                        ? labels.object + "'s vertex " + std::to_string(i) + " " + shown(v) +
                              " is " + depth + " deep inside " + labels.other
                        : labels.other + "'s vertex " + std::to_string(i) + " " + shown(v) +
                              " is " + depth + " deep inside " + labels.object);
  }
}

// Face-face patches: coplanar triangles with opposite normals, clipped against each other.
void face_patches(const Polyhedron& a, const Polyhedron& b, Collector& out, const Labels& labels) {
  for (std::size_t s = 0; s < a.triangles.size(); ++s) {
    check_time_limit("deriving the contacts of two polyhedra");
    const Point& na = a.face_normals[a.face_of[s]];
    const Rational ca = dot(na, a.vertices[a.triangles[s][0]]);
    for (std::size_t t = 0; t < b.triangles.size(); ++t) {
      const Point& nb = b.face_normals[b.face_of[t]];
      const bool opposite = negated(na) == nb, same = na == nb;
      if (!opposite && !same) continue;
      if (dot(na, b.vertices[b.triangles[t][0]]) != ca) continue;
      const std::size_t k = drop_axis(na);
      const std::vector<Point> patch = clip(projected_ccw(a, s, k), projected_ccw(b, t, k));
      if (patch.size() < 3 || twice_area(patch) == 0) continue;
      if (same)
        overlap(labels, "a face of each lies on the plane " + shown(na) + " . x = " + ca.get_str() +
                            " with both bodies on the same side");
      for (const Point& q : patch) out.add_single(lift(q, k, na, ca), na, "patch-corner");
    }
  }
}

// Edge-face patches: an edge of one lying on a face of the other. `a_edges` of polyhedron
// `e` lie on faces of `f`; the normal is `sign` times the face's normal.
void edge_patches(const Polyhedron& e, const std::vector<Edge>& edges, const Polyhedron& f,
                  int sign, Collector& out) {
  for (const Edge& ed : edges) {
    check_time_limit("deriving the contacts of two polyhedra");
    const Point &p = e.vertices[ed.a], &q = e.vertices[ed.b];
    for (std::size_t t = 0; t < f.triangles.size(); ++t) {
      const Point& n = f.face_normals[f.face_of[t]];
      const Rational c = dot(n, f.vertices[f.triangles[t][0]]);
      if (dot(n, p) != c || dot(n, q) != c) continue;
      const std::size_t k = drop_axis(n);
      Rational lo, hi;
      if (!clip_segment(project(p, k), project(q, k), projected_ccw(f, t, k), lo, hi)) continue;
      // Along the face's rim (a real edge of f) it is an edge-edge contact, which the
      // vertices at its ends give; only a segment through the face's interior is a patch.
      if (locate(f, add(p, scaled(sub(q, p), (lo + hi) / 2))).where != Local::Where::face) continue;
      const Point normal = sign > 0 ? n : negated(n);
      out.add_single(add(p, scaled(sub(q, p), lo)), normal, "patch-corner");
      out.add_single(add(p, scaled(sub(q, p), hi)), normal, "patch-corner");
    }
  }
}

// An edge of `e` through the interior of a face of `f` (its ends strictly on either side of
// the face's plane, the crossing point inside the face): the interiors meet.
void check_piercing(const Polyhedron& e, const std::vector<Edge>& edges, const Polyhedron& f,
                    const std::string& whose, const Labels& labels) {
  for (const Edge& ed : edges) {
    check_time_limit("deriving the contacts of two polyhedra");
    const Point &p = e.vertices[ed.a], &q = e.vertices[ed.b];
    for (std::size_t t = 0; t < f.triangles.size(); ++t) {
      const Point& n = f.face_normals[f.face_of[t]];
      const Rational c = dot(n, f.vertices[f.triangles[t][0]]);
      const Rational sp = dot(n, p) - c, sq = dot(n, q) - c;
      if (!(sgn(sp) * sgn(sq) < 0)) continue;
      const Point h = add(p, scaled(sub(q, p), sp / (sp - sq)));
      const std::size_t k = drop_axis(n);
      const std::vector<Point> tri = projected_ccw(f, t, k);
      const Point hq = project(h, k);
      if (orient2(tri[0], tri[1], hq) < 0 || orient2(tri[1], tri[2], hq) < 0 ||
          orient2(tri[2], tri[0], hq) < 0)
        continue;
      if (locate(f, h).where != Local::Where::face) continue;  // on an edge: edge-edge
      const Rational depth2 = std::min(sp * sp, sq * sq) / dot(n, n);
      overlap(labels, whose + " edge " + std::to_string(ed.a) + "-" + std::to_string(ed.b) +
                          " passes through a face at " + shown(h) + ", " + shown_distance(depth2) +
                          " deep");
    }
  }
}

}  // namespace

void spatial_touch(const Polyhedron& a, const Polyhedron& b, Collector& out, const Labels& labels) {
  check_vertices_outside(a, b, true, labels);
  check_vertices_outside(b, a, false, labels);
  const std::vector<Edge> ea = real_edges(a), eb = real_edges(b);
  check_piercing(a, ea, b, labels.object + "'s", labels);
  check_piercing(b, eb, a, labels.other + "'s", labels);
  face_patches(a, b, out, labels);
  edge_patches(a, ea, b, -1, out);
  edge_patches(b, eb, a, +1, out);
  // Vertices on the other's boundary.
  for (std::size_t i : used_vertices(a)) {
    check_time_limit("deriving the contacts of two polyhedra");
    const Point& v = a.vertices[i];
    const Local lb = locate(b, v);
    if (lb.on_boundary()) resolve(out, v, locate(a, v), lb, labels);
  }
  for (std::size_t i : used_vertices(b)) {
    check_time_limit("deriving the contacts of two polyhedra");
    const Point& v = b.vertices[i];
    const Local la = locate(a, v);
    if (la.on_boundary()) resolve(out, v, la, locate(b, v), labels);
  }
  // Edges crossing at a point inside both.
  for (const Edge& e : ea) {
    check_time_limit("deriving the contacts of two polyhedra");
    const Point &p = a.vertices[e.a], &q = a.vertices[e.b];
    for (const Edge& f : eb) {
      const Point &r = b.vertices[f.a], &s = b.vertices[f.b];
      if (orient3(p, q, r, s) != 0) continue;
      const Point u = sub(q, p), w = sub(s, r);
      const Point uw = cross(u, w);
      if (is_zero(uw)) continue;  // parallel: their ends are vertex contacts
      // p + t u = r + m w: t = ((r - p) x w) . (u x w) / |u x w|^2
      const Rational uu = dot(uw, uw);
      const Rational tt = dot(cross(sub(r, p), w), uw) / uu;
      const Rational mm = dot(cross(sub(r, p), u), uw) / uu;
      if (!(tt > 0 && tt < 1 && mm > 0 && mm < 1)) continue;
      const Point x = add(p, scaled(u, tt));
      resolve(out, x, locate(a, x), locate(b, x), labels);
    }
  }
}

}  // namespace polycone::geometry::detail
