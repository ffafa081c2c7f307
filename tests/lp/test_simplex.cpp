// The exact LP: known answers, and certificates that verify on random problems of every
// status.
#include <gtest/gtest.h>

#include <random>

#include "polycone/core/errors.hpp"
#include "polycone/lp/simplex.hpp"
#include "support/families.hpp"
#include "support/random_lps.hpp"

namespace polycone::lp {
namespace {

using families::row;  // a vector of Rationals from integers

TEST(Simplex, KnownOptimum) {
  // maximize x + y s.t. x <= 2, y <= 3, x + 2y <= 6: the vertices are (0,0), (2,0),
  // (2,2), (0,3); x + y is largest, 4, at (2, 2).
  Problem p{2, {row({1, 0}), row({0, 1}), row({1, 2})}, row({2, 3, 6}), {}, row({1, 1})};
  const Solution s = solve(p);
  ASSERT_EQ(s.status, Status::optimal);
  EXPECT_EQ(s.value, Rational(4));
  EXPECT_EQ(s.x, row({2, 2}));
  EXPECT_TRUE(verify(p, s));
}

TEST(Simplex, FractionalOptimumIsExact) {
  // maximize y s.t. 3x + y <= 1, -3x + y <= 0: at x = 1/6, y = 1/2
  Problem p{2, {row({3, 1}), row({-3, 1})}, row({1, 0}), {}, row({0, 1})};
  const Solution s = solve(p);
  ASSERT_EQ(s.status, Status::optimal);
  EXPECT_EQ(s.value, Rational(1, 2));
  EXPECT_EQ(s.x, (RVector{Rational(1, 6), Rational(1, 2)}));
  EXPECT_TRUE(verify(p, s));
}

TEST(Simplex, InfeasibleHasFarkasCertificate) {
  Problem p{1, {row({1}), row({-1})}, row({-1, -1}), {}, row({1})};  // x <= -1 and x >= 1
  const Solution s = solve(p);
  ASSERT_EQ(s.status, Status::infeasible);
  EXPECT_TRUE(verify(p, s));
}

TEST(Simplex, UnboundedHasRay) {
  Problem p{2, {row({-1, 0}), row({0, -1})}, row({0, 0}), {}, row({1, 1})};
  const Solution s = solve(p);
  ASSERT_EQ(s.status, Status::unbounded);
  EXPECT_TRUE(verify(p, s));
}

TEST(Simplex, EqualityRowsAndFreeVariables) {
  // maximize x s.t. x + y = 1, y >= -2 (as -y <= 2): x = 3
  Problem p{2, {row({1, 1}), row({0, -1})}, row({1, 2}), {true, false}, row({1, 0})};
  const Solution s = solve(p);
  ASSERT_EQ(s.status, Status::optimal);
  EXPECT_EQ(s.value, Rational(3));
  EXPECT_TRUE(verify(p, s));
}

TEST(Simplex, NoConstraintsAndZeroObjective) {
  Problem p{3, {}, {}, {}, {}};
  const Solution s = solve(p);
  ASSERT_EQ(s.status, Status::optimal);
  EXPECT_EQ(s.value, Rational(0));
  Problem q{2, {}, {}, {}, row({1, 0})};
  EXPECT_EQ(solve(q).status, Status::unbounded);
  EXPECT_TRUE(verify(q, solve(q)));
}

TEST(Simplex, RandomProblemsCertificatesVerify) {
  std::mt19937_64 rng(2026);
  int counts[3] = {0, 0, 0};
  for (int k = 0; k < 1500; ++k) {
    const Problem p = testing::random_problem(rng, k, 3, 6, 12);
    const Solution s = solve(p);
    ++counts[static_cast<int>(s.status)];
    ASSERT_TRUE(verify(p, s)) << "case " << k;
  }
  // the generator reaches every status
  EXPECT_GT(counts[0], 50);
  EXPECT_GT(counts[1], 50);
  EXPECT_GT(counts[2], 50);
}

TEST(Simplex, StandardFormFeasibility) {
  // y1 (1,0) + y2 (0,1) = (2,3), y >= 0
  StandardProblem p{{row({1, 0}), row({0, 1})}, row({2, 3}), {}, {}};
  StandardSolution s = solve(p);
  ASSERT_EQ(s.status, Status::optimal);
  EXPECT_EQ(s.y, row({2, 3}));
  EXPECT_TRUE(verify(p, s));
  p.c = row({-1, 3});  // not a nonnegative combination: Farkas x with x.M_j <= 0, c.x > 0
  s = solve(p);
  ASSERT_EQ(s.status, Status::infeasible);
  EXPECT_TRUE(verify(p, s));
}

TEST(Simplex, SizeMismatchIsAnInputError) {
  Problem p{2, {row({1, 2, 3})}, row({0}), {}, {}};
  EXPECT_THROW(solve(p), InputError);
}

}  // namespace
}  // namespace polycone::lp
