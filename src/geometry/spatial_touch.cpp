// The contacts of two closed polyhedral surfaces whose interiors do not meet (touch.hpp).
#include <algorithm>
#include <array>
#include <map>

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

// The triangle's corners projected, counter-clockwise.
std::array<Point2, 3> projected_ccw(const Solid& s, std::size_t t, std::size_t k) {
  std::array<Point2, 3> q{project(s.corner(t, 0), k), project(s.corner(t, 1), k),
                          project(s.corner(t, 2), k)};
  if (orientation(q[0], q[1], q[2]) < 0) std::swap(q[1], q[2]);
  return q;
}

// Sutherland-Hodgman: the convex polygon `poly` clipped by the counter-clockwise triangle.
std::vector<Point2> clip(std::vector<Point2> poly, const std::array<Point2, 3>& tri) {
  for (std::size_t e = 0; e < 3 && !poly.empty(); ++e) {
    const Point2 &c = tri[e], &d = tri[(e + 1) % 3];
    std::vector<Point2> next;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Point2 &p = poly[i], &q = poly[(i + 1) % poly.size()];
      const Rational sp = orient(c, d, p), sq = orient(c, d, q);
      if (sp >= 0) next.push_back(p);
      if ((sp > 0 && sq < 0) || (sp < 0 && sq > 0)) next.push_back(p + (q - p) * (sp / (sp - sq)));
    }
    poly.swap(next);
  }
  return poly;
}

Rational twice_area(const std::vector<Point2>& poly) {
  Rational s = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) s += cross2(poly[i], poly[(i + 1) % poly.size()]);
  return s;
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

void check_vertices_outside(const Solid& inner, const Solid& outer, bool inner_is_object,
                            const Labels& labels) {
  for (std::size_t i : used_vertices(inner.mesh)) {
    check_time_limit("deriving the contacts of two polyhedra");
    const Point3& v = inner.vertices[i];
    if (locate(outer, v).where != Local::Where::inside) continue;
    const Point3 d = nearest_boundary_point(outer, v) - v;
    const std::string depth = shown_distance(dot(d, d));
    overlap(labels, inner_is_object
                        ? labels.object + "'s vertex " + std::to_string(i) + " " + shown(v) +
                              " is " + depth + " deep inside " + labels.other
                        : labels.other + "'s vertex " + std::to_string(i) + " " + shown(v) +
                              " is " + depth + " deep inside " + labels.object);
  }
}

// Face-face patches: coplanar triangles with opposite normals, clipped against each other.
void face_patches(const Solid& a, const Solid& b, Collector& out, const Labels& labels) {
  for (std::size_t s = 0; s < a.mesh.triangles.size(); ++s) {
    check_time_limit("deriving the contacts of two polyhedra");
    const Point3& na = a.normal(s);
    const Rational ca = dot(na, a.corner(s, 0));
    for (std::size_t t = 0; t < b.mesh.triangles.size(); ++t) {
      const Point3& nb = b.normal(t);
      const bool opposite = -na == nb, same = na == nb;
      if (!opposite && !same) continue;
      if (side_of_plane(na, ca, b.corner(t, 0)) != 0) continue;
      const std::size_t k = drop_axis(na);
      const std::array<Point2, 3> mine = projected_ccw(a, s, k);
      const std::vector<Point2> patch =
          clip(std::vector<Point2>(mine.begin(), mine.end()), projected_ccw(b, t, k));
      if (patch.size() < 3 || twice_area(patch) == 0) continue;
      if (same)
        overlap(labels, "a face of each lies on the plane " + shown(na) + " . x = " + ca.get_str() +
                            " with both bodies on the same side");
      for (const Point2& q : patch)
        out.add_single(to_point(lift(q, k, na, ca)), to_point(na), "patch-corner");
    }
  }
}

// Edge-face patches: an edge of one lying on a face of the other. `a_edges` of polyhedron
// `e` lie on faces of `f`; the normal is `sign` times the face's normal.
void edge_patches(const Solid& e, const std::vector<Edge>& edges, const Solid& f, int sign,
                  Collector& out) {
  for (const Edge& ed : edges) {
    check_time_limit("deriving the contacts of two polyhedra");
    const Point3 &p = e.vertices[ed.a], &q = e.vertices[ed.b];
    for (std::size_t t = 0; t < f.mesh.triangles.size(); ++t) {
      const Point3& n = f.normal(t);
      const Rational c = dot(n, f.corner(t, 0));
      if (side_of_plane(n, c, p) != 0 || side_of_plane(n, c, q) != 0) continue;
      const std::size_t k = drop_axis(n);
      Rational lo, hi;
      if (!clip_segment(project(p, k), project(q, k), projected_ccw(f, t, k), lo, hi)) continue;
      // Along the face's rim (a real edge of f) it is an edge-edge contact, which the
      // vertices at its ends give; only a segment through the face's interior is a patch.
      if (locate(f, p + (q - p) * ((lo + hi) / 2)).where != Local::Where::face) continue;
      const Point normal = to_point(sign > 0 ? n : -n);
      out.add_single(to_point(p + (q - p) * lo), normal, "patch-corner");
      out.add_single(to_point(p + (q - p) * hi), normal, "patch-corner");
    }
  }
}

// An edge of `e` through the interior of a face of `f` (its ends strictly on either side of
// the face's plane, the crossing point inside the face): the interiors meet.
void check_piercing(const Solid& e, const std::vector<Edge>& edges, const Solid& f,
                    const std::string& whose, const Labels& labels) {
  for (const Edge& ed : edges) {
    check_time_limit("deriving the contacts of two polyhedra");
    const Point3 &p = e.vertices[ed.a], &q = e.vertices[ed.b];
    for (std::size_t t = 0; t < f.mesh.triangles.size(); ++t) {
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
}

}  // namespace

void spatial_touch(const Polyhedron& pa, const Polyhedron& pb, Collector& out,
                   const Labels& labels) {
  const Solid a(pa), b(pb);
  check_vertices_outside(a, b, true, labels);
  check_vertices_outside(b, a, false, labels);
  const std::vector<Edge> ea = real_edges(pa), eb = real_edges(pb);
  check_piercing(a, ea, b, labels.object + "'s", labels);
  check_piercing(b, eb, a, labels.other + "'s", labels);
  face_patches(a, b, out, labels);
  edge_patches(a, ea, b, -1, out);
  edge_patches(b, eb, a, +1, out);
  // Vertices on the other's boundary.
  for (std::size_t i : used_vertices(pa)) {
    check_time_limit("deriving the contacts of two polyhedra");
    const Point3& v = a.vertices[i];
    const Local lb = locate(b, v);
    if (lb.on_boundary()) resolve(out, to_point(v), locate(a, v), lb, labels);
  }
  for (std::size_t i : used_vertices(pb)) {
    check_time_limit("deriving the contacts of two polyhedra");
    const Point3& v = b.vertices[i];
    const Local la = locate(a, v);
    if (la.on_boundary()) resolve(out, to_point(v), la, locate(b, v), labels);
  }
  // Edges crossing at a point inside both.
  for (const Edge& e : ea) {
    check_time_limit("deriving the contacts of two polyhedra");
    const Point3 &p = a.vertices[e.a], &q = a.vertices[e.b];
    for (const Edge& f : eb) {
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
}

}  // namespace polycone::geometry::detail
