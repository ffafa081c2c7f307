// White-box tests of the double description's integer kernels (src/cone/arithmetic.hpp)
// and of the canonical form in machine integers (src/cone/canonical_machine.hpp), each
// against GMP on seeded random numbers. A wrong gcd or an unnoticed overflow here would
// give a valid but non-canonical (or wrong) answer far away, so they are checked directly.
#include <gtest/gtest.h>

#include <optional>
#include <random>
#include <vector>

#include "cone/arithmetic.hpp"
#include "cone/canonical_machine.hpp"
#include "polycone/linalg/elimination.hpp"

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
    auto draw = [&] {
      return static_cast<std::int64_t>(rng() & static_cast<std::uint64_t>(mask)) - mask / 2;
    };
    std::int64_t a = draw(), b = draw(), x[6], y[6];
    for (int j = 0; j < 6; ++j)
      // times 6 (common factors) only where that cannot overflow the test's own int64
      x[j] = draw() * (k % 3 == 0 && bits <= 60 ? 6 : 1),
      y[j] = draw() * (k % 3 == 0 && bits <= 60 ? 6 : 1);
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

// The 128-bit tier's wide steps (products past 128 bits formed in GMP, narrowed back when
// the primitive result fits): combinations and dot products of numbers of up to 126 bits
// with large common factors and zeros, against GMP: equal when no Overflow is thrown, and
// an Overflow only when the result does not fit, leaving the output (here also x) as it was.
TEST(ArithmeticKernels, WideCombinationsOf128BitNumbersAgreeWithGmpOrOverflow) {
  std::mt19937_64 rng(129);
  const Arith<Int128> a128;
  const Arith<mpz_class> gmp;
  auto signed_of = [&](UInt128 u) {
    const auto v = static_cast<Int128>(u >> 2);  // < 2^126
    return rng() % 2 ? v : -v;
  };
  auto mpz_of = [](Int128 v) {
    const Integer m = to_mpz(v < 0 ? UInt128(0) - static_cast<UInt128>(v) : UInt128(v));
    return v < 0 ? Integer(-m) : m;
  };
  int wide = 0, overflowed = 0, dots = 0;
  for (int k = 0; k < 4000; ++k) {
    const int bits = 2 + static_cast<int>(rng() % 125);
    const int common_bits = static_cast<int>(rng() % (bits > 2 ? bits - 1 : 1));
    const UInt128 common = random_u128(rng, 1 + common_bits) | 1;
    const int rest = bits - common_bits;
    auto draw = [&](bool may_be_zero) -> Int128 {
      if (may_be_zero && rng() % 4 == 0) return 0;
      return signed_of((random_u128(rng, rest) * common) << 2);
    };
    Int128 a = draw(false), b = draw(false), x[7], y[7];
    for (int j = 0; j < 7; ++j) x[j] = draw(true), y[j] = draw(true);
    mpz_class ga = mpz_of(a), gb = mpz_of(b), gx[7], gy[7], gw[7];
    for (int j = 0; j < 7; ++j) gx[j] = mpz_of(x[j]), gy[j] = mpz_of(y[j]);
    gmp.combine_normalized(gw, ga, gx, gb, gy, 7);
    Int128 before[7];
    std::copy(x, x + 7, before);
    try {
      a128.combine_normalized(x, a, x, b, y, 7);  // out = x, as the kernel allows
      for (int j = 0; j < 7; ++j) ASSERT_EQ(mpz_of(x[j]), gw[j]) << k;
      ++wide;
    } catch (const Overflow&) {
      ++overflowed;
      bool fits = true;
      for (auto& v : gw) fits = fits && mpz_sizeinbase(v.get_mpz_t(), 2) <= 127;
      ASSERT_FALSE(fits) << k;
      for (int j = 0; j < 7; ++j) ASSERT_EQ(x[j], before[j]) << k;
    }
    std::copy(before, before + 7, x);
    mpz_class dot = 0;
    for (int j = 0; j < 7; ++j) dot += gx[j] * gy[j];
    const std::uint32_t at[3] = {1, 4, 6};
    mpz_class dot_at = gx[1] * gy[1] + gx[4] * gy[4] + gx[6] * gy[6];
    try {
      ASSERT_EQ(mpz_of(a128.dot(x, y, 7)), dot) << k;
      ++dots;
    } catch (const Overflow&) {
      ASSERT_GT(mpz_sizeinbase(dot.get_mpz_t(), 2), 127u) << k;
    }
    try {
      ASSERT_EQ(mpz_of(a128.dot_at(x, y, at, 3)), dot_at) << k;
    } catch (const Overflow&) {
      ASSERT_GT(mpz_sizeinbase(dot_at.get_mpz_t(), 2), 127u) << k;
    }
  }
  EXPECT_GT(wide, 500);
  EXPECT_GT(overflowed, 500);
  EXPECT_GT(dots, 100);
}

