// The answer's size checks (FORMATS.md section 6, src/cone/conversion.cpp and
// reverse_search.hpp): a conversion whose answer cannot fit in max_rays stops at once with a
// LimitError saying how large the answer is and naming --max-rays, and a conversion whose
// answer fits is never stopped: its answer is cddlib's, to the ray, at max_rays = its size.
//  - The product bound, certain: a cone that is a product of cones sharing one coordinate
//    has at least the product of their answers' sizes (the cube in R^199: 2^199 vertices).
//  - Reverse search's estimate: random probes of its tree (Knuth's estimator), checked
//    here for unbiasedness against known counts.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <numeric>
#include <random>
#include <string>

#include "cone/exact_rows.hpp"
#include "cone/reverse_search.hpp"
#include "polycone/cone/conversion.hpp"
#include "polycone/core/errors.hpp"
#include "support/cdd_oracle.hpp"
#include "support/families.hpp"

namespace polycone {
namespace {

using families::homogenized_face;
using families::homogenized_span;

const ConversionMethod kMethods[] = {ConversionMethod::automatic,
                                     ConversionMethod::double_description,
                                     ConversionMethod::reverse_search};

std::string method_name(ConversionMethod m) {
  return m == ConversionMethod::automatic            ? "auto"
         : m == ConversionMethod::double_description ? "dd"
                                                     : "rs";
}

// The product of k triangles conv{0, e_1, e_2} in R^2k: 3k facets, 3^k vertices.
io::CddMatrix triangles_h(std::size_t k) {
  io::CddMatrix m = families::matrix(io::Representation::H, 2 * k + 1);
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t c : {2 * i + 1, 2 * i + 2}) {
      std::vector<Rational> r(2 * k + 1, Rational(0));
      r[c] = 1;
      m.rows.push_back(r);
    }
    std::vector<Rational> r(2 * k + 1, Rational(0));
    r[0] = 1;
    r[2 * i + 1] = r[2 * i + 2] = -1;
    m.rows.push_back(r);
  }
  return m;
}

// cddlib's rays, primitive and sorted: our canonical form of a pointed cone's span form.
Matrix cdd_rays(const FaceForm& f) {
  Matrix rays = testing::cdd_span_form(f).rays;
  for (Vector& r : rays) make_primitive(r);
  std::sort(rays.begin(), rays.end());
  return rays;
}
Matrix cdd_facets(const SpanForm& s) {
  Matrix rows = testing::cdd_face_form(s).inequalities;
  for (Vector& r : rows) make_primitive(r);
  std::sort(rows.begin(), rows.end());
  return rows;
}

// The LimitError's message of a conversion that must stop, and the seconds it took.
template <class F>
std::string limit_message(F&& convert, double* seconds) {
  const auto start = std::chrono::steady_clock::now();
  std::string what;
  try {
    convert();
    ADD_FAILURE() << "no LimitError";
  } catch (const LimitError& e) {
    what = e.what();
  }
  *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return what;
}

