// The Ferrari-Canny epsilon (analysis/quality.hpp): values worked out by hand, against an
// independent double-precision computation of the hull written here (brute force over the
// hyperplanes through dof of the unit wrenches), invariance under rigid motions, and the
// verdict epsilon > 0 against force_closure() on many random grasps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include "polycone/analysis/forces.hpp"
#include "polycone/analysis/quality.hpp"
#include "polycone/contact/friction.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/io/scene_json.hpp"
#include "quality_common.hpp"

namespace polycone {
namespace {

using testing::FramedGrasp;
using testing::Q;
using testing::quality_of;
using D = std::vector<double>;

// A scene file's contacts and quality frame (io::quality_frame()).
FramedGrasp scene_of(const std::string& json) {
  const io::SceneFile file = io::parse_scene(json, "test.json");
  return {io::scene_with_contacts(file), io::quality_frame(file)};
}

// ---- by hand ----

// The unit square held at the midpoints of its left and right sides, mu = 1. The unit
// wrenches (moments about the centre (1/2, 1/2), divided by rho) are (-1, +-1, -+1/(2 rho))
// and (1, +-1, +-1/(2 rho)): a tetrahedron whose four facets are equally far from the
// origin, 1 / sqrt(2 + 4 rho^2). The default rho is the distance to a corner, 1/sqrt(2):
// epsilon = 1/2. With torque_scale 1/2 the points are (+-1, +-1, +-1) of product 1, the
// regular tetrahedron of inradius 1/sqrt(3).
TEST(QualityByHand, SquareHeldAtTwoMidpointsWithFriction) {
  const std::string body =
      R"("space": "planar", "friction": 1, "object": {"box": [[0, 0], [1, 1]]},
         "fingers": [{"point": [0, "1/2"]}, {"point": [1, "1/2"]}])";
  const GraspQuality q = quality_of(scene_of(R"({"polycone": 1, )" + body + "}"));
  ASSERT_TRUE(q.closed);
  EXPECT_TRUE(q.exact);
  EXPECT_EQ(q.epsilon_squared, Rational(1, 4));
  EXPECT_DOUBLE_EQ(q.epsilon, 0.5);
  EXPECT_EQ(q.centroid, (Q{Rational(1, 2), Rational(1, 2)}));
  EXPECT_EQ(q.torque_scale_squared, Rational(1, 2));
  EXPECT_EQ(q.facets, 4u);
  const GraspQuality t =
      quality_of(scene_of(R"({"polycone": 1, "torque_scale": "1/2", )" + body + "}"));
  EXPECT_EQ(t.epsilon_squared, Rational(1, 3));
  EXPECT_NEAR(t.epsilon, 1 / std::sqrt(3.0), 1e-15);
  // the weakest direction is a unit facet normal, at distance epsilon from the origin
  double norm = 0;
  for (double x : t.weakest_direction) norm += x * x;
  EXPECT_NEAR(norm, 1, 1e-15);
  for (double x : t.weakest_direction) EXPECT_NEAR(std::fabs(x), 1 / std::sqrt(3.0), 1e-15);
}

// Frictionless, the same two fingers cannot hold the square; four fingers at the midpoints
// of its sides cannot either (it turns about its centre).
TEST(QualityByHand, OpenGraspsHaveEpsilonZero) {
  for (const char* fingers :
       {R"([{"point": [0, "1/2"]}, {"point": [1, "1/2"]}])",
        R"([{"point": ["1/2", 0]}, {"point": [1, "1/2"]}, {"point": ["1/2", 1]},
            {"point": [0, "1/2"]}])"}) {
    const GraspQuality q = quality_of(scene_of(
        std::string(R"({"polycone": 1, "space": "planar", "object": {"box": [[0, 0], [1, 1]]},
                        "fingers": )") +
        fingers + "}"));
    EXPECT_FALSE(q.closed);
    EXPECT_EQ(q.epsilon, 0);
    EXPECT_EQ(q.epsilon_squared, 0);
  }
}

