// Planar modular fixtures (issue 15, item 3): the designs against a brute force written
// apart (fixture_oracle.hpp), every design form-closed by the conversion, its contacts where
// the model puts them, and answers that must agree under rigid motions and scaling.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <tuple>

#include "fixture_oracle.hpp"
#include "polycone/analysis/form_closure_test.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/geometry/polygon.hpp"
#include "polycone/io/fixtures_report.hpp"
#include "polycone/io/scene_json.hpp"
#include "polycone/synthesis/fixture.hpp"

namespace polycone {
namespace {

using synthesis::Fixture;
using synthesis::FixtureOptions;
using synthesis::synthesize_fixtures;

geometry::Polygon polygon(const std::vector<std::pair<Rational, Rational>>& pts) {
  std::vector<geometry::Point> v;
  for (const auto& [x, y] : pts) v.push_back({x, y});
  return geometry::make_polygon(v, "test polygon");
}

std::vector<std::array<double, 2>> doubles(const geometry::Polygon& p) {
  std::vector<std::array<double, 2>> out;
  for (const auto& v : p.vertices) out.push_back({v[0].get_d(), v[1].get_d()});
  return out;
}

FixtureOptions options(const Rational& pitch, const Rational& radius) {
  FixtureOptions o;
  o.pitch = pitch;
  o.radius = radius;
  return o;
}

// The same design: locators, pose (angle and translation) and clamp edge. (The edge
// triple may differ where a locator touches several edges: the pose is the design.)
bool same_design(const Fixture& f, const testing::OracleDesign& o, double pitch) {
  for (int i = 0; i < 3; ++i)
    if (f.locators[i][0] != o.locators[i][0] || f.locators[i][1] != o.locators[i][1]) return false;
  if (f.edges[3] != o.edges[3]) return false;
  const double angle = std::atan2(f.sin.value, f.cos.value);
  if (std::abs(std::remainder(angle - o.angle, 2 * M_PI)) > 1e-6) return false;
  // The oracle's translation moves the part's frame onto the lattice's: the same.
  return std::hypot(f.translation[0].value - o.translation.x(),
                    f.translation[1].value - o.translation.y()) < 1e-6 * (1 + pitch);
}

struct Comparison {
  std::size_t exact = 0, sure = 0, ambiguous = 0, matched = 0, several = 0;
};

// The exact designs against the brute force: every sure design of the oracle is found, with
// the same edges and vertices touched, and the exact search finds no more than the oracle's
// sure and ambiguous ones together.
Comparison compare_with_oracle(const geometry::Polygon& part, const Rational& pitch,
                               const Rational& radius, std::size_t at_least) {
  const auto exact = synthesize_fixtures(part, options(pitch, radius));
  const auto oracle = testing::brute_force_fixtures(doubles(part), pitch.get_d(), radius.get_d());
  std::vector<bool> used(exact.fixtures.size(), false);
  Comparison out;
  out.exact = exact.fixtures.size();
  out.sure = oracle.sure.size();
  out.ambiguous = oracle.ambiguous;
  for (const auto& o : oracle.sure) {
    bool hit = false;
    for (std::size_t k = 0; k < exact.fixtures.size() && !hit; ++k) {
      const Fixture& f = exact.fixtures[k];
      if (used[k] || !same_design(f, o, pitch.get_d())) continue;
      used[k] = hit = true;
      ++out.matched;
      for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(f.locator_edges[i], o.touched_edges[i]) << "locator " << i + 1;
        EXPECT_EQ(f.locator_vertices[i], o.touched_vertices[i]) << "locator " << i + 1;
        EXPECT_TRUE(std::find(o.touched_edges[i].begin(), o.touched_edges[i].end(), f.edges[i]) !=
                    o.touched_edges[i].end());
      }
    }
    std::size_t touches = 0;
    for (int i = 0; i < 3; ++i) touches += o.touched_edges[i].size() + o.touched_vertices[i].size();
    out.several += touches > 3;
    if (!hit && std::getenv("FIXTURE_DEBUG")) {
      std::printf("missed: [%ld %ld] [%ld %ld] edges %zu %zu %zu clamp %zu angle %.9f touches",
                  o.locators[1][0], o.locators[1][1], o.locators[2][0], o.locators[2][1],
                  o.edges[0], o.edges[1], o.edges[2], o.edges[3], o.angle);
      for (int i = 0; i < 3; ++i) {
        std::printf(" {");
        for (const std::size_t j : o.touched_edges[i]) std::printf(" %zu", j);
        for (const std::size_t j : o.touched_vertices[i]) std::printf(" v%zu", j);
        std::printf(" }%s", o.any[i] ? "any" : "");
      }
      std::printf("\n");
    }
  }
  std::printf(
      "exact %zu designs; brute force %zu sure (%zu touching more than once), %zu "
      "ambiguous\n",
      out.exact, out.sure, out.several, out.ambiguous);
  EXPECT_EQ(out.matched, oracle.sure.size())
      << "designs the brute force found and the search missed";
  // The search's others (the brute force left them ambiguous): each closed by the
  // conversion on its own scene (exact where the pose is rational).
  for (std::size_t k = 0; k < exact.fixtures.size(); ++k)
    if (!used[k]) {
      EXPECT_TRUE(is_form_closed(synthesis::fixture_scene(exact.fixtures[k])));
    }
  EXPECT_LE(exact.fixtures.size(), oracle.sure.size() + oracle.ambiguous)
      << "designs the search found and the brute force did not";
  EXPECT_GE(oracle.sure.size(), at_least) << "the case should have designs to compare";
  return out;
}

TEST(FixtureSynthesis, TriangleAgainstBruteForce) {
  compare_with_oracle(polygon({{0, 0}, {5, 0}, {1, 4}}), Rational(3, 2), 0, 50);
}

TEST(FixtureSynthesis, QuadrilateralWithRoundLocatorsAgainstBruteForce) {
  compare_with_oracle(
      polygon({{0, 0}, {4, Rational(1, 3)}, {Rational(7, 2), 3}, {Rational(1, 2), Rational(5, 2)}}),
      Rational(3, 2), Rational(1, 4), 20);
}

TEST(FixtureSynthesis, NonconvexPartAgainstBruteForce) {
  // An L: locators may sit in its notch, and must not cut the part.
  compare_with_oracle(
      polygon({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, Rational(5, 2)}, {0, Rational(5, 2)}}),
      Rational(1), Rational(1, 5), 20);
}

