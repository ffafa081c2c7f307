// The double description's pair search on packed zero sets and its second row order
// (issue 32): many rows, where the rays a row cuts off share few of them, and the rows by
// norm (RowOrder::min_norm), which `automatic` turns to where lex_min's cones grow early.
// Every answer is checked independently: each facet holds on every generator and is tight on
// generators of rank d - 1 (the rank test), and the count equals cddlib's (GMP, a test-only
// oracle); every order and method gives the same canonical answer, and so does automatic's
// race of two orders (RivalOrder), the rival made to win at once or to lose.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <random>

#include "cone/exact_rows.hpp"
#include "polycone/cone/conversion.hpp"
#include "support/cdd_oracle.hpp"
#include "support/cone_checks.hpp"

namespace polycone {
namespace {

// The integer points x of R^k with |x|^2 = r2, as the rays (1, x) of the cone over their
// convex hull, in lexicographic order of x.
SpanForm sphere_points(std::size_t k, int r2) {
  SpanForm s;
  s.dim = k + 1;
  int bound = 0;
  while ((bound + 1) * (bound + 1) <= r2) ++bound;
  std::vector<int> x(k, -bound);
  for (;;) {
    int sum = 0;
    for (int v : x) sum += v * v;
    if (sum == r2) {
      Vector ray{Integer(1)};
      for (int v : x) ray.emplace_back(v);
      s.rays.push_back(std::move(ray));
    }
    std::size_t j = k;
    while (j > 0 && x[j - 1] == bound) x[--j] = -bound;
    if (j == 0) break;
    ++x[j - 1];
  }
  return s;
}

// Every facet holds on every generator and is a facet: the generators tight on it have rank
// dim - 1 (the rank test on the polar, whose rows are the generators).
void expect_facets_of(const SpanForm& s, const FaceForm& f) {
  EXPECT_TRUE(f.equalities.empty());
  EXPECT_TRUE(testing::span_in_face(s, f));
  const FaceForm polar{s.dim, s.rays, s.lines};
  for (const Vector& a : f.inequalities) EXPECT_TRUE(testing::is_extreme(polar, a, 0));
}

ConversionOptions with(ConversionMethod method, RowOrder order) {
  ConversionOptions o;
  o.method = method;
  o.order = order;
  return o;
}

// 312 points in R^4 (|x|^2 = 18), 744 facets: more than 128 rows (five words of zero set),
// and in lex_min order the rays cut off by a point share few of the points before it, so the
// pair search runs on packed zero sets (63 of the 307 steps).
TEST(ConversionOrders, PointsOnASphereGiveTheirFacetsInEveryOrder) {
  const SpanForm s = sphere_points(4, 18);
  ASSERT_EQ(s.rays.size(), 312u);
  const FaceForm lex =
      to_face_form(s, with(ConversionMethod::double_description, RowOrder::lex_min));
  expect_facets_of(s, lex);
  EXPECT_EQ(lex.inequalities.size(), testing::cdd_face_form(s).inequalities.size());
  for (RowOrder order : {RowOrder::max_index, RowOrder::min_norm}) {
    const FaceForm other = to_face_form(s, with(ConversionMethod::double_description, order));
    EXPECT_EQ(other.inequalities, lex.inequalities);
    EXPECT_EQ(other.equalities, lex.equalities);
  }
  const FaceForm automatic = to_face_form(s, with(ConversionMethod::automatic, RowOrder::lex_min));
  EXPECT_EQ(automatic.inequalities, lex.inequalities);
}

// The norm order: the rows by ascending sum of absolute values, ties in lex_min order. On
// points of two spheres, |x|^2 = 9 and 18 in R^4, the inner ones first: their facets are the
// outer sphere's, whatever the order.
TEST(ConversionOrders, NormOrderOnTwoSpheres) {
  SpanForm s = sphere_points(4, 18);
  const SpanForm inner = sphere_points(4, 9);
  s.rays.insert(s.rays.end(), inner.rays.begin(), inner.rays.end());
  const FaceForm by_norm =
      to_face_form(s, with(ConversionMethod::double_description, RowOrder::min_norm));
  const FaceForm outer = to_face_form(sphere_points(4, 18));
  EXPECT_EQ(by_norm.inequalities, outer.inequalities);
  expect_facets_of(s, by_norm);
}

// The face form f by the double description in lex_min order from 64-bit integers (widening
// as it overflows), its rows in the order given as the rival: share 1e300 keeps the rival
// within pace, so it wins its first trial, after the first row, and finishes alone; share
// -1 never lets it add a row.
SpanForm raced(const FaceForm& f, double share, ConversionStats& st) {
  const detail::RowsRef ref{f.dim, f.inequalities, f.equalities};
  const detail::RivalOrder rival{&ref, RowOrder::max_index, 0, 0.0, share};
  return detail::run_double_description(detail::prepare<std::int64_t>(ref, RowOrder::lex_min),
                                        f.dim, ConversionOptions{}, st, {}, rival);
}

void expect_same(const SpanForm& a, const SpanForm& b) {
  EXPECT_EQ(a.rays, b.rays);
  EXPECT_EQ(a.lines, b.lines);
}

TEST(ConversionOrders, EitherRunOfTheRaceGivesTheSameAnswer) {
  const SpanForm points = sphere_points(4, 18);
  std::vector<FaceForm> faces{FaceForm{points.dim, points.rays, {}}};
  // 40 random points of R^5 with entries up to 2^28: the run overflows 64 and 128 bits
  std::mt19937_64 rng(32);
  std::uniform_int_distribution<long> entry(-(1L << 28), 1L << 28);
  FaceForm wide{6, {}, {}};
  for (int i = 0; i < 40; ++i) {
    Vector row{Integer(-(1L << 28))};
    for (int j = 0; j < 5; ++j) row.emplace_back(entry(rng));
    wide.inequalities.push_back(std::move(row));
  }
  faces.push_back(wide);
  // with equalities and a lineality space: the sphere's rows, one of them an equality, in R^6
  FaceForm lifted{6, {}, {}};
  for (const Vector& r : points.rays) {
    Vector row = r;
    row.emplace_back(0);
    lifted.inequalities.push_back(std::move(row));
  }
  lifted.equalities.push_back(lifted.inequalities.back());
  lifted.inequalities.pop_back();
  faces.push_back(lifted);
  for (const FaceForm& f : faces) {
    ConversionOptions exact;
    exact.method = ConversionMethod::double_description;
    exact.gmp_only = true;
    const SpanForm plain = to_span_form(f, exact);
    ConversionStats won, lost;
    expect_same(raced(f, 1e300, won), plain);
    EXPECT_TRUE(won.rival_order);
    expect_same(raced(f, -1.0, lost), plain);
    EXPECT_FALSE(lost.rival_order);
  }
}

// The lex_min order of the rows (detail::insertion_order): a stable insertion sort for up to
// 24 rows, std::stable_sort past that; both the same order as a reference stable sort, on rows
// with many ties (repeated rows keep their order among themselves).
TEST(ConversionOrders, LexMinOrderIsStableForFewAndManyRows) {
  std::mt19937_64 rng(2424);
  for (std::size_t m : {0, 1, 2, 5, 23, 24, 25, 40, 100}) {
    const std::size_t dim = 3;
    std::vector<std::int64_t> rows(m * dim);
    for (auto& x : rows) x = static_cast<std::int64_t>(rng() % 3) - 1;  // many equal rows
    std::vector<std::size_t> want(m);
    for (std::size_t i = 0; i < m; ++i) want[i] = i;
    std::stable_sort(want.begin(), want.end(), [&](std::size_t a, std::size_t b) {
      return std::lexicographical_compare(
          rows.begin() + static_cast<std::ptrdiff_t>(b * dim),
          rows.begin() + static_cast<std::ptrdiff_t>((b + 1) * dim),
          rows.begin() + static_cast<std::ptrdiff_t>(a * dim),
          rows.begin() + static_cast<std::ptrdiff_t>((a + 1) * dim));
    });
    EXPECT_EQ(detail::insertion_order(rows, dim, RowOrder::lex_min), want) << "m = " << m;
  }
}

}  // namespace
}  // namespace polycone
