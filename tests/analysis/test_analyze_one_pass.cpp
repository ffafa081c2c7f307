// analyze() walks the scene's tree of contact rows once for both form closure and the
// admissible displacement set (and reads frictionless force closure off form closure): its
// answers are checked against the definitions, by an oracle that enumerates every choice of
// the "any" contacts' rows without the walk, on every example scene and on random scenes.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "polycone/analysis/analyze.hpp"
#include "polycone/cone/decisions.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/io/scene_json.hpp"

namespace polycone {
namespace {

namespace fs = std::filesystem;

// The oracle: the paper's definition, without the walk. A displacement dq is admissible when
// d . dq <= 0 for every row of an "all" contact and for some row of an "any" contact
// (section 2.1); the set is the union, over every full choice of one row per "any" contact,
// of the cones face{chosen rows} (no pruning, no simplification, no certificates).
std::vector<std::vector<Vector>> contact_rows(const Scene& s) {
  std::vector<std::vector<Vector>> rows;
  for (const Contact& c : s.contacts) {
    rows.emplace_back();
    for (const auto& n : c.normals) rows.back().push_back(contact_vector(s.space, c.point, n));
  }
  return rows;
}

Rational dot(const Vector& a, const Vector& b) {
  Rational t = 0;
  for (std::size_t i = 0; i < a.size(); ++i) t += Rational(a[i] * b[i]);
  return t;
}

bool admissible(const Scene& s, const std::vector<std::vector<Vector>>& rows, const Vector& dq) {
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const bool any = s.contacts[i].combine == Combine::any;
    bool some = false, every = true;
    for (const Vector& d : rows[i]) {
      if (dot(d, dq) <= 0)
        some = true;
      else
        every = false;
    }
    if (any ? !some : !every) return false;
  }
  return true;
}

// Every full choice's cone face{rows}, in the order of the choices.
std::vector<Cone> choice_cones(const Scene& s, const std::vector<std::vector<Vector>>& rows) {
  const std::size_t n = dof(s.space);
  std::vector<std::size_t> any;
  Matrix fixed;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (s.contacts[i].combine == Combine::any)
      any.push_back(i);
    else
      fixed.insert(fixed.end(), rows[i].begin(), rows[i].end());
  }
  std::vector<Cone> cones;
  std::vector<std::size_t> pick(any.size(), 0);
  while (true) {
    Matrix m = fixed;
    for (std::size_t k = 0; k < any.size(); ++k) m.push_back(rows[any[k]][pick[k]]);
    cones.push_back(Cone::from_face(FaceForm{n, m, {}}));
    std::size_t k = 0;
    while (k < any.size() && ++pick[k] == rows[any[k]].size()) pick[k++] = 0;
    if (k == any.size()) break;
  }
  return cones;
}

bool in_union(const std::vector<Piece>& pieces, const Vector& v) {
  for (const Piece& p : pieces)
    if (contains(p.cone, v).contains) return true;
  return false;
}

