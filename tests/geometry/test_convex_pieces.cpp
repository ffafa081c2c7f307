// Convex decomposition (geometry/convex_pieces.hpp) checked against independent oracles:
// the mesh's volume by the divergence theorem on its triangles (and, for the holed boxes,
// the closed form box minus prism), the pieces' interiors pairwise separated by a plane
// found exactly, and thousands of seeded random rational points classified alike by the
// mesh (geometry::locate) and by the pieces. Rotation by a rational rotation keeps the count
// and the volumes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "geometry/mesh_families.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/geometry/convex_pieces.hpp"
#include "polycone/geometry/kernel.hpp"
#include "polycone/geometry/locate.hpp"
#include "polycone/geometry/polygon.hpp"
#include "polycone/geometry/polyhedron.hpp"

namespace polycone::geometry {
namespace {

using kernel::Point2;
using kernel::Point3;
using namespace families;

// Six times the volume, by the divergence theorem on the triangles.
Rational mesh_volume6(const Polyhedron& p) {
  const auto v = kernel::typed<3>(p.vertices);
  Rational s = 0;
  for (const auto& t : p.triangles) s += dot(v[t[0]], cross(v[t[1]], v[t[2]]));
  return s;
}

// Six times a convex piece's volume: each facet's vertices ordered about their centroid,
// fanned, and joined to the piece's vertex centroid.
Rational piece_volume6(const ConvexPiece& c) {
  const auto v = kernel::typed<3>(c.vertices);
  Point3 g;
  for (const auto& x : v) g += x;
  g *= Q(1, static_cast<long>(v.size()));
  Rational s = 0;
  for (std::size_t f = 0; f < c.normals.size(); ++f) {
    const Point3 n = kernel::typed<3>(c.normals[f]);
    std::vector<Point3> on;
    for (const auto& x : v)
      if (dot(n, x) == c.offsets[f]) on.push_back(x);
    EXPECT_GE(on.size(), 3u) << "a facet with fewer than 3 vertices" << [&] {
      std::string t = "facet " + kernel::shown(n) + " <= " + c.offsets[f].get_str() + " of";
      for (std::size_t e = 0; e < c.normals.size(); ++e)
        t += " " + kernel::shown(kernel::typed<3>(c.normals[e])) + "<=" + c.offsets[e].get_str();
      t += "; vertices";
      for (const auto& x : v) t += " " + kernel::shown(x);
      return t;
    }();
    if (on.size() < 3) continue;
    const std::size_t k = kernel::drop_axis(n);
    Point2 h;
    for (const auto& x : on) h += kernel::project(x, k);
    h *= Q(1, static_cast<long>(on.size()));
    std::sort(on.begin(), on.end(), [&](const Point3& a, const Point3& b) {
      const Point2 pa = kernel::project(a, k) - h, pb = kernel::project(b, k) - h;
      const bool ua = pa[1] > 0 || (pa[1] == 0 && pa[0] > 0);
      const bool ub = pb[1] > 0 || (pb[1] == 0 && pb[0] > 0);
      if (ua != ub) return ua;
      return cross2(pa, pb) > 0;
    });
    for (std::size_t i = 1; i + 1 < on.size(); ++i)
      s += abs(dot(on[0] - g, cross(on[i] - g, on[i + 1] - g)));
  }
  return s;
}

// Each piece is a convex polyhedron: its vertices satisfy its facets, each facet holds three
// of them or more, normals primitive and distinct.
void check_piece(const ConvexPiece& c) {
  ASSERT_GE(c.vertices.size(), 4u);
  ASSERT_EQ(c.normals.size(), c.offsets.size());
  ASSERT_GE(c.normals.size(), 4u);
  for (std::size_t f = 0; f < c.normals.size(); ++f) {
    const Point3 n = kernel::typed<3>(c.normals[f]);
    EXPECT_EQ(kernel::primitive(n), n);
    for (std::size_t g = 0; g < f; ++g) EXPECT_NE(c.normals[g], c.normals[f]);
    for (const auto& x : c.vertices) EXPECT_LE(dot(n, kernel::typed<3>(x)), c.offsets[f]);
  }
}

struct Box3 {
  Point3 lo, hi;
};
Box3 bounds(const ConvexPiece& c) {
  Box3 b{kernel::typed<3>(c.vertices[0]), kernel::typed<3>(c.vertices[0])};
  for (const auto& x : c.vertices)
    for (std::size_t k = 0; k < 3; ++k) {
      b.lo[k] = std::min(b.lo[k], x[k]);
      b.hi[k] = std::max(b.hi[k], x[k]);
    }
  return b;
}

// A plane n . x = c with a on or below it and b on or above it.
bool separates(const Point3& n, const std::vector<Point3>& a, const std::vector<Point3>& b) {
  if (kernel::is_zero(n)) return false;
  Rational top = dot(n, a[0]), bottom = dot(n, b[0]);
  for (const auto& x : a) top = std::max(top, dot(n, x));
  for (const auto& x : b) bottom = std::min(bottom, dot(n, x));
  return top <= bottom;
}

// The edges of a convex piece: pairs of vertices on two common facets.
std::vector<Point3> edge_directions(const ConvexPiece& c) {
  const auto v = kernel::typed<3>(c.vertices);
  std::vector<std::vector<std::size_t>> on(v.size());
  for (std::size_t f = 0; f < c.normals.size(); ++f) {
    const Point3 n = kernel::typed<3>(c.normals[f]);
    for (std::size_t i = 0; i < v.size(); ++i)
      if (dot(n, v[i]) == c.offsets[f]) on[i].push_back(f);
  }
  std::vector<Point3> out;
  for (std::size_t i = 0; i < v.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      std::size_t common = 0;
      for (std::size_t f : on[i]) common += std::count(on[j].begin(), on[j].end(), f);
      if (common >= 2) out.push_back(v[i] - v[j]);
    }
  return out;
}

// Two convex polytopes have disjoint interiors exactly when a plane separates them, and
// then one parallel to a facet of either or to an edge of each does.
bool interiors_disjoint(const ConvexPiece& p, const ConvexPiece& q,
                        const std::vector<Point3>& more_normals) {
  const auto a = kernel::typed<3>(p.vertices), b = kernel::typed<3>(q.vertices);
  for (const auto& n : p.normals)
    if (separates(kernel::typed<3>(n), a, b)) return true;
  for (const auto& n : q.normals)
    if (separates(-kernel::typed<3>(n), a, b)) return true;
  for (const auto& n : more_normals)  // the other pieces' facets: the partition's cuts
    if (separates(n, a, b) || separates(-n, a, b)) return true;
  for (const auto& d : edge_directions(p))
    for (const auto& e : edge_directions(q)) {
      const Point3 n = cross(d, e);
      if (separates(n, a, b) || separates(-n, a, b)) return true;
    }
  return false;
}

// Every pair of pieces whose boxes share a volume, or those of every `stride`-th piece with
// all the others (a large decomposition).
void check_disjoint(const std::vector<ConvexPiece>& pieces, std::size_t stride = 1) {
  std::vector<Box3> box;
  for (const auto& c : pieces) box.push_back(bounds(c));
  std::vector<Point3> normals;
  for (const auto& c : pieces)
    for (const auto& n : c.normals) normals.push_back(kernel::typed<3>(n));
  std::sort(normals.begin(), normals.end());
  normals.erase(std::unique(normals.begin(), normals.end()), normals.end());
  std::size_t tested = 0;
  for (std::size_t i = 0; i < pieces.size(); i += stride)
    for (std::size_t j = 0; j < pieces.size(); ++j) {
      if (j == i || (stride == 1 && j > i)) continue;
      bool apart = false;
      for (std::size_t k = 0; k < 3; ++k)
        apart = apart || box[i].hi[k] <= box[j].lo[k] || box[j].hi[k] <= box[i].lo[k];
      if (apart) continue;
      ++tested;
      ASSERT_TRUE(interiors_disjoint(pieces[i], pieces[j], normals))
          << "pieces " << i << " and " << j;
    }
  (void)tested;
}

// -1 outside every closed piece, 0 in some closed piece but no open one, 1 in an open one
// (the pieces whose boxes hold x tested).
int piece_class(const std::vector<ConvexPiece>& pieces, const std::vector<Box3>& boxes,
                const Point3& x) {
  int best = -1;
  for (std::size_t i = 0; i < pieces.size() && best < 1; ++i) {
    bool in_box = true;
    for (std::size_t k = 0; k < 3; ++k)
      in_box = in_box && boxes[i].lo[k] <= x[k] && x[k] <= boxes[i].hi[k];
    if (!in_box) continue;
    const ConvexPiece& c = pieces[i];
    int here = 1;
    for (std::size_t f = 0; f < c.normals.size() && here >= 0; ++f) {
      const int s = sgn(dot(kernel::typed<3>(c.normals[f]), x) - c.offsets[f]);
      if (s > 0) here = -1;
      if (s == 0) here = 0;
    }
    best = std::max(best, here);
  }
  return best;
}

// Random rational points of the bounding box (seeded), plus the centroids of some
// triangles (on the boundary), classified by the mesh and by the pieces.
void check_points(const Polyhedron& p, const std::vector<ConvexPiece>& pieces, std::size_t count,
                  unsigned seed) {
  const auto v = kernel::typed<3>(p.vertices);
  Point3 lo = v[p.triangles[0][0]], hi = lo;
  for (const auto& t : p.triangles)
    for (std::size_t i : t)
      for (std::size_t k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], v[i][k]);
        hi[k] = std::max(hi[k], v[i][k]);
      }
  std::mt19937_64 rng(seed);
  const long den = 1000003;  // a prime: the points miss the mesh's planes almost surely
  std::uniform_int_distribution<long> u(0, den);
  std::size_t inside = 0, boundary = 0;
  std::vector<Box3> boxes;
  for (const auto& c : pieces) boxes.push_back(bounds(c));
  for (std::size_t n = 0; n < count; ++n) {
    Point3 x;
    for (std::size_t k = 0; k < 3; ++k) x[k] = lo[k] + (hi[k] - lo[k]) * Q(u(rng), den);
    const Local::Where w = locate(p, kernel::to_point(x)).where;
    const int c = piece_class(pieces, boxes, x);
    if (w == Local::Where::outside) {
      EXPECT_EQ(c, -1) << kernel::shown(x);
    } else if (w == Local::Where::inside) {
      EXPECT_GE(c, 0) << kernel::shown(x);
      ++inside;
    } else {
      EXPECT_EQ(c, 0) << kernel::shown(x);
    }
  }
  EXPECT_GT(inside, 0u);
  const std::size_t step = std::max<std::size_t>(1, p.triangles.size() / 200);
  for (std::size_t t = 0; t < p.triangles.size(); t += step) {
    const Point3 g = (v[p.triangles[t][0]] + v[p.triangles[t][1]] + v[p.triangles[t][2]]) * Q(1, 3);
    EXPECT_EQ(piece_class(pieces, boxes, g), 0) << "triangle " << t;
    ++boundary;
  }
  EXPECT_GT(boundary, 0u);
}

