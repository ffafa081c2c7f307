// Grasp synthesis against answers found another way: every K-subset decided by converting its
// rows (one cone per choice of the "any" contacts), the classical counts (3 contacts in the
// plane, 6 in space never form-close; a 32-gon is never held by 4 frictionless fingers but is
// with friction), Nguyen's antipodal condition for two fingers with friction, and the same
// answer from 1 or 2 threads and from shares merged.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <barrier>
#include <cmath>
#include <functional>
#include <map>
#include <mutex>
#include <random>
#include <set>
#include <thread>

#include "polycone/analysis/forces.hpp"
#include "polycone/cone/cone.hpp"
#include "polycone/core/budget.hpp"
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

// An icosphere of 20 * 4^k triangles (unit radius), its coordinates the doubles of the
// normalized points (`grid` 0), as a float mesh gives them, or rounded to multiples of
// 1 / grid; with candidates at the centres of every `step`-th face.
struct Icosphere {
  geometry::Shape shape;
  CandidateSpec spec;
};

Icosphere icosphere(int subdivisions, std::size_t step, long grid) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<std::array<double, 3>> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                          {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                          {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<std::size_t, 3>> f = {
      {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  const auto unit = [](std::array<double, 3> p) {
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for (double& x : p) x /= r;
    return p;
  };
  for (auto& p : v) p = unit(p);
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> mids;
    const auto mid = [&](std::size_t a, std::size_t b) {
      const auto key = std::minmax(a, b);
      const auto it = mids.find(key);
      if (it != mids.end()) return it->second;
      v.push_back(
          unit({(v[a][0] + v[b][0]) / 2, (v[a][1] + v[b][1]) / 2, (v[a][2] + v[b][2]) / 2}));
      return mids[key] = v.size() - 1;
    };
    std::vector<std::array<std::size_t, 3>> g;
    for (const auto& [a, b, c] : f) {
      const std::size_t ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      g.insert(g.end(), {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}});
    }
    f = g;
  }
  std::vector<Point> pts;
  for (const auto& p : v) {
    Point q;
    for (double x : p)
      q.push_back(grid == 0 ? Rational(x)
                            : Rational(std::lround(x * static_cast<double>(grid)), grid));
    pts.push_back(q);
  }
  std::vector<std::vector<std::size_t>> faces;
  for (const auto& [a, b, c] : f) faces.push_back({a, b, c});
  Icosphere out{{"icosphere", geometry::make_polyhedron(pts, faces, "icosphere")}, {}};
  for (std::size_t k = 0; k < f.size(); k += step) {
    Point c(3);
    for (std::size_t i = 0; i < 3; ++i)
      c[i] = (pts[f[k][0]][i] + pts[f[k][1]][i] + pts[f[k][2]][i]) / 3;
    out.spec.points.push_back(c);
  }
  return out;
}

Candidates rough(Candidates c, const Rational& mu, bool soft = false) {
  for (auto& cs : c.contacts)
    for (Contact& k : cs) {
      k.friction = mu;
      if (soft) {
        k.soft = true;
        k.torsion = Rational(1, 10);
      }
    }
  return c;
}

// Force closure by conversion, an independent path: for every choice of the "any" contacts,
// the contact wrenches' face{rows} = {0}.
bool force_closed_by_conversion(const Scene& s) {
  const ChoiceTree tree = contact_wrench_tree(s);
  const std::size_t n = dof(s.space);
  std::vector<std::size_t> choice(tree.levels.size(), 0);
  while (true) {
    FaceForm f{n, tree.common, {}};
    for (std::size_t k = 0; k < tree.levels.size(); ++k)
      for (const auto& r : tree.levels[k][choice[k]]) f.inequalities.push_back(r);
    const Cone cone = Cone::from_face(f);
    if (!cone.span().rays.empty() || !cone.span().lines.empty()) return false;
    std::size_t k = 0;
    while (k < tree.levels.size() && ++choice[k] == tree.levels[k].size()) choice[k++] = 0;
    if (k == tree.levels.size()) return true;
  }
}

void expect_same_grasps(const GraspSynthesis& a, const GraspSynthesis& b) {
  ASSERT_EQ(a.grasps.size(), b.grasps.size());
  for (std::size_t i = 0; i < a.grasps.size(); ++i) {
    EXPECT_EQ(a.grasps[i].candidates, b.grasps[i].candidates) << i;
    EXPECT_EQ(a.grasps[i].quality.epsilon_squared, b.grasps[i].quality.epsilon_squared) << i;
  }
}

void expect_same_counts(const GraspSynthesis& a, const GraspSynthesis& b) {
  EXPECT_EQ(a.visited, b.visited);
  EXPECT_EQ(a.pruned_branches, b.pruned_branches);
  EXPECT_EQ(a.pruned_in_branches, b.pruned_in_branches);
  EXPECT_EQ(a.pruned_by_wrenches, b.pruned_by_wrenches);
  EXPECT_EQ(a.pruned_by_count, b.pruned_by_count);
  EXPECT_EQ(a.pruned_by_forces, b.pruned_by_forces);
  EXPECT_EQ(a.decided, b.decided);
  EXPECT_EQ(a.closed, b.closed);
  EXPECT_EQ(a.float_decisions, b.float_decisions);
  EXPECT_EQ(a.exact_decisions, b.exact_decisions);
  EXPECT_EQ(a.pruned_by_bound, b.pruned_by_bound);
  EXPECT_EQ(a.bound_branches, b.bound_branches);
  EXPECT_EQ(a.bar_raised, b.bar_raised);
  EXPECT_EQ(a.cut_by_lines, b.cut_by_lines);
  EXPECT_EQ(a.cut_by_learned, b.cut_by_learned);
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
    EXPECT_EQ(Integer(g.decided + g.pruned_by_count + g.pruned_by_forces + g.pruned_by_wrenches),
              g.subsets);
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

// Issue 29: the float filter, the walk's order and the branch pruning change no answer. On a
// float icosphere (coordinates the doubles of its points) and a rounded one, with friction,
// the same grasps with the same exact qualities as every subset decided exactly in index
// order, for --all and --best.
TEST(GraspSynthesis, FilterAndPruningKeepTheAnswers) {
  const Icosphere ball = icosphere(1, 10, 0);  // 8 face centres of a float icosphere
  const Candidates c =
      rough(make_candidates(Space::spatial, ball.shape, ball.spec), Rational(1, 2));
  GraspOptions fast;
  fast.fingers = 3;
  fast.threads = 1;
  GraspOptions slow = fast;
  slow.filter = false;
  slow.prune = false;
  const GraspSynthesis a = synthesize_grasps(base_of(Space::spatial), {}, c, fast);
  const GraspSynthesis b = synthesize_grasps(base_of(Space::spatial), {}, c, slow);
  expect_same_grasps(a, b);
  EXPECT_EQ(a.closed, b.closed);
  EXPECT_GT(a.closed, 0U);
  EXPECT_EQ(b.float_decisions, 0U);
  EXPECT_GT(a.float_decisions, 0U);

  const Icosphere r = icosphere(1, 8, 1000);  // 10 face centres, coordinates in 1/1000
  const Candidates rc = rough(make_candidates(Space::spatial, r.shape, r.spec), Rational(1, 2));
  fast.best = slow.best = 3;
  expect_same_grasps(synthesize_grasps(base_of(Space::spatial), {}, rc, fast),
                     synthesize_grasps(base_of(Space::spatial), {}, rc, slow));
}

// The pruned, filtered search against a brute force by conversion (force closure with the
// friction cones' wrenches, every subset), planar with friction: --all, and --best as the
// first of --all.
TEST(GraspSynthesis, FrictionAgainstBruteForceOnRandomPolygons) {
  std::mt19937 rng(2903);
  std::size_t held = 0;
  for (int trial = 0; trial < 4; ++trial) {
    CandidateSpec spec;
    spec.spacing = 2;
    const Candidates c =
        rough(make_candidates(Space::planar, random_convex_polygon(rng), spec), Rational(1, 3));
    GraspOptions o;
    o.fingers = 2 + trial % 2;
    const GraspSynthesis g = synthesize_grasps(base_of(Space::planar), {}, c, o);
    std::set<std::vector<std::size_t>> want;
    std::vector<std::size_t> subset;
    std::function<void(std::size_t)> rec = [&](std::size_t next) {
      if (subset.size() == o.fingers) {
        if (force_closed_by_conversion(grasp_scene(base_of(Space::planar), c, subset)))
          want.insert(subset);
        return;
      }
      for (std::size_t i = next; i < c.points.size(); ++i) {
        subset.push_back(i);
        rec(i + 1);
        subset.pop_back();
      }
    };
    rec(0);
    EXPECT_EQ(found(g), want) << "trial " << trial;
    held += want.size();
    EXPECT_EQ(g.closed, want.size());
    GraspOptions b = o;
    b.best = 3;
    const GraspSynthesis best = synthesize_grasps(base_of(Space::planar), {}, c, b);
    ASSERT_EQ(best.grasps.size(), std::min<std::size_t>(3, g.grasps.size()));
    for (std::size_t i = 0; i < best.grasps.size(); ++i) {
      EXPECT_EQ(best.grasps[i].candidates, g.grasps[i].candidates);
      EXPECT_EQ(best.grasps[i].quality.epsilon_squared, g.grasps[i].quality.epsilon_squared);
    }
  }
  EXPECT_GT(held, 10U);
}

// Every count (visited, pruned, decided, by the filter or exactly) is the same for 1, 2 and 8
// threads and for 3 shares merged, and so are the best grasps.
TEST(GraspSynthesis, CountsDoNotDependOnThreadsOrShares) {
  const Icosphere r = icosphere(1, 6, 1000);  // 14 face centres
  const Candidates c = rough(make_candidates(Space::spatial, r.shape, r.spec), Rational(1, 2));
  GraspOptions o;
  o.fingers = 3;
  o.best = 2;
  o.threads = 1;
  const GraspSynthesis one = synthesize_grasps(base_of(Space::spatial), {}, c, o);
  EXPECT_EQ(Integer(one.visited + one.pruned_in_branches), one.subsets);
  EXPECT_GT(one.pruned_branches, 0U);
  EXPECT_GT(one.cut_by_lines, 0U);  // the last finger's screens cut (and count the same)
  EXPECT_GT(one.cut_by_learned, 0U);
  for (std::size_t threads : {2U, 8U}) {
    o.threads = threads;
    const GraspSynthesis t = synthesize_grasps(base_of(Space::spatial), {}, c, o);
    expect_same_counts(one, t);
    expect_same_grasps(one, t);
  }
  o.threads = 1;
  std::vector<GraspSynthesis> shares;
  for (std::size_t p = 0; p < 3; ++p) {
    GraspOptions s = o;
    s.part = p;
    s.parts = 3;
    shares.push_back(synthesize_grasps(base_of(Space::spatial), {}, c, s));
  }
  const GraspSynthesis merged = merge_shares(shares, o.best);
  expect_same_counts(one, merged);
  expect_same_grasps(one, merged);
}

// Issue 29, the exhaustive walk's bounds (the bar's directions cutting whole branches and
// screening a leaf's last candidate, the line bound, the float bounds before the decisions,
// the bar raised between blocks): against a brute force over every subset, each decided by
// conversion and every closed one measured exactly, --all and --best N equal it (the best
// N: the first N by exact epsilon^2, then indices).
TEST(GraspSynthesis, BoundedWalkAgainstBruteForce) {
  const Icosphere r = icosphere(1, 8, 1000);  // 10 face centres, C(10, 3) = 120 subsets
  const Candidates c = rough(make_candidates(Space::spatial, r.shape, r.spec), Rational(1, 2));
  const Scene base = base_of(Space::spatial);
  QualityOptions q;
  q.frame = grasp_frame({}, c);
  std::vector<Grasp> want;
  for (std::size_t i = 0; i < c.points.size(); ++i)
    for (std::size_t j = i + 1; j < c.points.size(); ++j)
      for (std::size_t k = j + 1; k < c.points.size(); ++k) {
        const Scene s = grasp_scene(base, c, {i, j, k});
        if (force_closed_by_conversion(s)) want.push_back({{i, j, k}, epsilon_quality(s, q)});
      }
  std::sort(want.begin(), want.end(), [](const Grasp& a, const Grasp& b) {
    if (a.quality.epsilon_squared != b.quality.epsilon_squared)
      return a.quality.epsilon_squared > b.quality.epsilon_squared;
    return a.candidates < b.candidates;
  });
  ASSERT_GT(want.size(), 9U);
  GraspOptions o;
  o.fingers = 3;
  o.threads = 1;
  const GraspSynthesis all = synthesize_grasps(base, {}, c, o);
  ASSERT_EQ(all.grasps.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(all.grasps[i].candidates, want[i].candidates) << i;
    EXPECT_EQ(all.grasps[i].quality.epsilon_squared, want[i].quality.epsilon_squared) << i;
  }
  std::uint64_t cut = 0, lines = 0, learned = 0;
  for (std::size_t n : {1U, 2U, 5U, 9U}) {
    o.best = n;
    const GraspSynthesis g = synthesize_grasps(base, {}, c, o);
    ASSERT_EQ(g.grasps.size(), n);
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_EQ(g.grasps[i].candidates, want[i].candidates) << n << " " << i;
      EXPECT_EQ(g.grasps[i].quality.epsilon_squared, want[i].quality.epsilon_squared);
    }
    EXPECT_EQ(Integer(g.visited + g.pruned_in_branches), g.subsets);
    cut += g.pruned_by_bound;
    lines += g.cut_by_lines;
    learned += g.cut_by_learned;
  }
  EXPECT_GT(cut, 0U);    // the bound did cut
  EXPECT_GT(lines, 0U);  // and so did both screens of a leaf's last candidate
  EXPECT_GT(learned, 0U);
}

// The bar rises between blocks with every share's grasps (GraspOptions::exchange, as MPI
// ranks share them): three shares run at once, exchanging at each block, count exactly what
// one process counts, and find its best grasps.
TEST(GraspSynthesis, SharesExchangingTheBarCountAsOneProcess) {
  const Icosphere r = icosphere(1, 4, 1000);  // 20 face centres
  const Candidates c = rough(make_candidates(Space::spatial, r.shape, r.spec), Rational(1, 2));
  GraspOptions o;
  o.fingers = 3;
  o.best = 3;
  o.threads = 1;
  const GraspSynthesis one = synthesize_grasps(base_of(Space::spatial), {}, c, o);
  EXPECT_GT(one.bar_raised + one.pruned_by_bound, 0U);
  EXPECT_GT(one.cut_by_learned, 0U);
  constexpr std::size_t kParts = 3;
  std::mutex m;
  std::map<std::size_t, std::vector<Grasp>> pools;
  std::map<std::size_t, bool> stops;
  std::barrier sync(static_cast<std::ptrdiff_t>(kParts));
  std::vector<GraspSynthesis> shares(kParts);
  std::vector<std::thread> runs;
  for (std::size_t p = 0; p < kParts; ++p)
    runs.emplace_back([&, p] {
      GraspOptions s = o;
      s.part = p;
      s.parts = kParts;
      std::size_t round = 0;
      s.exchange = [&m, &pools, &stops, &sync, &round](std::vector<Grasp>& best, bool stopped) {
        {
          const std::lock_guard<std::mutex> lock(m);
          pools[round].insert(pools[round].end(), best.begin(), best.end());
          stops[round] = stops[round] || stopped;
        }
        sync.arrive_and_wait();
        const std::lock_guard<std::mutex> lock(m);
        best = merge_best(pools[round], 3);
        return stops[round++];
      };
      shares[p] = synthesize_grasps(base_of(Space::spatial), {}, c, s);
    });
  for (std::thread& t : runs) t.join();
  const GraspSynthesis merged = merge_shares(shares, o.best);
  expect_same_counts(one, merged);
  expect_same_grasps(one, merged);
}

// Two hard fingers never hold a body in space (nothing resists the twist about the line
// between them); two soft fingers hold a sphere at antipodal points with friction.
TEST(GraspSynthesis, TwoFingersOnASphere) {
  Icosphere r = icosphere(1, 8, 1000);  // 10 face centres and their antipodes
  const std::size_t half = r.spec.points.size();
  for (std::size_t i = 0; i < half; ++i) {
    Point q = r.spec.points[i];
    for (Rational& x : q) x = -x;
    r.spec.points.push_back(q);
  }
  const Candidates hard = rough(make_candidates(Space::spatial, r.shape, r.spec), Rational(1, 2));
  GraspOptions o;
  o.fingers = 2;
  o.best = 1;
  o.threads = 1;
  const GraspSynthesis h = synthesize_grasps(base_of(Space::spatial), {}, hard, o);
  EXPECT_EQ(h.closed, 0U);
  EXPECT_EQ(h.subsets, 190);
  const Candidates soft =
      rough(make_candidates(Space::spatial, r.shape, r.spec), Rational(1, 2), true);
  const GraspSynthesis g = synthesize_grasps(base_of(Space::spatial), {}, soft, o);
  std::size_t antipodal = 0;
  for (std::size_t i = 0; i < soft.points.size(); ++i)
    for (std::size_t j = i + 1; j < soft.points.size(); ++j) {
      const auto& p = soft.points[i];
      const auto& q = soft.points[j];
      if (p[0] == -q[0] && p[1] == -q[1] && p[2] == -q[2]) {
        ++antipodal;
        EXPECT_TRUE(force_closed_by_conversion(grasp_scene(base_of(Space::spatial), soft, {i, j})));
      }
    }
  EXPECT_GE(antipodal, half);
  EXPECT_GE(g.closed, antipodal);
  ASSERT_EQ(g.grasps.size(), 1U);
  EXPECT_TRUE(force_closed_by_conversion(
      grasp_scene(base_of(Space::spatial), soft, g.grasps[0].candidates)));
}

// At the time limit, the best grasps so far, each closed and measured exactly, and the
// result marked incomplete.
TEST(GraspSynthesis, TheTimeLimitKeepsTheBestSoFar) {
  const Icosphere ball = icosphere(1, 1, 0);  // 80 face centres of a float icosphere
  const Candidates c =
      rough(make_candidates(Space::spatial, ball.shape, ball.spec), Rational(1, 2));
  GraspOptions o;
  o.fingers = 3;
  o.best = 3;
  o.threads = 1;
  Budget budget;
  budget.set_time_limit(0.5);
  const BudgetScope scope(budget);
  GraspSynthesis g;
  try {
    g = synthesize_grasps(base_of(Space::spatial), {}, c, o);
  } catch (const LimitError&) {
    GTEST_SKIP() << "the machine is too slow to reach the walk within 0.5 s";
  }
  EXPECT_FALSE(g.complete);  // C(80, 3) = 82160 subsets take far longer
  EXPECT_LT(Integer(g.visited + g.pruned_in_branches), g.subsets);
  budget.clear_time_limit();
  for (const Grasp& gr : g.grasps) {
    EXPECT_TRUE(force_closed_by_conversion(grasp_scene(base_of(Space::spatial), c, gr.candidates)));
    EXPECT_GT(gr.quality.epsilon_squared, 0);
  }
}

// --sample: the same subsets for the same seed (others for another), each drawn once; every
// grasp reported closes (by conversion), none better than the exhaustive best; the result
// says it is not exhaustive.
TEST(GraspSynthesis, SamplingIsReproducibleAndEveryGraspCloses) {
  const Icosphere r = icosphere(1, 4, 1000);  // 20 face centres
  const Candidates c = rough(make_candidates(Space::spatial, r.shape, r.spec), Rational(1, 2));
  GraspOptions o;
  o.fingers = 3;
  o.best = 4;
  o.sample = 300;
  o.seed = 5;
  const auto drawn = sample_subsets(c, o);
  EXPECT_EQ(sample_subsets(c, o), drawn);
  EXPECT_EQ(std::set<std::vector<std::size_t>>(drawn.begin(), drawn.end()).size(), drawn.size());
  GraspOptions other = o;
  other.seed = 6;
  EXPECT_NE(sample_subsets(c, other), drawn);
  const GraspSynthesis a = synthesize_grasps(base_of(Space::spatial), {}, c, o);
  o.threads = 2;
  const GraspSynthesis b = synthesize_grasps(base_of(Space::spatial), {}, c, o);
  expect_same_grasps(a, b);
  expect_same_counts(a, b);
  EXPECT_FALSE(a.exhaustive);
  EXPECT_EQ(a.sampled, 300U);
  EXPECT_EQ(a.visited, drawn.size());
  ASSERT_FALSE(a.grasps.empty());
  for (const Grasp& g : a.grasps)
    EXPECT_TRUE(force_closed_by_conversion(grasp_scene(base_of(Space::spatial), c, g.candidates)));
  GraspOptions all = o;
  all.sample = 0;
  all.best = 1;
  const GraspSynthesis exhaustive = synthesize_grasps(base_of(Space::spatial), {}, c, all);
  EXPECT_TRUE(exhaustive.exhaustive);
  EXPECT_LE(a.grasps[0].quality.epsilon_squared, exhaustive.grasps[0].quality.epsilon_squared);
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
