// The grasp-synthesis objects of examples/synthesis/objects (float meshes written by
// scripts/make-grasp-objects.py: an icosphere, an ellipsoid, a torus, a mug with a handle, a
// drill-like handle) against classical results, not against anything the program printed:
// - a body whose contact lines all pass through one point (the sphere's centre) or all meet
//   one line (the axis of a torus or of a mug's body, a surface of revolution) is never
//   held by frictionless fingers: no contact force has a moment about that point or line;
//   the premise is checked exactly on the candidates' contacts;
// - two hard fingers with friction never hold a body in space: no force through either
//   contact has a moment about the line through both;
// - two soft fingers with friction hold it exactly when the segment between them lies
//   strictly inside both friction cones (Nguyen 1988; both forces towards each other, or
//   both away, as two fingers inside a mug push its walls apart); the synthesis uses inscribed
//   pyramids of 8 edges, so a pair whose segment is within the pyramids' inscribed circular
//   cone (half-angle atan(mu cos(pi/8)), less a margin) must close, and a pair outside the
//   Coulomb cone (atan mu, plus a margin) must not.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "polycone/io/synthesis_scene_file.hpp"
#include "polycone/synthesis/grasp.hpp"

namespace polycone::synthesis {
namespace {

const std::string kObjects = std::string(POLYCONE_EXAMPLES_DIR) + "/synthesis/objects/";

io::SynthesisScene load(const std::string& name) {
  return io::read_synthesis_scene_file(kObjects + name);
}

GraspSynthesis all_subsets(const io::SynthesisScene& s, std::size_t fingers, const Candidates& c) {
  GraspOptions o;
  o.fingers = fingers;
  o.best = 0;
  o.threads = 1;
  return synthesize_grasps(s.base, s.frame, c, o);
}

// The moment of the contact line (x, n) about the origin, exactly.
std::array<Rational, 3> moment(const Contact& c, const std::vector<Rational>& n) {
  const auto& x = c.point;
  return {x[1] * n[2] - x[2] * n[1], x[2] * n[0] - x[0] * n[2], x[0] * n[1] - x[1] * n[0]};
}

// The premise of the frictionless cases: every candidate touches one face (one normal), and
// its contact line has no moment about the origin (`all_axes`) or about the z axis.
void expect_lines_meet(const Candidates& c, bool all_axes) {
  ASSERT_FALSE(c.contacts.empty());
  for (std::size_t i = 0; i < c.contacts.size(); ++i) {
    ASSERT_EQ(c.contacts[i].size(), 1U) << i;
    ASSERT_EQ(c.contacts[i][0].normals.size(), 1U) << i;
    const auto m = moment(c.contacts[i][0], c.contacts[i][0].normals[0]);
    EXPECT_EQ(m[2], 0) << "candidate " << i;
    if (all_axes) {
      EXPECT_TRUE(m[0] == 0 && m[1] == 0) << "candidate " << i;
    }
  }
}

TEST(GraspObjects, FrictionlessFingersNeverHoldASphere) {
  const io::SynthesisScene s = load("sphere_feet.json");
  expect_lines_meet(s.candidates, true);
  const GraspSynthesis g = all_subsets(s, 7, s.candidates);
  EXPECT_EQ(g.subsets, 792);  // C(12, 7)
  EXPECT_EQ(g.closed, 0U);
  EXPECT_TRUE(g.grasps.empty());
}

TEST(GraspObjects, FrictionlessFingersNeverHoldASurfaceOfRevolution) {
  for (const char* name : {"torus_axis.json", "mug_axis.json"}) {
    SCOPED_TRACE(name);
    const io::SynthesisScene s = load(name);
    expect_lines_meet(s.candidates, false);
    const GraspSynthesis g = all_subsets(s, 7, s.candidates);
    EXPECT_GT(g.subsets, 700);
    EXPECT_EQ(g.closed, 0U);
  }
}

// The angle between the segment from candidate i to j and the force into the body at i
// (against the outward normal), from the exact points and normals.
double angle(const Candidates& c, std::size_t i, std::size_t j) {
  const Contact& a = c.contacts[i][0];
  const Contact& b = c.contacts[j][0];
  double d[3], n[3], dd = 0, nn = 0, dn = 0;
  for (int k = 0; k < 3; ++k) {
    d[k] = Rational(b.point[k] - a.point[k]).get_d();
    n[k] = -a.normals[0][k].get_d();
    dd += d[k] * d[k], nn += n[k] * n[k], dn += d[k] * n[k];
  }
  return std::acos(std::max(-1.0, std::min(1.0, dn / std::sqrt(dd * nn))));
}

Candidates hard(Candidates c) {
  for (auto& cs : c.contacts)
    for (Contact& k : cs) k.soft = false, k.torsion.reset();
  return c;
}

TEST(GraspObjects, TwoFingersFollowNguyensCondition) {
  std::size_t must_close = 0, must_not = 0;
  for (const char* name :
       {"sphere_feet_soft.json", "ellipsoid_faces.json", "drill_faces.json", "mug_faces.json"}) {
    SCOPED_TRACE(name);
    const io::SynthesisScene s = load(name);
    const Candidates& c = s.candidates;
    const GraspSynthesis g = all_subsets(s, 2, c);
    std::set<std::vector<std::size_t>> closed;
    for (const Grasp& gr : g.grasps) closed.insert(gr.candidates);
    EXPECT_EQ(closed.size(), g.closed);
    const double mu = 0.5;
    const double inside = std::atan(mu * std::cos(M_PI / 8)) * (1 - 1e-3);
    const double outside = std::atan(mu) * (1 + 1e-6);
    for (std::size_t i = 0; i < c.points.size(); ++i)
      for (std::size_t j = i + 1; j < c.points.size(); ++j) {
        ASSERT_EQ(c.contacts[i].size(), 1U);
        ASSERT_EQ(c.contacts[j].size(), 1U);
        // squeezing (each force along the segment towards the other) or pushing apart (a
        // mug's two inside walls)
        const double a = angle(c, i, j), b = angle(c, j, i);
        const double worst = std::min(std::max(a, b), std::max(M_PI - a, M_PI - b));
        const bool is_closed = closed.count({i, j}) == 1;
        if (worst < inside) {
          ++must_close;
          EXPECT_TRUE(is_closed) << i << " " << j << ": " << worst;
        } else if (worst > outside) {
          ++must_not;
          EXPECT_FALSE(is_closed) << i << " " << j << ": " << worst;
        }
      }
    // the same pairs with hard fingers: never
    const GraspSynthesis h = all_subsets(s, 2, hard(c));
    EXPECT_EQ(h.closed, 0U);
  }
  EXPECT_GE(must_close, 12U);  // the sphere's 6 antipodal pairs among them
  EXPECT_GT(must_not, 200U);
}

TEST(GraspObjects, TwoHardFingersNeverHoldTheSphere) {
  const io::SynthesisScene s = load("sphere_feet_friction.json");
  EXPECT_EQ(all_subsets(s, 2, s.candidates).closed, 0U);
}

}  // namespace
}  // namespace polycone::synthesis
