// Numerical stress: inputs that break floating-point cone codes.
//
// The promise: the exact conversion is always right (checked against cddlib's GMP mode, a
// test-only oracle, and by invariances that must hold exactly), and the float path
// (`--float`, to_*_verified_float) returns the exact answer every time: certified when
// its double-precision answer checks out, else recomputed, with the reason
// (FloatVerification::failure). How often it declines on the seeded stress set is printed
// and recorded as a test property (README "Reliability").
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <string>

#include "polycone/cone/conversion.hpp"
#include "polycone/cone/float_verification.hpp"
#include "polycone/io/cdd_cone.hpp"
#include "polycone/io/cdd_file.hpp"
#include "support/cdd_oracle.hpp"

namespace polycone {
namespace {

io::CddMatrix cdd(const std::string& text) {
  std::istringstream in(text);
  return io::read_cdd(in, "stress");
}

void expect_same(const SpanForm& a, const SpanForm& b, const std::string& what) {
  EXPECT_EQ(a.rays, b.rays) << what;
  EXPECT_EQ(a.lines, b.lines) << what;
}
void expect_same(const FaceForm& a, const FaceForm& b, const std::string& what) {
  EXPECT_EQ(a.inequalities, b.inequalities) << what;
  EXPECT_EQ(a.equalities, b.equalities) << what;
}

// cddlib's answer, made canonical by our own minimal-form code (the oracle's rays are in
// its own order and scaling; converting them back and forth fixes both).
SpanForm oracle_span(const FaceForm& f) {
  const SpanForm raw = testing::cdd_span_form(f);
  return to_span_form(to_face_form(raw));
}
FaceForm oracle_face(const SpanForm& s) {
  const FaceForm raw = testing::cdd_face_form(s);
  return to_face_form(to_span_form(raw));
}

// Every exact answer agrees with cddlib's GMP mode, counts included, and the verified
// float path returns it (certified or not).
void check_face_to_span(const FaceForm& f, const std::string& what, int* declined = nullptr) {
  const SpanForm exact = to_span_form(f);
  const SpanForm oracle = testing::cdd_span_form(f);
  EXPECT_EQ(exact.rays.size(), oracle.rays.size()) << what << ": rays, against cddlib GMP";
  EXPECT_EQ(exact.lines.size(), oracle.lines.size()) << what << ": lines, against cddlib GMP";
  expect_same(exact, oracle_span(f), what + ": against cddlib GMP");
  FloatVerification report;
  const SpanForm verified = to_span_form_verified_float(f, FloatOptions{}, {}, &report);
  expect_same(verified, exact, what + ": the verified float path");
  EXPECT_EQ(report.certified, report.failure.empty()) << what;
  if (declined != nullptr && !report.certified) ++*declined;
}
void check_span_to_face(const SpanForm& s, const std::string& what, int* declined = nullptr) {
  const FaceForm exact = to_face_form(s);
  const FaceForm oracle = testing::cdd_face_form(s);
  EXPECT_EQ(exact.inequalities.size(), oracle.inequalities.size()) << what << ": facets";
  expect_same(exact, oracle_face(s), what + ": against cddlib GMP");
  FloatVerification report;
  const FaceForm verified = to_face_form_verified_float(s, FloatOptions{}, {}, &report);
  expect_same(verified, exact, what + ": the verified float path");
  if (declined != nullptr && !report.certified) ++*declined;
}

// Scaling a row by a positive number never changes the cone: exactly the same answer.
FaceForm scaled(const FaceForm& f, const Integer& k) {
  FaceForm g = f;
  for (auto& row : g.inequalities)
    for (auto& x : row) x *= k;
  return g;
}

// cddlib issue 44 ("Wrong result without throwing any error on a well conditioned facet
// enumeration problem"): four generators of a pointed cone in R^3, in general position,
// for which cddlib's float mode reports two facets. A cone spanned by four rays of which
// none is in the cone of the others has four facets.
TEST(CddlibFloatFailures, Issue44FourGeneratorsGiveFourFacets) {
  const SpanForm s =
      io::span_form_of(cdd("V-representation\nbegin\n4 4 real\n0 0.5 1 -0.4561\n0 -0.5 1 -0.51431\n"
                           "0 0.47213 0.94423 0.48569\n0 -0.47213 0.94423 0.43067\nend\n"));
  const FaceForm exact = to_face_form(s);
  EXPECT_EQ(exact.inequalities.size(), 4u);
  EXPECT_TRUE(exact.equalities.empty());
  EXPECT_EQ(to_span_form(exact).rays.size(), 4u) << "every generator is extreme";
  check_span_to_face(s, "cddlib issue 44");
}

// cddlib issue 67 ("Missing Vertices in V-Rep conversion"): a polygon with nearly equal
// coefficients (0.058287363499403 and -0.0582873672246933), where cddlib's float mode
// reports 3 of the vertices; the reporter counts 5 in a plot.
TEST(CddlibFloatFailures, Issue67NearlyEqualCoefficients) {
  const FaceForm f =
      io::face_form_of(cdd("H-representation\nbegin\n6 3 real\n"
                           "-0.5367662906646729 0.9292178750038147 0.36953237652778625\n"
                           "0.39611172676086426 0.058287363499403 -0.9982998371124268\n"
                           "-0.17240175604820251 -0.0582873672246933 0.9982998371124268\n"
                           "-0.45 1. 0.\n0.45 -0. -1.\n-0.35 0. 1.\nend\n"));
  const SpanForm exact = to_span_form(f);
  std::size_t points = 0;  // the homogenizing coordinate is first: t > 0 is a vertex
  for (const Vector& r : exact.rays) points += r[0] > 0;
  EXPECT_EQ(points, 5u);
  check_face_to_span(f, "cddlib issue 67");
}

// cddlib issue 34 / CDDLib.jl issue 47 ("Numerically inconsistent"): ten points in R^3,
// two of them not vertices.
TEST(CddlibFloatFailures, Issue34NumericallyInconsistent) {
  const SpanForm s =
      io::span_form_of(cdd("V-representation\nbegin\n10 4 real\n"
                           "1 -8.02 -2.955 -2.412\n1 -7.942 -2.622 -2.362\n1 -7.956 -1.271 -2.403\n"
                           "1 -7.878 -0.937 -2.353\n1 -7.763 1.284 -2.392\n1 -7.685 1.617 -2.342\n"
                           "1 -7.699 2.968 -2.383\n1 -7.621 3.301 -2.333\n1 -6.495 3.278 -1.779\n"
                           "1 0.773 3.13 -2.645\nend\n"));
  check_span_to_face(s, "cddlib issue 34");
  const FaceForm facets = to_face_form(s);
  const SpanForm back = to_span_form(facets);
  EXPECT_EQ(back.rays.size(), testing::cdd_span_form(testing::cdd_face_form(s)).rays.size());
}

// The octahedron: every vertex lies on four facets (as degenerate as a polytope gets in
// R^3). Its facets perturbed by multiples of 1e-12: cddlib GMP and we must agree.
FaceForm octahedron_facets(std::mt19937_64* rng, int exponent) {
  // rows (1, s1, s2, s3) . (-t, x) <= 0 scaled: 10^e * (1 - s.x) >= 0, perturbed by +-1
  FaceForm f{4, {}, {}};
  const Integer unit = [&] {
    Integer p = 1;
    for (int i = 0; i < exponent; ++i) p *= 10;
    return p;
  }();
  std::uniform_int_distribution<int> noise(-3, 3);
  for (int mask = 0; mask < 8; ++mask) {
    Vector row{-unit};
    for (int k = 0; k < 3; ++k) row.push_back(((mask >> k) & 1 ? 1 : -1) * unit);
    if (rng != nullptr)
      for (auto& x : row) x += noise(*rng);
    f.inequalities.push_back(row);
  }
  f.inequalities.push_back(Vector{-1, 0, 0, 0});  // t >= 0
  return f;
}

TEST(NumericalStress, PerturbedOctahedronAt1eMinus12) {
  const SpanForm plain = to_span_form(octahedron_facets(nullptr, 12));
  std::size_t vertices = 0;
  for (const Vector& r : plain.rays) vertices += r[0] != 0;
  EXPECT_EQ(vertices, 6u) << "the octahedron has 6 vertices";
  std::mt19937_64 rng(12);
  for (int trial = 0; trial < 10; ++trial) {
    check_face_to_span(octahedron_facets(&rng, 12),
                       "perturbed octahedron " + std::to_string(trial));
  }
}

TEST(NumericalStress, NearParallelRows) {
  // the cone x3 >= |x1|, x3 >= |x2| with each facet doubled by a near-parallel copy, tilted
  // by 1e-12, 1e-13 .. 1e-15 (as exact integers: rows scaled by 10^15)
  for (int e = 12; e <= 15; ++e) {
    Integer scale = 1, tilt = 1;
    for (int i = 0; i < 15; ++i) scale *= 10;
    for (int i = 0; i < 15 - e; ++i) tilt *= 10;
    FaceForm f{3, {}, {}};
    for (int s1 : {-1, 1}) {
      f.inequalities.push_back(Vector{s1 * scale, 0, -scale});
      f.inequalities.push_back(Vector{s1 * scale, tilt, -scale});
      f.inequalities.push_back(Vector{0, s1 * scale, -scale});
      f.inequalities.push_back(Vector{-tilt, s1 * scale, -scale});
    }
    check_face_to_span(f, "near-parallel rows at 1e-" + std::to_string(e));
  }
}

TEST(NumericalStress, HugeAndTinyMagnitudesAreTheSameCone) {
  // rows scaled by 10^300, or read from a cdd file as decimals times 1e-300: the same cone,
  // hence the same canonical answer
  std::mt19937_64 rng(300);
  Integer e300 = 1;
  for (int i = 0; i < 300; ++i) e300 *= 10;
  for (int trial = 0; trial < 5; ++trial) {
    const FaceForm f = octahedron_facets(&rng, 2);
    const SpanForm base = to_span_form(f);
    expect_same(to_span_form(scaled(f, e300)), base, "rows times 1e300");
    std::ostringstream ine;  // H row "0 c" is the face vector -c
    ine << "H-representation\nbegin\n" << f.inequalities.size() << " 5 real\n";
    for (const Vector& row : f.inequalities) {
      ine << 0;
      for (const Integer& x : row) ine << " " << Integer(-x) << "e-300";
      ine << "\n";
    }
    ine << "end\n";
    const FaceForm tiny = io::face_form_of(cdd(ine.str()));
    ASSERT_EQ(tiny.dim, 4u);
    expect_same(to_span_form(tiny), base, "rows times 1e-300, read from a cdd file");
  }
}

TEST(NumericalStress, SixtyDigitIntegers) {
  std::mt19937_64 rng(60);
  std::uniform_int_distribution<int> digit(0, 9);
  auto big = [&] {
    std::string s = std::to_string(1 + digit(rng) % 9);
    for (int i = 1; i < 60; ++i) s += static_cast<char>('0' + digit(rng));
    return Integer(rng() % 2 ? s : "-" + s);
  };
  for (int trial = 0; trial < 6; ++trial) {
    FaceForm f{4, {}, {}};
    for (int i = 0; i < 7; ++i) f.inequalities.push_back(Vector{big(), big(), big(), big()});
    check_face_to_span(f, "60-digit rows, trial " + std::to_string(trial));
    SpanForm s{4, f.inequalities, {}};
    check_span_to_face(s, "60-digit generators, trial " + std::to_string(trial));
  }
}

// The seeded stress set: the octahedron (every vertex on four facets) with its facets
// perturbed by +-3 units of 10^-e, e = 2 .. 15, and its perturbed vertices converted back.
// The verified float path always returns the exact answer (check_* above); here we count,
// per magnitude, how often it declines, and how often double precision alone (what a float
// tool such as cddlib's float mode prints) has the wrong number of rays. Recorded as test
// properties; README "Reliability" quotes them.
std::size_t float_ray_count(const FaceForm& f) {
  FloatFaceForm ff{f.dim, {}, {}};
  for (const Vector& row : f.inequalities) {
    std::vector<double> r;
    for (const Integer& x : row) r.push_back(x.get_d());
    ff.inequalities.push_back(r);
  }
  return to_span_form_float(ff).rays.size();
}

TEST(NumericalStress, HowOftenFloatDeclines) {
  std::mt19937_64 rng(2026);
  int declined = 0, total = 0, float_wrong = 0;
  std::ostringstream table;
  for (int e : {2, 3, 4, 6, 9, 12, 15}) {
    int d = 0, w = 0;
    for (int trial = 0; trial < 10; ++trial) {
      const FaceForm f = octahedron_facets(&rng, e);
      check_face_to_span(f, "stress 1e-" + std::to_string(e), &d);
      w += float_ray_count(f) != to_span_form(f).rays.size();
      SpanForm s{4, to_span_form(f).rays, {}};
      for (auto& r : s.rays)  // the vertices perturbed too, then back to facets
        for (std::size_t k = 1; k < r.size(); ++k)
          r[k] = r[k] * 1000 + static_cast<int>(rng() % 3) - 1;
      check_span_to_face(s, "stress vertices 1e-" + std::to_string(e), &d);
      total += 2;
    }
    declined += d;
    float_wrong += w;
    table << "[ stress ] 1e-" << e << ": float declined " << d << " of 20, double precision "
          << "alone had the wrong ray count on " << w << " of 10 facet inputs\n";
  }
  std::cout << table.str() << "[ stress ] in all: the verified float path declined " << declined
            << " of " << total << " conversions and returned the exact answer every time; "
            << "double precision alone was wrong on " << float_wrong << " of " << total / 2 << "\n";
  ::testing::Test::RecordProperty("float_declined", declined);
  ::testing::Test::RecordProperty("float_conversions", total);
  ::testing::Test::RecordProperty("float_alone_wrong", float_wrong);
}

}  // namespace
}  // namespace polycone
