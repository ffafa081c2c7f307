// The paper's Fig. 5 example reproduced exactly, and classical results of grasping theory.
#include <gtest/gtest.h>

#include <random>

#include "polycone/analysis/analyze.hpp"
#include "polycone/cone/decisions.hpp"
#include "polycone/cone/operations.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/io/scene_json.hpp"
#include "polycone/linalg/elimination.hpp"
#include "support/certificates.hpp"

namespace polycone {
namespace {

std::vector<Rational> q(std::initializer_list<Rational> xs) { return xs; }

Contact point_contact(std::vector<Rational> x, std::vector<Rational> n) {
  Contact c;
  c.point = std::move(x);
  c.normals = {std::move(n)};
  return c;
}

Scene fig5() {
  Scene s;
  s.space = Space::planar;
  s.contacts.push_back(point_contact(q({1, 1}), q({0, 1})));
  Contact p2;
  p2.point = q({-2, 0});
  p2.normals = {q({-1, 1}), q({-1, -1})};
  p2.combine = Combine::any;
  s.contacts.push_back(p2);
  s.contacts.push_back(point_contact(q({0, -1}), q({0, -1})));
  s.contacts.push_back(point_contact(q({2, -1}), q({0, -1})));
  return s;
}

Scene from_example(const std::string& name) {
  return io::load_scene_file(std::string(POLYCONE_SOURCE_DIR) + "/examples/scenes/" + name);
}

const Cone x_axis = Cone::from_span(SpanForm{3, {{1, 0, 0}}, {}});

TEST(PaperFig5, ContactVectorsAreTheFiguresOnes) {
  const Scene s = fig5();
  EXPECT_EQ(contact_vector(s.space, s.contacts[0].point, s.contacts[0].normals[0]),
            (Vector{0, 1, 1}));
  EXPECT_EQ(contact_vector(s.space, s.contacts[1].point, s.contacts[1].normals[0]),
            (Vector{-1, 1, -2}));
  EXPECT_EQ(contact_vector(s.space, s.contacts[1].point, s.contacts[1].normals[1]),
            (Vector{-1, -1, 2}));
  EXPECT_EQ(contact_vector(s.space, s.contacts[2].point, s.contacts[2].normals[0]),
            (Vector{0, -1, 0}));
  EXPECT_EQ(contact_vector(s.space, s.contacts[3].point, s.contacts[3].normals[0]),
            (Vector{0, -1, -2}));
}

TEST(PaperFig5, BothPiecesAreTheXAxisRay) {
  AnalysisOptions raw;
  raw.simplify = false;
  const DisplacementSet a = admissible_displacements(fig5(), raw);
  EXPECT_EQ(a.pieces_total, 2u);
  ASSERT_EQ(a.pieces.size(), 2u);  // A = A1 u A2 (eq. 33)
  for (const auto& p : a.pieces) EXPECT_TRUE(equals(p.cone, x_axis).equal);
  EXPECT_EQ(admissible_displacements(fig5()).pieces.size(), 1u);  // equal pieces merge
}

TEST(PaperFig5, AnalysisGivesThePapersAnswers) {
  for (const Scene& s : {fig5(), from_example("fig5.json")}) {
    const Analysis a = analyze(s);
    EXPECT_FALSE(a.form_closure.closed);
    EXPECT_TRUE(a.accessible);
    EXPECT_TRUE(testing::check(x_axis, NonzeroResult{true, a.form_closure.escape, {}, {}, {}}));
    // accessible in +x only
    ASSERT_EQ(a.translational.pieces().size(), 1u);
    EXPECT_EQ(a.translational.pieces()[0].span().rays, (Matrix{{1, 0}}));
    EXPECT_TRUE(a.translational.pieces()[0].span().lines.empty());
    // F = face{[1,0,0]} = {fx <= 0} (eq. 34-35)
    EXPECT_EQ(a.force_set.face().inequalities, (Matrix{{1, 0, 0}}));
    EXPECT_TRUE(a.force_set.face().equalities.empty());
    // hybrid control: +x is position controlled one way; fy and m are balanced both ways
    EXPECT_TRUE(a.hybrid.position_bidirectional.empty());
    EXPECT_EQ(a.hybrid.force_bidirectional, (Matrix{{0, 1, 0}, {0, 0, 1}}));
    EXPECT_EQ(a.hybrid.force_unidirectional, (Matrix{{-1, 0, 0}}));
  }
}

// A random planar or spatial point contact.
Contact random_contact(std::mt19937_64& rng, Space space) {
  std::uniform_int_distribution<int> u(-4, 4);
  const std::size_t k = point_dim(space);
  Contact c;
  c.point.resize(k);
  for (auto& x : c.point) x = u(rng);
  std::vector<Rational> n(k);
  do {
    for (auto& x : n) x = u(rng);
  } while (std::all_of(n.begin(), n.end(), [](const Rational& x) { return x == 0; }));
  c.normals = {n};
  return c;
}

TEST(Classical, TooFewFrictionlessContactsNeverFormClose) {
  std::mt19937_64 rng(5);
  for (int t = 0; t < 300; ++t) {
    for (Space space : {Space::planar, Space::spatial}) {
      Scene s;
      s.space = space;
      for (std::size_t i = 0; i < dof(space); ++i) s.contacts.push_back(random_contact(rng, space));
      const FormClosure fc = form_closure(s);
      ASSERT_FALSE(fc.closed) << "trial " << t;
      // the escape is admissible: d . dq <= 0 for every contact, and nonzero
      for (const auto& c : s.contacts)
        EXPECT_LE(dot(contact_vector(space, c.point, c.normals[0]), fc.escape), 0);
      EXPECT_FALSE(testing::is_zero(fc.escape));
    }
  }
}

TEST(Classical, DiskAndSphereAreNeverFormClosed) {
  // rational points on the unit circle (Pythagorean triples) with radial normals
  const std::vector<std::pair<int, int>> t = {{1, 2}, {2, 3}, {1, 4}, {3, 4},
                                              {2, 5}, {1, 6}, {5, 6}};
  std::mt19937_64 rng(6);
  for (int trial = 0; trial < 50; ++trial) {
    Scene disk, ball;
    disk.space = Space::planar;
    ball.space = Space::spatial;
    for (int i = 0; i < 10; ++i) {
      const auto [a, b] = t[rng() % t.size()];
      const Rational s(a, b);
      const Rational den = 1 + s * s;
      Rational cx = (1 - s * s) / den, cy = 2 * s / den;
      if (rng() % 2) cx = -cx;
      if (rng() % 2) cy = -cy;
      disk.contacts.push_back(point_contact(q({cx, cy}), q({cx, cy})));
      // on the sphere: (cx, cy, 0) rotated into a random coordinate plane
      std::vector<Rational> p =
          rng() % 2 ? q({cx, cy, 0}) : (rng() % 2 ? q({0, cx, cy}) : q({cy, 0, cx}));
      ball.contacts.push_back(point_contact(p, p));
    }
    const FormClosure d = form_closure(disk);
    ASSERT_FALSE(d.closed);
    EXPECT_FALSE(form_closure(ball).closed);
    // the rotation about the centre is always admissible
    EXPECT_TRUE(analyze(disk).displacement_set.as_union().contains({0, 0, 1}));
  }
}

TEST(Classical, SquareWithFourWellPlacedContactsIsFormClosed) {
  const Scene s = from_example("square_4_contacts.json");
  const FormClosure fc = form_closure(s);
  ASSERT_TRUE(fc.closed);
  ASSERT_EQ(fc.certificates.size(), 1u);
  const Cone a = Cone::from_face(FaceForm{3, fc.certificates[0].certificate.rows.inequalities, {}});
  EXPECT_TRUE(testing::check(a, fc.certificates[0].certificate));
  EXPECT_FALSE(analyze(s).accessible);
  // the same square held on one side less is not
  Scene three = s;
  three.contacts.pop_back();
  EXPECT_FALSE(form_closure(three).closed);
}

TEST(Classical, CubeWithSevenContactsIsFormClosedAndEachOneIsNeeded) {
  const Scene s = from_example("cube_7_contacts.json");
  ASSERT_EQ(s.contacts.size(), 7u);
  EXPECT_TRUE(form_closure(s).closed);
  for (std::size_t r = 0; r < 7; ++r) {
    Scene t = s;
    t.contacts.erase(t.contacts.begin() + static_cast<long>(r));
    EXPECT_FALSE(form_closure(t).closed) << "without contact " << r;
  }
}

TEST(Classical, PegInHoleIsDetachableOnlyAlongItsAxis) {
  const Analysis a = analyze(from_example("peg_in_hole.json"));
  EXPECT_TRUE(a.accessible);
  ASSERT_EQ(a.displacement_set.pieces.size(), 1u);
  EXPECT_EQ(a.displacement_set.pieces[0].cone.span().rays, (Matrix{{0, 0, 1, 0, 0, 0}}));
  EXPECT_TRUE(a.displacement_set.pieces[0].cone.span().lines.empty());
  ASSERT_EQ(a.translational.pieces().size(), 1u);
  EXPECT_EQ(a.translational.pieces()[0].span().rays, (Matrix{{0, 0, 1}}));
}

TEST(Classical, ConcaveCornerIntersectsConvexCornerUnites) {
  const std::vector<Rational> x = q({0, 0}), n1 = q({-1, 0}), n2 = q({0, -1});
  Scene s;
  s.space = Space::planar;
  Contact c;
  c.point = x;
  c.normals = {n1, n2};
  s.contacts = {c};
  const Vector d1 = contact_vector(s.space, x, n1), d2 = contact_vector(s.space, x, n2);
  const Cone f1 = Cone::from_face(FaceForm{3, {d1}, {}}),
             f2 = Cone::from_face(FaceForm{3, {d2}, {}});
  // concave ("all"): one piece, the intersection
  const DisplacementSet all = admissible_displacements(s);
  ASSERT_EQ(all.pieces.size(), 1u);
  EXPECT_TRUE(equals(all.pieces[0].cone, intersection(f1, f2)).equal);
  // convex ("any"): two pieces, the union
  s.contacts[0].combine = Combine::any;
  const DisplacementSet any = admissible_displacements(s);
  ASSERT_EQ(any.pieces.size(), 2u);
  EXPECT_TRUE(equals(any.pieces[0].cone, f1).equal);
  EXPECT_TRUE(equals(any.pieces[1].cone, f2).equal);
  // sliding into wall 1 along wall 2 is allowed by the vertex, not by the corner
  EXPECT_TRUE(any.as_union().contains({-1, 0, 0}));
  EXPECT_FALSE(all.as_union().contains({-1, 0, 0}));
  EXPECT_TRUE(all.as_union().contains({1, 1, 0}));
}

// Nguyen (1988): two planar contacts with friction are force-closed iff the segment
// between them lies inside both friction cones. Contacts at (-1, 0) and (1, 0) with
// normals (-1, a) and (1, -a): the segment makes the angle atan(a) with the normals, the
// cones have half-angle atan(mu). The boundary a = mu is not force-closed: the polyhedral
// cones are closed, and a strict positive span needs the segment strictly inside.
Scene antipodal(const Rational& a, const Rational& mu) {
  Scene s;
  s.space = Space::planar;
  s.contacts.push_back(point_contact(q({-1, 0}), q({-1, a})));
  s.contacts.push_back(point_contact(q({1, 0}), q({1, -a})));
  for (auto& c : s.contacts) c.friction = mu;
  return s;
}

TEST(Classical, NguyenAntipodalGraspBothSidesOfTheBoundary) {
  const Rational mu(1, 2);
  for (const Rational& eps : {Rational(1, 100), Rational(1, 1000000)}) {
    EXPECT_TRUE(force_closure(antipodal(mu - eps, mu)).closed);
    EXPECT_FALSE(force_closure(antipodal(mu + eps, mu)).closed);
  }
  EXPECT_FALSE(force_closure(antipodal(mu, mu)).closed);  // the non-strict boundary
  EXPECT_FALSE(force_closure(antipodal(Rational(0), Rational(0))).closed);  // frictionless
  const ForceClosure fc = force_closure(antipodal(Rational(1, 4), mu));
  ASSERT_TRUE(fc.closed);
  ASSERT_EQ(fc.certificates.size(), 1u);
  EXPECT_TRUE(fc.certificates[0].choice.empty());
  const Cone polar = Cone::from_face(fc.certificates[0].certificate.rows);
  EXPECT_TRUE(testing::check(polar, fc.certificates[0].certificate));
  EXPECT_TRUE(force_closure(from_example("antipodal_friction.json")).closed);
}

TEST(Friction, PlanarConeIsExactAndSpatialPyramidInscribed) {
  const auto planar = friction_edges(Space::planar, q({0, 1}), Rational(1, 2), 8);
  ASSERT_EQ(planar.size(), 2u);
  EXPECT_EQ(planar[0], q({Rational(-1, 2), 1}));
  EXPECT_EQ(planar[1], q({Rational(1, 2), 1}));
  for (const auto& n : {q({0, 0, 1}), q({1, 2, 3}), q({-3, 1, Rational(1, 2)})}) {
    for (std::size_t k : {3u, 4u, 8u, 16u}) {
      const Rational mu(7, 10);
      const auto edges = friction_edges(Space::spatial, n, mu, k);
      ASSERT_EQ(edges.size(), k);
      Rational nn = 0;
      for (const auto& x : n) nn += x * x;
      for (const auto& f : edges) {
        Rational fn = 0, ff = 0;
        for (std::size_t j = 0; j < 3; ++j) {
          fn += f[j] * n[j];
          ff += f[j] * f[j];
        }
        EXPECT_GT(fn, 0);
        EXPECT_LE(ff * nn - fn * fn, mu * mu * fn * fn);                      // inside the cone
        EXPECT_GE(ff * nn - fn * fn, Rational(99, 100) * mu * mu * fn * fn);  // near its edge
      }
    }
  }
}

TEST(Friction, ContactWrenchConeFaceFormHoldsEveryWrench) {
  Scene s = from_example("peg_in_hole.json");
  for (auto& c : s.contacts) c.friction = Rational(1, 2);
  s.friction_edges = 4;
  const Cone cwc = contact_wrench_cone(s);
  const FaceForm& f = cwc.face();
  for (const auto& w : contact_wrenches(s)) EXPECT_TRUE(testing::satisfies(f, w));
  EXPECT_EQ(contact_wrenches(s).size(), s.contacts.size() * 4u);
}

TEST(HybridControl, BidirectionalContactsGiveOrthogonalComplements) {
  std::mt19937_64 rng(8);
  for (int t = 0; t < 100; ++t) {
    Scene s;
    s.space = t % 2 ? Space::spatial : Space::planar;
    const std::size_t k = 1 + rng() % dof(s.space);
    for (std::size_t i = 0; i < k; ++i) {
      Contact c = random_contact(rng, s.space);
      std::vector<Rational> opposite = c.normals[0];
      for (auto& x : opposite) x = -x;
      c.normals.push_back(opposite);  // "all" of n and -n: a bidirectional constraint
      s.contacts.push_back(c);
    }
    const Analysis a = analyze(s);
    const std::size_t n = a.dof;
    const Matrix& pos = a.hybrid.position_bidirectional;
    const Matrix& force = a.hybrid.force_bidirectional;
    EXPECT_TRUE(a.hybrid.force_unidirectional.empty());
    EXPECT_EQ(rank(pos, n) + rank(force, n), n);
    for (const auto& p : pos)
      for (const auto& f : force) EXPECT_EQ(dot(p, f), 0);
    if (!pos.empty()) {
      EXPECT_TRUE(a.hybrid.position_unidirectional.at(0).empty());
    }
  }
}

TEST(Pruning, ClosedCommonPartCutsTheWholeTree) {
  Scene s = from_example("square_4_contacts.json");
  for (int i = 0; i < 12; ++i) {  // 2^12 pieces without pruning
    Contact c;
    c.point = q({1, 1});
    c.normals = {q({1, 0}), q({0, 1})};
    c.combine = Combine::any;
    s.contacts.push_back(c);
  }
  const DisplacementSet a = admissible_displacements(s);
  EXPECT_EQ(a.pieces_total, 4096u);
  EXPECT_EQ(a.pieces_examined, 1u);
  EXPECT_TRUE(a.pieces.empty());
  EXPECT_TRUE(form_closure(s).closed);
}

TEST(Pruning, LimitStopsRunawayCases) {
  Scene s;
  s.space = Space::planar;
  for (int i = 0; i < 16; ++i) {
    Contact c;
    c.point = q({i, 0});
    c.normals = {q({0, -1}), q({1, -1})};
    c.combine = Combine::any;
    s.contacts.push_back(c);
  }
  AnalysisOptions small;
  small.max_pieces = 100;
  EXPECT_THROW(admissible_displacements(s, small), LimitError);
}

}  // namespace
}  // namespace polycone
