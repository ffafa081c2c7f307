// Differential tests against cddlib (GMP), a test-only oracle: on a few hundred seeded
// random inputs, both directions give the same cone with the same numbers of extreme rays,
// lineality dimension, facets and equalities.
#include <gtest/gtest.h>

#include <random>

#include "polycone/cone/conversion.hpp"
#include "polycone/linalg/elimination.hpp"
#include "support/cdd_oracle.hpp"
#include "support/cone_checks.hpp"
#include "support/families.hpp"
#include "support/method_under_test.hpp"
#include "support/random_cones.hpp"

namespace polycone {
namespace {

using testing::RandomConeSpec;

RandomConeSpec spec_for(std::mt19937_64& rng, int k) {
  RandomConeSpec s;
  s.dim = 2 + static_cast<std::size_t>(k % 7);
  s.rows = s.dim + rng() % (3 * s.dim);
  s.max_abs = 1 + static_cast<int>(rng() % 5);
  s.degenerate = k % 3 == 0;
  s.in_subspace = k % 5 == 2;
  s.equalities = k % 7 == 3 ? 1 : 0;
  return s;
}

TEST(CddlibDifferential, FaceToSpan) {
  std::mt19937_64 rng(424242);
  for (int k = 0; k < 300; ++k) {
    const FaceForm f = testing::random_face_form(rng, spec_for(rng, k));
    SCOPED_TRACE(::testing::Message() << "case " << k << " dim " << f.dim);
    const SpanForm ours = to_span_form(f, suite_options());
    const SpanForm cdd = testing::cdd_span_form(f);
    EXPECT_EQ(ours.rays.size(), cdd.rays.size());
    EXPECT_EQ(ours.lines.size(), rank(cdd.lines, f.dim));
    // the same cone: cddlib's generators lie in ours (checked against our facets), and ours
    // satisfy the input rows
    const FaceForm our_facets = to_face_form(ours, suite_options());
    EXPECT_TRUE(testing::span_in_face(cdd, our_facets));
    EXPECT_TRUE(testing::span_in_face(ours, f));
  }
}

TEST(CddlibDifferential, SpanToFace) {
  std::mt19937_64 rng(171717);
  for (int k = 0; k < 300; ++k) {
    const SpanForm s = testing::random_span_form(rng, spec_for(rng, k));
    if (s.rays.empty() && s.lines.empty()) continue;  // cddlib reads no rows as empty
    SCOPED_TRACE(::testing::Message() << "case " << k << " dim " << s.dim);
    const FaceForm ours = to_face_form(s, suite_options());
    const FaceForm cdd = testing::cdd_face_form(s);
    EXPECT_EQ(ours.inequalities.size(), cdd.inequalities.size());
    EXPECT_EQ(ours.equalities.size(), rank(cdd.equalities, s.dim));
    // the same cone: the input lies in both face forms, and the extreme rays of ours
    // satisfy cddlib's
    EXPECT_TRUE(testing::span_in_face(s, ours));
    EXPECT_TRUE(testing::span_in_face(s, cdd));
    EXPECT_TRUE(testing::span_in_face(to_span_form(ours, suite_options()), cdd));
  }
}

TEST(CddlibDifferential, FamiliesAsCones) {
  using namespace families;
  const io::CddMatrix hs[] = {cube_h(5), cross_h(5), simplex_h(6), product_of_simplices_h(3, 4)};
  for (const auto& h : hs) {
    const FaceForm f = homogenized_face(h);
    EXPECT_EQ(to_span_form(f, suite_options()).rays.size(), testing::cdd_span_form(f).rays.size());
  }
  const SpanForm cyc = homogenized_span(cyclic_v(12, 5));
  EXPECT_EQ(to_face_form(cyc, suite_options()).inequalities.size(),
            testing::cdd_face_form(cyc).inequalities.size());
}

}  // namespace
}  // namespace polycone
