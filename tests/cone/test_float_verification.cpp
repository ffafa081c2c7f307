// The double-precision conversion checked exactly (float_verification.hpp): what it returns
// is always the exact conversion's answer; it is the double path's answer only when that
// was certified. The oracle is the exact conversion, itself tested against cddlib.
#include <gtest/gtest.h>

#include <random>

#include "polycone/cone/conversion.hpp"
#include "polycone/cone/float_verification.hpp"
#include "polycone/core/errors.hpp"
#include "support/families.hpp"
#include "support/random_cones.hpp"

namespace polycone {
namespace {

using testing::RandomConeSpec;

FloatSpanForm float_answer(const FaceForm& f) {
  auto to_double = [](const Matrix& m) {
    std::vector<std::vector<double>> out;
    for (const auto& r : m) {
      out.emplace_back();
      for (const auto& x : r) out.back().push_back(x.get_d());
    }
    return out;
  };
  return to_span_form_float(
      FloatFaceForm{f.dim, to_double(f.inequalities), to_double(f.equalities)});
}

TEST(FloatVerification, CyclicPolytopeIsRecomputedExactly) {
  // C(30, 6) has 3250 facets; the double path finds 1282 and says nothing
  const SpanForm cyclic = families::homogenized_span(families::cyclic_v(30, 6));
  FloatSpanForm as_double{cyclic.dim, {}, {}};
  for (const auto& r : cyclic.rays) {
    as_double.rays.emplace_back();
    for (const auto& x : r) as_double.rays.back().push_back(x.get_d());
  }
  EXPECT_NE(to_face_form_float(as_double).inequalities.size(), 3250u);
  FloatVerification report;
  const FaceForm f = to_face_form_verified_float(cyclic, {}, {}, &report);
  EXPECT_FALSE(report.certified);
  EXPECT_FALSE(report.failure.empty());
  EXPECT_EQ(report.failure.find('\n'), std::string::npos);
  const FaceForm exact = to_face_form(cyclic);
  EXPECT_EQ(exact.inequalities.size(), 3250u);
  EXPECT_EQ(f.inequalities, exact.inequalities);
  EXPECT_EQ(f.equalities, exact.equalities);
}

TEST(FloatVerification, SimpleConesAreCertified) {
  // simple vertices (cube, a simplex, a product of simplices) and simplicial facets
  // (cross-polytope, a small cyclic polytope): certified, and the same as the exact answer
  using namespace families;
  for (const io::CddMatrix& h : {cube_h(5), simplex_h(6), product_of_simplices_h(3, 4)}) {
    const FaceForm f = homogenized_face(h);
    FloatVerification report;
    const SpanForm s = to_span_form_verified_float(f, {}, {}, &report);
    EXPECT_TRUE(report.certified) << report.failure;
    EXPECT_EQ(report.failure, "");
    const SpanForm exact = to_span_form(f);
    EXPECT_EQ(s.rays, exact.rays);
    EXPECT_EQ(s.lines, exact.lines);
  }
  for (const io::CddMatrix& v : {cross_v(5), cyclic_v(10, 4)}) {
    const SpanForm s = homogenized_span(v);
    FloatVerification report;
    const FaceForm f = to_face_form_verified_float(s, {}, {}, &report);
    EXPECT_TRUE(report.certified) << report.failure;
    const FaceForm exact = to_face_form(s);
    EXPECT_EQ(f.inequalities, exact.inequalities);
    EXPECT_EQ(f.equalities, exact.equalities);
  }
}

TEST(FloatVerification, CertifiedModuloTheLinealitySpace) {
  // a simplicial cone in 3 of 7 dimensions plus an equality: 3 extreme rays modulo a
  // lineality space of dimension 3
  const FaceForm f{7,
                   {{1, 0, 2, 0, 0, 1, 0}, {0, -1, 1, 0, 3, 0, 0}, {-2, 1, 0, 1, 0, 0, 0}},
                   {{0, 0, 0, 1, 1, 1, 1}}};
  FloatVerification report;
  const SpanForm s = to_span_form_verified_float(f, {}, {}, &report);
  EXPECT_TRUE(report.certified) << report.failure;
  const SpanForm exact = to_span_form(f);
  EXPECT_EQ(exact.lines.size(), 3u);
  EXPECT_EQ(s.rays, exact.rays);
  EXPECT_EQ(s.lines, exact.lines);
}

TEST(FloatVerification, WrongAnswersAreNotCertified) {
  const FaceForm cube = families::homogenized_face(families::cube_h(3));
  const FloatSpanForm good = float_answer(cube);
  ASSERT_EQ(good.rays.size(), 8u);
  FloatVerification report;
  ASSERT_TRUE(verify_float_span_form(cube, good, 1e-9, &report)) << report.failure;
  EXPECT_EQ(verify_float_span_form(cube, good)->rays, to_span_form(cube).rays);
  // a vertex missing: every ray is sound, but an edge leads outside the answer
  FloatSpanForm missing = good;
  missing.rays.pop_back();
  EXPECT_FALSE(verify_float_span_form(cube, missing, 1e-9, &report));
  EXPECT_NE(report.failure.find("incomplete"), std::string::npos) << report.failure;
  // a ray moved off its vertex: its tight rows no longer have the rank of an extreme ray
  FloatSpanForm moved = good;
  moved.rays[0][1] += 0.25;
  EXPECT_FALSE(verify_float_span_form(cube, moved, 1e-9, &report));
  EXPECT_FALSE(report.failure.empty());
  // a line that is not there
  FloatSpanForm with_line = good;
  with_line.lines.push_back({0, 1, 0, 0});
  EXPECT_FALSE(verify_float_span_form(cube, with_line, 1e-9, &report));
  EXPECT_NE(report.failure.find("lineality"), std::string::npos) << report.failure;
  // no ray at all
  EXPECT_FALSE(verify_float_span_form(cube, FloatSpanForm{4, {}, {}}, 1e-9, &report));
  // a duplicate is the same extreme ray: still certified, once
  FloatSpanForm twice = good;
  twice.rays.push_back(good.rays[3]);
  const auto s = verify_float_span_form(cube, twice, 1e-9, &report);
  ASSERT_TRUE(s) << report.failure;
  EXPECT_EQ(s->rays.size(), 8u);
  // a vector of the wrong length is the caller's mistake
  FloatSpanForm short_ray = good;
  short_ray.rays[0].pop_back();
  EXPECT_THROW(verify_float_span_form(cube, short_ray), InputError);
}

TEST(FloatVerification, DegenerateRaysAreNotCertified) {
  // the cone over a square: its 4 rays are simple (2 tight rows in R^3): certified
  const FaceForm square{3, {{1, 0, -1}, {-1, 0, -1}, {0, 1, -1}, {0, -1, -1}}, {}};
  FloatVerification report;
  const SpanForm s = to_span_form_verified_float(square, {}, {}, &report);
  EXPECT_TRUE(report.certified) << report.failure;
  EXPECT_EQ(s.rays, to_span_form(square).rays);
  // the cone over a square pyramid in R^4: its base facet holds 4 vertices (a simple facet
  // 3), so it is not certified, and the exact answer is returned
  const SpanForm pyramid{
      4, {{1, 1, 0, 1}, {1, -1, 0, 1}, {-1, 1, 0, 1}, {-1, -1, 0, 1}, {0, 0, 1, 1}}, {}};
  const FaceForm f = to_face_form_verified_float(pyramid, {}, {}, &report);
  EXPECT_FALSE(report.certified);
  EXPECT_NE(report.failure.find("degenerate"), std::string::npos) << report.failure;
  const FaceForm exact = to_face_form(pyramid);
  EXPECT_EQ(exact.inequalities.size(), 5u);
  EXPECT_EQ(f.inequalities, exact.inequalities);
}

TEST(FloatVerification, NoRayIsCertifiedByGordansCertificate) {
  // {0} (the rows positively span R^3), and a cone that is its lineality space (a and -a):
  // the double path finds no ray, and an exact LP certifies it
  const FaceForm zero{3, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, -1, -1}}, {}};
  const FaceForm plane{3, {{1, 2, 3}, {-1, -2, -3}}, {}};
  for (const FaceForm& f : {zero, plane}) {
    FloatVerification report;
    const SpanForm s = to_span_form_verified_float(f, {}, {}, &report);
    EXPECT_TRUE(report.certified) << report.failure;
    const SpanForm exact = to_span_form(f);
    EXPECT_TRUE(exact.rays.empty());
    EXPECT_EQ(s.rays, exact.rays);
    EXPECT_EQ(s.lines, exact.lines);
  }
  // and its polar: the whole space has no facet
  FloatVerification report;
  const FaceForm whole =
      to_face_form_verified_float(SpanForm{3, zero.inequalities, {}}, {}, {}, &report);
  EXPECT_TRUE(report.certified) << report.failure;
  EXPECT_TRUE(whole.inequalities.empty() && whole.equalities.empty());
}