// analyze() against the oracle, under several options: form closure exactly when every
// choice's cone is {0}, an escape that is admissible and nonzero, certificates for a closed
// scene, and a displacement set equal to the union (every piece's rays and lines admissible;
// every choice cone's rays in the pieces; random integer displacements classified alike).
void expect_agrees_with_the_definition(const Scene& s, std::mt19937& rng) {
  const auto rows = contact_rows(s);
  const std::vector<Cone> cones = choice_cones(s, rows);
  bool closed = true;
  for (const Cone& c : cones) closed = closed && !is_nonzero(c).nonzero;
  std::vector<AnalysisOptions> variants(4);
  variants[1].simplify = false;
  variants[2].method = Method::lp;
  variants[3].friction_model = AnalysisOptions::FrictionModel::pyramid;
  for (std::size_t v = 0; v < variants.size(); ++v) {
    SCOPED_TRACE("options " + std::to_string(v));
    const Analysis a = analyze(s, variants[v]);
    EXPECT_EQ(a.dof, dof(s.space));
    ASSERT_EQ(a.form_closure.closed, closed);
    EXPECT_EQ(a.accessible, !closed);
    if (closed) {
      EXPECT_FALSE(a.form_closure.certificates.empty());
      EXPECT_TRUE(a.displacement_set.pieces.empty());
    } else {
      EXPECT_NE(a.form_closure.escape, Vector(dof(s.space), 0));
      EXPECT_TRUE(admissible(s, rows, a.form_closure.escape));
    }
    // frictionless force closure is form closure read as statics (section 3)
    bool frictionless = true;
    for (const Contact& c : s.contacts) frictionless = frictionless && !c.friction;
    if (frictionless) {
      EXPECT_EQ(a.force_closure.closed, closed);
    }
    const std::vector<Piece>& pieces = a.displacement_set.pieces;
    for (const Piece& p : pieces) {
      for (const Vector& r : p.cone.span().rays) EXPECT_TRUE(admissible(s, rows, r));
      for (const Vector& l : p.cone.span().lines) {
        EXPECT_TRUE(admissible(s, rows, l));
        Vector minus = l;
        for (auto& x : minus) x = -x;
        EXPECT_TRUE(admissible(s, rows, minus));
      }
    }
    for (const Cone& c : cones)
      for (const Vector& r : c.span().rays) EXPECT_TRUE(in_union(pieces, r));
    std::uniform_int_distribution<int> coord(-2, 2);
    for (int k = 0; k < 40; ++k) {
      Vector dq(dof(s.space));
      for (auto& x : dq) x = coord(rng);
      if (dq == Vector(dof(s.space), 0)) continue;  // 0 is admissible; the pieces omit {0}
      EXPECT_EQ(in_union(pieces, dq), admissible(s, rows, dq));
    }
  }
}

std::vector<fs::path> scene_files() {
  std::vector<fs::path> out;
  const std::string root = POLYCONE_SOURCE_DIR;
  for (const char* dir :
       {"/examples/scenes", "/examples/geometry", "/examples/modes", "/tests/picture/data"})
    for (const auto& e : fs::directory_iterator(root + dir))
      if (e.path().extension() == ".json") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(AnalyzeOnePass, AgreesWithTheDefinitionOnTheExampleScenes) {
  const std::vector<fs::path> files = scene_files();
  ASSERT_GE(files.size(), 20u);  // the examples are there
  std::mt19937 rng(27);
  std::size_t with_any = 0, closed = 0;
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.string());
    const Scene s = io::load_scene_file(f.string());
    std::size_t choices = 1;
    for (const Contact& c : s.contacts) {
      with_any += c.combine == Combine::any && c.normals.size() > 1;
      if (c.combine == Combine::any) choices *= c.normals.size();
    }
    if (choices > 4096) continue;  // the oracle enumerates every choice
    expect_agrees_with_the_definition(s, rng);
    closed += form_closure(s).closed;
  }
  EXPECT_GT(with_any, 0u);  // some walk a tree with levels
  EXPECT_GT(closed, 0u);
}

