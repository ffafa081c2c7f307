// The contacts of two closed polyhedral surfaces whose interiors do not meet (touch.hpp).
#include <algorithm>
#include <array>
#include <bit>
#include <optional>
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

// Face-face patches: coplanar triangles with opposite normals, clipped against each other.
// A vertex of a patch: where it is, and on which sides of the two triangles it lies (bit e:
// the side from corner e to corner e + 1, in the projected counter-clockwise order).
struct PatchVertex {
  Point2 p;
  unsigned s_sides = 0, t_sides = 0;
};

// The corner of a triangle on both sides of a two-bit mask.
std::size_t corner_of(unsigned sides) { return sides == 3 ? 1 : sides == 6 ? 2 : 0; }

// The triangle's corner indices in the projected counter-clockwise order.
std::array<std::size_t, 3> ccw_order(const Solid& s, std::size_t t, std::size_t k) {
  std::array<std::size_t, 3> o{0, 1, 2};
  if (orientation(project(s.corner(t, 0), k), project(s.corner(t, 1), k),
                  project(s.corner(t, 2), k)) < 0)
    std::swap(o[1], o[2]);
  return o;
}

// Sutherland-Hodgman: the triangle `mine` clipped by the counter-clockwise triangle `tri`,
// keeping each vertex's sides.
std::vector<PatchVertex> clip_labeled(const std::array<Point2, 3>& mine,
                                      const std::array<Point2, 3>& tri) {
  std::vector<PatchVertex> poly;
  for (std::size_t i = 0; i < 3; ++i)
    poly.push_back({mine[i], (1u << i) | (1u << ((i + 2) % 3)), 0});
  for (std::size_t e = 0; e < 3 && !poly.empty(); ++e) {
    const Point2 &c = tri[e], &d = tri[(e + 1) % 3];
    std::vector<PatchVertex> next;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const PatchVertex &p = poly[i], &q = poly[(i + 1) % poly.size()];
      const Rational sp = orient(c, d, p.p), sq = orient(c, d, q.p);
      if (sp >= 0) {
        next.push_back(p);
        if (sp == 0) next.back().t_sides |= 1u << e;
      }
      if ((sp > 0 && sq < 0) || (sp < 0 && sq > 0))
        next.push_back({p.p + (q.p - p.p) * (sp / (sp - sq)), p.s_sides & q.s_sides,
                        (p.t_sides & q.t_sides) | (1u << e)});
    }
    poly.swap(next);
  }
  return poly;
}