TEST(SizeChecks, BlowUpFamiliesStopAtOnceWithACertainBound) {
  // 2^199 = 803469022129495137770981046170581301261101496891396417650688
  const FaceForm cube = homogenized_face(families::cube_h(199));
  const SpanForm cross = homogenized_span(families::cross_v(199));
  const FaceForm triangles = homogenized_face(triangles_h(13));  // 3^13 = 1594323
  const FaceForm simplices = homogenized_face(families::product_of_simplices_h(40, 40));
  for (ConversionMethod m : kMethods) {
    SCOPED_TRACE(method_name(m));
    ConversionOptions options;  // the default max_rays, 10^6
    options.method = m;
    double seconds = 0;
    std::string what = limit_message([&] { to_span_form(cube, options); }, &seconds);
    EXPECT_NE(what.find("at least 8.03e59 extreme rays, more than 1000000"), std::string::npos)
        << what;
    EXPECT_NE(what.find("product of 199 cones"), std::string::npos) << what;
    EXPECT_NE(what.find("(max_rays)"), std::string::npos) << what;  // the key, spelt the C++ way
    EXPECT_LT(seconds, 20.0) << "the cube in R^199";
    what = limit_message([&] { to_face_form(cross, options); }, &seconds);
    EXPECT_NE(what.find("at least 8.03e59 facets"), std::string::npos) << what;
    EXPECT_LT(seconds, 20.0) << "the cross-polytope in R^199";
    what = limit_message([&] { to_span_form(triangles, options); }, &seconds);
    EXPECT_NE(what.find("at least 1594323 extreme rays"), std::string::npos) << what;
    EXPECT_LT(seconds, 20.0) << "13 triangles";
    // Delta_40 x Delta_40: 41^2 = 1681 vertices
    options.max_rays = 1680;
    what = limit_message([&] { to_span_form(simplices, options); }, &seconds);
    EXPECT_NE(what.find("at least 1681 extreme rays, more than 1680"), std::string::npos) << what;
  }
}

TEST(SizeChecks, AnswersOfExactlyTheLimitConvertAsCddlibs) {
  const FaceForm cube = homogenized_face(families::cube_h(10));
  const SpanForm cross = homogenized_span(families::cross_v(10));
  const FaceForm triangles = homogenized_face(triangles_h(6));                          // 729
  const FaceForm simplices = homogenized_face(families::product_of_simplices_h(7, 9));  // 80
  const Matrix cube_rays = cdd_rays(cube), triangle_rays = cdd_rays(triangles);
  const Matrix simplex_rays = cdd_rays(simplices), cross_facets = cdd_facets(cross);
  ASSERT_EQ(cube_rays.size(), 1024u);
  ASSERT_EQ(triangle_rays.size(), 729u);
  ASSERT_EQ(simplex_rays.size(), 80u);
  ASSERT_EQ(cross_facets.size(), 1024u);
  for (ConversionMethod m : kMethods) {
    SCOPED_TRACE(method_name(m));
    ConversionOptions options;
    options.method = m;
    options.max_rays = 1024;
    EXPECT_EQ(to_span_form(cube, options).rays, cube_rays);
    EXPECT_EQ(to_face_form(cross, options).inequalities, cross_facets);
    options.max_rays = 729;
    EXPECT_EQ(to_span_form(triangles, options).rays, triangle_rays);
    options.max_rays = 80;
    EXPECT_EQ(to_span_form(simplices, options).rays, simplex_rays);
    // one fewer: stopped by the bound, before any method runs
    double seconds = 0;
    options.max_rays = 1023;
    EXPECT_NE(limit_message([&] { to_span_form(cube, options); }, &seconds)
                  .find("at least 1024 extreme rays, more than 1023"),
              std::string::npos);
    EXPECT_NE(limit_message([&] { to_face_form(cross, options); }, &seconds)
                  .find("at least 1024 facets, more than 1023"),
              std::string::npos);
    options.max_rays = 728;
    EXPECT_NE(limit_message([&] { to_span_form(triangles, options); }, &seconds)
                  .find("at least 729 extreme rays"),
              std::string::npos);
  }
}

// A random cone in R^{1 + k}, the hub t first: 2k + 2 rows -(b, a), b in [0, 3] (b = 0:
// through the apex of the cone over the polyhedron), a in [-3, 3]^k: mostly polytopes, some
// unbounded, some empty at t = 1 or not pointed.
FaceForm random_factor(std::mt19937_64& rng, std::size_t k) {
  FaceForm f{k + 1, {}, {}};
  std::uniform_int_distribution<int> entry(-3, 3), offset(0, 3);
  for (std::size_t i = 0; i < 2 * k + 2; ++i) {
    Vector row(k + 1);
    row[0] = -offset(rng);
    for (std::size_t j = 1; j <= k; ++j) row[j] = entry(rng);
    f.inequalities.push_back(row);
  }
  if (rng() % 5 == 0) {  // an equality through the factor
    Vector row(k + 1);
    for (std::size_t j = 0; j <= k; ++j) row[j] = entry(rng);
    f.equalities.push_back(row);
  }
  return f;
}

