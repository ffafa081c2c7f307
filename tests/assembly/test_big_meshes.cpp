// Assemblies of finely triangulated meshes (issue 26): a box of hundreds of triangles plans
// as the same box of 12 does (the same contacts, reduced to the same corners, the same sweep
// cones and the same sequence), and the time limit and a stop request end the planning of
// a box of 50,000 triangles promptly, wherever it is (the convex pieces, the contacts).
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <map>
#include <thread>

#include "polycone/assembly/plan.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/geometry/polyhedron.hpp"

namespace polycone::assembly {
namespace {

using geometry::Point;

// The box [0, 1]^3 with each face cut into an n x n grid of squares, each into two
// triangles: 12 n^2 triangles, outward.
geometry::Polyhedron fine_box(long n) {
  std::map<std::array<long, 3>, std::size_t> index;
  std::vector<Point> vertices;
  auto vertex = [&](std::array<long, 3> g) {
    const auto [it, fresh] = index.emplace(g, vertices.size());
    if (fresh) {
      vertices.push_back({Rational(g[0], n), Rational(g[1], n), Rational(g[2], n)});
      for (Rational& x : vertices.back()) x.canonicalize();
    }
    return it->second;
  };
  std::vector<std::vector<std::size_t>> faces;
  for (std::size_t a = 0; a < 3; ++a)
    for (long side = 0; side < 2; ++side)
      for (long i = 0; i < n; ++i)
        for (long j = 0; j < n; ++j) {
          // (u, v) = (a + 1, a + 2) mod 3: e_u x e_v = e_a, so u, v counter-clockwise is
          // outward on the high side
          auto at = [&](long du, long dv) {
            std::array<long, 3> g{};
            g[a] = side * n;
            g[(a + 1) % 3] = i + du;
            g[(a + 2) % 3] = j + dv;
            return vertex(g);
          };
          std::vector<std::size_t> t1{at(0, 0), at(1, 0), at(1, 1)};
          std::vector<std::size_t> t2{at(0, 0), at(1, 1), at(0, 1)};
          if (side == 0) std::swap(t1[1], t1[2]), std::swap(t2[1], t2[2]);
          faces.push_back(t1);
          faces.push_back(t2);
        }
  return geometry::make_polyhedron(vertices, faces, "fine box");
}

// The box on a fixed base [-2, 2]^2 x [-1, 0] that it touches with its bottom face.
Assembly on_base(geometry::Polyhedron box) {
  Assembly a;
  a.space = Space::spatial;
  Part base;
  base.name = "base";
  base.fixed = true;
  base.shapes = {
      {"base", geometry::box_polyhedron({Rational(-2), Rational(-2), Rational(-1)},
                                        {Rational(2), Rational(2), Rational(0)}, "base")}};
  Part part;
  part.name = "box";
  part.shapes = {{"box", std::move(box)}};
  a.parts = {base, part};
  return a;
}

std::vector<std::pair<Point, std::vector<Point>>> contact_set(const PairRelation& p) {
  std::vector<std::pair<Point, std::vector<Point>>> out;
  for (const Contact& c : p.contacts) out.push_back({c.point, c.normals});
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<Matrix> sweep_set(const PairRelation& p) {
  std::vector<Matrix> out = p.sweeps;
  for (Matrix& m : out) std::sort(m.begin(), m.end());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(BigMeshes, AFinelyTriangulatedBoxPlansAsTheBoxOfTwelveTriangles) {
  const AssemblyPlan coarse = plan_assembly(on_base(fine_box(1)));
  const AssemblyPlan fine = plan_assembly(on_base(fine_box(6)));  // 432 triangles
  ASSERT_EQ(coarse.relations.pairs.size(), 1u);
  ASSERT_EQ(fine.relations.pairs.size(), 1u);
  EXPECT_EQ(contact_set(fine.relations.pairs[0]), contact_set(coarse.relations.pairs[0]));
  EXPECT_EQ(contact_set(coarse.relations.pairs[0]).size(), 4u);  // the bottom's corners
  EXPECT_EQ(sweep_set(fine.relations.pairs[0]), sweep_set(coarse.relations.pairs[0]));
  ASSERT_TRUE(coarse.sequence.disassemblable);
  ASSERT_TRUE(fine.sequence.disassemblable);
  ASSERT_EQ(fine.sequence.steps.size(), coarse.sequence.steps.size());
  for (std::size_t i = 0; i < fine.sequence.steps.size(); ++i) {
    EXPECT_EQ(fine.sequence.steps[i].remove, coarse.sequence.steps[i].remove);
    EXPECT_EQ(fine.sequence.steps[i].direction, coarse.sequence.steps[i].direction);
  }
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

TEST(BigMeshes, TheTimeLimitStopsABoxOfFiftyThousandTriangles) {
  const Assembly a = on_base(fine_box(64));  // 49,152 triangles
  set_time_limit(0.02);                      // the whole plan takes about 0.3 s
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THROW(plan_assembly(a), LimitError);
  const double took = seconds_since(start);
  clear_time_limit();
  std::printf("stopped by the limit of 0.02 s after %.2f s\n", took);
  EXPECT_LT(took, 10.0) << "a guard against a loop that never checks, not a timing";
}

TEST(BigMeshes, AStopRequestEndsABoxOfFiftyThousandTriangles) {
  const Assembly a = on_base(fine_box(64));
  // The request comes as soon as the planning reports its first stage, not after a fixed
  // sleep: the whole plan now takes less than half a second, and a fixed sleep raced it.
  std::atomic<bool> finished{false};
  const auto start = std::chrono::steady_clock::now();
  std::thread stop([&finished] {
    while (!finished.load() && Budget::process().progress().stage == nullptr)
      std::this_thread::yield();
    request_stop(15);
  });
  EXPECT_THROW(plan_assembly(a), Interrupted);
  finished.store(true);
  stop.join();
  const double took = seconds_since(start);
  clear_stop_request();
  std::printf("stopped by a request at the first stage after %.2f s\n", took);
  EXPECT_LT(took, 10.0) << "a guard against a loop that never checks, not a timing";
}

}  // namespace
}  // namespace polycone::assembly
