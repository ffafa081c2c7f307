// Grasp synthesis with the Coulomb model (issue 29, item 2): subsets the inscribed pyramids do
// not close are tried on the circumscribed pyramids in the float filter, then by the exact
// Coulomb test. Against answers worked by hand (Nguyen's antipodal condition for two soft
// fingers on a box, with the 4-edge pyramid's inscribed radius mu / sqrt 2 along a diagonal),
// conversions of finer inscribed and circumscribed pyramids, and a brute force by the
// analysis's own Coulomb test; the default (the inscribed pyramids) unchanged.
#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "polycone/analysis/forces.hpp"
#include "polycone/cone/cone.hpp"
#include "polycone/geometry/polyhedron.hpp"
#include "polycone/synthesis/grasp.hpp"

namespace polycone::synthesis {
namespace {

using geometry::Point;
using Model = AnalysisOptions::FrictionModel;

const geometry::Shape& box() {
  static const geometry::Shape b{
      "box", geometry::box_polyhedron({Rational(0), Rational(0), Rational(0)},
                                      {Rational(2), Rational(2), Rational(2)}, "box")};
  return b;
}

Scene base(std::size_t edges) {
  Scene s;
  s.space = Space::spatial;
  s.friction_edges = edges;
  return s;
}

Candidates with_friction(Candidates c, bool soft) {
  for (auto& cs : c.contacts)
    for (Contact& k : cs) {
      k.friction = Rational(1, 2);
      if (soft) {
        k.soft = true;
        k.torsion = Rational(1, 10);
      }
    }
  return c;
}

// face{wrenches} = {0} by conversion, with the given pyramid (no "any" contacts here).
bool closed_by_conversion(const Scene& s, FrictionPyramid pyramid) {
  const ChoiceTree tree = contact_wrench_tree(s, pyramid);
  EXPECT_TRUE(tree.levels.empty());
  const Cone cone = Cone::from_face(FaceForm{dof(s.space), tree.common, {}});
  return cone.span().rays.empty() && cone.span().lines.empty();
}

std::set<std::vector<std::size_t>> found(const GraspSynthesis& g) {
  std::set<std::vector<std::size_t>> out;
  for (const Grasp& gr : g.grasps) out.insert(gr.candidates);
  return out;
}

// Two soft fingers, mu = 1/2, one on the top face at (1 + a, 1 + a, 2) and one on the bottom
// at (1 - c, 1 - c, 0): the segment leans from the normal by tan(theta) = (a + c) / sqrt 2
// along a diagonal. Nguyen: closed under a cone iff the segment lies strictly inside it. The
// 4-edge inscribed pyramid (edges along the axes: a diamond of radius mu / sqrt 2 = 0.354
// along the diagonal) closes only tan < 0.354; the Coulomb cone tan < 1/2.
TEST(GraspCoulomb, NguyensPairsOnABoxUnderBothModels) {
  CandidateSpec spec;
  const auto p = [](long x, long y, long z) {
    return Point{Rational(x, 100), Rational(y, 100), Rational(z, 100)};
  };
  spec.points = {p(130, 130, 200),  // 0: a = 3/10 on the top face
                 p(70, 70, 0),      // 1: c = 3/10, tan 0.424: Coulomb only
                 p(100, 100, 0),    // 2: c = 0, tan 0.212: both
                 p(40, 40, 0),      // 3: c = 6/10, tan 0.636: neither
                 p(59, 59, 0),      // 4: c = 41/100, tan 0.50205: neither (just outside)
                 p(60, 60, 0)};     // 5: c = 4/10, tan 0.49497: Coulomb only (just inside)
  const Candidates c = with_friction(make_candidates(Space::spatial, box(), spec), true);
  GraspOptions o;
  o.fingers = 2;
  o.best = 0;
  o.threads = 1;
  const GraspSynthesis pyr = synthesize_grasps(base(4), {}, c, o);
  EXPECT_FALSE(pyr.coulomb);
  EXPECT_EQ(found(pyr), (std::set<std::vector<std::size_t>>{{0, 2}}));
  o.friction_model = Model::coulomb;
  const GraspSynthesis cou = synthesize_grasps(base(4), {}, c, o);
  EXPECT_TRUE(cou.coulomb);
  EXPECT_EQ(found(cou), (std::set<std::vector<std::size_t>>{{0, 1}, {0, 2}, {0, 5}}));
  EXPECT_EQ(cou.closed, 3U);
  EXPECT_EQ(cou.coulomb_closed, 2U);
  EXPECT_EQ(cou.coulomb_undetermined, 0U);
  EXPECT_GE(cou.coulomb_exact, 4U);  // {0,1}, {0,3}, {0,4}, {0,5}: the 4 circumscribed faces
                                     // (radius mu sqrt 2 on the diagonal) close them all
  for (const Grasp& g : cou.grasps) {
    EXPECT_TRUE(g.quality.closed);
    EXPECT_GT(g.quality.epsilon, 0);
  }
  // without the filter: the same grasps and qualities
  GraspOptions exact = o;
  exact.filter = false;
  exact.prune = false;
  const GraspSynthesis slow = synthesize_grasps(base(4), {}, c, exact);
  ASSERT_EQ(slow.grasps.size(), cou.grasps.size());
  for (std::size_t i = 0; i < slow.grasps.size(); ++i) {
    EXPECT_EQ(slow.grasps[i].candidates, cou.grasps[i].candidates);
    EXPECT_EQ(slow.grasps[i].quality.epsilon_squared, cou.grasps[i].quality.epsilon_squared);
  }
  EXPECT_EQ(slow.coulomb_closed, 2U);
  // independently, by conversion: 48 inscribed edges (radius mu cos(pi/48) = 0.4989) close
  // the two that only Coulomb closes; 48 circumscribed faces (mu / cos(pi/48) = 0.5011) do
  // not close pair {0, 4}; 4 inscribed edges close neither
  for (const std::size_t k : {1, 5}) {
    EXPECT_TRUE(closed_by_conversion(grasp_scene(base(48), c, {0, k}), FrictionPyramid::inscribed));
    EXPECT_FALSE(closed_by_conversion(grasp_scene(base(4), c, {0, k}), FrictionPyramid::inscribed));
  }
  EXPECT_FALSE(
      closed_by_conversion(grasp_scene(base(48), c, {0, 4}), FrictionPyramid::circumscribed));
  // best 1 under Coulomb: the most upright pair, {0, 2}, is among the closed and the best is
  // one of the three
  o.best = 1;
  const GraspSynthesis best = synthesize_grasps(base(4), {}, c, o);
  ASSERT_EQ(best.grasps.size(), 1U);
  EXPECT_EQ(best.grasps[0].candidates, cou.grasps[0].candidates);
  EXPECT_EQ(best.grasps[0].quality.epsilon_squared, cou.grasps[0].quality.epsilon_squared);
}

// Too few edges to decide: the refinement stops at max_friction_edges, the subset is counted
// undetermined and not closed.
TEST(GraspCoulomb, UndeterminedIsCountedNeverClosed) {
  CandidateSpec spec;
  const auto p = [](long x, long y, long z) {
    return Point{Rational(x, 100), Rational(y, 100), Rational(z, 100)};
  };
  spec.points = {p(130, 130, 200), p(60, 60, 0)};  // tan 0.49497: more than 4 edges
  const Candidates c = with_friction(make_candidates(Space::spatial, box(), spec), true);
  GraspOptions o;
  o.fingers = 2;
  o.best = 0;
  o.friction_model = Model::coulomb;
  o.analysis.max_friction_edges = 4;  // no refinement: inscribed no, circumscribed yes
  const GraspSynthesis g = synthesize_grasps(base(4), {}, c, o);
  EXPECT_TRUE(g.grasps.empty());
  EXPECT_EQ(g.closed, 0U);
  EXPECT_EQ(g.coulomb_undetermined, 1U);
  o.analysis.max_friction_edges = 256;
  EXPECT_EQ(synthesize_grasps(base(4), {}, c, o).grasps.size(), 1U);
}

// Three hard fingers on the box, 4-edge pyramids: the walk (filter, circumscribed
// necessary conditions and branch cuts) equals a brute force by the analysis's Coulomb test,
// and the default is the inscribed pyramids' answer.
TEST(GraspCoulomb, ThreeFingersAgainstTheCoulombTestOnEverySubset) {
  CandidateSpec spec;
  const auto p = [](int x, int y, int z) {
    return Point{Rational(x, 2), Rational(y, 2), Rational(z, 2)};
  };
  spec.points = {p(1, 1, 0), p(3, 1, 0), p(2, 3, 0), p(1, 2, 4), p(3, 2, 4), p(0, 1, 2), p(0, 3, 2),
                 p(4, 1, 2), p(4, 3, 2), p(1, 0, 2), p(3, 0, 3), p(1, 4, 1), p(3, 4, 2)};
  const Candidates c = with_friction(make_candidates(Space::spatial, box(), spec), false);
  const std::size_t n = c.points.size();
  std::set<std::vector<std::size_t>> coulomb, pyramid;
  AnalysisOptions co;
  co.max_friction_edges = 32;  // the undetermined ones cheap (counted in both)
  AnalysisOptions po;
  po.friction_model = Model::pyramid;
  std::size_t undetermined = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k) {
        const Scene s = grasp_scene(base(4), c, {i, j, k});
        const ForceClosure f = force_closure(s, co);
        if (!f.determined) ++undetermined;
        if (f.determined && f.closed) coulomb.insert({i, j, k});
        if (force_closure(s, po).closed) pyramid.insert({i, j, k});
      }
  GraspOptions o;
  o.fingers = 3;
  o.best = 0;
  o.analysis.max_friction_edges = 32;
  const GraspSynthesis def = synthesize_grasps(base(4), {}, c, o);
  EXPECT_EQ(found(def), pyramid);
  o.friction_model = Model::coulomb;
  const GraspSynthesis g = synthesize_grasps(base(4), {}, c, o);
  EXPECT_EQ(found(g), coulomb);
  EXPECT_EQ(g.coulomb_undetermined, undetermined);
  EXPECT_EQ(g.coulomb_closed, coulomb.size() - pyramid.size());
  // the inscribed pyramids' grasps are Coulomb grasps; here the refinement finds more
  for (const auto& s : pyramid) EXPECT_TRUE(coulomb.count(s)) << s[0] << s[1] << s[2];
  EXPECT_GT(coulomb.size(), pyramid.size());
  // threads: the same counts
  o.threads = 2;
  const GraspSynthesis two = synthesize_grasps(base(4), {}, c, o);
  EXPECT_EQ(found(two), coulomb);
  EXPECT_EQ(two.coulomb_exact, g.coulomb_exact);
  EXPECT_EQ(two.float_decisions, g.float_decisions);
  EXPECT_EQ(two.pruned_by_forces, g.pruned_by_forces);
}

}  // namespace
}  // namespace polycone::synthesis
