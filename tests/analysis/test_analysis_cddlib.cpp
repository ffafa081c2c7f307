// Differential test against a plain computation with cddlib (test-only oracle): expand
// every piece of the admissible displacement set, convert each with cddlib, sum them and
// take the polar; on seeded random planar and spatial scenes with "any" and "all" contacts.
#include <gtest/gtest.h>

#include <random>

#include "polycone/analysis/analyze.hpp"
#include "support/cdd_oracle.hpp"
#include "support/cone_checks.hpp"

namespace polycone {
namespace {

Scene random_scene(std::mt19937_64& rng, int k) {
  Scene s;
  s.space = k % 2 ? Space::spatial : Space::planar;
  const std::size_t pd = point_dim(s.space);
  std::uniform_int_distribution<int> u(-2, 2);
  const std::size_t contacts = 2 + rng() % (dof(s.space) + 3);
  for (std::size_t i = 0; i < contacts; ++i) {
    Contact c;
    c.point.resize(pd);
    for (auto& x : c.point) x = u(rng);
    const std::size_t normals = rng() % 3 == 0 ? 2 + rng() % 2 : 1;
    for (std::size_t j = 0; j < normals; ++j) {
      std::vector<Rational> n(pd);
      do {
        for (auto& x : n) x = u(rng);
      } while (std::all_of(n.begin(), n.end(), [](const Rational& x) { return x == 0; }));
      c.normals.push_back(n);
    }
    c.combine = rng() % 2 ? Combine::any : Combine::all;
    s.contacts.push_back(c);
  }
  return s;
}

// Every piece by brute force: the product of the "any" contacts' normals.
std::vector<FaceForm> all_pieces(const Scene& s) {
  std::vector<FaceForm> pieces{FaceForm{dof(s.space), {}, {}}};
  for (const auto& c : s.contacts) {
    std::vector<Vector> d;
    for (const auto& n : c.normals) d.push_back(contact_vector(s.space, c.point, n));
    if (c.combine == Combine::all) {
      for (auto& p : pieces) p.inequalities.insert(p.inequalities.end(), d.begin(), d.end());
      continue;
    }
    std::vector<FaceForm> next;
    for (const auto& p : pieces)
      for (const auto& v : d) {
        FaceForm q = p;
        q.inequalities.push_back(v);
        next.push_back(q);
      }
    pieces = next;
  }
  return pieces;
}

TEST(AnalysisCddlib, ForceSetFormClosureAndPieces) {
  std::mt19937_64 rng(31337);
  int closed = 0;
  for (int k = 0; k < 300; ++k) {
    const Scene s = random_scene(rng, k);
    SCOPED_TRACE(::testing::Message() << "scene " << k);
    const std::size_t n = dof(s.space);
    const Analysis a = analyze(s);
    // plain: every piece through cddlib, then the sum, then its polar through cddlib
    SpanForm sum{n, {}, {}};
    bool all_zero = true;
    for (const auto& p : all_pieces(s)) {
      const SpanForm ps = testing::cdd_span_form(p);
      all_zero = all_zero && ps.rays.empty() && ps.lines.empty();
      sum.rays.insert(sum.rays.end(), ps.rays.begin(), ps.rays.end());
      sum.lines.insert(sum.lines.end(), ps.lines.begin(), ps.lines.end());
      // each piece lies in the union we report: in one of our pieces
      if (!ps.rays.empty() || !ps.lines.empty()) {
        bool covered = false;
        for (const auto& ours : a.displacement_set.pieces)
          covered = covered || testing::span_in_face(ps, ours.cone.face());
        EXPECT_TRUE(covered);
      }
    }
    EXPECT_EQ(a.form_closure.closed, all_zero);
    closed += all_zero;
    // F = (sum)* as a face form, and its span form by cddlib
    const FaceForm f_plain{n, sum.rays, sum.lines};
    const SpanForm f_plain_span = testing::cdd_span_form(f_plain);
    EXPECT_TRUE(testing::span_in_face(f_plain_span, a.force_set.face()));
    EXPECT_TRUE(testing::span_in_face(a.force_set.span(), f_plain));
    // and each of our pieces is one of the plain pieces' cones (inside the union)
    for (const auto& ours : a.displacement_set.pieces) {
      bool found = false;
      for (const auto& p : all_pieces(s))
        found = found || testing::span_in_face(ours.cone.span(), p);
      EXPECT_TRUE(found);
    }
  }
  EXPECT_GT(closed, 10);
}

}  // namespace
}  // namespace polycone
