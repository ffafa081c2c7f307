#include "polycone/geometry/polyhedron.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <numeric>
#include <optional>
#include <utility>

#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/geometry/polygon.hpp"
#include "self_intersection.hpp"
#include "vec.hpp"

namespace polycone::geometry {

using namespace detail;

namespace {

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw InputError(where + ": " + what);
}

std::string edge_name(std::size_t a, std::size_t b) {
  return std::to_string(std::min(a, b)) + "-" + std::to_string(std::max(a, b));
}

// Whether the closed segments [a, b] and [c, d] of the plane meet.
bool segments_meet(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const int o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  const int o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && on_segment(c, a, b)) || (o2 == 0 && on_segment(d, a, b)) ||
         (o3 == 0 && on_segment(a, c, d)) || (o4 == 0 && on_segment(b, c, d));
}

// Triangulates face k after checking it: indices in range and distinct, the polygon planar
// and simple. A convex face (every turn the same way about its normal, its vertices in
// order about the first) is fanned; any other simple face is cut into triangles exactly by
// ear clipping in its plane projected onto a coordinate plane.
void fan(const std::vector<Point3>& v, const std::vector<std::size_t>& f, std::size_t k,
         const std::string& where, Polyhedron& out) {
  const std::string at = where + ": face " + std::to_string(k);
  if (f.size() < 3) fail(at, "a face needs at least 3 vertices, got " + std::to_string(f.size()));
  for (std::size_t i = 0; i < f.size(); ++i)
    if (f[i] >= v.size())
      fail(at, "vertex index " + std::to_string(f[i]) + " is out of range (there are " +
                   std::to_string(v.size()) + " vertices)");
  std::vector<std::size_t> sorted = f;  // a face may have any number of vertices: no n^2
  std::sort(sorted.begin(), sorted.end());
  const auto twice = std::adjacent_find(sorted.begin(), sorted.end());
  if (twice != sorted.end()) fail(at, "vertex " + std::to_string(*twice) + " appears twice");
  Point3 normal;  // Newell's normal: exact for a planar polygon
  for (std::size_t i = 0; i < f.size(); ++i) normal += cross(v[f[i]], v[f[(i + 1) % f.size()]]);
  if (is_zero(normal)) fail(at, "the face is degenerate (its vertices are collinear)");
  const std::size_t n = f.size();
  for (std::size_t i = 0; i < n; ++i)
    if (sign_of_dot(normal, v[f[i]] - v[f[0]]) != 0)
      fail(at, "the face is not planar (vertex " + std::to_string(f[i]) + " is off its plane)");
  bool convex = true;
  for (std::size_t i = 0; i < n && convex; ++i) {
    const Point3& a = v[f[i]];
    const Point3& b = v[f[(i + 1) % n]];
    const Point3& c = v[f[(i + 2) % n]];
    convex = sign_of_dot(cross(b - a, c - b), normal) > 0;
  }
  for (std::size_t i = 1; i + 1 < n && convex; ++i)  // winding once, not a star
    convex = sign_of_dot(cross(v[f[i]] - v[f[0]], v[f[i + 1]] - v[f[0]]), normal) > 0;
  if (convex) {
    for (std::size_t i = 1; i + 1 < n; ++i) {
      out.triangles.push_back({f[0], f[i], f[i + 1]});
      out.source_face.push_back(k);
    }
    return;
  }
  // Projected along the normal's largest axis (turned counter-clockwise below).
  const std::size_t axis = drop_axis(normal);
  std::vector<std::size_t> ring = f;
  std::vector<Point2> q;
  q.reserve(ring.size());
  for (std::size_t i : ring) q.push_back(project(v[i], axis));
  // Simple: no two edges meet but adjacent ones at their common vertex (which must not fold
  // back along the edge before it).
  for (std::size_t i = 0; i < n; ++i) {
    if ((i & 0x3f) == 0) check_time_limit("checking a polyhedron");
    const Point2 &a = q[i], &b = q[(i + 1) % n];
    const Point2& c = q[(i + 2) % n];
    if (orientation(a, b, c) == 0 && dot(b - a, c - b) < 0)
      fail(at, "the face is not simple (it folds back at vertex " +
                   std::to_string(ring[(i + 1) % n]) + ")");
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent across vertex 0
      if (segments_meet(a, b, q[j], q[(j + 1) % n]))
        fail(at, "the face is not simple (its edges " + std::to_string(ring[i]) + "-" +
                     std::to_string(ring[(i + 1) % n]) + " and " + std::to_string(ring[j]) + "-" +
                     std::to_string(ring[(j + 1) % n]) + " meet)");
    }
  }
  Rational area = 0;
  for (std::size_t i = 0; i < n; ++i) area += cross2(q[i], q[(i + 1) % n]);
  if (area < 0) {
    std::reverse(ring.begin(), ring.end());
    std::reverse(q.begin(), q.end());
  }
  Polygon polygon;
  for (const Point2& x : q) polygon.vertices.push_back(to_point(x));
  for (const auto& t : triangulate(polygon)) {
    std::array<std::size_t, 3> tri{ring[t[0]], ring[t[1]], ring[t[2]]};
    if (area < 0) std::swap(tri[1], tri[2]);  // back to the face's own turning
    out.triangles.push_back(tri);
    out.source_face.push_back(k);
  }
}

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

