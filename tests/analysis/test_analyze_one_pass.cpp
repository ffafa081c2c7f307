// analyze() walks the scene's tree of contact rows once for both form closure and the
// admissible displacement set (and reads frictionless force closure off form closure): its
// answers must be those of form_closure(), admissible_displacements() and force_closure()
// called one by one, on every example scene and on random scenes with "any" contacts.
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

void expect_same_nonzero(const NonzeroResult& a, const NonzeroResult& b) {
  EXPECT_EQ(a.nonzero, b.nonzero);
  EXPECT_EQ(a.element, b.element);
  EXPECT_EQ(a.rows.dim, b.rows.dim);
  EXPECT_EQ(a.rows.inequalities, b.rows.inequalities);
  EXPECT_EQ(a.rows.equalities, b.rows.equalities);
  EXPECT_EQ(a.inequality_multipliers, b.inequality_multipliers);
  EXPECT_EQ(a.equality_multipliers, b.equality_multipliers);
}

void expect_same_certificates(const std::vector<ClosureCertificate>& a,
                              const std::vector<ClosureCertificate>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE("certificate " + std::to_string(i));
    EXPECT_EQ(a[i].choice, b[i].choice);
    expect_same_nonzero(a[i].certificate, b[i].certificate);
  }
}

void expect_same(const FormClosure& a, const FormClosure& b) {
  SCOPED_TRACE("form closure");
  EXPECT_EQ(a.closed, b.closed);
  EXPECT_EQ(a.escape, b.escape);
  EXPECT_EQ(a.escape_choice, b.escape_choice);
  EXPECT_EQ(a.pieces_examined, b.pieces_examined);
  expect_same_certificates(a.certificates, b.certificates);
}

void expect_same(const DisplacementSet& a, const DisplacementSet& b) {
  SCOPED_TRACE("displacement set");
  EXPECT_EQ(a.dof, b.dof);
  EXPECT_EQ(a.pieces_examined, b.pieces_examined);
  EXPECT_EQ(a.pieces_total, b.pieces_total);
  ASSERT_EQ(a.pieces.size(), b.pieces.size());
  for (std::size_t i = 0; i < a.pieces.size(); ++i) {
    SCOPED_TRACE("piece " + std::to_string(i));
    EXPECT_EQ(a.pieces[i].choice, b.pieces[i].choice);
    const SpanForm& sa = a.pieces[i].cone.span();
    const SpanForm& sb = b.pieces[i].cone.span();
    EXPECT_EQ(sa.rays, sb.rays);
    EXPECT_EQ(sa.lines, sb.lines);
    EXPECT_EQ(a.pieces[i].cone.face().inequalities, b.pieces[i].cone.face().inequalities);
    EXPECT_EQ(a.pieces[i].cone.face().equalities, b.pieces[i].cone.face().equalities);
  }
}

void expect_same(const ForceClosure& a, const ForceClosure& b) {
  SCOPED_TRACE("force closure");
  EXPECT_EQ(a.closed, b.closed);
  EXPECT_EQ(a.unbalanced_wrench, b.unbalanced_wrench);
  EXPECT_EQ(a.unbalanced_choice, b.unbalanced_choice);
  EXPECT_EQ(a.choices_examined, b.choices_examined);
  EXPECT_EQ(a.model, b.model);
  EXPECT_EQ(a.determined, b.determined);
  EXPECT_EQ(a.decided_by, b.decided_by);
  EXPECT_EQ(a.friction_edges, b.friction_edges);
  EXPECT_EQ(a.margin, b.margin);
  EXPECT_EQ(a.rounds, b.rounds);
  expect_same_certificates(a.certificates, b.certificates);
}

// The one pass against the three calls, under several options.
void expect_one_pass_agrees(const Scene& s) {
  std::vector<AnalysisOptions> variants(4);
  variants[1].simplify = false;
  variants[2].method = Method::lp;
  variants[3].friction_model = AnalysisOptions::FrictionModel::pyramid;
  for (std::size_t v = 0; v < variants.size(); ++v) {
    SCOPED_TRACE("options " + std::to_string(v));
    const AnalysisOptions& o = variants[v];
    const Analysis a = analyze(s, o);
    EXPECT_EQ(a.dof, dof(s.space));
    expect_same(a.form_closure, form_closure(s, o));
    EXPECT_EQ(a.accessible, !form_closure(s, o).closed);
    expect_same(a.displacement_set, admissible_displacements(s, o));
    expect_same(a.force_closure, force_closure(s, o));
  }
}

std::vector<fs::path> scene_files() {
  std::vector<fs::path> out;
  const std::string root = POLYCONE_SOURCE_DIR;
  for (const char* dir :
       {"/examples/scenes", "/examples/geometry", "/examples/modes", "/tests/svg/data"})
    for (const auto& e : fs::directory_iterator(root + dir))
      if (e.path().extension() == ".json") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(AnalyzeOnePass, AgreesWithTheSeparateCallsOnTheExampleScenes) {
  const std::vector<fs::path> files = scene_files();
  ASSERT_GE(files.size(), 20u);  // the examples are there
  std::size_t with_any = 0;
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.string());
    const Scene s = io::load_scene_file(f.string());
    std::size_t choices = 1;
    for (const Contact& c : s.contacts) {
      with_any += c.combine == Combine::any && c.normals.size() > 1;
    expect_one_pass_agrees(s);
  }
  EXPECT_GT(with_any, 0u);  // some walk a tree with levels
}

// Random planar scenes, many with several "any" contacts, so that form closure stops at an
// escape while the displacement set walks on, or every branch is cut with a certificate.
TEST(AnalyzeOnePass, AgreesWithTheSeparateCallsOnRandomScenes) {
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
    expect_one_pass_agrees(s);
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