// The product of the factors in R^{1 + sum k}, the hub at column `hub`, the factors'
// columns shuffled, plus sometimes the row t >= 0 (on the hub alone) and a zero column.
FaceForm random_product(std::mt19937_64& rng, const std::vector<FaceForm>& factors) {
  std::size_t dim = 1;
  for (const FaceForm& f : factors) dim += f.dim - 1;
  const bool zero_column = rng() % 4 == 0;
  dim += zero_column;
  std::vector<std::size_t> place(dim);
  std::iota(place.begin(), place.end(), std::size_t(0));
  std::shuffle(place.begin() + (rng() % 2 == 0 ? 1 : 0), place.end(), rng);  // place[0]: hub
  FaceForm out{dim, {}, {}};
  std::size_t next = 1;
  for (const FaceForm& f : factors) {
    for (const Matrix* rows : {&f.inequalities, &f.equalities})
      for (const Vector& r : *rows) {
        Vector v(dim, Integer(0));
        v[place[0]] = r[0];
        for (std::size_t j = 1; j < f.dim; ++j) v[place[next + j - 1]] = r[j];
        (rows == &f.inequalities ? out.inequalities : out.equalities).push_back(v);
      }
    next += f.dim - 1;
  }
  if (rng() % 2 == 0) {
    Vector v(dim, Integer(0));
    v[place[0]] = -1;
    out.inequalities.push_back(v);
  }
  std::shuffle(out.inequalities.begin(), out.inequalities.end(), rng);
  return out;
}

TEST(SizeChecks, TheProductBoundNeverStopsAnAnswerThatFits) {
  std::mt19937_64 rng(2612);
  int bound_fired = 0, cases = 0;
  for (int c = 0; c < 150; ++c) {
    std::vector<FaceForm> factors;
    const std::size_t k = 2 + rng() % 3;
    for (std::size_t i = 0; i < k; ++i) factors.push_back(random_factor(rng, 1 + rng() % 3));
    const FaceForm f = random_product(rng, factors);
    SCOPED_TRACE(::testing::Message() << "case " << c << " dim " << f.dim);
    const SpanForm cdd = testing::cdd_span_form(f);
    const std::size_t n = cdd.rays.size();
    if (n < 2) continue;
    ++cases;
    for (ConversionMethod m : kMethods) {
      SCOPED_TRACE(method_name(m));
      ConversionOptions options;
      options.method = m;
      options.max_rays = m == ConversionMethod::double_description ? 1000000 : n;
      const SpanForm ours = to_span_form(f, options);  // at the limit: never stopped
      EXPECT_EQ(ours.rays.size(), n);
      options.max_rays = n - 1;
      try {
        to_span_form(f, options);
        ADD_FAILURE() << "converted " << n << " rays with max_rays " << n - 1;
      } catch (const LimitError& e) {
        bound_fired += std::string(e.what()).find("at least") != std::string::npos;
      }
    }
  }
  EXPECT_GT(cases, 100);
  EXPECT_GT(bound_fired, 30) << "the bound is exact on products of polytopes: it must fire";
}

