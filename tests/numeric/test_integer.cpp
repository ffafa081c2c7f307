#include "polycone/numeric/integer.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "polycone/errors.hpp"

namespace polycone {
namespace {

Rational parsed(const std::string& s) {
  Rational r;
  EXPECT_TRUE(parse_rational(s, r)) << s;
  return r;
}

TEST(ParseRational, IntegersFractionsDecimals) {
  EXPECT_EQ(parsed("-12"), Rational(-12));
  EXPECT_EQ(parsed("+7"), Rational(7));
  EXPECT_EQ(parsed("3/6"), Rational(1, 2));
  EXPECT_EQ(parsed("-3/4"), Rational(-3, 4));
  EXPECT_EQ(parsed("0.1"), Rational(1, 10));  // the exact decimal, not the double
  EXPECT_EQ(parsed("-.5"), Rational(-1, 2));
  EXPECT_EQ(parsed("2."), Rational(2));
  EXPECT_EQ(parsed("1.5e-3"), Rational(3, 2000));
  EXPECT_EQ(parsed("1E3"), Rational(1000));
  // leading zeros are decimal, never octal
  EXPECT_EQ(parsed("010/03"), Rational(10, 3));
  EXPECT_EQ(parsed("08"), Rational(8));
  EXPECT_EQ(parsed("0.125"), Rational(1, 8));
  EXPECT_EQ(parsed("-0.0009765625"), Rational(-1, 1024));
  EXPECT_EQ(parsed("123456789012345678901234567890"),
            Rational(Integer("123456789012345678901234567890")));
}

TEST(ParseRational, RejectsNonNumbers) {
  Rational r(5);
  for (const char* bad : {"", "abc", "nan", "NaN", "inf", "-inf", "1/0", "1/", "/2", "1.2.3",
                          "1e", "e5", "--1", "1e99999999", "0x10", "1,5", "."}) {
    EXPECT_FALSE(parse_rational(bad, r)) << bad;
  }
  EXPECT_EQ(r, Rational(5));  // untouched
}

TEST(RationalFromDouble, IsExact) {
  EXPECT_EQ(rational_from_double(0.5), Rational(1, 2));
  // 0.1 as a double is 3602879701896397 / 2^55
  EXPECT_EQ(rational_from_double(0.1), Rational(Integer(3602879701896397), Integer(1) << 55));
  EXPECT_THROW(rational_from_double(std::numeric_limits<double>::quiet_NaN()), InputError);
  EXPECT_THROW(rational_from_double(std::numeric_limits<double>::infinity()), InputError);
}

TEST(PrimitiveVectors, ScaleByPositiveFactors) {
  EXPECT_EQ(primitive_integer_vector({Rational(1, 2), Rational(-1, 3), Rational(0)}),
            (Vector{3, -2, 0}));
  Vector v{4, -6, 8};
  make_primitive(v);
  EXPECT_EQ(v, (Vector{2, -3, 4}));
  Vector z{0, 0};
  make_primitive(z);
  EXPECT_EQ(z, (Vector{0, 0}));
  EXPECT_EQ(dot(Vector{1, 2, 3}, Vector{4, -5, 6}), Integer(12));
}

}  // namespace
}  // namespace polycone
