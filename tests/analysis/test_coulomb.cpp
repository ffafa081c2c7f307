// Spatial force closure with the true Coulomb cones (the Coulomb friction model): verdicts
// against an independent sandwich of 64-edge inscribed and circumscribed pyramids built
// here and decided by the exact simplex, Nguyen's antipodal grasps on both sides of the boundary,
// and every certificate checked exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "polycone/analysis/analyze.hpp"
#include "polycone/contact/friction.hpp"
#include "polycone/linalg/elimination.hpp"
#include "support/cdd_oracle.hpp"
#include "support/certificates.hpp"
#include "support/random_grasps.hpp"

namespace polycone {
namespace {

using Q = std::vector<Rational>;

Rational dotq(const Q& a, const Q& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Q crossq(const Q& a, const Q& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Rational q_of(double x) {  // the nearest multiple of 2^-40
  Rational r(static_cast<long>(std::llround(x * 1099511627776.0)), 1099511627776L);
  r.canonicalize();
  return r;
}

// The test's own exact test of the Coulomb cone: |f x n|^2 <= mu^2 (f . n)^2, f . n >= 0.
bool inside(const Q& f, const Q& n, const Rational& mu) {
  const Rational fn = dotq(f, n);
  const Q x = crossq(f, n);
  return fn >= 0 && dotq(x, x) <= mu * mu * fn * fn;
}
// ... and of a half-space {g . f <= 0} holding the cone: the cone's axis and the circle of its
// boundary rays are on the right side, i.e. g . n <= 0 and |g x n|^2 mu^2 <= (g . n)^2.
bool holds(const Q& g, const Q& n, const Rational& mu) {
  const Rational gn = dotq(g, n);
  const Q x = crossq(g, n);
  return gn <= 0 && mu * mu * dotq(x, x) <= gn * gn;
}

// k rational edges about n at radius r (in units of |n|), in doubles then exact.
std::vector<Q> ring(const Q& n, double r, std::size_t k, double phase) {
  const double nx = n[0].get_d(), ny = n[1].get_d(), nz = n[2].get_d();
  const double nn = std::sqrt(nx * nx + ny * ny + nz * nz);
  // a tangent basis from the axis e_x or e_y, whichever is less aligned
  double ux, uy, uz;
  if (std::fabs(nx) < std::fabs(ny)) {
    ux = 0, uy = nz, uz = -ny;
  } else {
    ux = -nz, uy = 0, uz = nx;
  }
  const double un = std::sqrt(ux * ux + uy * uy + uz * uz);
  ux *= nn / un, uy *= nn / un, uz *= nn / un;
  const double vx = (ny * uz - nz * uy) / nn, vy = (nz * ux - nx * uz) / nn,
               vz = (nx * uy - ny * ux) / nn;
  std::vector<Q> out;
  for (std::size_t j = 0; j < k; ++j) {
    const double t = phase + 2 * M_PI * static_cast<double>(j) / static_cast<double>(k);
    const double c = std::cos(t), s = std::sin(t);
    out.push_back({q_of(nx + r * (c * ux + s * vx)), q_of(ny + r * (c * uy + s * vy)),
                   q_of(nz + r * (c * uz + s * vz))});
  }
  return out;
}

std::vector<Q> inscribed64(const Q& n, const Rational& mu) {
  for (double shrink = 0.999;; shrink *= 0.999) {
    auto e = ring(n, mu.get_d() * shrink, 64, 0.1);
    bool ok = true;
    for (const auto& f : e) ok = ok && inside(f, n, mu);
    if (ok) return e;
  }
}

// Edges at radius mu / cos(pi/64) and a little more: the cone they span holds K when every
// face (two consecutive edges) holds it.
std::vector<Q> circumscribed64(const Q& n, const Rational& mu) {
  for (double grow = 1.001;; grow *= 1.001) {
    auto e = ring(n, mu.get_d() / std::cos(M_PI / 64) * grow, 64, 0.1);
    bool ok = true;
    for (std::size_t j = 0; j < e.size(); ++j) {
      Q g = crossq(e[(j + 1) % e.size()], e[j]);  // outward for a counter-clockwise ring
      if (dotq(g, n) > 0) g = {-g[0], -g[1], -g[2]};
      ok = ok && holds(g, n, mu);
    }
    if (ok) return e;
  }
}

Vector wrench_of(const Q& x, const Q& f) {
  const Q m = crossq(x, f);
  return primitive_integer_vector({f[0], f[1], f[2], m[0], m[1], m[2]});
}

// Gordan's certificate checked here: positive multipliers sum the rows to 0, rank 6.
void expect_gordan(const NonzeroResult& r) {
  EXPECT_EQ(rank(r.rows.inequalities, 6), 6u);
  Vector sum(6, Integer(0));
  for (std::size_t i = 0; i < r.rows.inequalities.size(); ++i) {
    EXPECT_GT(r.inequality_multipliers[i], 0);
    for (std::size_t j = 0; j < 6; ++j)
      sum[j] += r.inequality_multipliers[i] * r.rows.inequalities[i][j];
  }
  EXPECT_TRUE(testing::is_zero(sum));
}

// Do the wrenches positively span R^6? face{W} = {0}, by the exact simplex (the verdicts
// under test decide by conversion: a different code path), its answer checked.
bool spans(const Matrix& w) {
  const Cone polar = Cone::from_face(FaceForm{6, w, {}});
  const NonzeroResult r = is_nonzero(polar, Method::lp);
  if (r.nonzero) {  // u != 0 with w . u <= 0 for every wrench
    EXPECT_FALSE(testing::is_zero(r.element));
    for (const auto& x : w) EXPECT_LE(dot(x, r.element), 0);
  } else {
    expect_gordan(r);
  }
  return !r.nonzero;
}

// The 64-edge sandwich's wrenches: inscribed (their cone lies in the true CWC) or
// circumscribed (theirs holds it).
Matrix sandwich_wrenches(const Scene& s, bool inscribed) {
  Matrix w;
  for (const auto& c : s.contacts) {
    const Rational mu = *c.friction;
    for (const auto& f :
         inscribed ? inscribed64(c.normals[0], mu) : circumscribed64(c.normals[0], mu))
      w.push_back(wrench_of(c.point, f));
  }
  return w;
}

// 1: closed, 0: not closed, -1: the sandwich does not decide.
int sandwich(const Scene& s) {
  if (spans(sandwich_wrenches(s, true))) return 1;
  if (!spans(sandwich_wrenches(s, false))) return 0;
  return -1;
}

void check_certificate(const Scene& s, const ForceClosure& fc) {
  ASSERT_TRUE(fc.determined);
  if (fc.closed) {
    // the deciding pyramids' edges lie inside the true cones, and Gordan's certificate holds
    for (const auto& c : s.contacts)
      for (const auto& f : friction_edges(s.space, c.normals[0], *c.friction, fc.friction_edges))
        EXPECT_TRUE(inside(f, c.normals[0], *c.friction));
    ASSERT_FALSE(fc.certificates.empty());
    for (const auto& cert : fc.certificates) expect_gordan(cert.certificate);
  } else {
    // the unbalanced wrench separates every true cone: u . [f; x cross f] = g . f <= 0
    const Vector& u = fc.unbalanced_wrench;
    ASSERT_EQ(u.size(), 6u);
    EXPECT_FALSE(testing::is_zero(u));
    for (const auto& c : s.contacts) {
      const Q uf{Rational(u[0]), Rational(u[1]), Rational(u[2])};
      const Q um{Rational(u[3]), Rational(u[4]), Rational(u[5])};
      Q g = crossq(um, c.point);
      for (std::size_t j = 0; j < 3; ++j) g[j] += uf[j];
      for (const auto& n : c.normals)
        EXPECT_TRUE(holds(g, n, c.friction ? *c.friction : Rational(0)));
    }
  }
}

TEST(CoulombForceClosure, RandomGraspsAgreeWithAFineSandwich) {
  std::mt19937_64 rng(1818);
  int yes = 0, no = 0, pyramid_wrong = 0;
  for (int t = 0; t < 32; ++t) {
    const Scene s =
        testing::random_grasp(rng, t % 2 == 1, 3 + static_cast<std::size_t>(t % 4 >= 2));
    const ForceClosure fc = force_closure(s);
    check_certificate(s, fc);
    // a disagreement with the sandwich where it decides: "yes" while the circumscribed
    // pyramids do not close, or "no" while the inscribed ones do
    if (fc.closed) {
      EXPECT_TRUE(spans(sandwich_wrenches(s, false)))
          << "grasp " << t << " (" << fc.decided_by << ")";
    } else {
      EXPECT_FALSE(spans(sandwich_wrenches(s, true)))
          << "grasp " << t << " (" << fc.decided_by << ")";
    }
    (fc.closed ? yes : no)++;
    AnalysisOptions old;
    old.friction_model = AnalysisOptions::FrictionModel::pyramid;
    if (force_closure(s, old).closed != fc.closed) ++pyramid_wrong;
  }
  EXPECT_GE(yes, 8);
  EXPECT_GE(no, 8);
  std::cout << "yes " << yes << ", no " << no << ", the 8-edge pyramid model wrong on "
            << pyramid_wrong << "\n";
}

// The grasp: 3 fingers on a sphere, mu = 0.16. Inscribed 8-edge pyramids say no;
// the true cones close it.
TEST(CoulombForceClosure, TheGraspThePyramidModelGotWrong) {
  Scene s;
  s.space = Space::spatial;
  for (const Q& p : {Q{Rational(71, 100), Rational(691, 1000), Rational(-136, 1000)},
                     Q{Rational(936, 1000), Rational(-41, 1000), Rational(349, 1000)},
                     Q{Rational(-994, 1000), Rational(101, 1000), Rational(-34, 1000)}}) {
    Contact c;
    c.point = p;
    c.normals = {p};
    c.friction = Rational(16, 100);
    s.contacts.push_back(c);
  }
  EXPECT_EQ(sandwich(s), 1);
  const ForceClosure fc = force_closure(s);
  EXPECT_TRUE(fc.closed);
  check_certificate(s, fc);
  AnalysisOptions old;
  old.friction_model = AnalysisOptions::FrictionModel::pyramid;
  EXPECT_FALSE(force_closure(s, old).closed);  // the old model's answer, kept under its name
}

// Nguyen's antipodal pair in space: fingers at -+x with normals tilted by atan(a) in one
// plane, and a frictionless slot (two contacts with both z normals at +-y) that supplies fz
// and the torque about x, which a pair of point contacts cannot. Force-closed iff the line
// between the fingers lies strictly inside both cones: tan a < mu. Rotated by an exact
// rational rotation, so that no pyramid edge is aligned with the tilt.
Scene antipodal(const Rational& a, const Rational& mu) {
  const std::vector<Q> rz{
      {Rational(3, 5), Rational(-4, 5), 0}, {Rational(4, 5), Rational(3, 5), 0}, {0, 0, 1}};
  const std::vector<Q> rx{
      {1, 0, 0}, {0, Rational(5, 13), Rational(-12, 13)}, {0, Rational(12, 13), Rational(5, 13)}};
  auto rot = [&](const Q& v) {
    Q w(3, 0), out(3, 0);
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) w[i] += rx[i][k] * v[k];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) out[i] += rz[i][k] * w[k];
    return out;
  };
  Scene s;
  s.space = Space::spatial;
  auto add = [&](Q x, std::vector<Q> ns, std::optional<Rational> f) {
    Contact c;
    c.point = rot(x);
    for (auto& n : ns) c.normals.push_back(rot(n));
    c.friction = f;
    s.contacts.push_back(c);
  };
  add({-1, 0, 0}, {{-1, a, 0}}, mu);
  add({1, 0, 0}, {{1, -a, 0}}, mu);
  add({0, 1, 0}, {{0, 0, 1}, {0, 0, -1}}, std::nullopt);
  add({0, -1, 0}, {{0, 0, 1}, {0, 0, -1}}, std::nullopt);
  return s;
}

TEST(CoulombForceClosure, NguyenAntipodalBothSidesOfTheBoundary) {
  const Rational mu(1, 2);
  const ForceClosure below = force_closure(antipodal(mu * Rational(999, 1000), mu));
  EXPECT_TRUE(below.determined);
  EXPECT_TRUE(below.closed);
  EXPECT_GE(below.friction_edges, 64u);  // it takes fine pyramids: 1 - cos(pi / k) < 1e-3
  const ForceClosure above = force_closure(antipodal(mu * Rational(1001, 1000), mu));
  EXPECT_TRUE(above.determined);
  EXPECT_FALSE(above.closed);
  // exactly on the boundary no pyramid decides; the coplanar pair's exact test does: no
  const ForceClosure on = force_closure(antipodal(mu, mu));
  EXPECT_TRUE(on.determined);
  EXPECT_FALSE(on.closed);
  for (const Rational& a :
       std::vector<Rational>{mu * Rational(999, 1000), mu * Rational(1001, 1000), mu}) {
    const Scene s = antipodal(a, mu);
    const ForceClosure fc = force_closure(s);
    if (!fc.closed) {
      // check the separating wrench on every contact (the slot's normals are frictionless)
      const Vector& u = fc.unbalanced_wrench;
      for (const auto& c : s.contacts) {
        Q g = crossq(Q{Rational(u[3]), Rational(u[4]), Rational(u[5])}, c.point);
        for (std::size_t j = 0; j < 3; ++j) g[j] += Rational(u[j]);
        for (const auto& n : c.normals)
          EXPECT_TRUE(holds(g, n, c.friction ? *c.friction : Rational(0)));
      }
    }
  }
  // with a refinement limit too low to decide, the verdict is undetermined, not a guess
  AnalysisOptions low;
  low.max_friction_edges = 16;
  const ForceClosure undecided = force_closure(antipodal(mu * Rational(999, 1000), mu), low);
  EXPECT_FALSE(undecided.determined);
  EXPECT_GT(undecided.margin, 0.0);
}

TEST(CoulombForceClosure, CollinearContactsNeverClose) {
  Scene s;
  s.space = Space::spatial;
  for (int i = -1; i <= 1; i += 2) {
    Contact c;
    c.point = {i, 0, 0};
    c.normals = {{i, 0, 0}};
    c.friction = Rational(3);  // however large
    s.contacts.push_back(c);
  }
  const ForceClosure fc = force_closure(s);
  EXPECT_FALSE(fc.closed);
  check_certificate(s, fc);
}

TEST(CoulombFriction, CircumscribedPyramidsHoldTheCone) {
  for (const Q& n : {Q{0, 0, 1}, Q{1, 2, 3}, Q{-3, 1, Rational(1, 2)}})
    for (std::size_t k : {3u, 4u, 8u, 32u}) {
      const Rational mu(7, 10);
      const Matrix edges = circumscribed_friction_edges(n, mu, k);
      ASSERT_EQ(edges.size(), k);
      for (const auto& e : edges)
        EXPECT_FALSE(inside(Q(e.begin(), e.end()), n, mu * Rational(999, 1000)));
      // every inscribed edge lies in the circumscribed cone (a sandwich)
      const FaceForm faces = testing::cdd_face_form(SpanForm{3, edges, {}});
      for (const auto& f : friction_edges(Space::spatial, n, mu, 16))
        EXPECT_TRUE(testing::satisfies(faces, primitive_integer_vector(f)));
      // and each face of the circumscribed cone holds the Coulomb cone
      for (const auto& a : faces.inequalities) EXPECT_TRUE(holds(Q(a.begin(), a.end()), n, mu));
    }
}

}  // namespace
}  // namespace polycone