TEST(FixtureSynthesis, LatticeAlignedSquareAgainstBruteForce) {
  // Rational poses, and many point locators exactly at (convex) corners: "any" contacts,
  // which close only where both of their normals do.
  const auto exact = synthesize_fixtures(polygon({{0, 0}, {2, 0}, {2, 2}, {0, 2}}), options(1, 0));
  compare_with_oracle(polygon({{0, 0}, {2, 0}, {2, 2}, {0, 2}}), 1, 0, 8);
  std::size_t rational = 0;
  for (const Fixture& f : exact.fixtures) rational += f.rational;
  EXPECT_EQ(rational, exact.fixtures.size())
      << "a 2 x 2 square on a unit lattice sits at rational poses";
}

// Issue 26, item 1: a locator disk in a concave corner touches both its edges, and presses
// on both. The design, checked from its own numbers: the pose puts the third
// locator's centre at distance R from edges 2 and 3, inside both; with both normals the
// four contacts close (by the conversion), with edge 2's alone they do not.
TEST(FixtureSynthesis, ALocatorInAConcaveCornerPressesOnBothEdges) {
  const geometry::Polygon part =
      polygon({{0, 0}, {Rational(5, 2), 0}, {Rational(5, 2), 1}, {1, 1}, {1, 2}, {0, 2}});
  const Rational c(3, 5), s(-4, 5), tx(-17, 25), ty(31, 25), radius(1, 5);
  const auto posed = [&](const geometry::Point& p) -> geometry::Point {
    return {c * p[0] - s * p[1] + tx, s * p[0] + c * p[1] + ty};
  };
  const std::size_t n = part.vertices.size();
  // The squared distance from lattice point q to posed edge k's line, the foot's edge
  // parameter and the side (< 0: outside the counter-clockwise part).
  const auto distance2 = [&](const geometry::Point& q, std::size_t k, Rational& along,
                             Rational& side) -> Rational {
    const geometry::Point a = posed(part.vertices[k]), b = posed(part.vertices[(k + 1) % n]);
    const Rational ex = b[0] - a[0], ey = b[1] - a[1], ux = q[0] - a[0], uy = q[1] - a[1];
    along = (ux * ex + uy * ey) / (ex * ex + ey * ey);
    side = ex * uy - ey * ux;
    return side * side / (ex * ex + ey * ey);
  };
  Rational along, side;
  const auto at = [](long x, long y) { return geometry::Point{Rational(x), Rational(y)}; };
  const std::vector<std::pair<geometry::Point, std::size_t>> touches = {
      {at(0, 0), 0}, {at(0, 2), 5}, {at(1, 1), 2}, {at(1, 1), 3}};
  for (const auto& [q, k] : touches) {
    EXPECT_EQ(distance2(q, k, along, side), radius * radius) << "edge " << k;
    EXPECT_TRUE(along > 0 && along < 1 && side < 0) << "edge " << k;
  }
  // The scene: each locator at its centre (the lines of its forces pass through it), the
  // clamp at the middle of edge 2, normals from the part into the locators.
  const auto normal = [&](std::size_t k) -> std::vector<Rational> {
    const geometry::Point a = posed(part.vertices[k]), b = posed(part.vertices[(k + 1) % n]);
    return {b[1] - a[1], a[0] - b[0]};
  };
  const auto scene = [&](bool both) {
    Scene sc;
    sc.space = Space::planar;
    for (const auto& [q, k] : touches) {
      if (!both && k == 3) continue;
      if (k == 3) {
        sc.contacts.back().normals.push_back(normal(3));
        continue;
      }
      Contact ct;
      ct.point = {q[0], q[1]};
      ct.normals = {normal(k)};
      sc.contacts.push_back(ct);
    }
    Contact clamp;
    const geometry::Point mid = posed({Rational(7, 4), 1});
    clamp.point = {mid[0], mid[1]};
    clamp.normals = {normal(2)};
    sc.contacts.push_back(clamp);
    return sc;
  };
  EXPECT_TRUE(is_form_closed(scene(true)));
  EXPECT_FALSE(is_form_closed(scene(false))) << "edge 2's normal alone does not close";
  // The search lists it, with both normals.
  const auto r = synthesize_fixtures(part, options(1, radius));
  const Fixture* found = nullptr;
  for (const Fixture& f : r.fixtures)
    if (f.locators[1][0] == 0 && f.locators[1][1] == 2 && f.locators[2][0] == 1 &&
        f.locators[2][1] == 1 && f.edges[3] == 2 && f.cos.exact == c && f.sin.exact == s &&
        f.translation[0].exact == tx && f.translation[1].exact == ty)
      found = &f;
  ASSERT_NE(found, nullptr) << "the issue's design is missing (" << r.fixtures.size()
                            << " designs)";
  EXPECT_EQ(found->locator_edges[2], (std::vector<std::size_t>{2, 3}));
  EXPECT_EQ(found->locator_edges[0], (std::vector<std::size_t>{0}));
  EXPECT_EQ(found->locator_edges[1], (std::vector<std::size_t>{5}));
  ASSERT_EQ(found->contacts[2].normals.size(), 2U);
  EXPECT_FALSE(found->contacts[2].any);
  EXPECT_EQ(*found->contacts[2].point[0].exact, 1);
  EXPECT_EQ(*found->contacts[2].point[1].exact, 1);
  EXPECT_TRUE(is_form_closed(synthesis::fixture_scene(*found)));
  EXPECT_TRUE(found->quality.closed);
}