using Wide3 = std::array<Wide, 3>;

// The cross product (b - a) x (c - a) of grid points, exact (components below 2^75).
Wide3 grid_normal(const GridPoint& a, const GridPoint& b, const GridPoint& c) {
  const Wide ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
  const Wide vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
  return {uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx};
}

Wide wide_abs(Wide x) { return x < 0 ? -x : x; }

Wide wide_gcd(Wide a, Wide b) {
  a = wide_abs(a), b = wide_abs(b);
  while (b != 0) {
    const Wide r = a % b;
    a = b, b = r;
  }
  return a;
}

// The primitive positive multiple of a nonzero vector (as kernel::primitive()).
Wide3 grid_primitive(Wide3 n) {
  const Wide g = wide_gcd(wide_gcd(n[0], n[1]), n[2]);
  for (Wide& x : n) x /= g;
  return n;
}

Integer wide_integer(Wide x) {
  const bool negative = x < 0;
  const auto u = static_cast<UWide>(negative ? -x : x);
  Integer z = static_cast<unsigned long>(static_cast<std::uint64_t>(u >> 64));
  mpz_mul_2exp(z.get_mpz_t(), z.get_mpz_t(), 64);
  z += static_cast<unsigned long>(static_cast<std::uint64_t>(u));
  if (negative) z = -z;
  return z;
}

// a . (b x c) of grid points (below 2^113 in magnitude).
Wide grid_det(const GridPoint& a, const GridPoint& b, const GridPoint& c) {
  const Wide bx = b[0], by = b[1], bz = b[2], cx = c[0], cy = c[1], cz = c[2];
  return a[0] * (by * cz - bz * cy) + a[1] * (bz * cx - bx * cz) + a[2] * (bx * cy - by * cx);
}

struct EdgeUse {
  std::size_t lo, hi, t;
  bool operator<(const EdgeUse& o) const {
    return lo != o.lo ? lo < o.lo : hi != o.hi ? hi < o.hi : t < o.t;
  }
};

}  // namespace

Polyhedron make_polyhedron(const std::vector<Point>& vertices,
                           const std::vector<std::vector<std::size_t>>& faces,
                           const std::string& where, Facing facing) {
  return detail::make_polyhedron_in(vertices, faces, where, facing, true);
}

