// make_polyhedron() in integers (issue 28: reading big meshes fast): on a mesh whose
// coordinates are integers over one denominator below 2^36 (every snapped mesh), the checks,
// the volume's sign, the normals and the self-intersection check run in 128-bit integers.
// These tests hold the integer path to the rational one (make_polyhedron_in(..., false), the
// code as it was before) on meshes and on thousands of broken ones, result for result and
// message for message, and check the grid's bounds by hand-worked cases.
#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <random>
#include <string>

#include "geometry/mesh_families.hpp"
#include "geometry/self_intersection.hpp"
#include "polycone/core/errors.hpp"

namespace polycone::geometry {
namespace {

using detail::integer_grid;
using detail::make_polyhedron_in;
using families::Mesh;
using families::Q;
using kernel::shown;

// Everything make_polyhedron() gives, or its message.
std::string outcome(const Mesh& m, bool integers, Facing facing = Facing::either) {
  Polyhedron p;
  try {
    p = make_polyhedron_in(m.v, m.f, "m", facing, integers);
  } catch (const InputError& e) {
    return std::string("error: ") + e.what();
  }
  std::string s;
  for (std::size_t t = 0; t < p.triangles.size(); ++t)
    s += std::to_string(p.triangles[t][0]) + " " + std::to_string(p.triangles[t][1]) + " " +
         std::to_string(p.triangles[t][2]) + " face " + std::to_string(p.face_of[t]) + " from " +
         std::to_string(p.source_face[t]) + "\n";
  for (const Point& n : p.face_normals) s += shown(n) + "\n";
  return s;
}

Mesh noisy_sphere(std::size_t rings, std::size_t segments, unsigned seed) {
  return families::star(rings, segments,
                        families::random_radii(rings * segments + 2, 900, 1100, 1000, seed));
}

TEST(MeshGrid, TheGridAndItsBounds) {
  // 1/3 and 1/5 over 15; 7/2 and -1/6 over 6
  const auto g = integer_grid({{Q(1, 3), Q(1, 5), Q(0, 1)}, {Q(7, 2), Q(-1, 6), Q(2, 1)}});
  ASSERT_TRUE(g);
  // d = lcm(3, 5, 2, 6) = 30
  EXPECT_EQ((*g)[0], (detail::GridPoint{10, 6, 0}));
  EXPECT_EQ((*g)[1], (detail::GridPoint{105, -5, 60}));
  const Rational big = Rational(detail::kGridLimit - 1);
  EXPECT_TRUE(integer_grid({{big, -big, Q(0, 1)}}));
  EXPECT_FALSE(integer_grid({{big + 1, Q(0, 1), Q(0, 1)}}));
  EXPECT_FALSE(integer_grid({{-big - 1, Q(0, 1), Q(0, 1)}}));
  // 2^36 - 1 halves: d = 2, numerators 2^37 - 2: too large
  EXPECT_FALSE(integer_grid({{big, Q(1, 2), Q(0, 1)}}));
  Rational tiny(1);
  mpz_mul_2exp(tiny.get_den_mpz_t(), tiny.get_den_mpz_t(), 63);
  EXPECT_FALSE(integer_grid({{tiny, Q(0, 1), Q(0, 1)}}));
}

// The tetrahedron 0, L e_x, L e_y, L e_z at the grid's limit (L = 2^36 - 1) and past it (L =
// 2^36, rationals): its faces' normals are -e_z, -e_y, -e_x and (1, 1, 1), whatever L.
TEST(MeshGrid, TetrahedraAtTheLimit) {
  for (const std::int64_t l : {detail::kGridLimit - 1, detail::kGridLimit}) {
    const Rational L(l), z(0);
    const Mesh m{{{z, z, z}, {L, z, z}, {z, L, z}, {z, z, L}},
                 {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}};
    EXPECT_EQ(bool(integer_grid(m.v)), l < detail::kGridLimit);
    const Polyhedron p = make_polyhedron(m.v, m.f, "tet", Facing::outward);
    ASSERT_EQ(p.face_normals.size(), 4u);
    EXPECT_EQ(shown(p.face_normals[0]), "(0, 0, -1)");
    EXPECT_EQ(shown(p.face_normals[1]), "(0, -1, 0)");
    EXPECT_EQ(shown(p.face_normals[2]), "(-1, 0, 0)");
    EXPECT_EQ(shown(p.face_normals[3]), "(1, 1, 1)");
    EXPECT_EQ(outcome(m, true), outcome(m, false));
    // turned inside out: the volume's sign found negative
    Mesh inverted = m;
    for (auto& f : inverted.f) std::swap(f[1], f[2]);
    EXPECT_EQ(outcome(inverted, true, Facing::outward),
              "error: m: face 0 turns clockwise seen from outside, as every face does: the "
              "surface is inverted (its signed volume is negative); reverse the order of each "
              "face's vertices");
    EXPECT_EQ(outcome(inverted, false, Facing::outward), outcome(inverted, true, Facing::outward));
  }
}

// The mesh with each coordinate rounded to a multiple of 1 / den, then times `scale`.
Mesh snapped(Mesh m, long den, long scale = 1) {
  for (Point& x : m.v)
    for (Rational& c : x) c = Q(std::lround(c.get_d() * static_cast<double>(den)), den) * scale;
  return m;
}

TEST(MeshGrid, FamiliesAgreeWithRationals) {
  // on grids of 1/10^6 (below 2^36 after 3^10 times the sphere: 1.1 * 10^6 * 59049 < 2^36),
  // and off any grid (the box's outer ring, radial projections; the rotated box)
  const std::vector<std::pair<Mesh, bool>> meshes = {
      {snapped(families::holed_box(16, Q(1, 2)), 1000000), true},
      {families::prism(families::L_polygon(), Q(0, 1), Q(2, 1)), true},
      {families::prism(families::bracket_polygon(6), Q(-1, 3), Q(1, 7)), true},
      {noisy_sphere(8, 12, 7), true},
      {snapped(noisy_sphere(12, 16, 8), 1000000, 59049), true},
      {families::holed_box(16, Q(1, 2)), false},
      {families::rotated(families::holed_box(16, Q(0, 1)), 1, 2, 3, 4), false}};
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(bool(integer_grid(meshes[i].first.v)), meshes[i].second);
    const std::string a = outcome(meshes[i].first, true);
    EXPECT_EQ(a.rfind("error", 0), std::string::npos) << a;
    EXPECT_EQ(a, outcome(meshes[i].first, false));
  }
}

// Broken meshes: a vertex moved (onto another, near it, to an edge's midpoint, through the
// surface), an index changed, a face turned, dropped or doubled. Each gives the same triangles
// or the same message in integers as in rationals.
TEST(MeshGrid, BrokenMeshesGiveTheSameMessages) {
  const std::vector<Mesh> bases = {noisy_sphere(6, 10, 3),
                                   snapped(families::holed_box(8, Q(1, 2)), 1000),
                                   families::prism(families::U_polygon(), Q(0, 1), Q(1, 1)),
                                   snapped(noisy_sphere(5, 8, 4), 1000000, 59049)};
  for (const Mesh& m : bases) ASSERT_TRUE(integer_grid(m.v));
  std::mt19937_64 rng(2026);
  std::map<std::string, int> kinds;  // the messages' kinds: what the surface is not
  int passed = 0;
  for (int round = 0; round < 800; ++round) {
    Mesh m = bases[static_cast<std::size_t>(round) % bases.size()];
    const auto pick = [&](std::size_t n) {
      return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
    };
    const std::size_t kind = pick(8), vi = pick(m.v.size()), fi = pick(m.f.size());
    auto& f = m.f[fi];
    switch (kind) {
      case 0:
        m.v[vi] = m.v[pick(m.v.size())];
        break;
      case 1:
        for (Rational& x : m.v[vi]) x += Q(static_cast<long>(pick(201)) - 100, 200);
        break;
      case 2: {
        const Point& a = m.v[f[0]];
        const Point& b = m.v[f[1]];
        m.v[f[2]] = {(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2};
        break;
      }
      case 3:
        for (Rational& x : m.v[vi]) x = -x / 3;
        break;
      case 4:
        f[pick(f.size())] = pick(m.v.size());
        break;
      case 5:
        std::reverse(f.begin(), f.end());
        break;
      case 6:
        m.f.erase(m.f.begin() + static_cast<std::ptrdiff_t>(fi));
        break;
      default:
        m.f.push_back(f);
        break;
    }
    const std::string a = outcome(m, true);
    ASSERT_EQ(a, outcome(m, false)) << "round " << round << " kind " << kind;
    if (a.rfind("error: ", 0) != 0) {
      ++passed;
      continue;
    }
    for (const char* k : {"not closed", "not manifold", "not consistently oriented",
                          "intersects itself", "degenerate", "appears twice", "no volume"})
      if (a.find(k) != std::string::npos) ++kinds[k];
  }
  EXPECT_GT(passed, 50);
  for (const char* k : {"not closed", "not manifold", "not consistently oriented",
                        "intersects itself", "degenerate", "appears twice"})
    EXPECT_GT(kinds[k], 5) << k;
}

}  // namespace
}  // namespace polycone::geometry