// The whole check of one decomposition; returns the pieces.
std::vector<ConvexPiece> check_decomposition(const Polyhedron& p, std::size_t points = 2000,
                                             unsigned seed = 1, std::size_t stride = 1) {
  const std::vector<ConvexPiece> pieces = convex_pieces(Shape{"mesh", p});
  Rational total = 0;
  for (const auto& c : pieces) {
    check_piece(c);
    total += piece_volume6(c);
  }
  EXPECT_EQ(total, mesh_volume6(p));
  check_disjoint(pieces, stride);
  check_points(p, pieces, points, seed);
  return pieces;
}

std::vector<Rational> sorted_volumes(const std::vector<ConvexPiece>& pieces) {
  std::vector<Rational> out;
  for (const auto& c : pieces) out.push_back(piece_volume6(c));
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ConvexPieces, ABoxIsOnePieceWithItsCornersAndFacets) {
  const Polyhedron p = box_polyhedron({0, 0, 0}, {1, 2, 3}, "box");
  const auto pieces = convex_pieces(Shape{"box", p});
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_EQ(pieces[0].vertices.size(), 8u);
  EXPECT_EQ(pieces[0].normals.size(), 6u);
  EXPECT_EQ(piece_volume6(pieces[0]), 36);  // 6 * 1 * 2 * 3
}

