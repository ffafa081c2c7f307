#include "polycone/geometry/locate.hpp"

#include <algorithm>
#include <map>
#include <set>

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
  static const int dirs[][3] = {{1, 3, 7},   {5, 1, 11},   {13, 17, 1},   {-7, 2, 19},
                                {3, -23, 5}, {29, 31, -2}, {-37, -1, 41}, {43, -47, 53}};
  for (const auto& d : dirs) {
    const Point3 r{d[0], d[1], d[2]};
    bool degenerate = false, inside = false;
    for (std::size_t t = 0; t < p.triangles.size() && !degenerate; ++t) {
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

}  // namespace

namespace detail {

Local locate(const Solid& s, const Point3& x) {
  const Polyhedron& p = s.mesh;
  Local out;
  std::set<std::size_t> faces;
  std::vector<std::size_t> holding;
  for (std::size_t t = 0; t < p.triangles.size(); ++t) {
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
    out.saddle = true;
    if (normals.size() != 3 || pair_sign.size() != 3) return out;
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
  std::vector<Point3> candidates;
  for (std::size_t t = 0; t < s.mesh.triangles.size(); ++t)
    candidates.push_back(closest_on_triangle(x, s.corner(t, 0), s.corner(t, 1), s.corner(t, 2)));
  return nearest(candidates, x);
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