// The JSON report writes such a locator as a contact of section 2 with both normals: its
// four contacts, as written, make a scene that the scene reader and the conversion close.
TEST(FixtureSynthesis, TheReportsContactsAreAScene) {
  io::FixtureScene fs;
  fs.part = polygon({{0, 0}, {Rational(5, 2), 0}, {Rational(5, 2), 1}, {1, 1}, {1, 2}, {0, 2}});
  const auto r = synthesize_fixtures(fs.part, options(1, Rational(1, 5)));
  std::ostringstream text;
  io::write_fixtures_json(text, fs, r);
  const auto j = nlohmann::json::parse(text.str());
  ASSERT_EQ(j.at("fixtures").size(), r.fixtures.size());
  std::size_t several = 0;
  for (const auto& f : j.at("fixtures")) {
    bool two = false;
    for (const auto& c : f.at("contacts")) two = two || c.contains("normals");
    if (!two) continue;
    ++several;
    EXPECT_EQ(f.at("locator_edges").size(), 3U);
    const nlohmann::json scene = {
        {"polycone", 1}, {"space", "planar"}, {"contacts", f.at("contacts")}};
    EXPECT_TRUE(is_form_closed(io::load_scene(scene.dump(), "report.json"))) << f.dump();
  }
  EXPECT_GT(several, 0U);
}