Polyhedron detail::make_polyhedron_in(const std::vector<Point>& vertices,
                                      const std::vector<std::vector<std::size_t>>& faces,
                                      const std::string& where, Facing facing, bool integers) {
  for (std::size_t i = 0; i < vertices.size(); ++i)
    if (vertices[i].size() != 3)
      fail(where + ": vertex " + std::to_string(i),
           "expected 3 numbers, got " + std::to_string(vertices[i].size()));
  if (faces.size() < 4)
    fail(where, "a closed surface needs at least 4 faces, got " + std::to_string(faces.size()));
  // Integer coordinates over one denominator when they are small enough (meshes snapped to a
  // grid): the checks and normals of triangles in integers; rationals otherwise, and for the
  // other faces. Both give the same signs, so the same results and messages.
  const std::optional<std::vector<GridPoint>> grid =
      integers ? integer_grid(vertices) : std::nullopt;
  std::vector<Point3> corner;
  const auto corners = [&]() -> const std::vector<Point3>& {
    if (corner.empty() && !vertices.empty()) corner = typed<3>(vertices);
    return corner;
  };
  Polyhedron p;
  p.vertices = vertices;
  for (std::size_t k = 0; k < faces.size(); ++k) {
    if ((k & 0xff) == 0) check_time_limit("checking a polyhedron");
    const std::vector<std::size_t>& f = faces[k];
    if (grid && f.size() == 3 && f[0] < vertices.size() && f[1] < vertices.size() &&
        f[2] < vertices.size() && f[0] != f[1] && f[0] != f[2] && f[1] != f[2]) {
      // A triangle: Newell's normal is (b - a) x (c - a), and a triangle with a nonzero one
      // is planar and convex (fan() fans it as it is).
      const Wide3 n = grid_normal((*grid)[f[0]], (*grid)[f[1]], (*grid)[f[2]]);
      if (n[0] == 0 && n[1] == 0 && n[2] == 0)
        fail(where + ": face " + std::to_string(k),
             "the face is degenerate (its vertices are collinear)");
      p.triangles.push_back({f[0], f[1], f[2]});
      p.source_face.push_back(k);
      continue;
    }
    fan(corners(), f, k, where, p);
  }
  const std::size_t nt = p.triangles.size();
  // Each undirected edge must be used by exactly two triangles, once in each direction: the
  // uses sorted by (lo, hi) and triangle, checked edge by edge in that order.
  std::vector<EdgeUse> uses;
  uses.reserve(3 * nt);
  for (std::size_t t = 0; t < nt; ++t) {
    if ((t & 0xfff) == 0) check_time_limit("checking a polyhedron");
    for (std::size_t e = 0; e < 3; ++e) {
      const std::size_t a = p.triangles[t][e], b = p.triangles[t][(e + 1) % 3];
      uses.push_back({std::min(a, b), std::max(a, b), t});
    }
  }
  std::sort(uses.begin(), uses.end());
  auto runs = [&](std::size_t t, std::size_t a, std::size_t b) {  // triangle t runs a -> b
    for (std::size_t e = 0; e < 3; ++e)
      if (p.triangles[t][e] == a && p.triangles[t][(e + 1) % 3] == b) return true;
    return false;
  };
  for (std::size_t i = 0, j = 0; i < uses.size(); i = j) {
    if ((i & 0xfff) == 0) check_time_limit("checking a polyhedron");
    const std::size_t a = uses[i].lo, b = uses[i].hi;
    for (j = i + 1; j < uses.size() && uses[j].lo == a && uses[j].hi == b;) ++j;
    const std::size_t count = j - i;
    if (count == 1)
      fail(where, "edge " + edge_name(a, b) + " belongs to face " +
                      std::to_string(p.source_face[uses[i].t]) +
                      " only: the surface is not closed");
    if (count > 2) {
      std::string list;
      for (std::size_t m = i; m < j; ++m)
        list += (m > i ? ", " : "") + std::to_string(p.source_face[uses[m].t]);
      fail(where, "edge " + edge_name(a, b) + " is shared by " + std::to_string(count) +
                      " faces (" + list + "): the surface is not manifold");
    }
    if (runs(uses[i].t, a, b) == runs(uses[i + 1].t, a, b))
      fail(where, "faces " + std::to_string(p.source_face[uses[i].t]) + " and " +
                      std::to_string(p.source_face[uses[i + 1].t]) + " run edge " +
                      edge_name(a, b) + " the same way: the surface is not consistently oriented");
  }
  // Each vertex's triangles form one fan: walking across edges around it reaches them all
  // (two sheets that share only a vertex are not a manifold surface). Each directed edge is
  // now run by exactly one triangle: run_by, sorted by (from, to), finds it.
  std::vector<EdgeUse> run_by;  // (from, to, triangle)
  run_by.reserve(3 * nt);
  std::vector<std::size_t> start(vertices.size() + 1, 0);  // vertex -> its triangles in `around`
  for (std::size_t t = 0; t < nt; ++t)
    for (std::size_t e = 0; e < 3; ++e) {
      run_by.push_back({p.triangles[t][e], p.triangles[t][(e + 1) % 3], t});
      ++start[p.triangles[t][e] + 1];
    }
  std::sort(run_by.begin(), run_by.end());
  for (std::size_t v = 0; v < vertices.size(); ++v) start[v + 1] += start[v];
  std::vector<std::size_t> around(3 * nt);  // by vertex, each vertex's triangles in order
  {
    std::vector<std::size_t> next(start.begin(), start.end() - 1);
    for (std::size_t t = 0; t < nt; ++t)
      for (std::size_t e = 0; e < 3; ++e) around[next[p.triangles[t][e]]++] = t;
  }
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    if ((v & 0xff) == 0) check_time_limit("checking a polyhedron");
    const std::size_t count = start[v + 1] - start[v];
    if (count == 0) continue;
    const std::size_t first = around[start[v]];
    std::size_t t = first, seen = 0;
    do {
      const auto& tr = p.triangles[t];
      const std::size_t at = tr[0] == v ? 0 : tr[1] == v ? 1 : 2;
      const std::size_t before = tr[(at + 2) % 3];  // t runs before -> v
      const auto it = std::lower_bound(run_by.begin(), run_by.end(), EdgeUse{v, before, 0});
      t = it->t;  // the edge check found the edge run both ways
      ++seen;
    } while (t != first && seen <= count);
    if (seen != count)
      fail(where, "vertex " + std::to_string(v) +
                      " joins separate sheets of the surface: the surface is not manifold");
  }
  // Six times the signed volume (d^3 times it on the grid); turn the surface outward.
  int volume_sign = 0;
  if (grid) {
    Integer total = 0;
    Wide part = 0;  // below 2^123: flushed every 1024 triangles
    for (std::size_t t = 0; t < nt; ++t) {
      const auto& tr = p.triangles[t];
      part += grid_det((*grid)[tr[0]], (*grid)[tr[1]], (*grid)[tr[2]]);
      if ((t & 0x3ff) == 0x3ff || t + 1 == nt) {
        total += wide_integer(part);
        part = 0;
      }
    }
    volume_sign = sgn(total);
  } else {
    const std::vector<Point3>& c = corners();
    Rational volume = 0;
    for (const auto& t : p.triangles) volume += dot(c[t[0]], cross(c[t[1]], c[t[2]]));
    volume_sign = sgn(volume);
  }
  if (volume_sign == 0) fail(where, "the surface encloses no volume");
  if (volume_sign < 0 && facing == Facing::outward)
    fail(where, "face " + std::to_string(p.source_face[0]) +
                    " turns clockwise seen from outside, as every face does: the surface is "
                    "inverted (its signed volume is negative); reverse the order of each "
                    "face's vertices");
  if (volume_sign < 0)
    for (auto& t : p.triangles) std::swap(t[1], t[2]);
  // Merge coplanar triangles across shared edges (union-find over the edges).
  std::vector<std::size_t> parent(nt);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  if (grid) {
    std::vector<Wide3> normal;
    normal.reserve(nt);
    for (const auto& t : p.triangles) {
      if ((normal.size() & 0xfff) == 0) check_time_limit("checking a polyhedron");
      normal.push_back(grid_primitive(grid_normal((*grid)[t[0]], (*grid)[t[1]], (*grid)[t[2]])));
    }
    for (std::size_t i = 0; i < uses.size(); i += 2)
      if (normal[uses[i].t] == normal[uses[i + 1].t])
        parent[find_root(parent, uses[i].t)] = find_root(parent, uses[i + 1].t);
    std::vector<std::size_t> face_of_root(nt, nt);
    for (std::size_t t = 0; t < nt; ++t) {
      const std::size_t r = find_root(parent, t);
      if (face_of_root[r] == nt) {
        face_of_root[r] = p.face_normals.size();
        const Wide3& n = normal[t];
        p.face_normals.push_back({Rational(wide_integer(n[0])), Rational(wide_integer(n[1])),
                                  Rational(wide_integer(n[2]))});
      }
      p.face_of.push_back(face_of_root[r]);
    }
  } else {
    const std::vector<Point3>& c = corners();
    std::vector<Point3> normal;
    for (const auto& t : p.triangles) {
      if ((normal.size() & 0xfff) == 0) check_time_limit("checking a polyhedron");
      normal.push_back(primitive(cross(c[t[1]] - c[t[0]], c[t[2]] - c[t[0]])));
    }
    for (std::size_t i = 0; i < uses.size(); i += 2)
      if (normal[uses[i].t] == normal[uses[i + 1].t])
        parent[find_root(parent, uses[i].t)] = find_root(parent, uses[i + 1].t);
    std::map<std::size_t, std::size_t> face_of_root;
    for (std::size_t t = 0; t < nt; ++t) {
      const std::size_t r = find_root(parent, t);
      auto [it, fresh] = face_of_root.emplace(r, p.face_normals.size());
      if (fresh) p.face_normals.push_back(to_point(normal[t]));
      p.face_of.push_back(it->second);
    }
  }
  check_self_intersections(p, where, grid ? &*grid : nullptr);  // self_intersection.hpp
  return p;
}

