// The verified float LP (lp/verified.hpp) against the exact simplex: the same status and
// optimal value on random problems of every status, degenerate and cycling-prone ones, and
// certificates that verify exactly. (The feasibility certificate that the conversion's LP
// steps use is tested in tests/cone/test_conversion_methods.cpp, ConeMembership.)
#include <gtest/gtest.h>

#include <random>

#include "polycone/core/errors.hpp"
#include "polycone/lp/verified.hpp"
#include "support/families.hpp"
#include "support/random_lps.hpp"

namespace polycone::lp {
namespace {

using families::row;  // a vector of Rationals from integers

// Same status and value as the exact simplex; the verified certificate checks exactly.
void expect_agrees(const Problem& p, const std::string& what, int* certified = nullptr) {
  const Solution exact = solve(p);
  VerifiedStats st;
  const Solution fast = solve_verified(p, &st);
  ASSERT_EQ(fast.status, exact.status) << what;
  if (exact.status == Status::optimal) {
    ASSERT_EQ(fast.value, exact.value) << what;
  }
  ASSERT_TRUE(verify(p, fast)) << what;
  if (certified && st.float_basis_certified && !st.fell_back) ++*certified;
}

using testing::random_problem;

TEST(VerifiedLp, RandomProblemsOfEveryStatusAgreeWithTheExactSimplex) {
  std::mt19937_64 rng(2026);
  int counts[3] = {0, 0, 0}, certified = 0;
  for (int k = 0; k < 1500; ++k) {
    const Problem p = random_problem(rng, k, 3, 6, 12);
    ++counts[static_cast<int>(solve(p).status)];
    expect_agrees(p, "case " + std::to_string(k), &certified);
  }
  EXPECT_GT(counts[0], 50);
  EXPECT_GT(counts[1], 50);
  EXPECT_GT(counts[2], 50);
  // the float basis answers most problems by itself (else the fast path is no path)
  EXPECT_GT(certified, 1200);
}

TEST(VerifiedLp, LargerProblemsAgree) {
  std::mt19937_64 rng(7);
  for (int k = 0; k < 200; ++k)
    expect_agrees(random_problem(rng, k, 50, 12, 40), "case " + std::to_string(k));
}

TEST(VerifiedLp, BealeCyclingExample) {
  // Beale's example (1955), on which Dantzig's rule with the textbook tie-break cycles:
  // minimize -3/4 x4 + 20 x5 - 1/2 x6 + 6 x7 subject to
  //   1/4 x4 - 8 x5 - x6 + 9 x7 <= 0,  1/2 x4 - 12 x5 - 1/2 x6 + 3 x7 <= 0,  x6 <= 1, x >= 0.
  // Its optimum is -5/4 (x4 = 1, x6 = 1).
  StandardProblem p;
  const Rational q(1, 4), h(1, 2);
  p.M = {{q, -8, -1, 9, 1, 0, 0}, {h, -12, -h, 3, 0, 1, 0}, {0, 0, 1, 0, 0, 0, 1}};
  p.c = row({0, 0, 1});
  p.w = {-Rational(3, 4), 20, -h, 6, 0, 0, 0};
  const StandardSolution s = solve_verified(p);
  ASSERT_EQ(s.status, Status::optimal);
  EXPECT_EQ(s.value, Rational(-5, 4));
  EXPECT_TRUE(verify(p, s));
}

TEST(VerifiedLp, HighlyDegenerateConeProblems) {
  // maximize a random c over {A x <= 0, sum-bound <= 1}: every vertex but one sits at 0.
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> u(-5, 5);
  for (int k = 0; k < 300; ++k) {
    Problem p;
    p.num_vars = 2 + rng() % 6;
    const std::size_t m = 3 + rng() % 30;
    for (std::size_t i = 0; i <= m; ++i) {
      RVector a(p.num_vars);
      for (auto& x : a) x = u(rng);
      p.A.push_back(a);
      p.b.emplace_back(i == m ? 1 : 0);
    }
    p.c = p.A.back();
    // many duplicate and opposite rows: ties everywhere
    for (std::size_t i = 0; i < m / 3; ++i) p.A.push_back(p.A[i]), p.b.emplace_back(0);
    expect_agrees(p, "case " + std::to_string(k));
  }
}

TEST(VerifiedLp, IllConditionedNumbersStillExact) {
  // Rows whose float images are (nearly) equal: the float run may pick a wrong basis; the
  // exact check must then catch it and the exact simplex answer.
  const Integer big("1000000000000000000000");
  Problem p;
  p.num_vars = 2;
  p.A = {{Rational(big + 1), Rational(big)}, {Rational(big), Rational(big - 1)}, {-1, 0}, {0, -1}};
  p.b = {Rational(big), Rational(big), 0, 0};
  p.c = row({1, 1});
  expect_agrees(p, "near-parallel rows");
  p.c = row({1, -1});
  expect_agrees(p, "near-parallel rows, other objective");
}

TEST(VerifiedLp, SizeMismatchIsAnInputError) {
  Problem p{2, {row({1, 2, 3})}, row({0}), {}, {}};
  EXPECT_THROW(solve_verified(p), InputError);
  StandardProblem q{{row({1, 0})}, row({1, 2}), {}, {}};
  EXPECT_THROW(solve_verified(q), InputError);
}

}  // namespace
}  // namespace polycone::lp