// The same corners against the brute force, on the example's plate and other parts: a disk
// in a notch (R > 0), a point locator at a reflex vertex (R = 0 on a lattice-aligned L).
TEST(FixtureSynthesis, CornerDesignsAgainstBruteForce) {
  const geometry::Polygon plate =
      polygon({{0, 0}, {Rational(5, 2), 0}, {Rational(5, 2), 1}, {1, 1}, {1, 2}, {0, 2}});
  std::size_t several = 0;
  const char* only = std::getenv("FIXTURE_CASE");
  const auto run = [&](int id) { return !only || std::atoi(only) == id; };
  if (run(1)) several += compare_with_oracle(plate, 1, Rational(1, 5), 200).several;
  if (run(2)) several += compare_with_oracle(plate, 1, 0, 100).several;
  // A U with a slot one pitch wide: a disk of radius 1/2 across it touches both sides.
  const geometry::Polygon u =
      polygon({{0, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  if (run(3)) several += compare_with_oracle(u, 1, Rational(1, 2), 20).several;
  EXPECT_GT(several, 0U) << "the cases should have locators touching twice";
}

// Each design: closed by the conversion (not the search's own test), each locator's contact
// on its edge at distance R from the lattice point, the clamp's inside the clamp segment.
void check_designs(const geometry::Polygon& part, const FixtureOptions& o) {
  const auto r = synthesize_fixtures(part, o);
  ASSERT_FALSE(r.fixtures.empty());
  const std::size_t m = part.vertices.size();
  for (const Fixture& f : r.fixtures) {
    const Scene s = synthesis::fixture_scene(f);
    EXPECT_TRUE(is_form_closed(s));
    EXPECT_TRUE(f.quality.closed);
    EXPECT_GT(f.quality.epsilon, 0);
    const double c = f.cos.value, sn = f.sin.value;
    EXPECT_NEAR(c * c + sn * sn, 1, 1e-12);
    // The point of the part's frame at world point (px, py), and its place along edge k:
    // the signed distance from the edge's line (< 0 outside) and the edge parameter.
    const auto on_edge = [&](double px, double py, std::size_t k, double& t) {
      const double x = px - f.translation[0].value, y = py - f.translation[1].value;
      const double lx = c * x + sn * y, ly = -sn * x + c * y;
      const auto& a = part.vertices[k];
      const auto& b = part.vertices[(k + 1) % m];
      const double ex = b[0].get_d() - a[0].get_d(), ey = b[1].get_d() - a[1].get_d();
      const double ux = lx - a[0].get_d(), uy = ly - a[1].get_d();
      t = (ux * ex + uy * ey) / (ex * ex + ey * ey);
      return (ex * uy - ey * ux) / std::hypot(ex, ey);
    };
    for (int k = 0; k < 4; ++k) {
      const double px = f.contacts[k].point[0].value, py = f.contacts[k].point[1].value;
      double t = 0;
      if (k == 3) {  // the clamp: on its edge, inside it
        EXPECT_NEAR(on_edge(px, py, f.edges[3], t), 0, 1e-9);
        EXPECT_GT(t, 0);
        EXPECT_LT(t, 1);
        continue;
      }
      const double qx = f.locators[k][0].get_d() * o.pitch.get_d();
      const double qy = f.locators[k][1].get_d() * o.pitch.get_d();
      const auto& touched = f.locator_edges[k];
      EXPECT_NE(std::find(touched.begin(), touched.end(), f.edges[k]), touched.end());
      EXPECT_EQ(f.contacts[k].normals.size(), touched.size() + f.locator_vertices[k].size());
      if (touched.size() == 1 && f.locator_vertices[k].empty()) {
        // On the posed edge, inside it, at distance R from the lattice point.
        EXPECT_NEAR(on_edge(px, py, f.edges[k], t), 0, 1e-9);
        EXPECT_GT(t, 0);
        EXPECT_LT(t, 1);
        EXPECT_NEAR(std::hypot(px - qx, py - qy), o.radius.get_d(), 1e-9);
        continue;
      }
      // Touching several: the contact at the lattice point (the disk's centre), each edge at
      // distance R outside it (R = 0: at their common vertex, "any" where it is convex).
      EXPECT_NEAR(px, qx, 1e-12 * (1 + std::abs(qx)));
      EXPECT_NEAR(py, qy, 1e-12 * (1 + std::abs(qy)));
      for (const std::size_t j : touched) {
        EXPECT_NEAR(on_edge(qx, qy, j, t), -o.radius.get_d(), 1e-9);
        if (o.radius == 0) {
          EXPECT_TRUE(std::abs(t) < 1e-9 || std::abs(t - 1) < 1e-9) << t;
        } else {
          EXPECT_GT(t, 0);
          EXPECT_LT(t, 1);
        }
      }
    }
    if (f.rational && o.radius == 0) {
      // Exactly: each locator's contact is its lattice point.
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(*f.contacts[k].point[0].exact, Rational(f.locators[k][0]) * o.pitch);
        EXPECT_EQ(*f.contacts[k].point[1].exact, Rational(f.locators[k][1]) * o.pitch);
      }
    }
    EXPECT_EQ(f.locators[0][0], 0);
    EXPECT_EQ(f.locators[0][1], 0);
    EXPECT_TRUE(f.locators[0] < f.locators[1] && f.locators[1] < f.locators[2]);
  }
}

TEST(FixtureSynthesis, EveryDesignIsFormClosedByTheConversion) {
  check_designs(polygon({{0, 0}, {5, 0}, {1, 4}}), options(Rational(3, 2), 0));
  check_designs(polygon({{0, 0}, {2, 0}, {2, 2}, {0, 2}}), options(1, 0));
  // The paper's Fig. 5 part: edges of irrational length, where a pose can make one
  // coordinate of a normal rational and not the other (the normal must stay one direction).
  check_designs(polygon({{-2, 0}, {-1, 1}, {3, 1}, {3, -1}, {-1, -1}}), options(1, 0));
  check_designs(polygon({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, Rational(5, 2)}, {0, Rational(5, 2)}}),
                options(1, Rational(1, 5)));
  check_designs(
      polygon({{0, 0}, {4, Rational(1, 3)}, {Rational(7, 2), 3}, {Rational(1, 2), Rational(5, 2)}}),
      options(Rational(3, 2), Rational(1, 4)));
}

std::vector<std::pair<Rational, Rational>> moved(const geometry::Polygon& p, const Rational& c,
                                                 const Rational& s, const Rational& tx,
                                                 const Rational& ty, const Rational& scale) {
  std::vector<std::pair<Rational, Rational>> out;
  for (const auto& v : p.vertices)
    out.push_back({scale * (c * v[0] - s * v[1]) + tx, scale * (s * v[0] + c * v[1]) + ty});
  return out;
}

std::vector<double> qualities(const synthesis::FixtureSynthesis& r) {
  std::vector<double> q;
  for (const Fixture& f : r.fixtures) q.push_back(f.quality.epsilon);
  std::sort(q.begin(), q.end());
  return q;
}

TEST(FixtureSynthesis, TheSameDesignsWhereverThePartStartsAndAtAnyScale) {
  const geometry::Polygon part =
      polygon({{0, 0}, {4, Rational(1, 3)}, {Rational(7, 2), 3}, {Rational(1, 2), Rational(5, 2)}});
  for (const Rational& radius : {Rational(0), Rational(1, 4)}) {
    const auto base = synthesize_fixtures(part, options(2, radius));
    ASSERT_FALSE(base.fixtures.empty());
    // The part given turned (3/5, 4/5) and moved: the pose absorbs it, the designs stay.
    const auto turned = synthesize_fixtures(
        polygon(moved(part, Rational(3, 5), Rational(4, 5), Rational(7, 3), Rational(-2), 1)),
        options(2, radius));
    // And far from the origin, where the terms of the pose's equation are large.
    const auto far = synthesize_fixtures(
        polygon(moved(part, Rational(-4, 5), Rational(3, 5), Rational(1000), Rational(-777), 1)),
        options(2, radius));
    for (const auto* other : {&turned, &far}) {
      EXPECT_EQ(other->fixtures.size(), base.fixtures.size());
      const auto qa = qualities(base), qb = qualities(*other);
      ASSERT_EQ(qa.size(), qb.size());
      for (std::size_t k = 0; k < qa.size(); ++k) EXPECT_NEAR(qa[k], qb[k], 1e-9);
    }
    // Part, pitch and radius scaled together: the same designs, the same locators.
    const auto scaled = synthesize_fixtures(polygon(moved(part, 1, 0, 0, 0, Rational(5, 3))),
                                            options(Rational(10, 3), radius * Rational(5, 3)));
    ASSERT_EQ(scaled.fixtures.size(), base.fixtures.size());
    const auto keys = [](const synthesis::FixtureSynthesis& r) {
      std::vector<
          std::tuple<std::array<std::array<Integer, 2>, 3>, std::array<std::size_t, 4>, long>>
          k;
      for (const Fixture& f : r.fixtures)
        k.emplace_back(f.locators, f.edges,
                       std::lround(1e6 * std::atan2(f.sin.value, f.cos.value)));
      std::sort(k.begin(), k.end());
      return k;
    };
    EXPECT_EQ(keys(scaled), keys(base));
  }
}

// Issue 26, items 2 and 7: part, pitch and radius scaled together give the same designs,
// mapped by the scale, at every scale the exact numbers allow (a double bound overflowed
// past 1e38, and an absolute slack swamped a part of 1e-15), and the same search counts.
Rational power_of_ten(int k) {
  Integer p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, static_cast<unsigned long>(std::abs(k)));
  return k >= 0 ? Rational(p) : Rational(1) / Rational(p);
}

