#include "polycone/geometry/locate.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "polycone/core/errors.hpp"
#include "vec.hpp"

namespace polycone::geometry {

using namespace detail;

namespace {

Point edge_normal(const Point& a, const Point& b) {  // outward for a counter-clockwise polygon
  return primitive({b[1] - a[1], a[0] - b[0]});
}

// Crossing parity of the horizontal ray from x (x is not on the boundary), with the
// half-open rule on y, so a vertex on the ray counts once: exact, no special cases.
bool inside_polygon(const Polygon& p, const Point& x) {
  bool inside = false;
  const std::size_t n = p.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point& a = p.vertices[i];
    const Point& b = p.vertices[(i + 1) % n];
    if ((a[1] > x[1]) != (b[1] > x[1])) {
      const Rational xi = a[0] + (x[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
      if (xi > x[0]) inside = !inside;
    }
  }
  return inside;
}

// Drops the coordinate where the normal is largest, so the projected triangle keeps its area.
std::size_t drop_axis(const Point& n) {
  std::size_t k = 0;
  for (std::size_t i = 1; i < 3; ++i)
    if (abs(n[i]) > abs(n[k])) k = i;
  return k;
}
Point project(const Point& p, std::size_t drop) {
  Point q;
  for (std::size_t i = 0; i < 3; ++i)
    if (i != drop) q.push_back(p[i]);
  return q;
}

// x in the closed triangle a, b, c of normal n (x assumed in its plane).
bool in_triangle(const Point& x, const Point& a, const Point& b, const Point& c, const Point& n) {
  const std::size_t k = drop_axis(n);
  const Point X = project(x, k), A = project(a, k), B = project(b, k), C = project(c, k);
  const int s = sgn(orient2(A, B, C));
  return sgn(orient2(A, B, X)) * s >= 0 && sgn(orient2(B, C, X)) * s >= 0 &&
         sgn(orient2(C, A, X)) * s >= 0;
}

// The outward normal of triangle t: its face's (a positive multiple of the cross product of
// its edges, as the triangles run counter-clockwise seen from outside), so nothing is
// computed per triangle.
const Point& tri_normal(const Polyhedron& p, std::size_t t) { return p.face_normals[p.face_of[t]]; }

// x is outside the bounding box of triangle t: comparisons only, before any product.
bool outside_box(const Polyhedron& p, std::size_t t, const Point& x) {
  const auto& tr = p.triangles[t];
  const auto& v = p.vertices;
  for (std::size_t k = 0; k < 3; ++k) {
    if (x[k] < v[tr[0]][k] && x[k] < v[tr[1]][k] && x[k] < v[tr[2]][k]) return true;
    if (x[k] > v[tr[0]][k] && x[k] > v[tr[1]][k] && x[k] > v[tr[2]][k]) return true;
  }
  return false;
}

// Ray casting with exact arithmetic; a ray that grazes an edge or lies in a plane is
// replaced by the next one of a fixed list, so the answer is deterministic.
bool inside_polyhedron(const Polyhedron& p, const Point& x) {
  // outside the bounding box: outside (comparisons only, before any ray)
  for (std::size_t k = 0; k < 3; ++k) {
    bool below = true, above = true;
    for (const auto& t : p.triangles)
      for (std::size_t i : t) {
        below = below && x[k] < p.vertices[i][k];
        above = above && x[k] > p.vertices[i][k];
      }
    if (below || above) return false;
  }
  static const int dirs[][3] = {{1, 3, 7},   {5, 1, 11},   {13, 17, 1},   {-7, 2, 19},
                                {3, -23, 5}, {29, 31, -2}, {-37, -1, 41}, {43, -47, 53}};
  for (const auto& d : dirs) {
    const Point r = {Rational(d[0]), Rational(d[1]), Rational(d[2])};
    bool degenerate = false, inside = false;
    for (std::size_t t = 0; t < p.triangles.size() && !degenerate; ++t) {
      const Point& n = tri_normal(p, t);
      const Point& a = p.vertices[p.triangles[t][0]];
      const Rational nr = dot(n, r), na = dot(n, sub(a, x));
      if (nr == 0) {
        if (na == 0) degenerate = true;
        continue;
      }
      const Rational s = na / nr;
      if (s <= 0) continue;
      const Point h = add(x, scaled(r, s));
      const Point& b = p.vertices[p.triangles[t][1]];
      const Point& c = p.vertices[p.triangles[t][2]];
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

}  // namespace

Local locate(const Polygon& poly, const Point& x) {
  Local out;
  const auto& v = poly.vertices;
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (v[i] != x) continue;
    const Point& prev = v[(i + n - 1) % n];
    const Point& next = v[(i + 1) % n];
    out.where = Local::Where::vertex;
    const Point n1 = edge_normal(prev, v[i]), n2 = edge_normal(v[i], next);
    out.concave = orient2(prev, v[i], next) < 0;
    if (out.concave)
      out.pieces = {{n1}, {n2}};
    else
      out.pieces = {{n1, n2}};
    return out;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (on_segment(x, v[i], v[(i + 1) % n])) {
      out.where = Local::Where::face;
      out.pieces = {{edge_normal(v[i], v[(i + 1) % n])}};
      return out;
    }
  out.where = inside_polygon(poly, x) ? Local::Where::inside : Local::Where::outside;
  return out;
}

Local locate(const Polyhedron& p, const Point& x) {
  Local out;
  std::set<std::size_t> faces;
  std::vector<std::size_t> holding;
  for (std::size_t t = 0; t < p.triangles.size(); ++t) {
    const auto& tr = p.triangles[t];
    if (outside_box(p, t, x)) continue;
    const Point& n = tri_normal(p, t);
    if (dot(n, sub(x, p.vertices[tr[0]])) != 0) continue;
    if (!in_triangle(x, p.vertices[tr[0]], p.vertices[tr[1]], p.vertices[tr[2]], n)) continue;
    faces.insert(p.face_of[t]);
    holding.push_back(t);
  }
  if (faces.empty()) {
    out.where = inside_polyhedron(p, x) ? Local::Where::inside : Local::Where::outside;
    return out;
  }
  std::vector<Point> normals;
  normals.reserve(faces.size());
  for (std::size_t f : faces) normals.push_back(p.face_normals[f]);
  if (normals.size() == 1) {
    out.where = Local::Where::face;
    out.pieces = {normals};
    return out;
  }
  // Rank of the normals: 2 on an edge, 3 at a vertex.
  bool rank3 = false;
  for (std::size_t i = 0; i < normals.size() && !rank3; ++i)
    for (std::size_t j = i + 1; j < normals.size() && !rank3; ++j)
      for (std::size_t k = j + 1; k < normals.size() && !rank3; ++k)
        rank3 = dot(normals[i], cross(normals[j], normals[k])) != 0;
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
      const Point &a = p.vertices[ia], &b = p.vertices[ib];
      if (!on_segment(x, a, b)) continue;
      const std::size_t u = running(p, holding, ib, ia);  // it holds x too, on its edge
      if (p.face_of[u] == p.face_of[t]) continue;
      const int s =
          sgn(dot(cross(p.face_normals[p.face_of[t]], p.face_normals[p.face_of[u]]), sub(b, a)));
      (s > 0 ? convex : concave) += 1;
      const std::size_t i = slot(p.face_of[t]), j = slot(p.face_of[u]);
      pair_sign[{std::min(i, j), std::max(i, j)}] = s;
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
      if (sign > 0) out.pieces.push_back({normals[ij.first], normals[ij.second]});
    for (std::size_t f = 0; f < 3; ++f) {
      bool all_concave = true;
      for (const auto& [ij, sign] : pair_sign)
        if ((ij.first == f || ij.second == f) && sign > 0) all_concave = false;
      if (all_concave) out.pieces.push_back({normals[f]});
    }
    out.saddle = false;
    out.mixed = true;
    return out;
  }
  out.concave = concave > 0;
  if (out.concave)
    for (const Point& n : normals) out.pieces.push_back({n});
  else
    out.pieces = {normals};
  return out;
}

Local locate(const Shape& shape, const Point& x) {
  return std::visit([&](const auto& body) { return locate(body, x); }, shape.body);
}

namespace {

// The closest point of the closed triangle a, b, c to x (exact).
Point closest_on_triangle(const Point& x, const Point& a, const Point& b, const Point& c) {
  const Point n = cross(sub(b, a), sub(c, a));
  Point q = sub(x, scaled(n, dot(n, sub(x, a)) / dot(n, n)));
  if (in_triangle(q, a, b, c, n)) return q;
  Point best = closest_on_segment(x, a, b);
  for (const Point& cand : {closest_on_segment(x, b, c), closest_on_segment(x, c, a)}) {
    const Point d1 = sub(cand, x), d0 = sub(best, x);
    if (dot(d1, d1) < dot(d0, d0)) best = cand;
  }
  return best;
}

}  // namespace

Point nearest_boundary_point(const Shape& shape, const Point& x) {
  std::vector<Point> candidates;
  if (const auto* poly = std::get_if<Polygon>(&shape.body)) {
    const auto& v = poly->vertices;
    for (std::size_t i = 0; i < v.size(); ++i)
      candidates.push_back(closest_on_segment(x, v[i], v[(i + 1) % v.size()]));
  } else {
    const auto& p = std::get<Polyhedron>(shape.body);
    for (const auto& t : p.triangles)
      candidates.push_back(
          closest_on_triangle(x, p.vertices[t[0]], p.vertices[t[1]], p.vertices[t[2]]));
  }
  Point best = candidates.at(0);
  Rational best_d = dot(sub(best, x), sub(best, x));
  for (const Point& c : candidates) {
    const Rational d = dot(sub(c, x), sub(c, x));
    if (d < best_d) best = c, best_d = d;
  }
  return best;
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
