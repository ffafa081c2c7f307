// Grasp synthesis against answers found another way: every K-subset decided by converting its
// rows (one cone per choice of the "any" contacts), the classical counts (3 contacts in the
// plane, 6 in space never form-close; a 32-gon is never held by 4 frictionless fingers but is
// with friction), Nguyen's antipodal condition for two fingers with friction, and the same
// answer from 1 or 2 threads and from shares merged.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <set>

#include "polycone/cone/cone.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/geometry/polygon.hpp"
#include "polycone/geometry/polyhedron.hpp"
#include "polycone/synthesis/grasp.hpp"

namespace polycone::synthesis {
namespace {

using geometry::Point;

Point pt(long x, long y) { return {Rational(x), Rational(y)}; }

// A random convex polygon: the hull of random lattice points.
geometry::Shape random_convex_polygon(std::mt19937& rng) {
  std::uniform_int_distribution<int> d(-6, 6);
  while (true) {
    std::vector<Point> pts;
    for (int i = 0; i < 8; ++i) pts.push_back(pt(d(rng), d(rng)));
    const std::vector<Point> hull = geometry::convex_hull(pts);
    if (hull.size() >= 3) return {"object", geometry::make_polygon(hull, "object")};
  }
}

Scene base_of(Space space) {
  Scene s;
  s.space = space;
  return s;
}

// Closed by conversion: for every choice of the "any" contacts' normals, face{rows} = {0},
// read off the span form of the cone (a different path from is_form_closed's dependency test
// and the tree walk).
bool closed_by_conversion(const Scene& s) {
  const std::size_t n = dof(s.space);
  std::vector<const Contact*> any;
  Matrix common;
  for (const Contact& c : s.contacts) {
    if (c.combine == Combine::any && c.normals.size() > 1)
      any.push_back(&c);
    else
      for (const auto& nv : c.normals) common.push_back(contact_vector(s.space, c.point, nv));
  }
  std::vector<std::size_t> choice(any.size(), 0);
  while (true) {
    FaceForm f{n, common, {}};
    for (std::size_t k = 0; k < any.size(); ++k)
      f.inequalities.push_back(contact_vector(s.space, any[k]->point, any[k]->normals[choice[k]]));
    const Cone cone = Cone::from_face(f);
    const SpanForm& span = cone.span();
    if (!span.rays.empty() || !span.lines.empty()) return false;
    std::size_t k = 0;
    while (k < any.size() && ++choice[k] == any[k]->normals.size()) choice[k++] = 0;
    if (k == any.size()) return true;
  }
}

std::set<std::vector<std::size_t>> brute_force(const Scene& base, const Candidates& c,
                                               std::size_t k) {
  std::set<std::vector<std::size_t>> out;
  std::vector<std::size_t> subset;
  std::function<void(std::size_t)> rec = [&](std::size_t next) {
    if (subset.size() == k) {
      if (closed_by_conversion(grasp_scene(base, c, subset))) out.insert(subset);
      return;
    }
    for (std::size_t i = next; i < c.points.size(); ++i) {
      subset.push_back(i);
      rec(i + 1);
      subset.pop_back();
    }
  };
  rec(0);
  return out;
}

std::set<std::vector<std::size_t>> found(const GraspSynthesis& g) {
  std::set<std::vector<std::size_t>> out;
  for (const Grasp& gr : g.grasps) out.insert(gr.candidates);
  return out;
}

TEST(GraspSynthesis, AllAgainstBruteForceOnRandomPolygons) {
  std::mt19937 rng(41);
  std::size_t closed = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const geometry::Shape obj = random_convex_polygon(rng);
    CandidateSpec spec;
    spec.spacing = Rational(3, 2);
    const Candidates c = make_candidates(Space::planar, obj, spec);
    GraspOptions o;
    o.fingers = 4;
    if (c.points.size() > 22) continue;
    const GraspSynthesis g = synthesize_grasps(base_of(Space::planar), {}, c, o);
    EXPECT_EQ(found(g), brute_force(base_of(Space::planar), c, 4)) << "trial " << trial;
    EXPECT_EQ(g.closed, g.grasps.size());
    EXPECT_EQ(Integer(g.decided + g.pruned_by_count + g.pruned_by_forces), g.subsets);
    // sorted by exact quality, best first
    for (std::size_t i = 1; i < g.grasps.size(); ++i)
      EXPECT_GE(g.grasps[i - 1].quality.epsilon_squared, g.grasps[i].quality.epsilon_squared);
    closed += g.grasps.size();
  }
  EXPECT_GT(closed, 20U);
}

TEST(GraspSynthesis, AllAgainstBruteForceOnABox) {
  const geometry::Shape box{
      "box", geometry::box_polyhedron({Rational(0), Rational(0), Rational(0)},
                                      {Rational(2), Rational(2), Rational(2)}, "box")};
  // Points inside faces, none on edges: 13 candidates, C(13, 7) = 1716 subsets.
  CandidateSpec spec;
  const auto p = [](int x, int y, int z) {
    return Point{Rational(x, 2), Rational(y, 2), Rational(z, 2)};
  };
  spec.points = {p(1, 1, 0), p(3, 1, 0), p(2, 3, 0), p(1, 2, 4), p(3, 2, 4), p(0, 1, 2), p(0, 3, 2),
                 p(4, 1, 2), p(4, 3, 2), p(1, 0, 2), p(3, 0, 3), p(1, 4, 1), p(3, 4, 2)};
  const Candidates c = make_candidates(Space::spatial, box, spec);
  GraspOptions o;
  o.fingers = 7;
  const GraspSynthesis g = synthesize_grasps(base_of(Space::spatial), {}, c, o);
  const auto want = brute_force(base_of(Space::spatial), c, 7);
  EXPECT_EQ(found(g), want);
  EXPECT_FALSE(want.empty());
  // Six contacts never hold a body in space, nor three in the plane.
  o.fingers = 6;
  const GraspSynthesis six = synthesize_grasps(base_of(Space::spatial), {}, c, o);
  EXPECT_TRUE(six.grasps.empty());
  EXPECT_EQ(six.decided, 0U);  // every subset rejected by the count, exactly
}

TEST(GraspSynthesis, ThreeFingersNeverHoldAPolygon) {
  std::mt19937 rng(42);
  for (int trial = 0; trial < 5; ++trial) {
    CandidateSpec spec;
    spec.spacing = 2;
    const Candidates c = make_candidates(Space::planar, random_convex_polygon(rng), spec);
    GraspOptions o;
    o.fingers = 3;
    EXPECT_TRUE(synthesize_grasps(base_of(Space::planar), {}, c, o).grasps.empty());
  }
}

// A regular 32-gon with rational vertices (a circle's Pythagorean points): frictionless
// fingers at its edge midpoints never hold it with 4 (the normals nearly meet at the centre,
// a disc cannot be form-closed at all), but with friction 3 can.
TEST(GraspSynthesis, ThirtyTwoGonNeedsFriction) {
  std::vector<Point> v;
  // 8 Pythagorean directions per quadrant-symmetric octant: (a, b) with a^2 + b^2 = 65^2.
  const int trip[][2] = {{65, 0},  {63, 16}, {60, 25}, {56, 33}, {52, 39},
                         {39, 52}, {33, 56}, {25, 60}, {16, 63}};
  std::vector<std::pair<int, int>> q1;
  for (const auto& t : trip) q1.push_back({t[0], t[1]});
  // 8 per quadrant: drop (52, 39)'s mirror duplicate to make 32 distinct (65, 0) ... (0, 65).
  q1.erase(q1.begin() + 4);
  for (int quadrant = 0; quadrant < 4; ++quadrant)
    for (const auto& [a, b] : q1) {
      int x = a, y = b;
      for (int r = 0; r < quadrant; ++r) std::swap(x, y), x = -x;
      v.push_back(pt(x, y));
    }
  const geometry::Shape gon{"gon", geometry::make_polygon(v, "gon")};
  ASSERT_EQ(std::get<geometry::Polygon>(gon.body).vertices.size(), 32U);
  CandidateSpec spec;
  const auto& w = std::get<geometry::Polygon>(gon.body).vertices;
  for (std::size_t i = 0; i < w.size(); i += 2) {  // every other edge's midpoint
    const Point& a = w[i];
    const Point& b = w[(i + 1) % w.size()];
    spec.points.push_back({(a[0] + b[0]) / 2, (a[1] + b[1]) / 2});
  }
  const Candidates c = make_candidates(Space::planar, gon, spec);
  GraspOptions o;
  o.fingers = 4;
  o.best = 1;
  EXPECT_TRUE(synthesize_grasps(base_of(Space::planar), {}, c, o).grasps.empty());
  Candidates rough = c;
  for (auto& cs : rough.contacts)
    for (Contact& k : cs) k.friction = Rational(1, 2);
  o.fingers = 3;
  const GraspSynthesis g = synthesize_grasps(base_of(Space::planar), {}, rough, o);
  ASSERT_EQ(g.grasps.size(), 1U);
  EXPECT_GT(g.grasps[0].quality.epsilon, 0);
}

// Nguyen (1988): two fingers with friction hold a planar part exactly when the segment
// between them lies inside both friction cones (strictly).
TEST(GraspSynthesis, TwoFingersWithFrictionAreNguyensAntipodalPairs) {
  std::mt19937 rng(43);
  std::size_t pairs = 0, held = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const geometry::Shape obj = random_convex_polygon(rng);
    const auto& v = std::get<geometry::Polygon>(obj.body).vertices;
    CandidateSpec spec;  // points inside edges: one normal each
    for (std::size_t i = 0; i < v.size(); ++i)
      for (int k = 1; k <= 3; ++k) {
        const Point& a = v[i];
        const Point& b = v[(i + 1) % v.size()];
        spec.points.push_back(
            {a[0] + (b[0] - a[0]) * Rational(k, 4), a[1] + (b[1] - a[1]) * Rational(k, 4)});
      }
    Candidates c = make_candidates(Space::planar, obj, spec);
    const Rational mu(1, 2);
    for (auto& cs : c.contacts)
      for (Contact& k : cs) k.friction = mu;
    GraspOptions o;
    o.fingers = 2;
    const auto got = found(synthesize_grasps(base_of(Space::planar), {}, c, o));
    for (std::size_t i = 0; i < c.points.size(); ++i)
      for (std::size_t j = i + 1; j < c.points.size(); ++j) {
        // Inside the cone of the inward normal m with half-angle atan(mu), strictly:
        // d . m > 0 and (d . m)^2 (1 + mu^2) > |d|^2 |m|^2.
        const auto inside = [&](std::size_t from, std::size_t to, bool& edge) {
          const auto& n = c.contacts[from][0].normals[0];
          const Rational dx = c.points[to][0] - c.points[from][0];
          const Rational dy = c.points[to][1] - c.points[from][1];
          const Rational dm = -(dx * n[0] + dy * n[1]);
          const Rational lhs = dm * dm * (1 + mu * mu);
          const Rational rhs = (dx * dx + dy * dy) * (n[0] * n[0] + n[1] * n[1]);
          edge = edge || (dm > 0 && lhs == rhs);
          return dm > 0 && lhs > rhs;
        };
        bool edge = false;
        const bool antipodal = inside(i, j, edge) && inside(j, i, edge);
        if (edge) continue;  // on a cone's boundary: not a case the theorem settles strictly
        ++pairs;
        held += antipodal;
        EXPECT_EQ(got.count({i, j}) == 1, antipodal)
            << "trial " << trial << " pair " << i << " " << j;
      }
  }
  EXPECT_GT(held, 10U);
  EXPECT_GT(pairs, 200U);
}