// A soft finger's torsion is the only moment about the line of two antipodal fingers: the
// hull reaches gamma along it, so epsilon <= gamma (rho = 1 here: the contact points are at
// distance 1 from the centroid).
TEST(QualityByHand, TwoSoftFingersAreBoundedByTheirTorsion) {
  const GraspQuality q = quality_of(scene_of(R"({"polycone": 1, "space": "spatial",
      "friction": "1/2", "soft": true, "torsion": "1/10",
      "contacts": [{"point": [-1, 0, 0], "normal": [-1, 0, 0]},
                   {"point": [1, 0, 0], "normal": [1, 0, 0]}]})"));
  ASSERT_TRUE(q.closed);
  EXPECT_EQ(q.torque_scale_squared, 1);
  EXPECT_LE(q.epsilon_squared, Rational(1, 100));
  EXPECT_GT(q.epsilon_squared, 0);
}

// The centroid of a spatial object is its volume centroid: an L-shaped prism.
TEST(QualityByHand, VolumeCentroidOfAnLShape) {
  // an L of two unit cubes [0,2]x[0,1]x[0,1] and [0,1]x[1,2]x[0,1]: centroid (5/6, 5/6, 1/2)
  const FramedGrasp s = scene_of(R"({"polycone": 1, "space": "spatial", "contacts": [],
    "object": {"polyhedron": {"vertices": [[0,0,0],[2,0,0],[2,1,0],[1,1,0],[1,2,0],[0,2,0],
                                           [0,0,1],[2,0,1],[2,1,1],[1,1,1],[1,2,1],[0,2,1]],
      "faces": [[0,5,4,3],[0,3,2,1],[6,7,8,9],[6,9,10,11],[0,1,7,6],[1,2,8,7],[2,3,9,8],
                [3,4,10,9],[4,5,11,10],[5,0,6,11]]}}})");
  ASSERT_TRUE(s.frame.centroid.has_value());
  EXPECT_EQ(*s.frame.centroid, (Q{Rational(5, 6), Rational(5, 6), Rational(1, 2)}));
  EXPECT_EQ(s.frame.vertices.size(), 12u);
  // the default torque scale: the farthest vertex, (2, 0, 0) or (0, 2, 0) at z = 0 or 1
  const Rational d = Rational(7, 6) * Rational(7, 6) + Rational(25, 36) + Rational(1, 4);
  EXPECT_EQ(quality_of(s).torque_scale_squared, d);
}

// ---- an independent computation in doubles ----

