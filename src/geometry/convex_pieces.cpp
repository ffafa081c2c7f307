#include "polycone/geometry/convex_pieces.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <variant>

#include "polycone/cone/cone.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/geometry/locate.hpp"
#include "polycone/geometry/polygon.hpp"
#include "polycone/geometry/polyhedron.hpp"
#include "solid.hpp"
#include "vec.hpp"

namespace polycone::geometry {

using namespace detail;

namespace {

bool convex_polygon(const Polygon& p) {
  const std::vector<Point2> v = typed<2>(p.vertices);
  for (std::size_t i = 0; i < v.size(); ++i)
    if (orientation(v[i], v[(i + 1) % v.size()], v[(i + 2) % v.size()]) < 0) return false;
  return true;
}

// A face plane n . x = c, n primitive (an outward normal of the polyhedron's face).
struct Plane {
  Point3 n;
  Rational c;
  bool operator==(const Plane& o) const { return n == o.n && c == o.c; }
};

// One triangle of each face.
std::vector<std::size_t> first_triangles(const Polyhedron& p) {
  std::vector<std::size_t> first(p.face_normals.size(), p.triangles.size());
  for (std::size_t t = p.triangles.size(); t-- > 0;) first[p.face_of[t]] = t;
  return first;
}

// The distinct planes of the faces, with either orientation counted once, in the order of
// the faces.
std::vector<Plane> face_planes(const Solid& s) {
  const std::vector<std::size_t> first = first_triangles(s.mesh);
  std::vector<Plane> out;
  std::set<std::pair<Point3, Rational>> seen;
  for (std::size_t f = 0; f < first.size(); ++f) {
    if ((f & 0xff) == 0) check_time_limit("cutting a polyhedron into convex pieces");
    Plane pl{s.normals[f], dot(s.normals[f], s.corner(first[f], 0))};
    const auto nonzero =
        std::find_if(pl.n.begin(), pl.n.end(), [](const Rational& x) { return x != 0; });
    if (*nonzero < 0) {
      pl.n = -pl.n;
      pl.c = -pl.c;
    }
    if (seen.insert({pl.n, pl.c}).second) out.push_back(pl);
  }
  return out;
}

// Whether the closed surface bounds a convex body: every vertex on or below every face's
// plane. A concave edge (found in one pass over the edges) answers no at once; otherwise
// the test is faces x vertices, with the faces merged (a finely triangulated box has 6).
bool convex_polyhedron(const Solid& s, const std::vector<std::size_t>& used) {
  const Polyhedron& p = s.mesh;
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> run_by;  // (a, b) -> triangle
  for (std::size_t t = 0; t < p.triangles.size(); ++t)
    for (std::size_t e = 0; e < 3; ++e)
      run_by[{p.triangles[t][e], p.triangles[t][(e + 1) % 3]}] = t;
  std::size_t step = 0;
  for (const auto& [ab, t] : run_by) {
    if ((++step & 0xfff) == 0) check_time_limit("cutting a polyhedron into convex pieces");
    const std::size_t u = run_by.at({ab.second, ab.first});
    if (p.face_of[t] == p.face_of[u]) continue;
    // (n_t x n_u) . (b - a) > 0 where t runs a -> b: a convex edge (as in locate.cpp)
    if (sign_of_dot(cross(s.normal(t), s.normal(u)), s.vertices[ab.second] - s.vertices[ab.first]) <
        0)
      return false;
  }
  const std::vector<std::size_t> first = first_triangles(p);
  for (std::size_t f = 0; f < first.size(); ++f) {
    check_time_limit("cutting a polyhedron into convex pieces");
    const Point3& n = s.normals[f];
    const Rational c = dot(n, s.corner(first[f], 0));
    for (std::size_t i : used)
      if (side_of_plane(n, c, s.vertices[i]) > 0) return false;
  }
  return true;
}

// The vertices on three or more faces. Every extreme point of the body's hull is one: a
// vertex on one face plane is inside that planar face, and one on two lies inside a segment
// of their common line, so neither is a corner (a finely triangulated box has thousands of
// such vertices and 8 corners). The sweep cones of the hull need only these.
std::vector<Point> corner_candidates(const Polyhedron& p, const std::vector<std::size_t>& used) {
  std::vector<std::vector<std::size_t>> faces_at(p.vertices.size());
  for (std::size_t t = 0; t < p.triangles.size(); ++t)
    for (std::size_t v : p.triangles[t]) faces_at[v].push_back(p.face_of[t]);
  std::vector<Point> out;
  for (std::size_t i : used) {
    auto& f = faces_at[i];
    std::sort(f.begin(), f.end());
    if (std::unique(f.begin(), f.end()) - f.begin() >= 3) out.push_back(p.vertices[i]);
  }
  return out;
}

// A convex cell {x | a . x <= b for each row}, with its vertices.
struct Cell {
  std::vector<std::pair<Point3, Rational>> rows;
  std::vector<Point3> vertices;
};

// The vertices of a bounded cell: the rays of the cone {(x, s) | a . x - b s <= 0, s >= 0}
// with s > 0, divided by s.
std::vector<Point3> vertices_of(const std::vector<std::pair<Point3, Rational>>& rows) {
  FaceForm f{4, {}, {}};
  for (const auto& [a, b] : rows) {
    std::vector<Rational> r{a[0], a[1], a[2], -b};
    f.inequalities.push_back(primitive_integer_vector(r));
  }
  f.inequalities.push_back({0, 0, 0, -1});  // s >= 0
  const Cone k = Cone::from_face(std::move(f));
  std::vector<Point3> out;
  for (const Vector& r : k.span().rays) {
    if (r[3] <= 0) continue;
    out.push_back({Rational(r[0], r[3]), Rational(r[1], r[3]), Rational(r[2], r[3])});
    for (Rational& x : out.back()) x.canonicalize();
  }
  return out;
}

// The piece whose corners are the points of `v` (all of them extreme), its facets those of
// the cone over {(x, 1)}: rows a with a . (x, 1) <= 0, i.e. a[:d] . x <= -a[d].
ConvexPiece piece_of(std::vector<Point> v) {
  const std::size_t d = v.front().size();
  SpanForm span{d + 1, {}, {}};
  for (const Point& x : v) {
    std::vector<Rational> h(x.begin(), x.end());
    h.push_back(1);
    span.rays.push_back(primitive_integer_vector(h));
  }
  const Cone k = Cone::from_span(std::move(span));
  ConvexPiece out;
  out.vertices = std::move(v);
  for (const Vector& row : k.face().inequalities) {
    const Point a(row.begin(), row.begin() + static_cast<std::ptrdiff_t>(d));
    const Vector n = primitive_integer_vector(a);
    std::size_t i = 0;
    while (n[i] == 0) ++i;
    out.normals.emplace_back(n.begin(), n.end());
    out.offsets.push_back(-Rational(row[d]) * Rational(n[i]) / a[i]);
  }
  return out;
}

void check_count(std::size_t count, const DecompositionOptions& o) {
  if (count > o.max_pieces)
    throw LimitError("the convex decomposition has more than " + std::to_string(o.max_pieces) +
                     " pieces (" + option_key("max_convex_pieces") + "); raise it");
}

std::vector<ConvexPiece> decompose(const Solid& s, const std::vector<Plane>& planes,
                                   const DecompositionOptions& o) {
  const std::vector<std::size_t> used = used_vertices(s.mesh);
  Point3 lo = s.vertices[used[0]], hi = lo;
  for (std::size_t i : used)
    for (std::size_t k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], s.vertices[i][k]);
      hi[k] = std::max(hi[k], s.vertices[i][k]);
    }
  Cell box;
  for (std::size_t k = 0; k < 3; ++k) {
    Point3 e;
    e[k] = 1;
    box.rows.push_back({e, hi[k]});
    e[k] = -1;
    box.rows.push_back({e, -lo[k]});
  }
  box.vertices = vertices_of(box.rows);
  std::vector<Cell> cells{box};
  for (const Plane& pl : planes) {
    std::vector<Cell> next;
    for (Cell& c : cells) {
      check_time_limit("cutting a polyhedron into convex pieces");
      bool below = false, above = false;
      for (const Point3& v : c.vertices) {
        const int side = side_of_plane(pl.n, pl.c, v);
        below = below || side < 0;
        above = above || side > 0;
      }
      if (!(below && above)) {
        next.push_back(std::move(c));
        continue;
      }
      Cell a = c, b = c;
      a.rows.push_back({pl.n, pl.c});
      b.rows.push_back({-pl.n, -pl.c});
      a.vertices = vertices_of(a.rows);
      b.vertices = vertices_of(b.rows);
      next.push_back(std::move(a));
      next.push_back(std::move(b));
    }
    cells = std::move(next);
  }
  std::vector<ConvexPiece> out;
  for (const Cell& c : cells) {
    check_time_limit("cutting a polyhedron into convex pieces");
    Point3 mid;
    for (const Point3& v : c.vertices) mid += v;
    for (Rational& x : mid) x /= static_cast<long>(c.vertices.size());
    if (locate(s, mid).where == Local::Where::inside) {
      out.push_back(piece_of(to_points(c.vertices)));
      check_count(out.size(), o);
    }
  }
  return out;
}

}  // namespace

std::vector<ConvexPiece> convex_pieces(const Shape& s, const DecompositionOptions& o) {
  if (const auto* poly = std::get_if<Polygon>(&s.body)) {
    if (convex_polygon(*poly)) return {piece_of(poly->vertices)};
    std::vector<ConvexPiece> out;
    for (const auto& t : triangulate(*poly)) {
      check_time_limit("cutting a polygon into convex pieces");
      out.push_back(piece_of({poly->vertices[t[0]], poly->vertices[t[1]], poly->vertices[t[2]]}));
      check_count(out.size(), o);
    }
    return out;
  }
  const auto& p = std::get<Polyhedron>(s.body);
  const Solid solid(p);
  const std::vector<std::size_t> used = used_vertices(p);
  if (convex_polyhedron(solid, used)) return {piece_of(corner_candidates(p, used))};
  return decompose(solid, face_planes(solid), o);
}

}  // namespace polycone::geometry
