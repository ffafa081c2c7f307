// resists() (analysis/resists.hpp): every certificate checked exactly (the multipliers are
// >= 0, each generator is a friction-cone edge's wrench, and they sum to w; or the twist does
// positive work against w and none on the contacts), the verdict against cddlib's facets of
// each choice's cone, and against force closure (a force-closed grasp resists everything).
#include <gtest/gtest.h>

#include <random>

#include "polycone/analysis/forces.hpp"
#include "polycone/analysis/resists.hpp"
#include "polycone/contact/friction.hpp"
#include "polycone/core/errors.hpp"
#include "quality_common.hpp"
#include "support/cdd_oracle.hpp"

namespace polycone {
namespace {

using testing::Q;

Rational dot_q(const Q& a, const Q& b) {
  Rational s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

Q random_wrench(std::mt19937_64& rng, std::size_t dof) {
  Q w;
  for (std::size_t i = 0; i < dof; ++i) w.emplace_back(static_cast<long>(rng() % 7) - 3);
  return w;
}

// The choices' generator rows (primitive integer directions) from contact_wrench_tree.
std::vector<Matrix> choice_generators(const Scene& s) {
  const ChoiceTree t = contact_wrench_tree(s);
  std::vector<Matrix> out;
  std::vector<std::size_t> choice(t.levels.size(), 0);
  for (;;) {
    Matrix rows = t.common;
    for (std::size_t l = 0; l < t.levels.size(); ++l)
      rows.insert(rows.end(), t.levels[l][choice[l]].begin(), t.levels[l][choice[l]].end());
    out.push_back(rows);
    std::size_t l = 0;
    while (l < t.levels.size() && ++choice[l] == t.levels[l].size()) choice[l++] = 0;
    if (l == t.levels.size()) break;
  }
  return out;
}

// cddlib's verdict: w in every choice's cone span{generators}, read off cddlib's facets.
bool cdd_resists(const Scene& s, const Q& w) {
  const std::size_t dof = w.size();
  for (const Matrix& rows : choice_generators(s)) {
    const FaceForm f = testing::cdd_face_form(SpanForm{dof, rows, {}});
    for (const auto& a : f.inequalities)
      if (dot_q(Q(a.begin(), a.end()), w) > 0) return false;
    for (const auto& e : f.equalities)
      if (dot_q(Q(e.begin(), e.end()), w) != 0) return false;
  }
  return true;
}

Q generator_of(const Scene& s, const ResistingForce& f, const Rational& torsion) {
  const Contact& c = s.contacts[f.contact];
  if (s.space == Space::planar)
    return {f.force[0], f.force[1], c.point[0] * f.force[1] - c.point[1] * f.force[0]};
  return soft_wrench(c.point, f.force, c.normals[f.normal], torsion);
}

void check_certificate(const Scene& s, const Q& w, const Resistance& r) {
  if (r.resists) {
    ASSERT_FALSE(r.balances.empty());
    for (const auto& b : r.balances) {
      Q sum(w.size(), Rational(0));
      for (const auto& f : b.forces) {
        ASSERT_GT(f.multiplier, 0);
        const Contact& c = s.contacts[f.contact];
        const Rational mu = c.friction ? *c.friction : Rational(0);
        // the force is in the contact's friction cone about its normal
        EXPECT_TRUE(in_coulomb_cone(f.force, c.normals[f.normal], mu));
        // and the wrench is its wrench, with the torsion of the edge's sign for a soft one
        const Rational gamma = c.torsion_of();
        const Rational torsion = gamma > 0 && f.edge % 2 == 1 ? -gamma : gamma;
        EXPECT_EQ(f.wrench, generator_of(s, f, torsion));
        for (std::size_t i = 0; i < w.size(); ++i) sum[i] += f.multiplier * f.wrench[i];
      }
      EXPECT_EQ(sum, w);
    }
    return;
  }
  ASSERT_EQ(r.twist.size(), w.size());
  EXPECT_GT(dot_q(w, r.twist), 0);
  // d . dq <= 0 for every generator of the failing choice
  const ChoiceTree t = contact_wrench_tree(s, FrictionPyramid::inscribed, r.contact_edges);
  Matrix rows = t.common;
  ASSERT_EQ(r.failing_choice.size(), t.levels.size());
  for (std::size_t l = 0; l < t.levels.size(); ++l)
    rows.insert(rows.end(), t.levels[l][r.failing_choice[l]].begin(),
                t.levels[l][r.failing_choice[l]].end());
  for (const auto& d : rows) EXPECT_LE(dot_q(Q(d.begin(), d.end()), r.twist), 0);
}

TEST(Resists, CertificatesAndCddlibPlanar) {
  std::mt19937_64 rng(11);
  std::size_t yes = 0, no = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Scene s = testing::random_planar_grasp(rng, 1 + trial % 5).scene;
    const Q w = random_wrench(rng, 3);
    const Resistance r = resists(s, w);
    check_certificate(s, w, r);
    EXPECT_EQ(r.resists, cdd_resists(s, w));
    (r.resists ? yes : no)++;
  }
  EXPECT_GT(yes, 40u);
  EXPECT_GT(no, 40u);
}

TEST(Resists, CertificatesAndCddlibSpatial) {
  std::mt19937_64 rng(12);
  std::size_t yes = 0, no = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const bool friction = trial % 3 != 0, soft = trial % 4 == 1;
    const Scene s = testing::random_spatial_grasp(rng, 2 + trial % 4, friction, soft, 6).scene;
    const Q w = random_wrench(rng, 6);
    AnalysisOptions pyramid;  // cddlib gets the same pyramids: no refinement
    pyramid.friction_model = AnalysisOptions::FrictionModel::pyramid;
    const Resistance r = resists(s, w, pyramid);
    check_certificate(s, w, r);
    EXPECT_EQ(r.resists, cdd_resists(s, w));
    (r.resists ? yes : no)++;
    // the Coulomb model: a "yes" on the pyramids stays a yes; its certificate is checked
    const Resistance c = resists(s, w);
    check_certificate(s, w, c);
    if (r.resists) {
      EXPECT_TRUE(c.resists);
    }
  }
  EXPECT_GT(yes, 15u);
  EXPECT_GT(no, 15u);
}

// A force-closed grasp resists every wrench; a grasp that resists +-e_i for every axis is
// force-closed.
TEST(Resists, ForceClosedGraspsResistEveryWrench) {
  std::mt19937_64 rng(13);
  std::size_t closed = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const bool planar = trial % 2 == 0;
    const Scene s = planar ? testing::random_planar_grasp(rng, 3 + trial % 4).scene
                           : testing::random_spatial_grasp(rng, 3 + trial % 5, trial % 4 != 0,
                                                           trial % 5 == 0, 6)
                                 .scene;
    AnalysisOptions pyramid;
    pyramid.friction_model = AnalysisOptions::FrictionModel::pyramid;
    const bool fc = force_closure(s, pyramid).closed;
    const std::size_t n = dof(s.space);
    for (int k = 0; k < 3 && fc; ++k) {
      const Q w = random_wrench(rng, n);
      const Resistance r = resists(s, w, pyramid);
      EXPECT_TRUE(r.resists);
      check_certificate(s, w, r);
    }
    // the simplex's corners and their negation: all resisted exactly when closed
    bool all = true;
    Q minus_sum(n, Rational(0));
    for (std::size_t i = 0; i < n; ++i) {
      Q e(n, Rational(0));
      e[i] = 1;
      all = all && resists(s, e, pyramid).resists;
      minus_sum[i] = -1;
    }
    all = all && resists(s, minus_sum, pyramid).resists;
    EXPECT_EQ(all, fc);
    if (fc) ++closed;
  }
  EXPECT_GT(closed, 30u);
}

TEST(Resists, WrongLengthIsRefused) {
  std::mt19937_64 rng(1);
  const Scene s = testing::random_planar_grasp(rng, 3).scene;
  EXPECT_THROW(resists(s, {1, 2}), InputError);
}

}  // namespace
}  // namespace polycone