double dotd(const D& a, const D& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

// The unit wrenches of the scene under one choice of the "any" contacts, in doubles: forces
// scaled to a unit normal component, moments about c divided by rho. Planar friction edges
// n +- mu n_perp are formed here; spatial pyramids are friction_edges() (the pyramid is
// what the quality is defined on), turned into doubles.
std::vector<D> unit_wrenches(const Scene& s, const std::vector<std::size_t>& choice, const D& c,
                             double rho) {
  std::vector<D> out;
  std::size_t level = 0;
  for (const Contact& k : s.contacts) {
    std::vector<std::size_t> normals;
    if (k.combine == Combine::any && k.normals.size() > 1) {
      normals.push_back(choice[level++]);
    } else {
      for (std::size_t j = 0; j < k.normals.size(); ++j) normals.push_back(j);
    }
    const double mu = k.friction ? k.friction->get_d() : 0;
    const double gamma = k.torsion_of().get_d();
    for (std::size_t j : normals) {
      D n;
      for (const auto& x : k.normals[j]) n.push_back(x.get_d());
      const double len = std::sqrt(dotd(n, n));
      for (auto& x : n) x /= len;
      D x;
      for (std::size_t i = 0; i < k.point.size(); ++i) x.push_back(k.point[i].get_d() - c[i]);
      std::vector<D> forces;
      if (s.space == Space::planar) {
        forces.push_back({n[0] - mu * n[1], n[1] + mu * n[0]});
        if (mu > 0) forces.push_back({n[0] + mu * n[1], n[1] - mu * n[0]});
      } else {
        for (const auto& f :
             friction_edges(s.space, k.normals[j], k.friction ? *k.friction : 0, s.edges_of(k)))
          forces.push_back({f[0].get_d(), f[1].get_d(), f[2].get_d()});
      }
      for (D f : forces) {
        const double fn = dotd(f, n);
        for (auto& v : f) v /= fn;
        if (s.space == Space::planar) {
          out.push_back({f[0], f[1], (x[0] * f[1] - x[1] * f[0]) / rho});
          continue;
        }
        const D m{x[1] * f[2] - x[2] * f[1], x[2] * f[0] - x[0] * f[2], x[0] * f[1] - x[1] * f[0]};
        for (double sign : gamma > 0 ? D{1, -1} : D{0}) {
          D w = f;
          for (std::size_t i = 0; i < 3; ++i) w.push_back((m[i] + sign * gamma * n[i]) / rho);
          out.push_back(w);
        }
      }
    }
  }
  return out;
}

// Solves A a = 1 (A square) by Gaussian elimination with partial pivoting; false if singular.
bool solve_ones(std::vector<D> a, D& x) {
  const std::size_t n = a.size();
  D b(n, 1.0);
  for (std::size_t col = 0; col < n; ++col) {
    std::size_t p = col;
    for (std::size_t r = col + 1; r < n; ++r)
      if (std::fabs(a[r][col]) > std::fabs(a[p][col])) p = r;
    if (std::fabs(a[p][col]) < 1e-10) return false;
    std::swap(a[p], a[col]);
    std::swap(b[p], b[col]);
    for (std::size_t r = col + 1; r < n; ++r) {
      const double f = a[r][col] / a[col][col];
      for (std::size_t k = col; k < n; ++k) a[r][k] -= f * a[col][k];
      b[r] -= f * b[col];
    }
  }
  x.assign(n, 0);
  for (std::size_t r = n; r-- > 0;) {
    double v = b[r];
    for (std::size_t k = r + 1; k < n; ++k) v -= a[r][k] * x[k];
    x[r] = v / a[r][r];
  }
  return true;
}

// The inscribed radius of conv(points) about the origin: the least 1 / |a| over the
// hyperplanes a . x = 1 through dim affinely independent points with a . p <= 1 for every
// point (the facets; the origin is inside when such hyperplanes exist and none is at 0).
// Returns -1 when no facet was found.
double brute_force_epsilon(const std::vector<D>& pts) {
  const std::size_t d = pts.front().size();
  double best = -1;
  std::vector<std::size_t> idx(d);
  std::function<void(std::size_t, std::size_t)> rec = [&](std::size_t start, std::size_t depth) {
    if (depth == d) {
      std::vector<D> a;
      for (std::size_t i : idx) a.push_back(pts[i]);
      D x;
      if (!solve_ones(a, x)) return;
      for (const D& p : pts)
        if (dotd(x, p) > 1 + 1e-9) return;
      const double dist = 1 / std::sqrt(dotd(x, x));
      if (best < 0 || dist < best) best = dist;
      return;
    }
    for (std::size_t i = start; i < pts.size(); ++i) {
      idx[depth] = i;
      rec(i + 1, depth + 1);
    }
  };
  rec(0, 0);
  return best;
}

// The least brute-force epsilon over the choices of the "any" contacts.
double reference_epsilon(const Scene& s, const GraspQuality& q) {
  D c;
  for (const auto& x : q.centroid) c.push_back(x.get_d());
  std::vector<std::size_t> sizes;
  for (const auto& k : s.contacts)
    if (k.combine == Combine::any && k.normals.size() > 1) sizes.push_back(k.normals.size());
  std::vector<std::size_t> choice(sizes.size(), 0);
  double best = -1;
  for (;;) {
    const double e = brute_force_epsilon(unit_wrenches(s, choice, c, q.torque_scale));
    if (best < 0 || e < best) best = e;
    std::size_t l = 0;
    while (l < sizes.size() && ++choice[l] == sizes[l]) choice[l++] = 0;
    if (l == sizes.size()) break;
  }
  return best;
}

// The default torque scale, computed here: the farthest contact point from the centroid.
double reference_torque_scale(const Scene& s, const Q& c) {
  double best = 0;
  for (const auto& k : s.contacts) {
    double d2 = 0;
    for (std::size_t i = 0; i < c.size(); ++i) {
      const double v = k.point[i].get_d() - c[i].get_d();
      d2 += v * v;
    }
    best = std::max(best, d2);
  }
  return std::sqrt(best);
}

void expect_matches_reference(const FramedGrasp& g, std::size_t& closed) {
  const Scene& s = g.scene;
  const GraspQuality q = quality_of(g);
  EXPECT_NEAR(q.torque_scale, reference_torque_scale(s, q.centroid), 1e-12 * q.torque_scale);
  if (!q.closed) return;
  ++closed;
  const double ref = reference_epsilon(s, q);
  ASSERT_GT(ref, 0);
  EXPECT_NEAR(q.epsilon, ref, 1e-9 * ref) << "exact " << q.exact << ", bound " << q.error_bound;
  if (q.exact) {
    EXPECT_EQ(q.error_bound, 0);
  }
  EXPECT_LE(q.error_bound, 1e-11);
}

TEST(QualityAgainstDoubles, RandomPlanarGrasps) {
  std::mt19937_64 rng(20261217);
  std::size_t closed = 0;
  for (int trial = 0; trial < 300; ++trial)
    expect_matches_reference(testing::random_planar_grasp(rng, 2 + trial % 5), closed);
  EXPECT_GT(closed, 60u);  // the comparison ran on many closed grasps
}

TEST(QualityAgainstDoubles, RandomSpatialGrasps) {
  std::mt19937_64 rng(17);
  std::size_t closed = 0;
  for (int trial = 0; trial < 100; ++trial)  // frictionless, 7 to 9 fingers
    expect_matches_reference(testing::random_spatial_grasp(rng, 7 + trial % 3, false, false, 8),
                             closed);
  for (int trial = 0; trial < 60; ++trial)  // friction, 3 or 4 fingers, pyramids of 4 edges
    expect_matches_reference(testing::random_spatial_grasp(rng, 3 + trial % 2, true, false, 4),
                             closed);
  for (int trial = 0; trial < 40; ++trial)  // soft fingers with friction, 2 fingers, 4 edges
    expect_matches_reference(testing::random_spatial_grasp(rng, 2, true, true, 4), closed);
  EXPECT_GT(closed, 20u);
}

// ---- rigid motions ----

void expect_invariant(const FramedGrasp& s, const testing::Motion& m, std::size_t& closed) {
  const GraspQuality a = quality_of(s);
  const GraspQuality b = quality_of(testing::moved(s, m));
  EXPECT_EQ(a.closed, b.closed);
  EXPECT_EQ(a.epsilon_squared, b.epsilon_squared);  // exactly: |R n| = |n|, the same rounding
  EXPECT_EQ(a.torque_scale_squared, b.torque_scale_squared);
  EXPECT_EQ(a.facets, b.facets);
  if (a.closed) ++closed;
}

TEST(QualityInvariance, RigidMotionsOfRandomGrasps) {
  std::mt19937_64 rng(99);
  std::size_t closed = 0;
  for (int trial = 0; trial < 150; ++trial)
    expect_invariant(testing::random_planar_grasp(rng, 3 + trial % 4), testing::planar_motion(),
                     closed);
  // spatial: frictionless and soft frictionless (a pyramid's edges are chosen in the frame,
  // so a rotated pyramid is another pyramid: friction is left out here)
  for (int trial = 0; trial < 30; ++trial)
    expect_invariant(testing::random_spatial_grasp(rng, 7 + trial % 3, false, false, 8),
                     testing::spatial_motion(), closed);
  for (int trial = 0; trial < 30; ++trial)
    expect_invariant(testing::random_spatial_grasp(rng, 4 + trial % 3, false, true, 8),
                     testing::spatial_motion(), closed);
  EXPECT_GT(closed, 40u);
}

// The object and its fingers posed together: the centroid (the area centroid of the part)
// moves with them, and epsilon does not change.
TEST(QualityInvariance, APosedObjectMovesItsCentroid) {
  const std::string fingers = R"([{"point": [0, "1/2"]}, {"point": [3, 1]}, {"point": [2, 2]},
                                   {"point": [2, 0]}])";
  const FramedGrasp a = scene_of(R"({"polycone": 1, "space": "planar", "friction": "1/2",
      "object": {"polygon": [[0, 0], [3, 0], [3, 2], [1, 2], [0, 1]]}, "fingers": )" +
                                 fingers + "}");
  const testing::Motion m = testing::planar_motion();
  std::string moved_fingers = "[";
  for (const auto& c : a.scene.contacts) {
    const Q p = m.apply(c.point);
    moved_fingers += std::string(moved_fingers.size() > 1 ? ", " : "") + R"({"point": [")" +
                     p[0].get_str() + R"(", ")" + p[1].get_str() + R"("]})";
  }
  moved_fingers += "]";
  const FramedGrasp b = scene_of(R"({"polycone": 1, "space": "planar", "friction": "1/2",
      "object": {"polygon": [[0, 0], [3, 0], [3, 2], [1, 2], [0, 1]],
                 "pose": {"rotation": [["3/5", "-4/5"], ["4/5", "3/5"]],
                          "translation": ["7/3", "-5/2"]}}, "fingers": )" +
                                 moved_fingers + "}");
  ASSERT_TRUE(a.frame.centroid && b.frame.centroid);
  EXPECT_EQ(*b.frame.centroid, m.apply(*a.frame.centroid));
  const GraspQuality qa = quality_of(a), qb = quality_of(b);
  ASSERT_TRUE(qa.closed);
  EXPECT_EQ(qa.epsilon_squared, qb.epsilon_squared);
  EXPECT_EQ(qa.torque_scale_squared, qb.torque_scale_squared);
}

