#include <gtest/gtest.h>

#include <limits>

#include "polycone/core/errors.hpp"
#include "polycone/numeric/integer.hpp"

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
  for (const char* bad : {"", "abc", "nan", "NaN", "inf", "-inf", "1/0", "1/", "/2", "1.2.3", "1e",
                          "e5", "--1", "1e99999999", "0x10", "1,5", "."}) {
    EXPECT_FALSE(parse_rational(bad, r)) << bad;
  }
  EXPECT_EQ(r, Rational(5));  // untouched
}

Integer power_of_ten(unsigned long k) {
  Integer p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, k);
  return p;
}

TEST(ParseRational, ExponentsBeyondADouble) {
  EXPECT_EQ(parsed("1e400"), Rational(power_of_ten(400)));
  EXPECT_EQ(parsed("-2.5E+400"), Rational(-25 * power_of_ten(399)));
  EXPECT_EQ(parsed("1e-400"), Rational(Integer(1), power_of_ten(400)));
  EXPECT_EQ(parsed("0e99999"), Rational(0));
  EXPECT_EQ(parsed("1e00000000000000000000003"), Rational(1000));  // leading zeros of an exponent
  // the limit itself is read, one past it is not
  EXPECT_EQ(parsed("1e100000"), Rational(power_of_ten(100000)));
  EXPECT_EQ(parsed("1e-100000"), Rational(Integer(1), power_of_ten(100000)));
  Rational r(5);
  EXPECT_EQ(parse_rational_status("1e100001", r), NumberStatus::exponent_out_of_range);
  EXPECT_EQ(parse_rational_status("1e-100001", r), NumberStatus::exponent_out_of_range);
  EXPECT_EQ(parse_rational_status("1e99999999999999999999999999", r),
            NumberStatus::exponent_out_of_range);
  EXPECT_EQ(r, Rational(5));
}

TEST(ParseRational, LongDecimalsAreFinite) {
  // 0.000...01 with 5,001 digits after the point: 10^-5001, which an exponent bound on the
  // shifted value used to reject as "not a finite number"
  const std::string tiny = "0." + std::string(5000, '0') + "1";
  EXPECT_EQ(parsed(tiny), Rational(Integer(1), power_of_ten(5001)));
  const std::string ones(5001, '1');
  Rational expected(Integer(ones + "5"), Integer(10));
  expected.canonicalize();
  EXPECT_EQ(parsed(ones + ".5"), expected);
  // kMaxNumberDigits digits are read, one more is refused
  const std::string at_limit(kMaxNumberDigits, '9');
  EXPECT_EQ(parsed(at_limit), Rational(power_of_ten(kMaxNumberDigits) - 1));
  Rational r;
  EXPECT_EQ(parse_rational_status(at_limit + "9", r), NumberStatus::too_many_digits);
  EXPECT_EQ(parse_rational_status(at_limit + "/3", r), NumberStatus::too_many_digits);
  EXPECT_EQ(parse_rational_status("0." + at_limit, r), NumberStatus::too_many_digits);
}

TEST(ParseRational, ReasonsForRejecting) {
  Rational r;
  EXPECT_EQ(parse_rational_status("abc", r), NumberStatus::not_a_number);
  EXPECT_EQ(parse_rational_status("1e", r), NumberStatus::not_a_number);
  EXPECT_EQ(parse_rational_status("information", r), NumberStatus::not_a_number);
  for (const char* word : {"nan", "-NaN", "+inf", "Infinity", "-INFINITY"}) {
    EXPECT_EQ(parse_rational_status(word, r), NumberStatus::not_finite) << word;
  }
  EXPECT_EQ(parse_rational_status("3/0", r), NumberStatus::zero_denominator);
  EXPECT_EQ(parse_rational_status("3/-000", r), NumberStatus::zero_denominator);
  EXPECT_EQ(parse_rational_status("3/-6", r), NumberStatus::ok);
  EXPECT_EQ(r, Rational(-1, 2));
}

TEST(ParseRational, FaultMessagesNameTheLimit) {
  EXPECT_EQ(number_fault(NumberStatus::exponent_out_of_range, "1e100001"),
            "'1e100001' has an exponent out of range, beyond polycone's limit of 100000 in "
            "magnitude");
  const std::string digits = number_fault(NumberStatus::too_many_digits, std::string(2000000, '7'));
  EXPECT_EQ(digits, "'" + std::string(40, '7') +
                        "...' has more digits than polycone's limit of 1000000 for one number");
  EXPECT_EQ(number_fault(NumberStatus::not_finite, "nan"), "'nan' is not a finite number");
  EXPECT_EQ(number_fault(NumberStatus::zero_denominator, "1/0"), "'1/0' has a zero denominator");
  EXPECT_EQ(number_fault(NumberStatus::not_a_number, "x"), "'x' is not a number");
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
