// The convex pieces of a shape (convex_pieces.hpp).
//
// Polygons: itself when convex, else its ear-clipping triangles. Polyhedra: itself when
// convex (a linear test), else the inside leaves of a solid BSP autopartition (Paterson and
// Yao; Thibault and Naylor) in exact rationals: a node takes the plane of one of the surface
// fragments inside its cell, splits the fragments by it (exact convex polygon clipping),
// consumes those on the plane, and clips its cell, an exact convex polyhedron, into the two
// children's cells. A child without fragments lies wholly inside or outside the solid: the
// chosen fragment's outward normal decides (the side it points to is outside, the other
// inside), since the points just behind the fragment are inside and the cell's interior
// meets no surface. The inside cells are the pieces: union the solid, interiors disjoint.
#include "polycone/geometry/convex_pieces.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <string>
#include <utility>
#include <variant>

#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/geometry/polygon.hpp"
#include "polycone/geometry/polyhedron.hpp"
#include "solid.hpp"
#include "vec.hpp"

namespace polycone::geometry {

using namespace detail;

namespace {

constexpr const char* kWhat = "cutting a polyhedron into convex pieces";

// The limit on pieces: the options', unless the budget overrides its key (the CLI's
// --max-convex-pieces).
std::size_t most_pieces(const DecompositionOptions& o) {
  return static_cast<std::size_t>(current_budget().limit("max_convex_pieces", o.max_pieces));
}

void check_count(std::size_t count, std::size_t most) {
  if (count > most)
    throw LimitError("the convex decomposition of a shape has more than " + std::to_string(most) +
                     " pieces (" + option_key("max_convex_pieces") + "); raise it");
}

// ---- Polygons.

bool convex_polygon(const Polygon& p) {
  const std::vector<Point2> v = typed<2>(p.vertices);
  for (std::size_t i = 0; i < v.size(); ++i)
    if (orientation(v[i], v[(i + 1) % v.size()], v[(i + 2) % v.size()]) < 0) return false;
  return true;
}

// A convex counter-clockwise polygon with no straight vertex: its edges are its facets.
ConvexPiece polygon_piece(std::vector<Point> v) {
  ConvexPiece out;
  const std::vector<Point2> p = typed<2>(v);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point2 n = outward_normal(p[i], p[(i + 1) % p.size()]);
    out.offsets.push_back(dot(n, p[i]));
    out.normals.push_back(to_point(n));
  }
  out.vertices = std::move(v);
  return out;
}

// ---- Exact side-of-plane tests with a double filter.

using D3 = std::array<double, 3>;

D3 approx(const Point3& p) { return {p[0].get_d(), p[1].get_d(), p[2].get_d()}; }

// A plane n . x = c with n a primitive integer vector, and its doubles.
struct PlaneRec {
  Point3 n;
  Rational c;
  D3 nd{};
  double cd = 0;
  std::array<Integer, 4> z;  // the integer form z[0..2] . x = z[3]
};

PlaneRec make_plane(const Point3& n, const Rational& c) {
  PlaneRec p{n, c, approx(n), c.get_d(), {}};
  const Integer& q = c.get_den();
  for (std::size_t k = 0; k < 3; ++k) p.z[k] = n[k].get_num() * q;
  p.z[3] = c.get_num();
  return p;
}

// The point on three planes whose normals are independent, by Cramer's rule on their
// integer forms (one division per coordinate: cheaper than a chain of rational steps).
Point3 meet(const PlaneRec& a, const PlaneRec& b, const PlaneRec& c) {
  using Col = std::array<const Integer*, 3>;
  auto det = [](const Col& u, const Col& v, const Col& w) {
    return Integer(*u[0] * (*v[1] * *w[2] - *v[2] * *w[1]) -
                   *u[1] * (*v[0] * *w[2] - *v[2] * *w[0]) +
                   *u[2] * (*v[0] * *w[1] - *v[1] * *w[0]));
  };
  // the columns of the three planes' rows (A, B, C) and their right-hand sides D
  const Col x{&a.z[0], &b.z[0], &c.z[0]}, y{&a.z[1], &b.z[1], &c.z[1]},
      z{&a.z[2], &b.z[2], &c.z[2]}, d{&a.z[3], &b.z[3], &c.z[3]};
  const Integer den = det(x, y, z);
  Point3 out{Rational(det(d, y, z), den), Rational(det(x, d, z), den), Rational(det(x, y, d), den)};
  for (Rational& r : out) r.canonicalize();
  return out;
}

// The sign of n . x - c. The doubles nd, cd and xd are the exact values rounded toward zero
// (mpq_get_d), each within a relative 2^-52; the products and sums add at most 5 more
// roundings of 2^-53 relative to M = sum |n_i x_i| + |c|; so the computed value is within
// 16 * 2^-52 * M (< 4e-15 M) of the exact one, plus 1e-300 for underflow. Outside that band
// its sign is the exact sign; inside it, the sign is computed exactly.
int side(const PlaneRec& p, const Point3& x, const D3& xd) {
  const double a = p.nd[0] * xd[0], b = p.nd[1] * xd[1], c = p.nd[2] * xd[2];
  const double s = a + b + c - p.cd;
  const double m = std::fabs(a) + std::fabs(b) + std::fabs(c) + std::fabs(p.cd);
  if (std::isfinite(m)) {
    const double bound = 1e-14 * m + 1e-300;
    if (s > bound) return 1;
    if (s < -bound) return -1;
  }
  return side_of_plane(p.n, p.c, x);
}

// The point where the segment a -> b crosses the plane (a and b strictly on either side).
Point3 crossing(const PlaneRec& p, const Point3& a, const Point3& b) {
  const Point3 ab = b - a;
  const Rational t = (p.c - dot(p.n, a)) / dot(p.n, ab);
  return a + ab * t;
}

// ---- The planes: each geometric plane once (index g), as two oriented records 2g and
// 2g + 1 (the opposite normal).

struct Planes {
  std::vector<PlaneRec> rec;
  std::map<std::pair<Point3, Rational>, std::uint32_t> index;  // canonical (n, c) -> g

