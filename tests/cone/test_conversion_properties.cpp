// Seeded property tests on random cones in dimensions 2 to 8, degenerate ones included.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <thread>
#include <vector>

#include "polycone/cone/cone.hpp"
#include "polycone/cone/conversion.hpp"
#include "polycone/linalg/elimination.hpp"
#include "support/cone_checks.hpp"
#include "support/extreme_rays.hpp"
#include "support/method_under_test.hpp"
#include "support/random_cones.hpp"

namespace polycone {
namespace {

using testing::RandomConeSpec;

// The spec of case k: dimensions 2..8, a few to many rows, every fourth degenerate, some
// with equalities, some drawn in a subspace (so the cone has a lineality space).
RandomConeSpec spec_for(std::mt19937_64& rng, int k) {
  RandomConeSpec s;
  s.dim = 2 + static_cast<std::size_t>(k % 7);
  s.rows = 1 + rng() % (3 * s.dim);
  s.max_abs = 1 + static_cast<int>(rng() % 4);
  s.degenerate = k % 4 == 0;
  s.in_subspace = k % 5 == 1;
  s.equalities = k % 6 == 2 ? 1 + rng() % 2 : 0;
  return s;
}

void check_span_form(const FaceForm& f, const SpanForm& s) {
  // every output ray satisfies every input row; every line satisfies them with equality
  ASSERT_TRUE(testing::span_in_face(s, f));
  // every output ray is extreme (rank test), and the lines are independent
  for (const auto& r : s.rays)
    EXPECT_TRUE(testing::is_extreme(f, r, s.lines.size())) << to_string(r);
  EXPECT_EQ(rank(s.lines, s.dim), s.lines.size());
  // the lines span the whole lineality space of f
  Matrix all = f.inequalities;
  all.insert(all.end(), f.equalities.begin(), f.equalities.end());
  EXPECT_EQ(s.lines.size(), f.dim - rank(all, f.dim));
  // canonical: the lines are their own RREF basis, the rays are orthogonal to every line,
  // primitive, sorted and distinct (the reduction was wrong for two or more lines once)
  EXPECT_EQ(canonical_basis(s.lines, s.dim), s.lines);
  for (const auto& r : s.rays) {
    for (const auto& l : s.lines) EXPECT_EQ(dot(r, l), 0) << to_string(r);
    Vector p = r;
    make_primitive(p);
    EXPECT_EQ(p, r);
  }
  for (std::size_t i = 1; i < s.rays.size(); ++i)
    EXPECT_TRUE(std::lexicographical_compare(s.rays[i - 1].begin(), s.rays[i - 1].end(),
                                             s.rays[i].begin(), s.rays[i].end()));
}

TEST(ConversionProperties, FaceSpanFaceIsTheSameCone) {
  std::mt19937_64 rng(20261213);
  for (int k = 0; k < 600; ++k) {
    const RandomConeSpec spec = spec_for(rng, k);
    const FaceForm f = testing::random_face_form(rng, spec);
    SCOPED_TRACE(::testing::Message() << "case " << k << " dim " << spec.dim);
    const SpanForm s = to_span_form(f, suite_options());
    check_span_form(f, s);
    const FaceForm g = to_face_form(s, suite_options());
    // span(s) is in face(g), and face(g)'s span is in face(f): mutual containment
    ASSERT_TRUE(testing::span_in_face(s, g));
    const SpanForm s2 = to_span_form(g, suite_options());
    ASSERT_TRUE(testing::span_in_face(s2, f));
    // canonical forms: the same cone gives the same vectors
    EXPECT_EQ(s2.rays, s.rays);
    EXPECT_EQ(s2.lines, s.lines);
    // g is minimal: each row is a facet of span(s) (tight on a ray set of full rank - 1)
    const FaceForm sf{s.dim, s.rays, s.lines};  // the polar, whose extreme rays are g's rows
    for (const auto& a : g.inequalities)
      EXPECT_TRUE(testing::is_extreme(sf, a, g.equalities.size()));
  }
}

// Completeness, independently of the conversion: the brute force over row subsets of
// support/extreme_rays.hpp finds every extreme ray of a small cone, and the answer must hold
// exactly those (a dropped or an extra ray fails, which no round trip would show: the round
// trip of a smaller cone is that smaller cone). Larger cases, past the brute force's budget,
// still have each answer vector's extremality checked by an independent rank.
constexpr std::size_t kBruteForceSubsets = 2000;

TEST(ConversionProperties, FaceToSpanFindsEveryExtremeRay) {
  std::mt19937_64 rng(5150);
  int brute_forced = 0, cases = 0;
  for (int k = 0; k < 400; ++k, ++cases) {
    const RandomConeSpec spec = spec_for(rng, k);
    const FaceForm f = testing::random_face_form(rng, spec);
    SCOPED_TRACE(::testing::Message() << "case " << k << " dim " << spec.dim);
    const SpanForm s = to_span_form(f, suite_options());
    for (const auto& r : s.rays)
      EXPECT_TRUE(testing::is_extreme_by_elimination(f, r)) << to_string(r);
    const auto expected = testing::extreme_rays_by_brute_force(f, kBruteForceSubsets);
    if (!expected) continue;
    ++brute_forced;
    EXPECT_TRUE(testing::has_exactly_the_extreme_rays(f, s, *expected));
  }
  // most cases must have been within the brute force's reach, or this would prove little
  RecordProperty("brute_forced", brute_forced);
  EXPECT_GE(2 * brute_forced, cases);
}

TEST(ConversionProperties, SpanToFaceFindsEveryFacet) {
  // The facets of span(s) + lin(lines) are the extreme rays of its polar, face{s.rays}
  // with equalities s.lines (modulo the polar's lineality space, which the face form's
  // equalities span): the same brute force, on the polar.
  std::mt19937_64 rng(8128);
  int brute_forced = 0, cases = 0;
  for (int k = 0; k < 400; ++k, ++cases) {
    const RandomConeSpec spec = spec_for(rng, k);
    const SpanForm s = testing::random_span_form(rng, spec);
    SCOPED_TRACE(::testing::Message() << "case " << k << " dim " << spec.dim);
    const FaceForm g = to_face_form(s, suite_options());
    const FaceForm polar{s.dim, s.rays, s.lines};
    for (const auto& a : g.inequalities)
      EXPECT_TRUE(testing::is_extreme_by_elimination(polar, a)) << to_string(a);
    const auto expected = testing::extreme_rays_by_brute_force(polar, kBruteForceSubsets);
    if (!expected) continue;
    ++brute_forced;
    EXPECT_TRUE(testing::has_exactly_the_extreme_rays(
        polar, SpanForm{g.dim, g.inequalities, g.equalities}, *expected));
  }
  RecordProperty("brute_forced", brute_forced);
  EXPECT_GE(2 * brute_forced, cases);
}

TEST(ConversionProperties, PolarOfPolarIsTheCone) {
  std::mt19937_64 rng(7);
  for (int k = 0; k < 300; ++k) {
    const RandomConeSpec spec = spec_for(rng, k);
    const SpanForm s = testing::random_span_form(rng, spec);
    SCOPED_TRACE(::testing::Message() << "case " << k);
    // A* in face form is face{rays} with equalities lines; compute its span form, which is
    // the face form of A** = A read as rows. It must describe span(s).
    const Cone a = Cone::from_span(s);
    const Cone polar = a.polar();
    const SpanForm ps = polar.span();  // computed: = the minimal face form of A
    const FaceForm a_face{s.dim, ps.rays, ps.lines};
    EXPECT_TRUE(testing::span_in_face(s, a_face));
    // and (A*)* computed by converting again contains nothing more than A
    const Cone back = polar.polar();
    const SpanForm bs = back.span();
    EXPECT_TRUE(testing::span_in_face(bs, a_face));
    EXPECT_EQ(bs.rays, a.span().rays);
    EXPECT_EQ(bs.lines, a.span().lines);
  }
}

TEST(ConversionProperties, MachineIntegerAndGmpPathsAgree) {
  std::mt19937_64 rng(99);
  ConversionOptions gmp = suite_options();
  gmp.gmp_only = true;
  for (int k = 0; k < 200; ++k) {
    RandomConeSpec spec = spec_for(rng, k);
    spec.max_abs = k % 3 == 0 ? 1000000 : spec.max_abs;  // large entries force escalation
    const FaceForm f = testing::random_face_form(rng, spec);
    ConversionStats st;
    const SpanForm fast = to_span_form(f, suite_options(), &st);
    const SpanForm slow = to_span_form(f, gmp);
    EXPECT_EQ(fast.rays, slow.rays) << "case " << k;
    EXPECT_EQ(fast.lines, slow.lines) << "case " << k;
  }
}

TEST(ConversionProperties, WideLinealitySpacesAreReducedOrthogonally) {
  // few rows in a big space: lineality of dimension 2..5, entries large enough that the
  // canonical reduction leaves 64 bits (and sometimes 128), as in the yardstick's
  // randsph_d6_m004; every tier must give the same canonical form as GMP alone
  std::mt19937_64 rng(61);
  ConversionOptions gmp = suite_options();
  gmp.gmp_only = true;
  for (int k = 0; k < 120; ++k) {
    RandomConeSpec spec;
    spec.dim = 4 + static_cast<std::size_t>(k % 5);
    spec.rows = 1 + rng() % (spec.dim - 2);
    spec.max_abs = k % 2 == 0 ? 100 : 100000;
    const FaceForm f = testing::random_face_form(rng, spec);
    SCOPED_TRACE(::testing::Message() << "case " << k << " dim " << spec.dim);
    const SpanForm s = to_span_form(f, suite_options());
    ASSERT_GE(s.lines.size(), 2u);
    check_span_form(f, s);
    const SpanForm slow = to_span_form(f, gmp);
    EXPECT_EQ(s.rays, slow.rays);
    EXPECT_EQ(s.lines, slow.lines);
    // the same rays reduced by the library's rational projector (linalg)
    for (std::size_t i = 0; i < s.rays.size(); ++i)
      EXPECT_EQ(reduce_orthogonal(s.rays[i], s.lines), s.rays[i]);
  }
}

TEST(ConversionProperties, OverflowEscalatesToWiderIntegers) {
  // Entries near 2^62 overflow int64 products at once; the answer must still be exact.
  const Integer big = Integer(1) << 62;
  FaceForm f{3, {{big, 1, 0}, {-1, big, 1}, {0, -1, big}, {1, 1, 1}}, {}};
  ConversionStats st;
  const SpanForm s = to_span_form(f, suite_options(), &st);
  EXPECT_NE(st.arithmetic, ArithmeticUsed::int64);
  check_span_form(f, s);
  ConversionOptions gmp = suite_options();
  gmp.gmp_only = true;
  EXPECT_EQ(to_span_form(f, gmp).rays, s.rays);
}

TEST(ConversionProperties, ThreadsGiveTheSerialAnswers) {
  // each thread reuses its own double-description buffers: two threads converting at once
  // give exactly the answers of one thread converting in turn
  std::mt19937_64 rng(404);
  std::vector<FaceForm> cones;
  for (int k = 0; k < 160; ++k) cones.push_back(testing::random_face_form(rng, spec_for(rng, k)));
  std::vector<SpanForm> serial;
  for (const auto& f : cones) serial.push_back(to_span_form(f, suite_options()));
  std::vector<SpanForm> a(cones.size()), b(cones.size());
  std::thread t1([&] {
    for (std::size_t i = 0; i < cones.size(); ++i) a[i] = to_span_form(cones[i], suite_options());
  });
  std::thread t2([&] {
    for (std::size_t i = cones.size(); i-- > 0;) b[i] = to_span_form(cones[i], suite_options());
  });
  t1.join();
  t2.join();
  for (std::size_t i = 0; i < cones.size(); ++i) {
    EXPECT_EQ(a[i].rays, serial[i].rays) << i;
    EXPECT_EQ(b[i].rays, serial[i].rays) << i;
    EXPECT_EQ(a[i].lines, serial[i].lines) << i;
    EXPECT_EQ(b[i].lines, serial[i].lines) << i;
  }
}

TEST(ConversionProperties, RowOrderDoesNotChangeTheAnswer) {
  std::mt19937_64 rng(3);
  ConversionOptions given = suite_options();
  given.order = RowOrder::max_index;
  for (int k = 0; k < 150; ++k) {
    const FaceForm f = testing::random_face_form(rng, spec_for(rng, k));
    const SpanForm a = to_span_form(f, suite_options());
    const SpanForm b = to_span_form(f, given);
    EXPECT_EQ(a.rays, b.rays);
    EXPECT_EQ(a.lines, b.lines);
  }
}

TEST(ConversionProperties, FloatModeAgreesOnWellConditionedInput) {
  std::mt19937_64 rng(11);
  for (int k = 0; k < 150; ++k) {
    RandomConeSpec spec = spec_for(rng, k);
    spec.degenerate = false;
    const FaceForm f = testing::random_face_form(rng, spec);
    const SpanForm s = to_span_form(f, suite_options());
    FloatFaceForm ff{f.dim, {}, {}};
    for (const auto& r : f.inequalities) {
      ff.inequalities.emplace_back();
      for (const auto& x : r) ff.inequalities.back().push_back(x.get_d());
    }
    for (const auto& r : f.equalities) {
      ff.equalities.emplace_back();
      for (const auto& x : r) ff.equalities.back().push_back(x.get_d());
    }
    const FloatSpanForm fs = to_span_form_float(ff);
    EXPECT_EQ(fs.rays.size(), s.rays.size()) << "case " << k;
    EXPECT_EQ(fs.lines.size(), s.lines.size()) << "case " << k;
  }
}

}  // namespace
}  // namespace polycone
