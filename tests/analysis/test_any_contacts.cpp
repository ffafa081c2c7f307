// Contacts combined "any" (convex edges and vertices) in the statics and in hybrid control:
// answers that must agree with one another, checked against independent computations
// (every choice enumerated without pruning, each piece converted by cddlib).
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "polycone/analysis/analyze.hpp"
#include "polycone/cone/decisions.hpp"
#include "polycone/cone/operations.hpp"
#include "polycone/io/scene_json.hpp"
#include "polycone/linalg/elimination.hpp"
#include "support/cdd_oracle.hpp"
#include "support/certificates.hpp"

namespace polycone {
namespace {

std::vector<Rational> q(std::initializer_list<Rational> xs) { return xs; }

Contact contact(std::vector<Rational> x, std::vector<std::vector<Rational>> normals,
                Combine combine = Combine::all) {
  Contact c;
  c.point = std::move(x);
  c.normals = std::move(normals);
  c.combine = combine;
  return c;
}

std::vector<Rational> random_vector(std::mt19937_64& rng, std::size_t k, bool nonzero) {
  std::uniform_int_distribution<int> u(-3, 3);
  std::vector<Rational> v(k);
  do {
    for (auto& x : v) x = u(rng);
  } while (nonzero && std::all_of(v.begin(), v.end(), [](const Rational& x) { return x == 0; }));
  return v;
}

// A random scene with "all" and "any" contacts (1-3 normals each).
Scene random_any_scene(std::mt19937_64& rng, Space space, std::size_t contacts) {
  Scene s;
  s.space = space;
  const std::size_t k = point_dim(space);
  for (std::size_t i = 0; i < contacts; ++i) {
    const std::size_t normals = 1 + rng() % 3;
    std::vector<std::vector<Rational>> ns;
    for (std::size_t j = 0; j < normals; ++j) ns.push_back(random_vector(rng, k, true));
    // one draw per statement: the order of a call's arguments is the compiler's (GCC and
    // Clang differ), and the scenes must be the same with both
    const Combine combine = rng() % 3 == 0 ? Combine::all : Combine::any;
    std::vector<Rational> point = random_vector(rng, k, false);
    s.contacts.push_back(contact(std::move(point), ns, combine));
  }
  return s;
}

// Every choice of one normal per "any" contact, enumerated without pruning: the rows
// (contact vectors, or friction-edge wrenches) of each choice. Independent of the library's
// tree walks.
std::vector<Matrix> every_choice(const Scene& s, bool wrenches) {
  std::vector<Matrix> out{Matrix{}};
  for (const auto& c : s.contacts) {
    std::vector<Matrix> per_normal;
    for (const auto& n : c.normals) {
      Matrix rows;
      if (wrenches) {
        const Rational mu = c.friction ? *c.friction : Rational(0);
        for (const auto& f : friction_edges(s.space, n, mu, s.edges_of(c)))
          rows.push_back(wrench_direction(s.space, c.point, f));
      } else {
        rows.push_back(contact_vector(s.space, c.point, n));
      }
      per_normal.push_back(rows);
    }
    std::vector<Matrix> next;
    for (const auto& partial : out) {
      if (c.combine == Combine::all) {
        Matrix m = partial;
        for (const auto& r : per_normal) m.insert(m.end(), r.begin(), r.end());
        next.push_back(m);
      } else {
        for (const auto& r : per_normal) {
          Matrix m = partial;
          m.insert(m.end(), r.begin(), r.end());
          next.push_back(m);
        }
      }
    }
    out = std::move(next);
  }
  return out;
}

// The intersection over choices of span(choice's wrenches), each converted by cddlib.
Cone independent_cwc(const Scene& s) {
  const std::size_t n = dof(s.space);
  FaceForm all{n, {}, {}};
  for (const auto& w : every_choice(s, /*wrenches=*/true)) {
    const FaceForm f = testing::cdd_face_form(SpanForm{n, w, {}});
    all.inequalities.insert(all.inequalities.end(), f.inequalities.begin(), f.inequalities.end());
    all.equalities.insert(all.equalities.end(), f.equalities.begin(), f.equalities.end());
  }
  return Cone::from_face(all);
}

// Is x in the union of the choices' face forms {dq | rows . dq <= 0}?
bool in_some_choice(const std::vector<Matrix>& choices, const Vector& x) {
  for (const auto& rows : choices) {
    bool ok = true;
    for (const auto& r : rows) ok = ok && dot(r, x) <= 0;
    if (ok) return true;
  }
  return false;
}

Vector negated(Vector v) {
  for (auto& x : v) x = -x;
  return v;
}

std::vector<std::filesystem::path> example_scenes() {
  std::vector<std::filesystem::path> out;
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(POLYCONE_SOURCE_DIR) + "/examples/scenes"))
    if (e.path().extension() == ".json") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

Scene without_friction(Scene s) {
  for (auto& c : s.contacts) c.friction.reset();
  return s;
}

// ---- force closure and the CWC ------------------------------------------------------

TEST(AnyContacts, FrictionlessForceClosureIsFormClosureOnTheExamples) {
  const auto scenes = example_scenes();
  ASSERT_GE(scenes.size(), 6u);
  for (const auto& path : scenes) {
    const Scene s = without_friction(io::load_scene_file(path.string()));
    EXPECT_EQ(force_closure(s).closed, form_closure(s).closed) << path;
  }
}

TEST(AnyContacts, FrictionlessForceClosureIsFormClosureOnRandomScenes) {
  std::mt19937_64 rng(1010);
  int closed = 0, open = 0;
  for (int t = 0; t < 300; ++t) {
    const Space space = t % 3 == 2 ? Space::spatial : Space::planar;
    const Scene s = random_any_scene(rng, space, dof(space) + 1 + rng() % 4);
    const bool form = form_closure(s).closed;
    const ForceClosure fc = force_closure(s);
    ASSERT_EQ(fc.closed, form) << "trial " << t;
    (form ? closed : open)++;
    // the certificates: every cut branch positively spans, or the unbalanced wrench is
    // outside the chosen wrenches' cone
    if (fc.closed) {
      for (const auto& c : fc.certificates) {
        const Cone polar = Cone::from_face(c.certificate.rows);
        EXPECT_TRUE(testing::check(polar, c.certificate));
      }
    } else {
      EXPECT_FALSE(testing::is_zero(fc.unbalanced_wrench));
    }
    // with mu = 0 the CWC is F = A*
    const Analysis a = analyze(s);
    EXPECT_TRUE(equals(contact_wrench_cone(s), a.force_set).equal) << "trial " << t;
  }
  EXPECT_GT(closed, 20);  // both verdicts are exercised
  EXPECT_GT(open, 20);
}

TEST(AnyContacts, FrictionalCwcIsTheIntersectionOfThePiecesCones) {
  std::mt19937_64 rng(1818);
  for (int t = 0; t < 60; ++t) {
    const Space space = t % 4 == 3 ? Space::spatial : Space::planar;
    Scene s = random_any_scene(rng, space, 2 + rng() % 3);
    for (auto& c : s.contacts)
      if (rng() % 2) c.friction = Rational(static_cast<long>(1 + rng() % 4), 4);
    s.friction_edges = 4;
    const Cone expected = independent_cwc(s);
    EXPECT_TRUE(equals(contact_wrench_cone(s), expected).equal) << "trial " << t;
    // force closure: the CWC is the whole space
    const SpanForm& e = expected.span();
    const bool whole = e.rays.empty() && e.lines.size() == dof(space);
    EXPECT_EQ(force_closure(s).closed, whole) << "trial " << t;
  }
}

// The issue's scene: form closure no (escape dy - dtheta), F = {0}; it was "force closure
// yes (frictionless)" when "any" was read as "all".
TEST(AnyContacts, TwoConvexVerticesAreNotForceClosed) {
  Scene s;
  s.space = Space::planar;
  s.contacts.push_back(
      contact(q({0, 0}), {q({1, 0}), q({-1, 0}), q({0, 1}), q({0, -1})}, Combine::any));
  s.contacts.push_back(contact(q({1, 0}), {q({0, 1}), q({0, -1})}, Combine::any));
  const Analysis a = analyze(s);
  EXPECT_FALSE(a.form_closure.closed);
  EXPECT_FALSE(a.force_closure.closed);
  EXPECT_TRUE(a.force_set.span().rays.empty());
  EXPECT_TRUE(a.force_set.span().lines.empty());  // F = {0}
  EXPECT_TRUE(equals(contact_wrench_cone(s), Cone::zero(3)).equal);
}

// A unit square held by face contacts on three sides and a finger on the corner (1, 1)
// combined "any" of (1, 0) and (0, 1): a convex vertex alone gives no reaction force that
// the part must accept (the paper's remark on Fig. 5), so the square can slide out.
TEST(AnyContacts, SquareWithAConvexCornerIsNeitherFormNorForceClosed) {
  Scene s;
  s.space = Space::planar;
  s.contacts.push_back(contact(q({Rational(1, 2), 0}), {q({0, -1})}));
  s.contacts.push_back(contact(q({0, Rational(1, 2)}), {q({-1, 0})}));
  s.contacts.push_back(contact(q({Rational(1, 4), 0}), {q({0, -1})}));
  s.contacts.push_back(contact(q({1, 1}), {q({1, 0}), q({0, 1})}, Combine::any));
  const Analysis a = analyze(s);
  EXPECT_FALSE(a.form_closure.closed);
  EXPECT_FALSE(a.force_closure.closed);
  // and as "all" (a concave corner) it would be: a control that the verdicts differ
  s.contacts[3].combine = Combine::all;
  EXPECT_TRUE(form_closure(s).closed);
  EXPECT_TRUE(force_closure(s).closed);
}

TEST(AnyContacts, ForceSetIsFrictionlessAndCwcMuZeroMatchesIt) {
  Scene s = io::load_scene_file(std::string(POLYCONE_SOURCE_DIR) + "/examples/scenes/fig5.json");
  const Analysis a = analyze(s);
  EXPECT_TRUE(equals(contact_wrench_cone(s), a.force_set).equal);
  EXPECT_FALSE(a.force_closure.closed);
}

// ---- hybrid control: B = A n (-A) ----------------------------------------------------

TEST(HybridBothSenses, BlockUnderACornerFingerSlidesBothWays) {
  Scene s;
  s.space = Space::planar;
  s.contacts.push_back(contact(q({-1, 0}), {q({0, -1})}));
  s.contacts.push_back(contact(q({1, 0}), {q({0, -1})}));
  s.contacts.push_back(contact(q({1, 2}), {q({1, 0}), q({0, 1})}, Combine::any));
  const Analysis a = analyze(s);
  const ConeUnion& b = a.hybrid.position_both_senses;
  EXPECT_TRUE(b.contains({1, 0, 0}));
  EXPECT_TRUE(b.contains({-1, 0, 0}));
  EXPECT_FALSE(b.contains({0, 1, 0}));
  for (const auto& one : a.hybrid.position_unidirectional)
    for (const auto& r : one)
      EXPECT_FALSE(b.contains(r)) << "a both-senses direction listed as one sense";
  // no force along x is balanced
  EXPECT_FALSE(contains(a.force_set, {1, 0, 0}).contains);
  EXPECT_FALSE(contains(a.force_set, {-1, 0, 0}).contains);
}

TEST(HybridBothSenses, RandomScenesAgainstTheChoicesFaceForms) {
  std::mt19937_64 rng(1919);
  int nonempty = 0;
  for (int t = 0; t < 300; ++t) {
    const Space space = t % 3 == 2 ? Space::spatial : Space::planar;
    const Scene s = random_any_scene(rng, space, 1 + rng() % dof(space));
    const Analysis a = analyze(s);
    const auto choices = every_choice(s, /*wrenches=*/false);
    const ConeUnion& b = a.hybrid.position_both_senses;
    if (!b.pieces().empty()) ++nonempty;
    // every line of every piece lies in B
    for (const auto& p : a.displacement_set.pieces)
      for (const auto& l : p.cone.span().lines) {
        EXPECT_TRUE(b.contains(l)) << "trial " << t;
        EXPECT_TRUE(b.contains(negated(l))) << "trial " << t;
      }
    // every generator of B, and its negative, lies in A
    for (const auto& piece : b.pieces()) {
      Matrix gens = piece.span().rays;
      gens.insert(gens.end(), piece.span().lines.begin(), piece.span().lines.end());
      for (const auto& g : piece.span().lines) gens.push_back(negated(g));
      for (const auto& g : gens) {
        EXPECT_TRUE(in_some_choice(choices, g)) << "trial " << t;
        EXPECT_TRUE(in_some_choice(choices, negated(g))) << "trial " << t;
      }
    }
    // every one-sense generator lies in A and its negative does not
    for (const auto& one : a.hybrid.position_unidirectional)
      for (const auto& r : one) {
        EXPECT_TRUE(in_some_choice(choices, r)) << "trial " << t;
        EXPECT_FALSE(in_some_choice(choices, negated(r))) << "trial " << t;
      }
    // lin(F) is orthogonal to every direction of B
    for (const auto& f : a.force_set.span().lines)
      for (const auto& piece : b.pieces()) {
        for (const auto& r : piece.span().rays) EXPECT_EQ(dot(f, r), 0) << "trial " << t;
        for (const auto& l : piece.span().lines) EXPECT_EQ(dot(f, l), 0) << "trial " << t;
      }
  }
  EXPECT_GT(nonempty, 50);
}

// Section 5.3: with every contact paired with its opposite, A is a subspace: B = A = lin(A)
// and F is its orthogonal complement.
TEST(HybridBothSenses, BidirectionalScenesGiveASubspace) {
  std::mt19937_64 rng(53);
  for (int t = 0; t < 100; ++t) {
    Scene s;
    s.space = t % 2 ? Space::spatial : Space::planar;
    const std::size_t k = 1 + rng() % dof(s.space);
    for (std::size_t i = 0; i < k; ++i) {
      auto n = random_vector(rng, point_dim(s.space), true);
      auto m = n;
      for (auto& x : m) x = -x;
      s.contacts.push_back(contact(random_vector(rng, point_dim(s.space), false), {n, m}));
    }
    const Analysis a = analyze(s);
    ASSERT_LE(a.displacement_set.pieces.size(), 1u);
    const std::size_t n = a.dof;
    const Matrix lines = a.displacement_set.pieces.empty()
                             ? Matrix{}
                             : a.displacement_set.pieces[0].cone.span().lines;
    if (!a.displacement_set.pieces.empty()) {
      EXPECT_TRUE(a.displacement_set.pieces[0].cone.span().rays.empty());
    }
    const ConeUnion& b = a.hybrid.position_both_senses;
    if (lines.empty()) {
      EXPECT_TRUE(b.pieces().empty());
    } else {
      ASSERT_EQ(b.pieces().size(), 1u);
      EXPECT_TRUE(equals(b.pieces()[0], Cone::from_span(SpanForm{n, {}, lines})).equal);
    }
    // F = B's orthogonal complement
    EXPECT_TRUE(a.force_set.span().rays.empty());
    EXPECT_EQ(rank(a.force_set.span().lines, n) + lines.size(), n);
    for (const auto& f : a.force_set.span().lines)
      for (const auto& l : lines) EXPECT_EQ(dot(f, l), 0);
  }
}

// ---- the union's simplification -------------------------------------------------------

// Simplification against the definition, pair by pair with is_subset (a different code path).
TEST(UnionSimplification, KeepsExactlyTheMaximalPieces) {
  std::mt19937_64 rng(77);
  for (int t = 0; t < 200; ++t) {
    const std::size_t d = 2 + rng() % 3;
    ConeUnion u(d);
    const std::size_t n = 1 + rng() % 8;
    for (std::size_t i = 0; i < n; ++i) {
      if (i > 0 && rng() % 4 == 0) {  // a copy, or a sub-cone, of an earlier piece
        const Cone& e = u.pieces()[rng() % i];
        if (rng() % 2 || e.span().rays.empty()) {
          u.add(Cone::from_span(e.span()));
        } else {
          SpanForm s{d, {e.span().rays[0]}, {}};
          u.add(Cone::from_span(s));
        }
        continue;
      }
      Matrix rays;
      const std::size_t k = rng() % 4;
      for (std::size_t j = 0; j < k; ++j) {
        Vector v(d);
        for (auto& x : v) x = static_cast<long>(rng() % 5) - 2;
        rays.push_back(v);
      }
      u.add(Cone::from_span(SpanForm{d, rays, {}}));
    }
    const auto kept = u.essential_pieces();
    std::vector<std::size_t> expected;
    for (std::size_t i = 0; i < n; ++i) {
      if (!is_nonzero(u.pieces()[i], Method::lp).nonzero) continue;
      bool redundant = false;
      for (std::size_t j = 0; j < n && !redundant; ++j) {
        if (i == j || !is_nonzero(u.pieces()[j], Method::lp).nonzero) continue;
        if (!is_subset(u.pieces()[i], u.pieces()[j], Method::lp).subset) continue;
        const bool equal = is_subset(u.pieces()[j], u.pieces()[i], Method::lp).subset;
        redundant = !equal || j < i;  // of equal pieces the first is kept
      }
      if (!redundant) expected.push_back(i);
    }
    EXPECT_EQ(kept, expected) << "trial " << t;
  }
}

// Thirteen "any" vertices resting on a floor, every piece nonzero: 8192 pieces. The
// simplification must finish (it was quadratic in LPs), and its answer is checked.
TEST(UnionSimplification, ThirteenAnyVerticesOnAFloor) {
  Scene s;
  s.space = Space::planar;
  for (int i = 0; i < 13; ++i)
    s.contacts.push_back(contact(q({i, 0}), {q({0, -1}), q({-1, -1 - i})}, Combine::any));
  const DisplacementSet a = admissible_displacements(s);
  EXPECT_EQ(a.pieces_total, 8192u);
  ASSERT_FALSE(a.pieces.empty());
  // each kept piece is nonzero and no kept piece lies in another (spot checks by LP)
  for (std::size_t i = 0; i < a.pieces.size() && i < 40; ++i)
    for (std::size_t j = 0; j < a.pieces.size() && j < 40; ++j)
      if (i != j) {
        EXPECT_FALSE(is_subset(a.pieces[i].cone, a.pieces[j].cone, Method::lp).subset);
      }
  // the union is unchanged: every leaf lies in a kept piece
  AnalysisOptions raw;
  raw.simplify = false;
  const DisplacementSet all = admissible_displacements(s, raw);
  EXPECT_EQ(all.pieces.size(), 8192u);
  for (std::size_t i = 0; i < all.pieces.size(); i += 97) {
    bool inside = false;
    for (const auto& p : a.pieces) inside = inside || is_subset(all.pieces[i].cone, p.cone).subset;
    EXPECT_TRUE(inside) << "leaf " << i;
  }
}

TEST(UnionSimplification, HugePieceCountsAreExact) {
  // a closed common part (the square held by four points), so the tree is cut at the root
  Scene s = io::load_scene_file(std::string(POLYCONE_SOURCE_DIR) +
                                "/examples/scenes/square_4_contacts.json");
  for (int i = 0; i < 70; ++i)
    s.contacts.push_back(contact(q({1, 1}), {q({1, 0}), q({0, 1})}, Combine::any));
  const DisplacementSet a = admissible_displacements(s);
  Integer two70 = 1;
  for (int i = 0; i < 70; ++i) two70 *= 2;
  EXPECT_EQ(a.pieces_total, two70);
  EXPECT_EQ(a.pieces_total.get_str(), "1180591620717411303424");
}

}  // namespace
}  // namespace polycone