void face_patches(const Indexed& ia, const Indexed& ib, const Pairs& tri_pairs, Collector& out,
                  const Labels& labels) {
  const Solid &a = ia.solid, &b = ib.solid;
  std::size_t step = 0;
  for (const auto& [s, t] : tri_pairs) {
    if ((++step & 0xff) == 0) check_time_limit("deriving the contacts of two polyhedra");
    const Point3& na = a.normal(s);
    const Point3& nb = b.normal(t);
    const bool opposite = -na == nb, same = na == nb;
    if (!opposite && !same) continue;
    const Rational ca = dot(na, a.corner(s, 0));
    if (side_of_plane(na, ca, b.corner(t, 0)) != 0) continue;
    const std::size_t k = drop_axis(na);
    const std::array<Point2, 3> mine = projected_ccw(a, s, k);
    const std::array<Point2, 3> theirs = projected_ccw(b, t, k);
    if (opposite && ia.inner(s) && ib.inner(t)) {
      // Both inside their faces: no patch corner of the hull, only the group's place, found
      // once: a patch of positive area unless a side's line has the other on or beyond it.
      if (out.has_group(to_point(na), ca)) continue;
      bool apart = false;
      for (int side = 0; side < 2 && !apart; ++side) {
        const auto& p = side == 0 ? mine : theirs;
        const auto& q = side == 0 ? theirs : mine;
        for (std::size_t e = 0; e < 3 && !apart; ++e)
          apart = orient(p[e], p[(e + 1) % 3], q[0]) <= 0 &&
                  orient(p[e], p[(e + 1) % 3], q[1]) <= 0 &&
                  orient(p[e], p[(e + 1) % 3], q[2]) <= 0;
      }
      if (!apart) out.add_group(to_point(a.corner(s, 0)), to_point(na));
      continue;
    }
    const std::vector<PatchVertex> patch = clip_labeled(mine, theirs);
    if (patch.size() < 3) continue;
    {
      Rational area = 0;
      for (std::size_t i = 0; i < patch.size(); ++i)
        area += cross2(patch[i].p, patch[(i + 1) % patch.size()].p);
      if (area == 0) continue;
    }
    if (same)
      overlap(labels, "a face of each lies on the plane " + shown(na) + " . x = " + ca.get_str() +
                          " with both bodies on the same side");
    // A point inside both faces (on no real edge of either) is inside the patches' union, so
    // no corner of its hull: only the others are written (the group keeps its place).
    const std::array<std::size_t, 3> os = ccw_order(a, s, k), ot = ccw_order(b, t, k);
    unsigned rim_s = 0, rim_t = 0;
    for (std::size_t e = 0; e < 3; ++e) {
      if (ia.rim_side(s, os[e], os[(e + 1) % 3])) rim_s |= 1u << e;
      if (ib.rim_side(t, ot[e], ot[(e + 1) % 3])) rim_t |= 1u << e;
    }
    const auto on_rim = [&](const PatchVertex& v) {
      if ((v.s_sides & rim_s) || (v.t_sides & rim_t)) return true;
      if (std::popcount(v.s_sides) == 2 && ia.on_rim[a.mesh.triangles[s][os[corner_of(v.s_sides)]]])
        return true;
      return std::popcount(v.t_sides) == 2 &&
             ib.on_rim[b.mesh.triangles[t][ot[corner_of(v.t_sides)]]];
    };
    bool first = true;
    for (const PatchVertex& v : patch) {
      if (!on_rim(v)) continue;
      const Point x = to_point(lift(v.p, k, na, ca));
      if (first) out.add_group(x, to_point(na));
      first = false;
      out.add_single(x, to_point(na), "patch-corner");
    }
    if (first) out.add_group(to_point(lift(patch[0].p, k, na, ca)), to_point(na));
  }
}

// Edge-face patches: an edge of one lying on a face of the other. `a_edges` of polyhedron
// `e` lie on faces of `f`; the normal is `sign` times the face's normal.
void edge_patches(const Indexed& ie, const Pairs& edge_tris, const Solid& f, int sign,
                  Collector& out) {
  std::size_t step = 0;
  for (const auto& [ei, t] : edge_tris) {
    if ((++step & 0xff) == 0) check_time_limit("deriving the contacts of two polyhedra");
    const Edge& ed = ie.edges[ei];
    const Point3 &p = ie.solid.vertices[ed.a], &q = ie.solid.vertices[ed.b];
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

// An edge of `e` through the interior of a face of `f` (its ends strictly on either side of
// the face's plane, the crossing point inside the face): the interiors meet.
void check_piercing(const Indexed& ie, const Pairs& edge_tris, const Solid& f,
                    const std::string& whose, const Labels& labels) {
  std::size_t step = 0;
  for (const auto& [ei, t] : edge_tris) {
    if ((++step & 0xff) == 0) check_time_limit("deriving the contacts of two polyhedra");
    const Edge& ed = ie.edges[ei];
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
  check_piercing(ia, a_edge_tris, b, labels.object + "'s", labels);
  check_piercing(ib, b_edge_tris, a, labels.other + "'s", labels);
  face_patches(ia, ib, tri_pairs, out, labels);
  edge_patches(ia, a_edge_tris, b, -1, out);
  edge_patches(ib, b_edge_tris, a, +1, out);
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