void expect_same_number(const synthesis::FixtureNumber& x, const synthesis::FixtureNumber& base,
                        const Rational& scale) {
  ASSERT_EQ(x.exact.has_value(), base.exact.has_value());
  if (base.exact) {
    EXPECT_EQ(*x.exact, *base.exact * scale);
  } else {
    const double want = base.value * scale.get_d();
    EXPECT_NEAR(x.value, want, 1e-12 * std::max(std::abs(want), scale.get_d()));
  }
}

void expect_scaled(const synthesis::FixtureSynthesis& r, const synthesis::FixtureSynthesis& base,
                   const Rational& scale) {
  EXPECT_EQ(r.edge_triples, base.edge_triples);
  EXPECT_EQ(r.locator_triples, base.locator_triples);
  EXPECT_EQ(r.poses, base.poses);
  EXPECT_EQ(r.located, base.located);
  ASSERT_EQ(r.fixtures.size(), base.fixtures.size());
  for (std::size_t k = 0; k < r.fixtures.size(); ++k) {
    const Fixture& f = r.fixtures[k];
    const Fixture& g = base.fixtures[k];
    EXPECT_EQ(f.locators, g.locators);
    EXPECT_EQ(f.edges, g.edges);
    EXPECT_EQ(f.locator_edges, g.locator_edges);
    EXPECT_EQ(f.cos.exact, g.cos.exact);
    EXPECT_EQ(f.sin.exact, g.sin.exact);
    EXPECT_EQ(f.cos.value, g.cos.value);
    EXPECT_EQ(f.sin.value, g.sin.value);
    EXPECT_EQ(f.clamp_parameter, g.clamp_parameter);
    EXPECT_EQ(f.quality.epsilon_squared, g.quality.epsilon_squared);
    for (int i = 0; i < 2; ++i) expect_same_number(f.translation[i], g.translation[i], scale);
    for (int c = 0; c < 4; ++c)
      for (int i = 0; i < 2; ++i)
        expect_same_number(f.contacts[c].point[i], g.contacts[c].point[i], scale);
  }
}