  // The oriented record of the plane n . x = c (n primitive).
  std::uint32_t add(const Point3& n, const Rational& c) {
    const auto nonzero = std::find_if(n.begin(), n.end(), [](const Rational& x) { return x != 0; });
    const bool flip = *nonzero < 0;
    const Point3 cn = flip ? -n : n;
    const Rational cc = flip ? Rational(-c) : c;
    auto [it, fresh] =
        index.emplace(std::make_pair(cn, cc), static_cast<std::uint32_t>(rec.size()));
    if (fresh) {
      rec.push_back(make_plane(cn, cc));
      rec.push_back(make_plane(-cn, -cc));
    }
    return it->second + (flip ? 1 : 0);
  }
};

// ---- Convex cells: exact convex polyhedra, clipped by planes.

struct CellFace {
  std::uint32_t plane;              // oriented record: the outward normal
  std::vector<std::uint32_t> loop;  // counter-clockwise seen from outside
};

struct Cell {
  std::vector<Point3> v;
  std::vector<D3> vd;
  std::vector<CellFace> faces;
};

// The part of the cell where the plane rec `below` (outward) has n . x <= c, given the
// sides of the cell's vertices for it; empty when that part has no interior.
std::optional<Cell> clip_cell(const Cell& cell, const std::vector<int>& sides, std::uint32_t below,
                              const Planes& planes) {
  const bool some_below = std::find(sides.begin(), sides.end(), -1) != sides.end();
  const bool some_above = std::find(sides.begin(), sides.end(), 1) != sides.end();
  if (!some_below) return std::nullopt;
  if (!some_above) return cell;
  const PlaneRec& h = planes.rec[below];
  Cell out;
  constexpr std::uint32_t kNone = UINT32_MAX;
  std::vector<std::uint32_t> renum(cell.v.size(), kNone);
  for (std::size_t i = 0; i < cell.v.size(); ++i)
    if (sides[i] <= 0) {
      renum[i] = static_cast<std::uint32_t>(out.v.size());
      out.v.push_back(cell.v[i]);
      out.vd.push_back(cell.vd[i]);
    }
  // The crossing points: one per edge that crosses the plane, the meet of the two faces'
  // planes along that edge with the plane.
  struct Cut {
    std::uint32_t vertex;
    std::array<std::uint32_t, 2> planes;
  };
  std::map<std::pair<std::uint32_t, std::uint32_t>, Cut> cut;  // edge -> its crossing
  auto crossing_of = [&](std::uint32_t a, std::uint32_t b, std::uint32_t face_plane) {
    const std::pair<std::uint32_t, std::uint32_t> key{std::min(a, b), std::max(a, b)};
    const Cut fresh_cut{static_cast<std::uint32_t>(out.v.size()), {face_plane, face_plane}};
    auto [it, fresh] = cut.emplace(key, fresh_cut);
    if (fresh) {
      out.v.emplace_back();
      out.vd.emplace_back();
    } else {
      it->second.planes[1] = face_plane;
    }
    return it->second.vertex;
  };
  // The cap's edges: each face cut by the plane, or with an edge on it, has one edge on the
  // plane, which the cap runs the other way: cap_next[w] = u for a face's edge u -> w.
  std::map<std::uint32_t, std::uint32_t> cap_next;
  for (const CellFace& f : cell.faces) {
    bool below_here = false;
    for (std::uint32_t i : f.loop) below_here = below_here || sides[i] < 0;
    if (!below_here) continue;  // above the plane, or only touching it
    CellFace g{f.plane, {}};
    std::vector<bool> on;  // g's vertices on the plane
    for (std::size_t k = 0; k < f.loop.size(); ++k) {
      const std::uint32_t a = f.loop[k], b = f.loop[(k + 1) % f.loop.size()];
      if (sides[a] <= 0) {
        g.loop.push_back(renum[a]);
        on.push_back(sides[a] == 0);
      }
      if (sides[a] * sides[b] < 0) {
        g.loop.push_back(crossing_of(a, b, f.plane));
        on.push_back(true);
      }
    }
    for (std::size_t k = 0; k < g.loop.size(); ++k) {
      const std::size_t l = (k + 1) % g.loop.size();
      if (on[k] && on[l]) cap_next[g.loop[l]] = g.loop[k];
    }
    out.faces.push_back(std::move(g));
  }
  for (const auto& [edge, c] : cut) {
    out.v[c.vertex] = meet(planes.rec[c.planes[0]], planes.rec[c.planes[1]], h);
    out.vd[c.vertex] = approx(out.v[c.vertex]);
  }
  CellFace cap{below, {}};
  const std::uint32_t first = cap_next.begin()->first;
  std::uint32_t at = first;
  do {
    cap.loop.push_back(at);
    at = cap_next.at(at);
  } while (at != first && cap.loop.size() <= cap_next.size());
  out.faces.push_back(std::move(cap));
  return out;
}

ConvexPiece cell_piece(const Cell& c, const Planes& planes) {
  ConvexPiece out;
  for (const Point3& x : c.v) out.vertices.push_back(to_point(x));
  for (const CellFace& f : c.faces) {
    out.normals.push_back(to_point(planes.rec[f.plane].n));
    out.offsets.push_back(planes.rec[f.plane].c);
  }
  return out;
}

// ---- The fragments of the surface: convex polygons on the mesh's face planes.

struct Pool {  // the fragments' vertices
  std::vector<Point3> v;
  std::vector<D3> vd;
  std::uint32_t add(Point3 x) {
    vd.push_back(approx(x));
    v.push_back(std::move(x));
    return static_cast<std::uint32_t>(v.size() - 1);
  }
};

struct Fragment {
  std::uint32_t plane;  // oriented record: the solid's outward normal
  std::vector<std::uint32_t> loop;
};

// Where a fragment lies against a plane.
enum class Place { back, front, on, split };

Place place(const Fragment& f, std::uint32_t plane, const Planes& planes, const Pool& pool,
            std::vector<int>& sides) {
  if ((f.plane >> 1) == (plane >> 1)) return Place::on;
  const PlaneRec& h = planes.rec[plane];
  sides.resize(f.loop.size());
  bool below = false, above = false;
  for (std::size_t i = 0; i < f.loop.size(); ++i) {
    sides[i] = side(h, pool.v[f.loop[i]], pool.vd[f.loop[i]]);
    below = below || sides[i] < 0;
    above = above || sides[i] > 0;
  }
  if (below && above) return Place::split;
  if (below) return Place::back;
  if (above) return Place::front;
  return Place::on;  // cannot happen for a fragment of another plane (it has area)
}

// Splits a fragment that crosses the plane into its parts below and above.
void split(const Fragment& f, const std::vector<int>& sides, std::uint32_t plane,
           const Planes& planes, Pool& pool, Fragment& back, Fragment& front) {
  back = {f.plane, {}};
  front = {f.plane, {}};
  for (std::size_t k = 0; k < f.loop.size(); ++k) {
    const std::size_t l = (k + 1) % f.loop.size();
    const std::uint32_t a = f.loop[k], b = f.loop[l];
    if (sides[k] <= 0) back.loop.push_back(a);
    if (sides[k] >= 0) front.loop.push_back(a);
    if (sides[k] * sides[l] < 0) {
      // the same point for both sides, computed from the lower-numbered end for symmetry
      const std::uint32_t x =
          pool.add(crossing(planes.rec[plane], pool.v[std::min(a, b)], pool.v[std::max(a, b)]));
      back.loop.push_back(x);
      front.loop.push_back(x);
    }
  }
}

// The plane to split at: among a sample of the fragments' planes, the one that splits the
// fewest fragments of a sample of them, then the one that balances the two sides best.
std::uint32_t choose_plane(const std::vector<Fragment>& frags, const Planes& planes,
                           const Pool& pool, std::vector<int>& sides) {
  constexpr std::size_t kCandidates = 8, kSample = 400;
  const std::size_t n = frags.size();
  const std::size_t cstep = std::max<std::size_t>(1, n / kCandidates);
  const std::size_t sstep = std::max<std::size_t>(1, n / kSample);
  std::uint32_t best = frags[0].plane;
  long best_score = -1;
  std::vector<std::uint32_t> tried;
  for (std::size_t c = 0; c < n; c += cstep) {
    const std::uint32_t plane = frags[c].plane;
    if (std::find(tried.begin(), tried.end(), plane >> 1) != tried.end()) continue;
    tried.push_back(plane >> 1);
    long splits = 0, front = 0, back = 0;
    for (std::size_t i = 0; i < n; i += sstep) {
      switch (place(frags[i], plane, planes, pool, sides)) {
        case Place::split:
          ++splits;
          break;
        case Place::front:
          ++front;
          break;
        case Place::back:
          ++back;
          break;
        case Place::on:
          break;
      }
    }
    // a plane that leaves one side without fragments costs no split and ends that side
    const long score =
        splits == 0 && (front == 0 || back == 0) ? 0 : 1 + 4 * splits + std::labs(front - back);
    if (best_score < 0 || score < best_score) {
      best_score = score;
      best = plane;
    }
    if (best_score == 0) break;
  }
  return best;
}

// ---- Convex polyhedra: the linear test.

// Whether the closed surface bounds a convex body: it is connected and locally convex at
// every edge (the dihedral angle below 180 degrees or flat) and at every vertex (the
// vertices joined to it lie on or below the planes of its faces), which for a closed
// surface without self-intersections makes it the boundary of a convex body (van
// Heijenoort's theorem on locally convex surfaces).
bool convex_polyhedron(const Solid& s) {
  const Polyhedron& p = s.mesh;
  const std::size_t nt = p.triangles.size();
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> run_by;  // (a, b) -> triangle
  for (std::size_t t = 0; t < nt; ++t) {
    if ((t & 0xfff) == 0) check_time_limit(kWhat);
    for (std::size_t e = 0; e < 3; ++e)
      run_by[{p.triangles[t][e], p.triangles[t][(e + 1) % 3]}] = t;
  }
  std::vector<std::size_t> parent(nt);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  std::size_t step = 0;
  for (const auto& [ab, t] : run_by) {
    if ((++step & 0xfff) == 0) check_time_limit(kWhat);
    const std::size_t u = run_by.at({ab.second, ab.first});
    parent[root(t)] = root(u);
    if (p.face_of[t] == p.face_of[u]) continue;
    // (n_t x n_u) . (b - a) > 0 where t runs a -> b: a convex edge (as in locate.cpp)
    if (sign_of_dot(cross(s.normal(t), s.normal(u)), s.vertices[ab.second] - s.vertices[ab.first]) <
        0)
      return false;
  }
  for (std::size_t t = 0; t < nt; ++t)
    if (root(t) != root(0)) return false;
  // At each vertex: its neighbours against its distinct face planes.
  std::vector<std::vector<std::size_t>> faces_at(p.vertices.size()), next_to(p.vertices.size());
  for (std::size_t t = 0; t < nt; ++t)
    for (std::size_t e = 0; e < 3; ++e) {
      faces_at[p.triangles[t][e]].push_back(p.face_of[t]);
      next_to[p.triangles[t][e]].push_back(p.triangles[t][(e + 1) % 3]);
    }
  for (std::size_t v = 0; v < p.vertices.size(); ++v) {
    if ((v & 0xff) == 0) check_time_limit(kWhat);
    auto& f = faces_at[v];
    std::sort(f.begin(), f.end());
    f.erase(std::unique(f.begin(), f.end()), f.end());
    if (f.size() < 3) continue;  // inside a face or an edge: the edge test decided
    for (std::size_t face : f) {
      const Point3& n = s.normals[face];
      for (std::size_t w : next_to[v])
        if (sign_of_dot(n, s.vertices[w] - s.vertices[v]) > 0) return false;
    }
  }
  return true;
}

// A convex polyhedron's piece: its corners are the vertices on three or more faces (a
// vertex on one face plane is inside that planar face, one on two inside an edge), its
// facets its faces (in a convex body each plane holds one face).
ConvexPiece convex_piece(const Solid& s) {
  const Polyhedron& p = s.mesh;
  std::vector<std::vector<std::size_t>> faces_at(p.vertices.size());
  std::vector<std::size_t> first(p.face_normals.size(), p.triangles.size());
  for (std::size_t t = 0; t < p.triangles.size(); ++t) {
    if (first[p.face_of[t]] == p.triangles.size()) first[p.face_of[t]] = t;
    for (std::size_t v : p.triangles[t]) faces_at[v].push_back(p.face_of[t]);
  }
  ConvexPiece out;
  for (std::size_t i = 0; i < faces_at.size(); ++i) {
    auto& f = faces_at[i];
    std::sort(f.begin(), f.end());
    if (std::unique(f.begin(), f.end()) - f.begin() >= 3) out.vertices.push_back(p.vertices[i]);
  }
  for (std::size_t f = 0; f < first.size(); ++f) {
    out.normals.push_back(p.face_normals[f]);
    out.offsets.push_back(dot(s.normals[f], s.corner(first[f], 0)));
  }
  return out;
}

// ---- The autopartition.

std::vector<ConvexPiece> decompose(const Solid& s, const DecompositionOptions& o) {
  const Polyhedron& p = s.mesh;
  Planes planes;
  Pool pool;
  for (const Point3& x : s.vertices) pool.add(x);
  // The fragments: the triangles, on their faces' planes.
  std::vector<std::uint32_t> face_plane(p.face_normals.size(), UINT32_MAX);
  std::vector<Fragment> root;
  root.reserve(p.triangles.size());
  for (std::size_t t = 0; t < p.triangles.size(); ++t) {
    if ((t & 0xfff) == 0) check_time_limit(kWhat);
    std::uint32_t& fp = face_plane[p.face_of[t]];
    if (fp == UINT32_MAX) fp = planes.add(s.normal(t), dot(s.normal(t), s.corner(t, 0)));
    root.push_back({fp,
                    {static_cast<std::uint32_t>(p.triangles[t][0]),
                     static_cast<std::uint32_t>(p.triangles[t][1]),
                     static_cast<std::uint32_t>(p.triangles[t][2])}});
  }
  // The root cell: the bounding box.
  const std::vector<std::size_t> used = used_vertices(p);
  Point3 lo = s.vertices[used[0]], hi = lo;
  for (std::size_t i : used)
    for (std::size_t k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], s.vertices[i][k]);
      hi[k] = std::max(hi[k], s.vertices[i][k]);
    }
  Cell box;
  for (std::size_t i = 0; i < 8; ++i) {
    box.v.push_back({(i & 1) ? hi[0] : lo[0], (i & 2) ? hi[1] : lo[1], (i & 4) ? hi[2] : lo[2]});
    box.vd.push_back(approx(box.v.back()));
  }
  const std::array<std::array<std::uint32_t, 4>, 6> loops = {
      {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}}};
  for (std::size_t k = 0; k < 6; ++k) {
    Point3 n;
    n[k / 2] = (k % 2) ? 1 : -1;
    const Rational c = (k % 2) ? hi[k / 2] : Rational(-lo[k / 2]);
    box.faces.push_back({planes.add(n, c), {loops[k].begin(), loops[k].end()}});
  }
  struct Task {
    Cell cell;
    std::vector<Fragment> frags;
  };
  std::vector<Task> stack;
  stack.push_back({std::move(box), std::move(root)});
  std::vector<ConvexPiece> out;
  std::vector<int> sides;
  const std::size_t most = most_pieces(o);
  ProgressStage progress("convex pieces");
  while (!stack.empty()) {
    check_time_limit(kWhat);
    Task task = std::move(stack.back());
    stack.pop_back();
    const std::uint32_t plane = choose_plane(task.frags, planes, pool, sides);
    std::vector<Fragment> back, front;
    for (std::size_t i = 0; i < task.frags.size(); ++i) {
      if ((i & 0xff) == 0xff) check_time_limit(kWhat);
      Fragment& f = task.frags[i];
      switch (place(f, plane, planes, pool, sides)) {
        case Place::back:
          back.push_back(std::move(f));
          break;
        case Place::front:
          front.push_back(std::move(f));
          break;
        case Place::on:
          break;
        case Place::split: {
          Fragment b, a;
          split(f, sides, plane, planes, pool, b, a);
          back.push_back(std::move(b));
          front.push_back(std::move(a));
          break;
        }
      }
    }
    task.frags.clear();
    task.frags.shrink_to_fit();
    std::vector<int> cell_sides(task.cell.v.size());
    for (std::size_t i = 0; i < task.cell.v.size(); ++i)
      cell_sides[i] = side(planes.rec[plane], task.cell.v[i], task.cell.vd[i]);
    std::optional<Cell> behind = clip_cell(task.cell, cell_sides, plane, planes);
    if (!front.empty()) {
      for (int& x : cell_sides) x = -x;
      std::optional<Cell> ahead = clip_cell(task.cell, cell_sides, plane ^ 1, planes);
      if (ahead) stack.push_back({std::move(*ahead), std::move(front)});
    }
    if (!behind) continue;
    if (back.empty()) {
      out.push_back(cell_piece(*behind, planes));
      check_count(out.size(), most);
      progress.set_done(out.size());
    } else {
      stack.push_back({std::move(*behind), std::move(back)});
    }
  }
  return out;
}

}  // namespace

std::vector<ConvexPiece> convex_pieces(const Shape& s, const DecompositionOptions& o) {
  if (const auto* poly = std::get_if<Polygon>(&s.body)) {
    if (convex_polygon(*poly)) return {polygon_piece(poly->vertices)};
    const std::size_t most = most_pieces(o);
    std::vector<ConvexPiece> out;
    for (const auto& t : triangulate(*poly)) {
      check_time_limit("cutting a polygon into convex pieces");
      out.push_back(
          polygon_piece({poly->vertices[t[0]], poly->vertices[t[1]], poly->vertices[t[2]]}));
      check_count(out.size(), most);
    }
    return out;
  }
  const Solid solid(std::get<Polyhedron>(s.body));
  if (convex_polyhedron(solid)) return {convex_piece(solid)};
  return decompose(solid, o);
}

}  // namespace polycone::geometry