TEST(ConvexPieces, AFinelyTriangulatedBoxIsOnePiece) {
  // the cube [0, m]^3, each face an m x m grid of squares cut in two: 12 m^2 triangles
  const std::size_t m = 20;
  Mesh mesh;
  auto id = [&](std::size_t x, std::size_t y, std::size_t z) {
    mesh.v.push_back(R3(static_cast<long>(x), static_cast<long>(y), static_cast<long>(z)));
    return mesh.v.size() - 1;
  };
  std::vector<std::vector<std::vector<std::size_t>>> grid(
      m + 1, std::vector<std::vector<std::size_t>>(m + 1, std::vector<std::size_t>(m + 1, 0)));
  for (std::size_t x = 0; x <= m; ++x)
    for (std::size_t y = 0; y <= m; ++y)
      for (std::size_t z = 0; z <= m; ++z)
        if (x == 0 || y == 0 || z == 0 || x == m || y == m || z == m) grid[x][y][z] = id(x, y, z);
  for (std::size_t axis = 0; axis < 3; ++axis)
    for (std::size_t side = 0; side < 2; ++side)
      for (std::size_t i = 0; i < m; ++i)
        for (std::size_t j = 0; j < m; ++j) {
          auto at = [&](std::size_t a, std::size_t b) {
            std::size_t c[3];
            c[axis] = side * m;
            c[(axis + 1) % 3] = a;
            c[(axis + 2) % 3] = b;
            return grid[c[0]][c[1]][c[2]];
          };
          std::vector<std::size_t> q{at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
          if (side == 0) std::reverse(q.begin(), q.end());
          mesh.f.push_back({q[0], q[1], q[2]});
          mesh.f.push_back({q[0], q[2], q[3]});
        }
  const Polyhedron p = build(mesh);
  ASSERT_EQ(p.triangles.size(), 12 * m * m);
  const auto pieces = convex_pieces(Shape{"cube", p});
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_EQ(pieces[0].vertices.size(), 8u);  // the corners only
  EXPECT_EQ(pieces[0].normals.size(), 6u);
  EXPECT_EQ(piece_volume6(pieces[0]), 6 * m * m * m);
}

TEST(ConvexPieces, BlindAndThroughRoundHoles) {
  for (std::size_t n : {8, 16, 48}) {
    for (const Rational& bottom : {Q(1, 2), Rational(0)}) {
      SCOPED_TRACE("n = " + std::to_string(n) + ", bottom = " + bottom.get_str());
      std::vector<Point2> hole;
      const Polyhedron p = build(holed_box(n, bottom, &hole));
      // closed form: 6 * (the box minus the prism of the hole)
      EXPECT_EQ(mesh_volume6(p), 6 * (32 - twice_area(hole) / 2 * (2 - bottom)));
      const auto pieces = check_decomposition(p, 1500, static_cast<unsigned>(n));
      EXPECT_GE(pieces.size(), 2u);
    }
  }
}

TEST(ConvexPieces, LUAndStaircasePrisms) {
  struct Case {
    std::string name;
    std::vector<Point2> poly;
    std::size_t least;  // the fewest convex pieces: the reflex vertices + 1 for these
  };
  for (const Case& c :
       {Case{"L", L_polygon(), 2}, Case{"U", U_polygon(), 3}, Case{"staircase", staircase(5), 5}}) {
    SCOPED_TRACE(c.name);
    const Polyhedron p = build(prism(c.poly, 0, 2));
    EXPECT_EQ(mesh_volume6(p), 6 * twice_area(c.poly));  // 6 * area * height 2 / 2 ... * 2
    const auto pieces = check_decomposition(p);
    EXPECT_GE(pieces.size(), c.least);
  }
}

TEST(ConvexPieces, NonConvexFacesAreTriangulated) {
  // the U prism with each cap one non-convex octagon face
  const Polyhedron p = build(prism(U_polygon(), 0, 3, true));
  EXPECT_EQ(mesh_volume6(p), 6 * 3 * twice_area(U_polygon()) / 2);
  check_decomposition(p);
}

TEST(ConvexPieces, RandomStarShapedPolyhedron) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const Mesh m = star(6, 8, random_radii(64, 50, 100, 100, seed));
    check_decomposition(build(m), 2000, seed);
  }
}

