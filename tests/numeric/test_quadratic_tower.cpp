// The tower of quadratic fields behind the fixture poses (src/numeric/quadratic_tower.hpp):
// exact signs against identities worked by hand, where the doubles' filter must decline and
// the exact rule decide, and the canonical roots of rational radicands.
#include <gtest/gtest.h>

#include <cmath>

#include "numeric/quadratic_tower.hpp"

namespace polycone::detail {
namespace {

TEST(QuadraticTower, IdentitiesAreExactlyZero) {
  QuadraticTower t;
  const Surd r2 = t.adjoin_sqrt(Rational(2));
  const Surd r3 = t.lift(t.adjoin_sqrt(Rational(3)));
  const Surd r2l = t.lift(r2);
  EXPECT_EQ(t.levels(), 2U);
  // sqrt 6 is sqrt 2 sqrt 3: no new level, and (sqrt 2 + sqrt 3)^2 = 5 + 2 sqrt 6.
  const Surd r6 = t.adjoin_sqrt(Rational(6));
  EXPECT_EQ(t.levels(), 2U);
  const Surd sum = t.add(r2l, r3);
  EXPECT_EQ(t.sign(t.sub(t.mul(sum, sum), t.add(t.constant(5), t.scale(r6, 2)))), 0);
  // sqrt 8 = 2 sqrt 2 and sqrt(9/4) = 3/2: no new level either.
  EXPECT_EQ(t.sign(t.sub(t.adjoin_sqrt(Rational(8)), t.scale(r2l, 2))), 0);
  EXPECT_TRUE(QuadraticTower::is_rational(t.adjoin_sqrt(Rational(9, 4))));
  EXPECT_EQ(t.levels(), 2U);
  // A rational element is recognised; an irrational one is not.
  EXPECT_TRUE(QuadraticTower::is_rational(t.mul(r6, r6)));
  EXPECT_FALSE(QuadraticTower::is_rational(r6));
}

TEST(QuadraticTower, SignsBeyondTheDoublesResolution) {
  QuadraticTower t;
  // sqrt(10^40 + 1) - 10^20 = 1 / (sqrt(10^40 + 1) + 10^20) ~ 5e-21: positive, far below
  // what a double of 10^20 resolves, so only the exact rule can tell.
  const Rational n = Rational(Integer("10000000000000000000000000000000000000000")) + 1;
  const Surd root = t.adjoin_sqrt(n);
  const Surd ten20 = t.constant(Rational(Integer("100000000000000000000")));
  EXPECT_EQ(t.sign(t.sub(root, ten20)), 1);
  EXPECT_EQ(t.sign(t.sub(ten20, root)), -1);
  // and 2 (sqrt(10^40 + 1) - 10^20) 10^20 is just below 1.
  const Surd gap = t.scale(t.sub(root, ten20), Rational(Integer("200000000000000000000")));
  EXPECT_EQ(t.sign(t.sub(gap, t.constant(1))), -1);
  EXPECT_EQ(t.sign(t.sub(gap, t.constant(Rational(999999, 1000000)))), 1);
}

TEST(QuadraticTower, ASurdRadicandOnTop) {
  QuadraticTower t;
  const Surd r2 = t.adjoin_sqrt(Rational(2));
  // sqrt(3 + 2 sqrt 2) = 1 + sqrt 2, though the tower adjoins it as a new root.
  const Surd radicand = t.add(t.constant(3), t.scale(r2, 2));
  const Surd top = t.adjoin_sqrt(radicand);
  EXPECT_EQ(t.levels(), 2U);
  const Surd one_plus = t.add(t.constant(1), t.lift(r2));
  EXPECT_EQ(t.sign(t.sub(top, one_plus)), 0);
  EXPECT_EQ(t.sign(t.sub(t.mul(top, top), t.lift(radicand))), 0);
  // The nearest neighbours on either side, by 10^-30.
  const Rational tiny(1, Integer("1000000000000000000000000000000"));
  EXPECT_EQ(t.sign(t.sub(top, t.add(one_plus, t.constant(tiny)))), -1);
  EXPECT_EQ(t.sign(t.sub(top, t.sub(one_plus, t.constant(tiny)))), 1);
  EXPECT_NEAR(t.value(top), 1 + std::sqrt(2.0), 1e-15);
}

TEST(QuadraticTower, FilteredComparisonsAgreeWithExactOnes) {
  QuadraticTower t;
  const Surd a = t.adjoin_sqrt(Rational(5));
  const Surd b = t.lift(t.adjoin_sqrt(Rational(7)));
  const Surd al = t.lift(a);
  // (sqrt 5)(sqrt 7) - (sqrt 35): exactly 0; the filter must not claim a sign.
  const Surd r35 = t.adjoin_sqrt(Rational(35));
  EXPECT_EQ(t.filtered_difference_sign(al, b, r35, t.constant(1)), 2);
  EXPECT_EQ(t.sign(t.sub(t.mul(al, b), r35)), 0);
  // A clear case: sqrt 5 sqrt 7 > 5.
  EXPECT_EQ(t.filtered_difference_sign(al, b, t.constant(5), t.constant(1)), 1);
  // x^2 + y^2 - c: 5 + 7 - 12 = 0 exactly (declined), 5 + 7 - 11 > 0 (settled).
  EXPECT_EQ(t.filtered_norm_sign(al, b, Rational(12)), 2);
  EXPECT_EQ(t.filtered_norm_sign(al, b, Rational(11)), 1);
}

}  // namespace
}  // namespace polycone::detail