// The GMP tier's kernels that reuse numbers from call to call (dot_into into a scratch
// value, normalize's gcd kept by the thread): on a run of random vectors of mixed sizes,
// large ones before small ones (a stale limb would show), each result against the
// expression computed afresh by gmpxx.
TEST(ArithmeticKernels, GmpKernelsThatReuseNumbersAgreeWithFreshOnes) {
  std::mt19937_64 rng(7);
  const Arith<mpz_class> gmp;
  mpz_class scratch;  // reused by every dot_into below
  for (int k = 0; k < 3000; ++k) {
    const int words = 1 + static_cast<int>(rng() % (k % 2 == 0 ? 6 : 1));
    auto draw = [&] {
      mpz_class v = 0;
      for (int w = 0; w < words; ++w) v = (v << 64) + static_cast<unsigned long>(rng());
      if (rng() % 4 == 0) v = 0;
      return rng() % 2 == 0 ? mpz_class(-v) : v;
    };
    mpz_class x[7], y[7];
    const mpz_class common = static_cast<unsigned long>(1 + rng() % (k % 3 == 0 ? 1000 : 1));
    for (int j = 0; j < 7; ++j) x[j] = draw() * common, y[j] = draw();
    mpz_class fresh = 0;
    for (int j = 0; j < 7; ++j) fresh += x[j] * y[j];
    dot_into(gmp, scratch, x, y, 7);
    ASSERT_EQ(scratch, fresh) << k;
    const std::uint32_t at[3] = {0, 3, 6};
    dot_at_into(gmp, scratch, x, y, at, 3);
    ASSERT_EQ(scratch, mpz_class(x[0] * y[0] + x[3] * y[3] + x[6] * y[6])) << k;
    mpz_class g = 0;
    for (const auto& v : x) g = gcd(g, v);
    mpz_class expected[7];
    for (int j = 0; j < 7; ++j) expected[j] = g == 0 ? x[j] : mpz_class(x[j] / g);
    gmp.normalize(x, 7);
    for (int j = 0; j < 7; ++j) ASSERT_EQ(x[j], expected[j]) << k << " " << j;
  }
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
    const SpanForm exact = *MachineCanonical<mpz_class>(dim)(g);  // (GMP: always an answer)
    for (const auto& ray : exact.rays)
      for (const auto& l : exact.lines) ASSERT_EQ(dot(ray, l), 0) << k;
    try {
      // no answer: the bound on the projection's system passes 128 bits (solve_bits)
      if (const std::optional<SpanForm> machine = MachineCanonical<Int128>(dim)(r)) {
        ASSERT_EQ(machine->lines, exact.lines) << k;
        ASSERT_EQ(machine->rays, exact.rays) << k;
        ++fitted;
      }
    } catch (const Overflow&) {
    }
  }
  EXPECT_GT(fitted, 200);
}

TEST(ArithmeticKernels, CanonicalFormFromTheRowsEqualsTheOneFromTheLines) {
  // the two routes of MachineCanonical on the same cone: its lineality space L given by a
  // basis of lines (scrambled, as a double description leaves them), or as the kernel of
  // rows through their echelon form; random rays. Both must give the same bytes.
  std::mt19937_64 rng(31);
  int fitted = 0;
  for (int k = 0; k < 400; ++k) {
    const std::size_t dim = 2 + rng() % 9, m = 1 + rng() % (dim + 2);
    Matrix rows(m, Vector(dim));
    for (auto& r : rows)
      for (auto& x : r) x = static_cast<long>(rng() % 13) - 6;
    if (k % 3 == 0) rows.push_back(rows[0]);  // dependent rows
    const Matrix kernel = nullspace(rows, dim);
    DDResult<mpz_class> from_lines;
    from_lines.dim = dim;
    for (std::size_t i = 0; i < kernel.size(); ++i) {
      // line i: kernel[i] plus a multiple of the next one (the same span)
      const long c = i + 1 < kernel.size() ? static_cast<long>(rng() % 5) : 0;
      for (std::size_t j = 0; j < dim; ++j) {
        Integer x = kernel[i][j];
        if (c != 0) x += c * kernel[i + 1][j];
        from_lines.lines.push_back(x);
      }
    }
    const std::size_t rays = rng() % 5;
    for (std::size_t i = 0; i < rays * dim; ++i)
      from_lines.rays.push_back(static_cast<long>(rng() % 41) - 20);
    DDResult<mpz_class> from_rows;
    from_rows.dim = dim;
    from_rows.rays = from_lines.rays;
    const std::vector<mpz_class> rays_in = from_lines.rays;  // GMP's canonical form takes them
    std::vector<mpz_class> flat;
    for (const auto& r : rows) flat.insert(flat.end(), r.begin(), r.end());
    const RowEchelon<mpz_class> e =
        MachineCanonical<mpz_class>::row_echelon_from_right(flat.data(), rows.size(), dim);
    ASSERT_EQ(e.rank() + kernel.size(), dim) << k;
    const SpanForm a = *MachineCanonical<mpz_class>(dim)(from_lines);
    const SpanForm b = *MachineCanonical<mpz_class>(dim)(from_rows, e);
    ASSERT_EQ(a.lines, kernel) << k;
    ASSERT_EQ(a.lines, b.lines) << k;
    ASSERT_EQ(a.rays, b.rays) << k;
    // and in 64-bit integers, where they fit
    try {
      std::vector<std::int64_t> flat64;
      for (const auto& x : flat) flat64.push_back(x.get_si());
      DDResult<std::int64_t> r64;
      r64.dim = dim;
      for (const auto& x : rays_in) r64.rays.push_back(x.get_si());
      const auto e64 =
          MachineCanonical<std::int64_t>::row_echelon_from_right(flat64.data(), rows.size(), dim);
      if (const std::optional<SpanForm> c = MachineCanonical<std::int64_t>(dim)(r64, e64)) {
        ASSERT_EQ(c->lines, b.lines) << k;
        ASSERT_EQ(c->rays, b.rays) << k;
        ++fitted;
      }
    } catch (const Overflow&) {
    }
  }
  EXPECT_GT(fitted, 100);
}