// ---- the verdict: epsilon > 0 exactly when force_closure() says closed ----

void expect_same_verdict(const FramedGrasp& g, std::size_t& closed, std::size_t& open) {
  const Scene& s = g.scene;
  AnalysisOptions pyramid;
  pyramid.friction_model = AnalysisOptions::FrictionModel::pyramid;
  const ForceClosure fc = force_closure(s, pyramid);
  const GraspQuality q = quality_of(g);
  EXPECT_EQ(q.closed, fc.closed);
  EXPECT_EQ(q.epsilon > 0, fc.closed);
  EXPECT_EQ(sgn(q.epsilon_squared) > 0, fc.closed);
  (fc.closed ? closed : open)++;
  // the Coulomb model: the quality on the pyramids that decided it gives its verdict
  const ForceClosure coulomb = force_closure(s);
  if (!coulomb.determined) return;
  QualityOptions decided;
  decided.edges = coulomb.contact_edges;
  EXPECT_EQ(quality_of(g, decided).closed, coulomb.closed);
}

TEST(QualityVerdict, AgreesWithForceClosurePlanar) {
  std::mt19937_64 rng(5);
  std::size_t closed = 0, open = 0;
  for (int trial = 0; trial < 600; ++trial)
    expect_same_verdict(testing::random_planar_grasp(rng, 2 + trial % 6), closed, open);
  EXPECT_GT(closed, 100u);
  EXPECT_GT(open, 100u);
}