TEST(GraspSynthesis, ThreadsAndSharesGiveOneAnswer) {
  std::mt19937 rng(44);
  const geometry::Shape obj = random_convex_polygon(rng);
  CandidateSpec spec;
  spec.spacing = 1;
  const Candidates c = make_candidates(Space::planar, obj, spec);
  GraspOptions o;
  o.fingers = 4;
  o.threads = 1;
  const GraspSynthesis one = synthesize_grasps(base_of(Space::planar), {}, c, o);
  o.threads = 2;
  const GraspSynthesis two = synthesize_grasps(base_of(Space::planar), {}, c, o);
  std::vector<GraspSynthesis> shares;
  for (std::size_t p = 0; p < 3; ++p) {
    GraspOptions s = o;
    s.part = p;
    s.parts = 3;
    shares.push_back(synthesize_grasps(base_of(Space::planar), {}, c, s));
  }
  const GraspSynthesis merged = merge_shares(shares, 0);
  for (const GraspSynthesis* g : {&two, &merged}) {
    ASSERT_EQ(g->grasps.size(), one.grasps.size());
    for (std::size_t i = 0; i < one.grasps.size(); ++i) {
      EXPECT_EQ(g->grasps[i].candidates, one.grasps[i].candidates);
      EXPECT_EQ(g->grasps[i].quality.epsilon_squared, one.grasps[i].quality.epsilon_squared);
    }
    EXPECT_EQ(g->decided, one.decided);
    EXPECT_EQ(g->pruned_by_forces, one.pruned_by_forces);
  }
  // The best 5 are the first 5 of --all, whatever the bound cut.
  o.best = 5;
  const GraspSynthesis best = synthesize_grasps(base_of(Space::planar), {}, c, o);
  ASSERT_EQ(best.grasps.size(), std::min<std::size_t>(5, one.grasps.size()));
  for (std::size_t i = 0; i < best.grasps.size(); ++i)
    EXPECT_EQ(best.grasps[i].candidates, one.grasps[i].candidates);
}

TEST(GraspSynthesis, BadRequests) {
  std::mt19937 rng(45);
  CandidateSpec spec;
  spec.spacing = 2;
  const Candidates c = make_candidates(Space::planar, random_convex_polygon(rng), spec);
  GraspOptions o;
  o.fingers = c.points.size() + 1;
  EXPECT_THROW(synthesize_grasps(base_of(Space::planar), {}, c, o), InputError);
  o.fingers = 4;
  o.max_subsets = 3;
  EXPECT_THROW(synthesize_grasps(base_of(Space::planar), {}, c, o), LimitError);
  CandidateSpec off;
  off.points = {pt(100, 100)};
  EXPECT_THROW(make_candidates(Space::planar, random_convex_polygon(rng), off), InputError);
  CandidateSpec zero;
  zero.spacing = 0;
  EXPECT_THROW(make_candidates(Space::planar, random_convex_polygon(rng), zero), InputError);
}

}  // namespace
}  // namespace polycone::synthesis