TEST(ConvexPieces, NoisySphere) {
  // 10 rings of 20 segments: 360 triangles, radii 1 +- 1%; the pairs of every 10th piece.
  // (The exact oracles slow down with the pieces' corners: planes of noisy points meet in
  // rationals of hundreds of digits. The corpus's 10^4-triangle sphere is checked by its
  // own oracle, tests/corpus.)
  const Mesh m = star(10, 20, random_radii(200, 990, 1010, 1000, 7));
  const Polyhedron p = build(m);
  ASSERT_EQ(p.triangles.size(), 2 * 20 * 9u);
  const auto pieces = check_decomposition(p, 300, 7, 10);
  EXPECT_GE(pieces.size(), 20u);
}

TEST(ConvexPieces, RotationKeepsTheCountAndTheVolumes) {
  for (const Mesh& m : {holed_box(16, Q(1, 2)), prism(U_polygon(), 0, 2),
                        star(6, 8, random_radii(64, 50, 100, 100, 5))}) {
    const auto a = convex_pieces(Shape{"a", build(m)});
    const Polyhedron turned = build(rotated(m, 1, 2, 3, 4));
    const auto b = check_decomposition(turned, 500, 3);
    EXPECT_EQ(a.size(), b.size());
    EXPECT_EQ(sorted_volumes(a), sorted_volumes(b));
  }
}