TEST(QualityVerdict, AgreesWithForceClosureSpatial) {
  std::mt19937_64 rng(6);
  std::size_t closed = 0, open = 0;
  for (int trial = 0; trial < 120; ++trial)
    expect_same_verdict(testing::random_spatial_grasp(rng, 6 + trial % 5, false, false, 8), closed,
                        open);
  for (int trial = 0; trial < 100; ++trial)
    expect_same_verdict(testing::random_spatial_grasp(rng, 2 + trial % 3, true, false, 6), closed,
                        open);
  for (int trial = 0; trial < 40; ++trial)
    expect_same_verdict(testing::random_spatial_grasp(rng, 2 + trial % 2, trial % 2 == 0, true, 6),
                        closed, open);
  EXPECT_GT(closed, 20u);
  EXPECT_GT(open, 30u);
}

// A grasp the scene's 4-edge pyramids do not close but the Coulomb cones do (found by
// refinement): measured on the pyramids that decided, its epsilon is positive, as the
// verdict says; on the scene's own pyramids it is 0, as theirs says.
TEST(QualityVerdict, CoulombRefinedPyramids) {
  const Scene s = scene_of(R"({"polycone": 1, "space": "spatial", "friction": "4/5",
      "friction_edges": 4, "contacts": [
      {"point": ["-679/1000", "-223/500", "583/1000"], "normal": ["-679/1000", "-223/500", "583/1000"]},
      {"point": ["7/20", "697/1000", "313/500"], "normal": ["7/20", "697/1000", "313/500"]},
      {"point": ["-497/500", "-12/125", "1/20"], "normal": ["-497/500", "-12/125", "1/20"]}]})")
                      .scene;
  const ForceClosure fc = force_closure(s);
  ASSERT_TRUE(fc.closed);
  ASSERT_GT(fc.rounds, 1u);
  EXPECT_FALSE(epsilon_quality(s).closed);
  AnalysisOptions pyramid;
  pyramid.friction_model = AnalysisOptions::FrictionModel::pyramid;
  EXPECT_FALSE(force_closure(s, pyramid).closed);
  QualityOptions decided;
  decided.edges = fc.contact_edges;
  const GraspQuality q = epsilon_quality(s, decided);
  EXPECT_TRUE(q.closed);
  EXPECT_GT(q.epsilon, 0);
  EXPECT_FALSE(q.exact);  // the normals' lengths are irrational
  EXPECT_GT(q.error_bound, 0);
}

