// White-box tests of the double description's integer kernels (src/cone/arithmetic.hpp)
// and of the canonical form in machine integers (src/cone/canonical_machine.hpp), each
// against GMP on seeded random numbers. A wrong gcd or an unnoticed overflow here would
// give a valid but non-canonical (or wrong) answer far away, so they are checked directly.
#include <gtest/gtest.h>

#include <random>

#include "cone/arithmetic.hpp"
#include "cone/canonical_machine.hpp"

namespace polycone::detail {
namespace {

Integer to_mpz(UInt128 u) {
  return (Integer(static_cast<unsigned long>(u >> 64)) << 64) +
         Integer(static_cast<unsigned long>(u & ~std::uint64_t(0)));
}

// Random 128-bit numbers of random bit length, with a random common power of two and a
// random common odd factor, so that large gcds occur.
UInt128 random_u128(std::mt19937_64& rng, int bits) {
  UInt128 u = (static_cast<UInt128>(rng()) << 64) | rng();
  return bits >= 128 ? u : u & ((static_cast<UInt128>(1) << bits) - 1);
}

TEST(ArithmeticKernels, GcdAgreesWithGmp) {
  std::mt19937_64 rng(128);
  for (int k = 0; k < 20000; ++k) {
    const int shift = static_cast<int>(rng() % 70);
    const UInt128 common = random_u128(rng, 1 + static_cast<int>(rng() % 40)) | 1;
    UInt128 a = random_u128(rng, 1 + static_cast<int>(rng() % 50)) * common;
    UInt128 b = random_u128(rng, 1 + static_cast<int>(rng() % 50)) * common;
    if (shift + 90 < 127) {
      a <<= shift;
      b <<= shift;
    }
    Integer g;
    mpz_gcd(g.get_mpz_t(), to_mpz(a).get_mpz_t(), to_mpz(b).get_mpz_t());
    ASSERT_EQ(to_mpz(gcd_u128(a, b)), g) << k;
    const auto a64 = static_cast<std::uint64_t>(a), b64 = static_cast<std::uint64_t>(b);
    mpz_gcd(g.get_mpz_t(), to_mpz(a64).get_mpz_t(), to_mpz(b64).get_mpz_t());
    ASSERT_EQ(to_mpz(gcd_u64(a64, b64)), g) << k;
  }
}

TEST(ArithmeticKernels, CombinationsAgreeWithGmpOrOverflow) {
  // w = primitive(a x - b y) in 64 bits (with 128-bit intermediates) and in checked 128
  // bits, against GMP: equal when no Overflow is thrown
  std::mt19937_64 rng(64);
  const Arith<std::int64_t> a64;
  const Arith<Int128> a128;
  const Arith<mpz_class> gmp;
  int narrow = 0, overflowed = 0;
  for (int k = 0; k < 20000; ++k) {
    const int bits = 2 + static_cast<int>(rng() % 61);
    const std::int64_t mask = (std::int64_t(1) << bits) - 1;
    auto draw = [&] { return static_cast<std::int64_t>(rng() & static_cast<std::uint64_t>(mask)) - mask / 2; };
    std::int64_t a = draw(), b = draw(), x[6], y[6];
    for (int j = 0; j < 6; ++j) x[j] = draw() * (k % 3 == 0 ? 6 : 1), y[j] = draw() * (k % 3 == 0 ? 6 : 1);
    mpz_class ga = a, gb = b, gx[6], gy[6], gw[6];
    for (int j = 0; j < 6; ++j) gx[j] = static_cast<long>(x[j]), gy[j] = static_cast<long>(y[j]);
    gmp.combine_normalized(gw, ga, gx, gb, gy, 6);
    std::int64_t w[6];
    try {
      a64.combine_normalized(w, a, x, b, y, 6);
      for (int j = 0; j < 6; ++j) ASSERT_EQ(Integer(static_cast<long>(w[j])), gw[j]) << k;
      ++narrow;
    } catch (const Overflow&) {
      ++overflowed;
      // then the primitive result really does not fit in 64 bits
      bool fits = true;
      for (auto& v : gw) fits = fits && v.fits_slong_p() && v != LONG_MIN;
      ASSERT_FALSE(fits) << k;
    }
    Int128 wx[6], wy[6], ww[6];
    for (int j = 0; j < 6; ++j) wx[j] = x[j], wy[j] = y[j];
    a128.combine_normalized(ww, a, wx, b, wy, 6);  // products < 2^126: never overflows
    for (int j = 0; j < 6; ++j) ASSERT_EQ(Arith<Int128>::to_integer(ww[j]), gw[j]) << k;
  }
  EXPECT_GT(narrow, 1000);
  EXPECT_GT(overflowed, 100);
}

TEST(ArithmeticKernels, MachineCanonicalFormEqualsGmps) {
  // random rays and line bases (entries up to 2^10..2^40): the canonical form in 128 bits,
  // where it fits, equals the one in GMP; and GMP's is orthogonal to the lines
  std::mt19937_64 rng(7);
  int fitted = 0;
  for (int k = 0; k < 600; ++k) {
    const std::size_t dim = 3 + rng() % 6, lines = 1 + rng() % (dim - 1), rays = rng() % 6;
    const int bits = 4 + static_cast<int>(rng() % 37);
    DDResult<Int128> r;
    r.dim = dim;
    for (std::size_t i = 0; i < (lines + rays) * dim; ++i) {
      const Int128 v = static_cast<Int128>(rng() % (std::uint64_t(1) << bits)) -
                       static_cast<Int128>(std::uint64_t(1) << (bits - 1));
      (i < lines * dim ? r.lines : r.rays).push_back(v);
    }
    DDResult<mpz_class> g;
    g.dim = dim;
    g.lines = widened<mpz_class>(r.lines);
    g.rays = widened<mpz_class>(r.rays);
    const SpanForm exact = MachineCanonical<mpz_class>(dim)(g);
    for (const auto& ray : exact.rays)
      for (const auto& l : exact.lines) ASSERT_EQ(dot(ray, l), 0) << k;
    try {
      const SpanForm machine = MachineCanonical<Int128>(dim)(r);
      ASSERT_EQ(machine.lines, exact.lines) << k;
      ASSERT_EQ(machine.rays, exact.rays) << k;
      ++fitted;
    } catch (const Overflow&) {
    }
  }
  EXPECT_GT(fitted, 200);
}

}  // namespace
}  // namespace polycone::detail