TEST(ConvexPieces, ThePieceLimitNamesItsOption) {
  const Polyhedron p = build(holed_box(16, Q(1, 2)));
  try {
    convex_pieces(Shape{"a", p}, DecompositionOptions{3});
    FAIL() << "no LimitError";
  } catch (const LimitError& e) {
    EXPECT_EQ(e.option_keys(), std::vector<std::string>{"max_convex_pieces"});
  }
}

TEST(ConvexPieces, AStopRequestStopsIt) {
  const Polyhedron p = build(holed_box(48, Q(1, 2)));
  Budget budget;
  budget.request_stop();
  BudgetScope scope(budget);
  EXPECT_THROW(convex_pieces(Shape{"a", p}), Interrupted);
}

TEST(ConvexPieces, NonConvexPolygonsAreTriangles) {
  Polygon l;
  for (const Point2& x : L_polygon()) l.vertices.push_back({x[0], x[1]});
  const auto pieces = convex_pieces(Shape{"l", l});
  ASSERT_EQ(pieces.size(), 4u);  // 6 vertices: 4 triangles
  Rational area = 0;
  for (const auto& c : pieces) {
    ASSERT_EQ(c.vertices.size(), 3u);
    ASSERT_EQ(c.normals.size(), 3u);
    std::vector<Point2> t = kernel::typed<2>(c.vertices);
    area += twice_area(t);
    for (std::size_t f = 0; f < 3; ++f)
      for (const auto& x : t) EXPECT_LE(dot(kernel::typed<2>(c.normals[f]), x), c.offsets[f]);
  }
  EXPECT_EQ(area, twice_area(L_polygon()));
}

}  // namespace
}  // namespace polycone::geometry