TEST(QualityInput, WrongEdgeCountIsRefused) {
  std::mt19937_64 rng(1);
  const FramedGrasp s = testing::random_planar_grasp(rng, 3);
  QualityOptions o;
  o.edges = {8};
  EXPECT_THROW(quality_of(s, o), InputError);
}

// The frame is the caller's: its centroid and torque scale are checked as the scene file's
// keys are, and used as given.
TEST(QualityInput, TheFrameIsCheckedAndUsed) {
  std::mt19937_64 rng(1);
  FramedGrasp s = testing::random_planar_grasp(rng, 3);
  s.frame.centroid = Q{1, 2, 3};
  try {
    (void)quality_of(s);
    ADD_FAILURE() << "a spatial centroid for a planar scene was accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "centroid: expected 2 numbers, got 3");
  }
  s.frame.centroid = Q{Rational(1, 3), Rational(-2, 7)};
  s.frame.torque_scale = Rational(0);
  EXPECT_THROW(quality_of(s), InputError);
  s.frame.torque_scale = Rational(3, 2);
  const GraspQuality q = quality_of(s);
  EXPECT_EQ(q.centroid, *s.frame.centroid);
  EXPECT_EQ(q.torque_scale_squared, Rational(9, 4));
  // without a torque scale, the farthest of the frame's vertices (not the contacts)
  s.frame.torque_scale.reset();
  s.frame.vertices = {Q{Rational(1, 3), Rational(-2, 7) + 5}};
  EXPECT_EQ(quality_of(s).torque_scale_squared, 25);
}

}  // namespace
}  // namespace polycone