TEST(FixtureSynthesis, TheSameDesignsAtEveryScale) {
  const auto triangle = [](const Rational& s) { return polygon({{0, 0}, {4 * s, 0}, {0, 3 * s}}); };
  const auto base = synthesize_fixtures(triangle(1), options(1, 0));
  ASSERT_FALSE(base.fixtures.empty());
  for (const int k : {-15, -10, 38, 39, 100, 300}) {
    const Rational s = power_of_ten(k);
    SCOPED_TRACE("scale 1e" + std::to_string(k));
    expect_scaled(synthesize_fixtures(triangle(s), options(s, 0)), base, s);
  }
  // Round locators, edges of irrational length (the tower's deeper levels).
  const geometry::Polygon quad =
      polygon({{0, 0}, {4, Rational(1, 3)}, {Rational(7, 2), 3}, {Rational(1, 2), Rational(5, 2)}});
  const auto quad_base = synthesize_fixtures(quad, options(Rational(3, 2), Rational(1, 4)));
  ASSERT_FALSE(quad_base.fixtures.empty());
  for (const int k : {-15, 39, 300}) {
    const Rational s = power_of_ten(k);
    SCOPED_TRACE("scale 1e" + std::to_string(k));
    expect_scaled(synthesize_fixtures(polygon(moved(quad, 1, 0, 0, 0, s)),
                                      options(Rational(3, 2) * s, Rational(1, 4) * s)),
                  quad_base, s);
  }
  // Far from the origin (1e300 pitches, by a vector off the lattice): the same designs.
  const auto far = synthesize_fixtures(
      polygon(moved(quad, 1, 0, power_of_ten(300) + Rational(1, 3), -power_of_ten(300), 1)),
      options(Rational(3, 2), Rational(1, 4)));
  const auto keys = [](const synthesis::FixtureSynthesis& r) {
    std::vector<std::tuple<std::array<std::array<Integer, 2>, 3>, std::array<std::size_t, 4>, long>>
        k;
    for (const Fixture& f : r.fixtures)
      k.emplace_back(f.locators, f.edges, std::lround(1e9 * std::atan2(f.sin.value, f.cos.value)));
    std::sort(k.begin(), k.end());
    return k;
  };
  EXPECT_EQ(keys(far), keys(quad_base));
}