TEST(FloatVerification, SeededRandomConesAlwaysGiveTheExactAnswer) {
  // degenerate, lower-dimensional and non-pointed cones, with equalities and large
  // entries: whatever the double path does, the answer is the exact one
  std::mt19937_64 rng(5150);
  int certified = 0, declined = 0;
  for (int k = 0; k < 400; ++k) {
    RandomConeSpec spec;
    spec.dim = 2 + static_cast<std::size_t>(k % 8);
    spec.rows = 1 + rng() % (3 * spec.dim);
    spec.max_abs = k % 9 == 4 ? 1000000 : 1 + static_cast<int>(rng() % 6);
    spec.degenerate = k % 5 == 0;
    spec.in_subspace = k % 7 == 1;
    spec.equalities = k % 6 == 2 ? 1 : 0;
    SCOPED_TRACE(::testing::Message() << "case " << k << " dim " << spec.dim);
    FloatVerification report;
    if (k % 2 == 0) {
      const FaceForm f = testing::random_face_form(rng, spec);
      const SpanForm s = to_span_form_verified_float(f, {}, {}, &report);
      const SpanForm exact = to_span_form(f);
      ASSERT_EQ(s.rays, exact.rays);
      ASSERT_EQ(s.lines, exact.lines);
    } else {
      const SpanForm s = testing::random_span_form(rng, spec);
      const FaceForm f = to_face_form_verified_float(s, {}, {}, &report);
      const FaceForm exact = to_face_form(s);
      ASSERT_EQ(f.inequalities, exact.inequalities);
      ASSERT_EQ(f.equalities, exact.equalities);
    }
    ASSERT_EQ(report.certified, report.failure.empty()) << report.failure;
    (report.certified ? certified : declined) += 1;
  }
  // both outcomes occur: random cones in general position are simple, degenerate ones not
  EXPECT_GT(certified, 200);
  EXPECT_GT(declined, 20);
}

}  // namespace
}  // namespace polycone