Polyhedron box_polyhedron(const Point& lo, const Point& hi, const std::string& where) {
  if (lo.size() != 3 || hi.size() != 3)
    fail(where, "a spatial box is [[xmin, ymin, zmin], [xmax, ymax, zmax]]");
  for (std::size_t i = 0; i < 3; ++i)
    if (!(lo[i] < hi[i]))
      fail(where, "the box's min " + shown(lo) + " must be below its max " + shown(hi) +
                      " in every coordinate");
  std::vector<Point> v;
  for (std::size_t i = 0; i < 8; ++i)
    v.push_back({(i & 1) ? hi[0] : lo[0], (i & 2) ? hi[1] : lo[1], (i & 4) ? hi[2] : lo[2]});
  // Outward, counter-clockwise seen from outside.
  const std::vector<std::vector<std::size_t>> faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                                       {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  return make_polyhedron(v, faces, where);
}

std::vector<std::size_t> used_vertices(const Polyhedron& p) {
  std::vector<std::size_t> out;
  for (const auto& t : p.triangles) out.insert(out.end(), t.begin(), t.end());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Point volume_centroid(const Polyhedron& p) {
  const std::vector<Point3> v = typed<3>(p.vertices);
  Rational volume6 = 0;  // six times the volume
  Point3 weighted;
  for (const auto& t : p.triangles) {
    const Point3& a = v[t[0]];
    const Point3& b = v[t[1]];
    const Point3& c = v[t[2]];
    const Rational det = dot(a, cross(b, c));
    volume6 += det;
    for (std::size_t k = 0; k < 3; ++k) weighted[k] += det * (a[k] + b[k] + c[k]);
  }
  if (sgn(volume6) != 0) {
    for (auto& x : weighted) x /= 4 * volume6;
    return to_point(weighted);
  }
  const std::vector<std::size_t> used = used_vertices(p);
  Point3 mean;
  for (std::size_t i : used) mean += v[i];
  if (!used.empty())
    for (auto& x : mean) x /= Rational(used.size());
  return to_point(mean);
}

}  // namespace polycone::geometry
