// The contacts of two simple polygons whose interiors do not meet (touch.hpp).
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "touch.hpp"
#include "vec.hpp"

namespace polycone::geometry::detail {

namespace {

// Vertices of `inner` strictly inside `outer`: the deepest one, for the message.
void check_vertices_outside(const Polygon& inner, const Polygon& outer, bool inner_is_object,
                            const Labels& labels) {
  const Shape outer_shape{"", outer};
  for (std::size_t i = 0; i < inner.vertices.size(); ++i) {
    check_time_limit("deriving the contacts of two polygons");
    const Point& v = inner.vertices[i];
    if (locate(outer, v).where != Local::Where::inside) continue;
    const std::string depth = shown_distance(squared_boundary_distance(outer_shape, v));
    overlap(labels, (inner_is_object ? labels.object + "'s vertex " + shown(v) + " is " + depth +
                                           " deep inside " + labels.other
                                     : labels.other + "'s vertex " + shown(v) + " is " + depth +
                                           " deep inside " + labels.object));
  }
}

}  // namespace

void planar_touch(const Polygon& a, const Polygon& b, Collector& out, const Labels& labels) {
  check_vertices_outside(a, b, true, labels);
  check_vertices_outside(b, a, false, labels);
  const std::vector<Point2> va = typed<2>(a.vertices), vb = typed<2>(b.vertices);
  for (std::size_t i = 0; i < va.size(); ++i) {
    check_time_limit("deriving the contacts of two polygons");
    const Point2 &a0 = va[i], &a1 = va[(i + 1) % va.size()];
    for (std::size_t j = 0; j < vb.size(); ++j) {
      const Point2 &b0 = vb[j], &b1 = vb[(j + 1) % vb.size()];
      const Rational d0 = orient(a0, a1, b0), d1 = orient(a0, a1, b1);
      if (d0 == 0 && d1 == 0) {
        // Collinear edges: their overlap, if it has a length, is a patch.
        const Point2 dir = a1 - a0;
        const Rational len = dot(dir, dir);
        Rational lo = dot(b0 - a0, dir), hi = dot(b1 - a0, dir);
        if (lo > hi) std::swap(lo, hi);
        if (lo < 0) lo = 0;
        if (hi > len) hi = len;
        if (!(lo < hi)) continue;
        const Point2 na = outward_normal(a0, a1);
        if (na == outward_normal(b0, b1))
          overlap(labels, "edges of both run along " + shown(a0) + "-" + shown(a1) +
                              " with the bodies on the same side");
        out.add_single(to_point(a0 + dir * (lo / len)), to_point(na), "patch-corner");
        out.add_single(to_point(a0 + dir * (hi / len)), to_point(na), "patch-corner");
        continue;
      }
      const Rational d2 = orient(b0, b1, a0), d3 = orient(b0, b1, a1);
      if (sgn(d0) * sgn(d1) < 0 && sgn(d2) * sgn(d3) < 0)
        overlap(labels, "their edges cross at " + shown(b0 + (b1 - b0) * (d2 / (d2 - d3))));
    }
  }
  // Each vertex on the other's boundary: a vertex-face, face or vertex-vertex contact.
  for (const Point& v : a.vertices) {
    check_time_limit("deriving the contacts of two polygons");
    const Local lb = locate(b, v);
    if (lb.on_boundary()) resolve(out, v, locate(a, v), lb, labels);
  }
  for (const Point& v : b.vertices) {
    check_time_limit("deriving the contacts of two polygons");
    const Local la = locate(a, v);
    if (la.on_boundary()) resolve(out, v, la, locate(b, v), labels);
  }
}

}  // namespace polycone::geometry::detail