namespace polycone::geometry {
namespace {

// ---- Mesh validation (make_polyhedron): each bad surface named by its first bad face,
// edge or vertex.

std::string mesh_error(const std::vector<Point>& v, const families::Faces& f,
                       Facing facing = Facing::either) {
  try {
    make_polyhedron(v, f, "m.obj", facing);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

Point I3(long x, long y, long z) { return {Rational(x), Rational(y), Rational(z)}; }

// The unit tetrahedron, counter-clockwise seen from outside, and its vertices.
const families::Faces kTet = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
std::vector<Point> tet() { return {I3(0, 0, 0), I3(1, 0, 0), I3(0, 1, 0), I3(0, 0, 1)}; }

TEST(MeshValidation, AnOpenSurfaceNamesItsFirstBorderEdge) {
  // a square pyramid without its base
  const std::vector<Point> v = {I3(0, 0, 0), I3(1, 0, 0), I3(1, 1, 0), I3(0, 1, 0), I3(0, 0, 1)};
  EXPECT_EQ(mesh_error(v, {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}}),
            "m.obj: edge 0-1 belongs to face 0 only: the surface is not closed");
}

TEST(MeshValidation, AnEdgeOfFourFacesAndAVertexOfTwoFansAreNotManifold) {
  // two tetrahedra sharing the edge 0-1: the second is the first turned half a turn about x
  std::vector<Point> v = tet();
  v.push_back(I3(0, -1, 0));
  v.push_back(I3(0, 0, -1));
  families::Faces f = kTet;
  for (const auto& t : kTet) {
    std::vector<std::size_t> u;
    for (std::size_t i : t) u.push_back(i == 2 ? 4 : i == 3 ? 5 : i);
    f.push_back(u);
  }
  EXPECT_EQ(mesh_error(v, f),
            "m.obj: edge 0-1 is shared by 4 faces (0, 1, 4, 5): the surface is not manifold");
  // two tetrahedra sharing the vertex 0 only: the second is the first reflected through it
  v = tet();
  for (long s : {1, 2, 3}) v.push_back(I3(s == 1 ? -1 : 0, s == 2 ? -1 : 0, s == 3 ? -1 : 0));
  f = kTet;
  for (const auto& t : kTet)
    f.push_back({t[2] ? t[2] + 3 : 0, t[1] ? t[1] + 3 : 0, t[0] ? t[0] + 3 : 0});
  EXPECT_EQ(mesh_error(v, f),
            "m.obj: vertex 0 joins separate sheets of the surface: the surface is not manifold");
}

TEST(MeshValidation, AFaceTurnedTheOtherWayIsInconsistent) {
  families::Faces f = kTet;
  f[3] = {3, 2, 1};
  EXPECT_EQ(mesh_error(tet(), f),
            "m.obj: faces 0 and 3 run edge 1-2 the same way: the surface is not consistently "
            "oriented");
}

TEST(MeshValidation, AnInsideOutMeshIsInvertedWhereFacesMustFaceOut) {
  families::Faces f;
  for (const auto& t : kTet) f.push_back({t[2], t[1], t[0]});
  EXPECT_EQ(mesh_error(tet(), f, Facing::outward),
            "m.obj: face 0 turns clockwise seen from outside, as every face does: the surface is "
            "inverted (its signed volume is negative); reverse the order of each face's vertices");
  // inline polyhedra may turn either way: turned outward
  EXPECT_EQ(mesh_error(tet(), f), "no error");
  EXPECT_EQ(mesh_error(tet(), kTet, Facing::outward), "no error");
}

TEST(MeshValidation, NonConvexFacesAreCutIntoTrianglesAndCrossingOnesRefused) {
  // the L prism with each cap one hexagon: 6 side quads (12 triangles) and 2 x 4 triangles
  const Polyhedron p = build(prism(L_polygon(), 0, 1, true));
  EXPECT_EQ(p.triangles.size(), 20u);
  EXPECT_EQ(p.face_normals.size(), 8u);  // each cap merged back into one face
  EXPECT_EQ(locate(p, {Q(2, 1), Q(2, 1), Q(1, 2)}).where, Local::Where::outside);  // the notch
  EXPECT_EQ(locate(p, {Q(1, 2), Q(5, 2), Q(1, 2)}).where, Local::Where::inside);
  EXPECT_EQ(locate(p, {Q(2, 1), Q(1, 2), Q(1, 1)}).where, Local::Where::face);  // on the top
  // a pentagram: its edges cross
  const std::vector<Point> star5 = {I3(0, 3, 0), I3(2, -3, 0),  I3(-3, 1, 0),
                                    I3(3, 1, 0), I3(-2, -3, 0), I3(0, 0, 5)};
  EXPECT_EQ(mesh_error(star5, {{0, 1, 2, 3, 4}, {0, 1, 5}, {1, 2, 5}, {2, 3, 5}}),
            "m.obj: face 0: the face is not simple (its edges 0-1 and 2-3 meet)");
}

}  // namespace
}  // namespace polycone::geometry