// The mean of many probes is close to the number of extreme rays (the estimator is
// unbiased); on these small trees 4000 probes bring it within a few percent.
TEST(SizeChecks, TheEstimateIsUnbiased) {
  struct Case {
    FaceForm face;
    std::size_t rays;
  };
  std::vector<Case> cases = {
      {homogenized_face(families::cube_h(6)), 64},
      {homogenized_face(triangles_h(4)), 81},
      {homogenized_face(families::product_of_simplices_h(3, 4)), 20},
  };
  // the polar of the cyclic polytope C(12, 5): its facets, a simple polytope's vertices
  const SpanForm cyclic = homogenized_span(families::cyclic_v(12, 5));
  cases.push_back({FaceForm{cyclic.dim, cyclic.rays, {}},
                   static_cast<std::size_t>(families::cyclic_facets(12, 5).get_ui())});
  for (const Case& c : cases) {
    const detail::RowsRef ref{c.face.dim, c.face.inequalities, c.face.equalities};
    const auto rows = detail::prepare<mpz_class>(ref, RowOrder::lex_min, true);
    ASSERT_EQ(detail::reverse_search<mpz_class>(rows, {1000000}).ray_count(), c.rays);
    const std::vector<double> x = detail::probe_estimates<mpz_class>(rows, 4000);
    const double mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
    EXPECT_NEAR(mean, static_cast<double>(c.rays), 0.08 * static_cast<double>(c.rays))
        << c.rays << " rays";
    // the same probes in 64-bit integers: the same numbers
    EXPECT_EQ(detail::probe_estimates<std::int64_t>(
                  detail::prepare<std::int64_t>(ref, RowOrder::lex_min, true), 50),
              std::vector<double>(x.begin(), x.begin() + 50));
  }
}

// [-1, 1]^n skewed by the map with rows e_i + e_{i+1}: the cube's combinatorics (2^n
// vertices) in rows that no column splits (a chain), so no product bound.
FaceForm skewed_cube(std::size_t n) {
  FaceForm f = homogenized_face(families::cube_h(n));
  for (Vector& r : f.inequalities)
    for (std::size_t j = n; j >= 2; --j) r[j] += r[j - 1];
  return f;
}

// automatic: the double description outgrows the limit, then reverse search probes at once
// (its 20 probes in R^121 cost about 0.3 s) and stops.
TEST(SizeChecks, TheEstimateStopsACubeLikeConeThatIsNoProduct) {
  const FaceForm cube = skewed_cube(120);
  ConversionOptions options;
  options.max_rays = 1000;
  double seconds = 0;
  const std::string what = limit_message([&] { to_span_form(cube, options); }, &seconds);
  EXPECT_NE(what.find("by an estimate the answer has far more than 1000 extreme rays"),
            std::string::npos)
      << what;
  EXPECT_NE(what.find("(max_rays)"), std::string::npos) << what;  // the key, spelt the C++ way
  EXPECT_LT(seconds, 20.0);
}

TEST(SizeChecks, TheEstimateNeverStopsAnAnswerThatFits) {
  // answers of exactly the limit, with the probes run (more than 1024 bases): the answer
  // is the double description's, to the byte, and of the known size
  const FaceForm cube = skewed_cube(14);
  const SpanForm cyclic = homogenized_span(families::cyclic_v(24, 8));
  const std::size_t facets = families::cyclic_facets(24, 8).get_ui();
  ConversionOptions dd;
  dd.method = ConversionMethod::double_description;
  const SpanForm cube_rays = to_span_form(cube, dd);
  const FaceForm cyclic_facets = to_face_form(cyclic, dd);
  ASSERT_EQ(cube_rays.rays.size(), 16384u);
  ASSERT_EQ(cyclic_facets.inequalities.size(), facets);
  ConversionOptions rs;
  rs.method = ConversionMethod::reverse_search;
  rs.max_rays = 16384;
  ConversionStats st;
  EXPECT_EQ(to_span_form(cube, rs, &st).rays, cube_rays.rays);
  EXPECT_EQ(st.probes, 20u) << "the estimate ran";
  rs.max_rays = facets;
  st = {};
  EXPECT_EQ(to_face_form(cyclic, rs, &st).inequalities, cyclic_facets.inequalities);
  EXPECT_EQ(st.probes, 20u) << "the estimate ran";
}

}  // namespace
}  // namespace polycone