// The 3-4-5 triangle on the unit lattice: 1,564 designs, as an independent search (issue
// 26) and the brute force here find.
TEST(FixtureSynthesis, TriangleThreeFourFiveAgainstBruteForce) {
  const Comparison c = compare_with_oracle(polygon({{0, 0}, {4, 0}, {0, 3}}), 1, 0, 1000);
  EXPECT_EQ(c.sure, 1564U);
  EXPECT_EQ(c.exact, 1564U);
}

TEST(FixtureSynthesis, AFinerLatticeFindsMoreDesigns) {
  // Every design on pitch 2 is one on pitch 1 (locator [i, j] becomes [2i, 2j]).
  const geometry::Polygon part = polygon({{0, 0}, {5, 0}, {1, 4}});
  const auto coarse = synthesize_fixtures(part, options(2, 0));
  const auto fine = synthesize_fixtures(part, options(1, 0));
  ASSERT_FALSE(coarse.fixtures.empty());
  for (const Fixture& f : coarse.fixtures) {
    bool found = false;
    for (const Fixture& g : fine.fixtures) {
      bool same = g.edges == f.edges;
      for (int i = 0; i < 3 && same; ++i)
        same = g.locators[i][0] == 2 * f.locators[i][0] && g.locators[i][1] == 2 * f.locators[i][1];
      found = found || (same && std::abs(g.cos.value - f.cos.value) < 1e-9 &&
                        std::abs(g.sin.value - f.sin.value) < 1e-9);
    }
    EXPECT_TRUE(found);
  }
  EXPECT_GT(fine.fixtures.size(), coarse.fixtures.size());
}

TEST(FixtureSynthesis, BadRequests) {
  const geometry::Polygon part = polygon({{0, 0}, {5, 0}, {1, 4}});
  EXPECT_THROW(synthesize_fixtures(part, options(0, 0)), InputError);
  EXPECT_THROW(synthesize_fixtures(part, options(1, -1)), InputError);
  FixtureOptions few = options(1, 0);
  few.max_fixtures = 3;
  EXPECT_THROW(synthesize_fixtures(part, few), LimitError);
  FixtureOptions short_walk = options(1, 0);
  short_walk.max_triples = 10;
  EXPECT_THROW(synthesize_fixtures(part, short_walk), LimitError);
  // A part (or a radius) past the doubles' range in pitches: past --max-holes, said before
  // any double could overflow.
  const Rational huge = power_of_ten(400);
  EXPECT_THROW(synthesize_fixtures(polygon(moved(part, 1, 0, 0, 0, huge)), options(1, 0)),
               LimitError);
  EXPECT_THROW(synthesize_fixtures(part, options(1, huge)), LimitError);
  // A tiny part on a coarse lattice is no limit: its locators cannot reach it.
  EXPECT_TRUE(
      synthesize_fixtures(polygon(moved(part, 1, 0, 0, 0, power_of_ten(-300))), options(1, 0))
          .fixtures.empty());
}

}  // namespace
}  // namespace polycone
