// Every conversion method gives the same canonical answer (ConversionMethod): the automatic
// one, whose exact LPs answer {0} and drop redundant rows first, against the double
// description alone, on inputs made for the LP steps (many rows, hidden facets among
// redundant rows, positive spanning sets of full and of lower rank, equalities); and the
// counts against cddlib (GMP), a test-only oracle. The tests also check that the LP steps
// ran, so that they cannot pass by never firing.
#include <gtest/gtest.h>

#include <random>

#include "polycone/cone/conversion.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/linalg/elimination.hpp"
#include "polycone/lp/cone_membership.hpp"
#include "polycone/lp/simplex.hpp"
#include "support/cdd_oracle.hpp"
#include "support/cone_checks.hpp"
#include "support/families.hpp"
#include "support/random_cones.hpp"

namespace polycone {
namespace {

using testing::RandomConeSpec;

// k random rows and r positive combinations of two or three of them (redundant rows).
FaceForm hidden_facets(std::mt19937_64& rng, std::size_t dim, std::size_t k, std::size_t r,
                       int max_abs, std::size_t equalities, bool in_subspace) {
  RandomConeSpec s;
  s.dim = dim;
  s.rows = k;
  s.max_abs = max_abs;
  s.equalities = equalities;
  s.in_subspace = in_subspace;
  FaceForm f = testing::random_face_form(rng, s);
  std::uniform_int_distribution<int> w(0, 4);
  for (std::size_t i = 0; i < r; ++i) {
    Vector v(dim, Integer(0));
    for (int t = 0; t < 3; ++t) {
      const Vector& a = f.inequalities[rng() % k];
      const int c = w(rng);
      for (std::size_t j = 0; j < dim; ++j) v[j] += c * a[j];
    }
    f.inequalities.insert(
        f.inequalities.begin() + static_cast<long>(rng() % (f.inequalities.size() + 1)), v);
  }
  return f;
}

FaceForm many_rows(std::mt19937_64& rng, std::size_t dim, std::size_t m, bool in_subspace,
                   std::size_t equalities) {
  RandomConeSpec s;
  s.dim = dim;
  s.rows = m;
  s.max_abs = 4;
  s.in_subspace = in_subspace;
  s.equalities = equalities;
  return testing::random_face_form(rng, s);
}

// automatic with its LP steps wherever their signals fire (no trial run of the double
// description first), so that the tests exercise them
ConversionOptions with(ConversionMethod m) {
  ConversionOptions o;
  o.method = m;
  o.trial_rays = 1;
  return o;
}

struct Fired {
  int zero = 0, removed = 0, cases = 0;
};

// Method m against the double description alone, both directions (the rows read as
// generators too): identical answers. m's stats for each direction, and its span form.
void expect_agrees_with_dd(const FaceForm& f, ConversionMethod m, ConversionStats& span_st,
                           ConversionStats& face_st, SpanForm& span) {
  span = to_span_form(f, with(m), &span_st);
  const SpanForm d = to_span_form(f, with(ConversionMethod::double_description));
  ASSERT_EQ(span.rays, d.rays);
  ASSERT_EQ(span.lines, d.lines);
  const SpanForm gens{f.dim, f.inequalities, f.equalities};
  const FaceForm fm = to_face_form(gens, with(m), &face_st);
  const FaceForm fd = to_face_form(gens, with(ConversionMethod::double_description));
  ASSERT_EQ(fm.inequalities, fd.inequalities);
  ASSERT_EQ(fm.equalities, fd.equalities);
}

// automatic against the double description, counting the cases where its LP steps ran
void expect_methods_agree(const FaceForm& f, Fired& fired) {
  ConversionStats st, st2;
  SpanForm a;
  expect_agrees_with_dd(f, ConversionMethod::automatic, st, st2, a);
  fired.zero += st.zero_by_lp;
  fired.removed += st.redundant_rows_removed > 0;
  ++fired.cases;
  fired.zero += st2.zero_by_lp;
  fired.removed += st2.redundant_rows_removed > 0;
}

TEST(ConversionMethods, HiddenFacetsAmongRedundantRows) {
  std::mt19937_64 rng(1101);
  Fired fired;
  for (int c = 0; c < 120; ++c) {
    const std::size_t dim = 5 + c % 4, k = dim + rng() % 6, r = 4 * dim + rng() % (6 * dim);
    const FaceForm f = hidden_facets(rng, dim, k, r, 1 + static_cast<int>(rng() % 5),
                                     c % 7 == 3 ? 1 : 0, c % 5 == 2);
    SCOPED_TRACE(::testing::Message() << "case " << c << " dim " << dim);
    expect_methods_agree(f, fired);
  }
  EXPECT_GT(fired.removed, 60);  // the redundancy removal ran
}

TEST(ConversionMethods, ManyRowsZeroConesAndSubspaces) {
  std::mt19937_64 rng(2202);
  Fired fired;
  for (int c = 0; c < 200; ++c) {
    const std::size_t dim = 2 + c % 8, m = 2 * dim + 3 + rng() % (10 * dim);
    // c % 4 == 1: rows in a proper subspace, so they may span it positively while the cone
    // is a linear space, not {0} (the rank check of the LP step)
    const FaceForm f = many_rows(rng, dim, m, c % 4 == 1, c % 6 == 5 ? 1 : 0);
    SCOPED_TRACE(::testing::Message() << "case " << c << " dim " << dim);
    expect_methods_agree(f, fired);
  }
  EXPECT_GT(fired.zero, 60);  // {0} by LP ran
}

TEST(ConversionMethods, ClosedFormCountsWithRedundantRows) {
  // The cone over the cube [-1,1]^d: rows t >= x_i and t >= -x_i, i.e. (x_i - t) <= 0 and
  // (-x_i - t) <= 0 in R^(d+1), and 2^d extreme rays (1, +-1, ..., +-1). Add sums of pairs
  // of rows (redundant): the rays stay the 2^d, and every added row is dropped.
  for (std::size_t d = 4; d <= 8; ++d) {
    FaceForm f{d + 1, {}, {}};
    for (std::size_t i = 0; i < d; ++i)
      for (int s : {1, -1}) {
        Vector a(d + 1, Integer(0));
        a[0] = -1;
        a[1 + i] = s;
        f.inequalities.push_back(a);
      }
    const std::size_t facets = f.inequalities.size();
    for (std::size_t i = 0; i < facets; ++i)
      for (std::size_t j = i + 1; j < facets; ++j) {
        Vector v(d + 1);
        for (std::size_t k = 0; k <= d; ++k) v[k] = f.inequalities[i][k] + f.inequalities[j][k];
        f.inequalities.push_back(v);
      }
    ConversionStats st;
    const SpanForm s = to_span_form(f, with(ConversionMethod::automatic), &st);
    EXPECT_EQ(s.rays.size(), std::size_t(1) << d) << "d = " << d;
    EXPECT_TRUE(s.lines.empty());
    EXPECT_EQ(st.redundant_rows_removed, f.inequalities.size() - facets) << "d = " << d;
    // the float screens: -(sum of the rows) is strictly inside (no LP for {0}), and each
    // facet x_i - t <= 0 has the witness x = a_i - mu g (the sums of pairs, the redundant
    // rows, have none), so the removal certifies only the redundant rows by LP
    EXPECT_GE(st.lps_spared, facets + 1) << "d = " << d;
    // by default the double description first runs alone on a short leash (2 (m + d)
    // rays); on the cube with its few facets it finishes there, and no LP runs
    ConversionStats trial;
    EXPECT_EQ(to_span_form(f, {}, &trial).rays, s.rays);
    EXPECT_EQ(trial.redundant_rows_removed, 0u) << "d = " << d;
    EXPECT_LE(trial.max_intermediate_rays, 2 * (f.inequalities.size() + f.dim));
  }
}

TEST(ConversionMethods, PositiveSpanningRowsGiveZeroOrTheirOrthogonalSpace) {
  // rows +-e_1..+-e_k (and sums of them) in R^d: the cone is {0} when k = d, and the
  // span of e_(k+1)..e_d (d - k lines) when k < d: the LP step must not call it {0}.
  for (std::size_t d = 3; d <= 9; ++d)
    for (std::size_t k = d - 2; k <= d; ++k) {
      FaceForm f{d, {}, {}};
      for (std::size_t i = 0; i < k; ++i)
        for (int s : {1, -1}) {
          Vector a(d, Integer(0));
          a[i] = s;
          f.inequalities.push_back(a);
        }
      for (std::size_t i = 0; i + 1 < k; ++i) {
        Vector a(d, Integer(0));
        a[i] = 1;
        a[i + 1] = 1;
        f.inequalities.push_back(a);
        f.inequalities.push_back(a);
      }
      ConversionStats st;
      const SpanForm s = to_span_form(f, {}, &st);
      EXPECT_TRUE(s.rays.empty());
      EXPECT_EQ(s.lines.size(), d - k) << "d " << d << " k " << k;
      if (k < d) {
        EXPECT_FALSE(st.zero_by_lp);
      } else if (f.inequalities.size() > 2 * d + 2) {
        // the LP runs past 2 d + 2 rows, except in R^4 and below with up to 16 rows, where
        // the double description finds {0} itself
        EXPECT_EQ(st.zero_by_lp, d > 4 || f.inequalities.size() > 16) << "d " << d;
      }
      // no direction is strictly inside both a and -a: the float screen must find none
      EXPECT_EQ(st.lps_spared, 0u) << "d " << d << " k " << k;
    }
}

TEST(ConversionMethods, FloatScreensSpareTheLpsWhereEveryRowIsAFacet) {
  // The cone over the cube [-1,1]^k from its 2^k vertices (1, +-1, ..., +-1): 2^k rows in
  // R^(k+1), every one extreme, so no LP step can prove anything. The sum of the rows is
  // 2^k e_0, inside every row; vertex v has the witness v - mu 2^k e_0 for mu between the
  // largest v.w / 2^k over the other vertices w, (k - 1) / 2^k, and v.v / 2^k = (k + 1) / 2^k.
  // So the screens spare the {0} LP and every LP of the sample of 8 rows until it is
  // decided: after 7 rows with none redundant, 2 of 8 can no longer be reached.
  for (std::size_t k = 5; k <= 7; ++k) {
    SpanForm cube{k + 1, {}, {}};
    for (std::size_t mask = 0; mask < (std::size_t(1) << k); ++mask) {
      Vector v(k + 1, Integer(1));
      for (std::size_t i = 0; i < k; ++i) v[1 + i] = (mask >> i & 1) ? 1 : -1;
      cube.rays.push_back(v);
    }
    ConversionStats st;
    const FaceForm f = to_face_form(cube, {}, &st);
    const FaceForm dd = to_face_form(cube, with(ConversionMethod::double_description));
    EXPECT_EQ(f.inequalities, dd.inequalities) << "k = " << k;
    EXPECT_EQ(f.inequalities.size(), 2 * k) << "k = " << k;
    EXPECT_EQ(st.redundant_rows_removed, 0u);
    EXPECT_EQ(st.lps_spared, 1u + 7u) << "k = " << k;
  }
}

// m <= d rows in R^d with entries of about `bits` bits (and the equalities first); with
// `dependent`, the last row is a combination of two others.
FaceForm few_rows(std::mt19937_64& rng, std::size_t dim, std::size_t m, std::size_t equalities,
                  unsigned bits, bool dependent) {
  FaceForm f{dim, {}, {}};
  const auto entry = [&] {
    Integer x = static_cast<unsigned long>(rng() >> (64 - std::min(bits, 60u)));
    for (unsigned b = 60; b < bits; b += 60) x = (x << 60) + static_cast<unsigned long>(rng() >> 4);
    return rng() % 2 ? Integer(-x) : x;
  };
  for (std::size_t i = 0; i < m; ++i) {
    Vector r(dim);
    if (dependent && i + 1 == m && i >= 2) {
      for (std::size_t j = 0; j < dim; ++j)
        r[j] = 2 * f.inequalities[0][j] + 3 * f.inequalities[1][j];
    } else {
      for (auto& x : r) x = entry();
    }
    (i < equalities ? f.equalities : f.inequalities).push_back(r);
  }
  return f;
}

TEST(ConversionMethods, IndependentRowsInClosedFormAsTheDoubleDescription) {
  // automatic's closed form for linearly independent rows (simplicial.hpp) against the
  // double description, both directions (generators read as rows): small entries (where
  // the closed form pays), 40 and 70 bits (where it does not, in every tier), in GMP only;
  // and the rays solve A w_i = -e_i up to a positive factor. Dependent rows take the other
  // routes.
  std::mt19937_64 rng(7707);
  int closed = 0, dependent = 0;
  for (int c = 0; c < 150; ++c) {
    const std::size_t dim = 2 + c % 7, m = 1 + rng() % dim;
    const std::size_t eq = c % 5 == 4 ? rng() % (m + 1) : 0;
    const unsigned bits = c % 4 == 0 ? 2 : c % 4 == 1 ? 7 : c % 4 == 2 ? 40 : 70;
    const bool dep = c % 6 == 5 && m >= 3;
    const FaceForm f = few_rows(rng, dim, m, std::min(eq, dep ? m - 3 : m), bits, dep);
    SCOPED_TRACE(::testing::Message() << "case " << c << " dim " << dim << " rows " << m);
    ConversionStats st, st2;
    SpanForm s;
    expect_agrees_with_dd(f, ConversionMethod::automatic, st, st2, s);
    Matrix all = f.equalities;
    all.insert(all.end(), f.inequalities.begin(), f.inequalities.end());
    const bool independent = rank(all, dim) == m;  // (small random entries may not be)
    EXPECT_FALSE(independent && dep);
    EXPECT_FALSE(!independent && (st.simplicial || st2.simplicial));
    closed += st.simplicial + st2.simplicial;
    dependent += !independent;
    ConversionOptions gmp = with(ConversionMethod::automatic);
    gmp.gmp_only = true;
    EXPECT_EQ(to_span_form(f, gmp).rays, s.rays);
    if (!independent) continue;
    EXPECT_EQ(s.rays.size(), f.inequalities.size());
    EXPECT_EQ(s.lines.size(), dim - m);
    for (const Vector& w : s.rays) {  // a.w = 0 for all rows but one inequality, where < 0
      int negative = 0;
      for (const Matrix* rows : {&f.equalities, &f.inequalities})
        for (const Vector& a : *rows) {
          Integer p = 0;
          for (std::size_t j = 0; j < dim; ++j) p += a[j] * w[j];
          EXPECT_LE(sgn(p), 0);
          negative += sgn(p) < 0;
          if (rows == &f.equalities) {
            EXPECT_EQ(sgn(p), 0);
          }
        }
      EXPECT_EQ(negative, 1);
    }
  }
  EXPECT_GT(closed, 100);
  EXPECT_GT(dependent, 10);
}

TEST(ConversionMethods, CountsAgreeWithCddlib) {
  std::mt19937_64 rng(3303);
  for (int c = 0; c < 60; ++c) {
    const std::size_t dim = 5 + c % 3;
    const FaceForm f = c % 2 ? hidden_facets(rng, dim, dim + 3, 5 * dim, 3, 0, false)
                             : many_rows(rng, dim, 3 * dim, false, 0);
    SCOPED_TRACE(::testing::Message() << "case " << c);
    const SpanForm ours = to_span_form(f);
    const SpanForm cdd = testing::cdd_span_form(f);
    EXPECT_EQ(ours.rays.size(), cdd.rays.size());
    EXPECT_EQ(ours.lines.size(), rank(cdd.lines, f.dim));
  }
}

TEST(ConversionMethods, TwoWordZeroSetsAgreeWithCddlib) {
  // 65 to 128 rows: the double description's zero sets take two words, and the pairs are
  // found through their common subsets (double_description.hpp); the method alone here.
  std::mt19937_64 rng(5505);
  for (int c = 0; c < 24; ++c) {
    RandomConeSpec s;
    s.dim = 4 + c % 3;
    s.rows = 65 + rng() % 60;
    s.max_abs = 2 + c % 4;
    s.degenerate = c % 2 == 0;
    SCOPED_TRACE(::testing::Message() << "case " << c);
    const FaceForm f = testing::random_face_form(rng, s);
    const SpanForm g{f.dim, f.inequalities, f.equalities};
    const FaceForm ours = to_face_form(g, with(ConversionMethod::double_description));
    const FaceForm cdd = testing::cdd_face_form(g);
    EXPECT_EQ(ours.inequalities.size(), cdd.inequalities.size());
    EXPECT_EQ(ours.equalities.size(), rank(cdd.equalities, f.dim));
    // the same cone: the generators satisfy ours, and our face form's extreme rays
    // satisfy cddlib's
    EXPECT_TRUE(testing::span_in_face(g, ours));
    EXPECT_TRUE(
        testing::span_in_face(to_span_form(ours, with(ConversionMethod::double_description)), cdd));
  }
}

TEST(ConversionThreads, IdenticalBytesForEveryThreadCount) {
  // large enough that the steps' pair searches split over the threads (more than 64 rows,
  // thousands of rays), and small ones (which stay on one thread)
  // (and the split dot products, combinations, subset and inverted-list searches: more
  // than 128 rows for the lists, GMP for the heavier arithmetic)
  std::mt19937_64 rng(6606);
  for (int c = 0; c < 16; ++c) {
    RandomConeSpec s;
    s.dim = 5 + c % 2;
    s.rows = c < 8 ? 90 + rng() % 80 : c < 12 ? 10 + rng() % 10 : 150 + rng() % 100;
    s.max_abs = c % 3 == 0 ? 2 : 50;  // small entries: degenerate, many ties
    s.degenerate = c % 2 == 0;
    FaceForm f = testing::random_face_form(rng, s);
    // the cone over a polytope {y | r.y <= 100}: a first entry of -100 on every row, so
    // that there are many rays (random rows alone mostly give {0})
    for (auto& a : f.inequalities) a[0] = -100;
    SCOPED_TRACE(::testing::Message() << "case " << c << " rows " << f.inequalities.size());
    ConversionOptions one;
    one.method = ConversionMethod::double_description;
    one.gmp_only = c % 4 == 3;
    const SpanForm serial = to_span_form(f, one);
    const FaceForm serial_back = to_face_form(SpanForm{f.dim, f.inequalities, {}}, one);
    for (unsigned t : {2u, 3u}) {
      ConversionOptions many = one;
      many.threads = t;
      many.parallel_grain = 2e4;  // (the default before 1e5: these small steps split too)
      const SpanForm par = to_span_form(f, many);
      EXPECT_EQ(par.rays, serial.rays);
      EXPECT_EQ(par.lines, serial.lines);
      const FaceForm back = to_face_form(SpanForm{f.dim, f.inequalities, {}}, many);
      EXPECT_EQ(back.inequalities, serial_back.inequalities);
      EXPECT_EQ(back.equalities, serial_back.equalities);
    }
  }
}

// ---- reverse search (src/cone/reverse_search.hpp) -------------------------------------

// Reverse search and the double description, both directions: identical bytes, and the
// stats say reverse search ran (so the test cannot pass by running the DD twice).
void expect_reverse_search_agrees(const FaceForm& f) {
  ConversionStats st, face_st;
  SpanForm r;
  expect_agrees_with_dd(f, ConversionMethod::reverse_search, st, face_st, r);
  ASSERT_TRUE(st.reverse_search);
  ASSERT_TRUE(face_st.reverse_search);
  // each extreme ray is output at one basis of its own
  EXPECT_GE(st.bases, r.rays.size());
}

TEST(ReverseSearch, ClosedFormCountsOnDegenerateFamilies) {
  using namespace families;
  // cube [-1,1]^d: 2^d vertices, simple (one basis per vertex); cross polytope: 2d
  // vertices, each in 2^(d-1) facets (highly degenerate); simplex: d+1; the product of
  // simplices Delta_a x Delta_b: (a+1)(b+1) vertices, each in a+b of a+b+2 facets.
  for (std::size_t d = 2; d <= 6; ++d) {
    ConversionStats st;
    const FaceForm cube = homogenized_face(cube_h(d));
    EXPECT_EQ(to_span_form(cube, with(ConversionMethod::reverse_search), &st).rays.size(),
              std::size_t(1) << d);
    EXPECT_EQ(st.bases, std::size_t(1) << d) << "a simple polytope: one basis per vertex";
    const FaceForm cross = homogenized_face(cross_h(d));
    EXPECT_EQ(to_span_form(cross, with(ConversionMethod::reverse_search)).rays.size(), 2 * d);
    EXPECT_EQ(to_span_form(homogenized_face(simplex_h(d)), with(ConversionMethod::reverse_search))
                  .rays.size(),
              d + 1);
    expect_reverse_search_agrees(cross);
  }
  for (auto [a, b] : {std::pair<std::size_t, std::size_t>{2, 3}, {3, 3}, {2, 5}}) {
    const FaceForm p = homogenized_face(product_of_simplices_h(a, b));
    EXPECT_EQ(to_span_form(p, with(ConversionMethod::reverse_search)).rays.size(),
              (a + 1) * (b + 1));
    expect_reverse_search_agrees(p);
  }
  // the cyclic polytope C(n, d) has cyclic_facets(n, d) facets (Gale's evenness condition)
  const SpanForm cyc = homogenized_span(cyclic_v(10, 4));
  const FaceForm facets = to_face_form(cyc, with(ConversionMethod::reverse_search));
  EXPECT_EQ(Integer(static_cast<long>(facets.inequalities.size())), cyclic_facets(10, 4));
  expect_reverse_search_agrees(facets);
}

TEST(ReverseSearch, AgreesWithTheDoubleDescriptionOnRandomCones) {
  // lineality spaces, equalities (some dependent), degenerate rows, {0} and whole spaces
  std::mt19937_64 rng(7707);
  for (int c = 0; c < 240; ++c) {
    RandomConeSpec s;
    s.dim = 2 + c % 7;
    s.rows = 1 + rng() % (3 * s.dim + 2);
    s.max_abs = 1 + c % 5;
    s.degenerate = c % 3 == 0;
    s.in_subspace = c % 5 == 1;
    s.equalities = c % 4 == 2 ? 1 + rng() % 3 : 0;
    SCOPED_TRACE(::testing::Message() << "case " << c);
    FaceForm f = testing::random_face_form(rng, s);
    if (c % 2 == 1)  // the cone over a polytope: many rays
      for (auto& a : f.inequalities) a[0] = -1 - static_cast<long>(rng() % 20);
    expect_reverse_search_agrees(f);
  }
}

TEST(ReverseSearch, LargeEntriesEscalateToWiderIntegers) {
  // entries near 2^40: the dictionary's minors leave 64 bits, then 128; each tier gives
  // the GMP answer
  std::mt19937_64 rng(8808);
  int wide = 0;
  for (int c = 0; c < 30; ++c) {
    RandomConeSpec s;
    s.dim = 4 + c % 3;
    s.rows = 8 + rng() % 8;
    s.max_abs = 1 << 20;
    FaceForm f = testing::random_face_form(rng, s);
    for (auto& a : f.inequalities) a[0] = -(Integer(1) << 40) - static_cast<long>(rng() % 1000);
    ConversionOptions o = with(ConversionMethod::reverse_search);
    ConversionStats st;
    const SpanForm fast = to_span_form(f, o, &st);
    wide += st.arithmetic != ArithmeticUsed::int64;
    o.gmp_only = true;
    const SpanForm slow = to_span_form(f, o);
    EXPECT_EQ(fast.rays, slow.rays) << "case " << c;
    EXPECT_EQ(fast.rays, to_span_form(f, with(ConversionMethod::double_description)).rays);
  }
  EXPECT_GT(wide, 0);  // the escalation ran
}

TEST(ReverseSearch, TheLimitIsOnTheAnswer) {
  // the 6-cube's 64 vertices with a limit of 63 rays: a LimitError, not a partial answer
  ConversionOptions o = with(ConversionMethod::reverse_search);
  o.max_rays = 63;
  const FaceForm cube = families::homogenized_face(families::cube_h(6));
  EXPECT_THROW(to_span_form(cube, o), LimitError);
  o.max_rays = 64;
  EXPECT_EQ(to_span_form(cube, o).rays.size(), 64u);
}

TEST(ReverseSearch, AutomaticFallsBackWhenTheIntermediateConesOutgrowTheLimit) {
  // The 54 facets of the cyclic polytope C(12, 4) back to its 12 vertices: the double
  // description holds more rays than that on the way (checked below), so with max_rays
  // = 20 it stops; automatic then answers by reverse search, which holds the 12 only. The
  // double description alone reports the limit.
  const FaceForm facets = to_face_form(families::homogenized_span(families::cyclic_v(12, 4)));
  ConversionOptions dd = with(ConversionMethod::double_description);
  ConversionStats peak;
  const SpanForm unlimited = to_span_form(facets, dd, &peak);
  ASSERT_EQ(unlimited.rays.size(), 12u);
  ASSERT_GT(peak.max_intermediate_rays, 20u);
  ConversionOptions o;
  o.max_rays = 20;
  ConversionStats st;
  const SpanForm s = to_span_form(facets, o, &st);
  EXPECT_TRUE(st.reverse_search);
  EXPECT_TRUE(st.after_rays_limit);
  EXPECT_EQ(s.rays, unlimited.rays);
  dd.max_rays = 20;
  EXPECT_THROW(to_span_form(facets, dd), LimitError);
  // an answer above the limit is a LimitError for every method
  o.max_rays = 11;
  EXPECT_THROW(to_span_form(facets, o), LimitError);
}

TEST(ConversionThreads, CyclicPolytopesFacetsBackToVertices) {
  // hundreds of rows with sparse zero sets (the inverted-list search) and, span -> face,
  // many pairs to combine: the vertices and facets of C(n, 6) for every thread count
  using namespace families;
  for (std::size_t n : {14u, 16u}) {
    const SpanForm cyc = homogenized_span(cyclic_v(n, 6));
    ConversionOptions one;
    one.method = ConversionMethod::double_description;
    const FaceForm facets = to_face_form(cyc, one);
    ASSERT_EQ(Integer(static_cast<long>(facets.inequalities.size())), cyclic_facets(n, 6));
    const SpanForm vertices = to_span_form(facets, one);
    ASSERT_EQ(vertices.rays.size(), n);
    ConversionOptions two = one;
    two.threads = 2;
    two.parallel_grain = 2e4;  // (as in ConversionThreads)
    EXPECT_EQ(to_face_form(cyc, two).inequalities, facets.inequalities);
    EXPECT_EQ(to_span_form(facets, two).rays, vertices.rays);
  }
}

TEST(ConeMembership, AYesIsAlwaysTrue) {
  // certify_member's "yes" against the exact simplex on the same question
  std::mt19937_64 rng(4404);
  std::uniform_int_distribution<int> u(-3, 3);
  int yes = 0;
  for (int c = 0; c < 400; ++c) {
    const std::size_t dim = 2 + c % 6, m = 1 + rng() % (3 * dim);
    Matrix gens(m, Vector(dim)), lines(c % 3 == 0 ? 1 : 0, Vector(dim));
    for (auto* mat : {&gens, &lines})
      for (auto& g : *mat)
        for (auto& x : g) x = u(rng);
    Vector v(dim);
    for (auto& x : v) x = u(rng);
    lp::ConeMembership cone(dim, gens, lines);
    if (!cone.certify_member(v)) continue;
    ++yes;
    lp::StandardProblem p;
    p.M.assign(dim, lp::RVector());
    for (std::size_t i = 0; i < dim; ++i) {
      for (const auto& g : gens) p.M[i].emplace_back(g[i]);
      for (const auto& l : lines) p.M[i].emplace_back(l[i]);
    }
    p.c.assign(v.begin(), v.end());
    p.free.assign(m, false);
    p.free.resize(m + lines.size(), true);
    ASSERT_EQ(lp::solve(p).status, lp::Status::optimal) << "case " << c;
  }
  EXPECT_GT(yes, 100);
}

}  // namespace
}  // namespace polycone