// The 64-bit tier reads an input number off its limbs (Arith<int64>::from_integer): every
// number of the symmetric range |x| < 2^63 exactly, and an Overflow for everything else,
// against GMP's own fits_slong_p (which also admits -2^63, whose negation would not fit).
TEST(ArithmeticKernels, InputNumbersReadIn64BitsOrOverflow) {
  const Integer two63 = Integer(1) << 63;
  std::vector<Integer> xs = {0,
                             1,
                             -1,
                             two63 - 1,
                             -(two63 - 1),
                             two63,
                             -two63,
                             two63 + 1,
                             -(two63 + 1),
                             Integer(1) << 64,
                             -(Integer(1) << 64),
                             (Integer(1) << 64) - 1,
                             (Integer(1) << 200) + 5};
  std::mt19937_64 rng(64);
  xs.reserve(xs.size() + 2000);
  for (int k = 0; k < 2000; ++k) {
    Integer x = static_cast<unsigned long>(rng() >> (rng() % 64));
    if (k % 3 == 0) x = (x << 64) + static_cast<unsigned long>(rng());
    xs.push_back(k % 2 ? x : Integer(-x));
  }
  for (const Integer& x : xs) {
    const bool fits = x.fits_slong_p() && x != -two63;
    std::optional<std::int64_t> v;
    try {
      v = Arith<std::int64_t>::from_integer(x);
    } catch (const Overflow&) {
    }
    ASSERT_EQ(v.has_value(), fits) << x;
    if (v) {
      ASSERT_EQ(Integer(static_cast<long>(*v)), x);
    }
  }
}

// normalize divides a vector by the gcd of its entries (a division only where an entry is
// at least 16 times the running gcd, else the binary gcd alone): against GMP's gcd, on
// vectors with large and small common factors, zeros and signs.
TEST(ArithmeticKernels, NormalizeDividesByTheGcdOfTheEntries) {
  std::mt19937_64 rng(77);
  for (int k = 0; k < 20000; ++k) {
    const std::size_t n = 1 + rng() % 8;
    const std::int64_t common = 1 + static_cast<std::int64_t>(rng() % (k % 2 ? 7 : 100000));
    std::vector<std::int64_t> x(n);
    for (auto& v : x) {
      const int bits = 1 + static_cast<int>(rng() % 40);
      v = rng() % 5 == 0 ? 0 : static_cast<std::int64_t>(rng() >> (64 - bits)) * common;
      if (rng() % 2) v = -v;
    }
    Integer g = 0;
    for (auto v : x) {
      const Integer e = static_cast<long>(v);
      mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), e.get_mpz_t());
    }
    std::vector<std::int64_t> y = x;
    CheckedArith<std::int64_t>::normalize(y.data(), n);
    for (std::size_t i = 0; i < n; ++i) {
      const Integer want =
          g == 0 ? Integer(static_cast<long>(x[i])) : Integer(Integer(static_cast<long>(x[i])) / g);
      ASSERT_EQ(Integer(static_cast<long>(y[i])), want) << k << " " << i;
    }
  }
}

}  // namespace
}  // namespace polycone::detail
