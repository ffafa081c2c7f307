// The double description over threads (ConversionOptions::threads, issue 32 item 2): the
// large steps' products, pair searches (packed, whole and subsets), adjacency tests, column
// index and new rays run on the persistent pool. Every count gives the same bytes as one
// thread, the answers are the closed forms', the stats say the loops ran over threads (so
// that a test cannot pass by staying on one), and the ray limit is met as on one thread. Labelled
// "threads": the ThreadSanitizer preset runs it.
#include <gtest/gtest.h>

#include <string>

#include "polycone/cone/conversion.hpp"
#include "polycone/core/errors.hpp"
#include "support/families.hpp"

namespace polycone {
namespace {

using families::cyclic_facets;
using families::cyclic_v;
using families::homogenized_span;

// (the grain of the split loops as it was before the default rose to 1e5, so that these
// small conversions still split: the split code is what the tests check)
ConversionOptions dd_options(unsigned threads, bool gmp_only = false) {
  ConversionOptions o;
  o.method = ConversionMethod::double_description;
  o.threads = threads;
  o.gmp_only = gmp_only;
  o.parallel_grain = 2e4;
  return o;
}

// C(n, d) to its facets and back, on 1, 2 and 3 threads: the facets' count by the Upper
// Bound Theorem, the n vertices back, the same bytes on every count, and loops over threads
// in both directions whenever there are several.
void expect_cyclic_round_trip(std::size_t n, std::size_t d, bool gmp_only) {
  SCOPED_TRACE(::testing::Message() << "C(" << n << ", " << d << ") gmp " << gmp_only);
  const SpanForm cyc = homogenized_span(cyclic_v(n, d));
  ConversionStats st1, back1;
  const FaceForm facets = to_face_form(cyc, dd_options(1, gmp_only), &st1);
  ASSERT_EQ(Integer(static_cast<long>(facets.inequalities.size())), cyclic_facets(n, d));
  const SpanForm vertices = to_span_form(facets, dd_options(1, gmp_only), &back1);
  ASSERT_EQ(vertices.rays.size(), n);
  EXPECT_EQ(st1.parallel_loops, 0u);
  EXPECT_EQ(back1.parallel_loops, 0u);
  for (unsigned t : {2u, 3u}) {
    ConversionStats st, back;
    const FaceForm f = to_face_form(cyc, dd_options(t, gmp_only), &st);
    EXPECT_EQ(f.inequalities, facets.inequalities) << t;
    EXPECT_EQ(f.equalities, facets.equalities) << t;
    const SpanForm v = to_span_form(facets, dd_options(t, gmp_only), &back);
    EXPECT_EQ(v.rays, vertices.rays) << t;
    EXPECT_EQ(v.lines, vertices.lines) << t;
    EXPECT_GT(st.parallel_loops, 0u) << t;
    EXPECT_GT(back.parallel_loops, 0u) << t;
    EXPECT_EQ(st.arithmetic, st1.arithmetic);
  }
}

TEST(ConversionOverThreads, CyclicPolytopesInMachineIntegers) {
  // span -> face: 20 rows (one word of zero set: the subsets search and the plain scan),
  // thousands of intermediate rays; face -> span: 504 rows (packed zero sets)
  expect_cyclic_round_trip(20, 6, false);
}

TEST(ConversionOverThreads, CyclicPolytopesInGmp) {
  // the products and new rays of GMP numbers over threads (the grain given: see below)
  expect_cyclic_round_trip(20, 6, true);
}

TEST(ConversionOverThreads, TheGmpTierStaysOnOneThreadUnlessTheGrainIsGiven) {
  // With the default grain the GMP tier's loops run on one thread (split, they took as
  // long as on one: bench/RESULTS.md section 27); with the grain given they split. The same
  // bytes either way. C(20, 6), with the default's value given: its GMP steps pass it.
  const SpanForm cyc = homogenized_span(cyclic_v(20, 6));
  ConversionOptions defaults;
  defaults.method = ConversionMethod::double_description;
  defaults.gmp_only = true;
  defaults.threads = 2;
  ConversionOptions given = defaults;
  given.parallel_grain = 1e5;  // the default's value
  ConversionStats st, split;
  const FaceForm f = to_face_form(cyc, defaults, &st);
  const FaceForm g = to_face_form(cyc, given, &split);
  EXPECT_EQ(st.arithmetic, ArithmeticUsed::gmp);
  EXPECT_EQ(st.parallel_loops, 0u);
  EXPECT_GT(split.parallel_loops, 0u);
  EXPECT_EQ(f.inequalities, g.inequalities);
  EXPECT_EQ(f.equalities, g.equalities);
}

TEST(ConversionOverThreads, CyclicPolytopesWithFewRowsAndManyRays) {
  // C(40, 4): 40 rows one way (one word of zero set, so the column index is split by ranges
  // of rows within the word), 740 facets the other; in 64 bits and in GMP, whose new rays are
  // split from about 20 pairs a step
  expect_cyclic_round_trip(40, 4, false);
  expect_cyclic_round_trip(40, 4, true);
}

std::string limit_message(const FaceForm& f, unsigned threads, std::size_t max_rays) {
  ConversionOptions o = dd_options(threads);
  o.max_rays = max_rays;
  try {
    to_span_form(f, o);
  } catch (const LimitError& e) {
    return e.what();
  }
  return "no limit";
}

TEST(ConversionOverThreads, TheRayLimitIsMetAsOnOneThread) {
  // the facets of C(20, 6) back to its vertices: the intermediate cones pass 400 rays; the
  // error names the same ray count and row on every thread count
  const FaceForm facets = to_face_form(homogenized_span(cyclic_v(20, 6)), dd_options(1));
  ConversionOptions o = dd_options(1);
  ConversionStats st;
  to_span_form(facets, o, &st);
  ASSERT_GT(st.max_intermediate_rays, 400u);
  for (std::size_t max_rays : {150u, 400u}) {
    const std::string one = limit_message(facets, 1, max_rays);
    ASSERT_NE(one, "no limit");
    ASSERT_NE(one.find(std::to_string(max_rays)), std::string::npos) << one;
    for (unsigned t : {2u, 3u}) EXPECT_EQ(limit_message(facets, t, max_rays), one) << t;
  }
}

}  // namespace
}  // namespace polycone