// Random planar scenes, many with several "any" contacts, so that form closure stops at an
// escape while the displacement set walks on, or every branch is cut with a certificate.
TEST(AnalyzeOnePass, AgreesWithTheDefinitionOnRandomScenes) {
  std::mt19937 rng(20240612);
  auto small = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  std::size_t closed = 0, escaping_with_levels = 0;
  for (int trial = 0; trial < 150; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    Scene s;
    const int n = small(1, 6);
    for (int i = 0; i < n; ++i) {
      Contact c;
      c.point = {Rational(small(-4, 4), small(1, 3)), Rational(small(-4, 4), small(1, 3))};
      const int normals = small(0, 2) == 0 ? 1 : small(2, 3);
      while (c.normals.size() < static_cast<std::size_t>(normals)) {
        std::vector<Rational> nv = {Rational(small(-2, 2)), Rational(small(-2, 2))};
        if (nv[0] != 0 || nv[1] != 0) c.normals.push_back(nv);
      }
      c.combine = small(0, 3) == 0 ? Combine::all : Combine::any;
      if (small(0, 4) == 0) c.friction = Rational(small(1, 4), 2);
      s.contacts.push_back(std::move(c));
    }
    expect_agrees_with_the_definition(s, rng);
    const FormClosure fc = form_closure(s);
    closed += fc.closed;
    for (const Contact& c : s.contacts)
      if (!fc.closed && c.combine == Combine::any && c.normals.size() > 1) {
        ++escaping_with_levels;
        break;
      }
  }
  // both kinds of walk occur
  EXPECT_GT(closed, 0u);
  EXPECT_GT(escaping_with_levels, 0u);
}

TEST(AnalyzeOnePass, LimitIsTheDisplacementSetsLimit) {
  // With too small a node limit the one pass fails as admissible_displacements does.
  const Scene s = io::load_scene_file(std::string(POLYCONE_SOURCE_DIR) +
                                      "/examples/scenes/square_convex_corner.json");
  AnalysisOptions o;
  o.max_pieces = 2;
  std::string expected, got;
  try {
    admissible_displacements(s, o);
  } catch (const LimitError& e) {
    expected = e.what();
  }
  try {
    analyze(s, o);
  } catch (const LimitError& e) {
    got = e.what();
  }
  EXPECT_FALSE(expected.empty());
  EXPECT_EQ(got, expected);
}

// AnalysisOptions::prune_dominated walks fewer branches and must give the same set of cones:
// the same maximal pieces, equal as cones (found by the exact equality test), perhaps in
// another order; spatial scenes too, with "any" contacts at edges and corners.
TEST(PruneDominated, SameDisplacementSetFewerNodes) {
  std::mt19937 rng(20261217);
  auto small = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  std::size_t fewer = 0;
  for (int trial = 0; trial < 200; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    Scene s;
    s.space = trial % 2 ? Space::spatial : Space::planar;
    const std::size_t k = point_dim(s.space);
    const int n = small(2, 7);
    for (int i = 0; i < n; ++i) {
      Contact c;
      for (std::size_t j = 0; j < k; ++j) c.point.push_back(Rational(small(-3, 3), small(1, 2)));
      const int normals = small(0, 2) == 0 ? 1 : small(2, 3);
      while (c.normals.size() < static_cast<std::size_t>(normals)) {
        std::vector<Rational> nv;
        for (std::size_t j = 0; j < k; ++j) nv.push_back(Rational(small(-1, 1)));
        if (std::any_of(nv.begin(), nv.end(), [](const Rational& x) { return x != 0; }))
          c.normals.push_back(nv);
      }
      c.combine = small(0, 3) == 0 ? Combine::all : Combine::any;
      s.contacts.push_back(std::move(c));
    }
    AnalysisOptions pruned;
    pruned.prune_dominated = true;
    const DisplacementSet a = admissible_displacements(s);
    const DisplacementSet b = admissible_displacements(s, pruned);
    EXPECT_LE(b.pieces_examined, a.pieces_examined);
    fewer += b.pieces_examined < a.pieces_examined;
    ASSERT_EQ(a.pieces.size(), b.pieces.size());
    for (const Piece& p : a.pieces) {
      bool found = false;
      for (const Piece& q : b.pieces) found = found || equals(p.cone, q.cone).equal;
      EXPECT_TRUE(found) << "a piece of the full walk is missing";
    }
    // Form closure is unchanged: the option touches the displacement set only.
    EXPECT_EQ(form_closure(s, pruned).pieces_examined, form_closure(s).pieces_examined);
  }
  EXPECT_GT(fewer, 10u);
}

}  // namespace
}  // namespace polycone
