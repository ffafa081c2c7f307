#pragma once
// Fraction-free pivoting's exact steps, per arithmetic (internal): reverse search's pivots
// (reverse_search.cpp) and the closed form's Bareiss-Jordan solve (simplicial.hpp).
#include <cstdint>
#include <stdexcept>

#include "arithmetic.hpp"

namespace polycone::detail {

// The two operations of fraction-free pivoting, per arithmetic:
//   x = (x * p - c * d) / den, exactly (den divides it), and sign(a * b - c * d);
// den is given as a Divisor, made once per pivot (divisor(den)).
template <class T>
struct PivotOps;

// Machine integers: the products in W (int128 for both widths), every step checked.
template <class T, class W>
struct CheckedPivotOps {
  using Divisor = T;
  static Divisor divisor(T den) { return den; }
  static W diff(T a, T b, T c, T d) {
    W ab, cd, x;
    if (__builtin_mul_overflow(static_cast<W>(a), static_cast<W>(b), &ab) ||
        __builtin_mul_overflow(static_cast<W>(c), static_cast<W>(d), &cd) ||
        __builtin_sub_overflow(ab, cd, &x))
      throw Overflow{};
    return x;
  }
  static void cross_div(T& x, T p, T c, T d, T den) {
    const W v = diff(x, p, c, d);
    const W q = v / den;
    if (q * den != v) throw std::logic_error("fraction-free pivoting: a division is not exact");
    if (q != static_cast<W>(static_cast<T>(q))) throw Overflow{};  // does not fit in T
    x = static_cast<T>(q);
  }
  static int cross_sign(T a, T b, T c, T d) {
    const W v = diff(a, b, c, d);
    return (v > 0) - (v < 0);
  }
  static void negate(T& x) {
    if (__builtin_sub_overflow(T(0), x, &x)) throw Overflow{};
  }
  static int sign(T x) { return (x > 0) - (x < 0); }
  static void add(T& x, T a) {
    if (__builtin_add_overflow(x, a, &x)) throw Overflow{};
  }
};

// 64-bit integers, as lrs's 64-bit arithmetic but with every result checked: the products
// in 128 bits (two 64-bit factors cannot overflow them, nor can their difference: each
// product lies in [-2^126 + 2^63, 2^126]), and the exact division by den = 2^k o (o odd)
// without a division: q = (v >> k) * o^-1 modulo 2^64, which is the quotient when it fits
// in 64 bits. It does when v does (|q| <= |v|, den >= 1); otherwise q is checked by
// q * den == v in 128 bits (a quotient that does not fit fails it: Overflow).
template <>
struct PivotOps<std::int64_t> : CheckedPivotOps<std::int64_t, Int128> {
  using T = std::int64_t;
  struct Divisor {
    T den;
    int shift;
    std::uint64_t inverse;  // of den >> shift, modulo 2^64
  };
  static Divisor divisor(T den) {
    const int k = __builtin_ctzll(static_cast<std::uint64_t>(den));
    const std::uint64_t o = static_cast<std::uint64_t>(den) >> k;
    std::uint64_t x = o;                         // o * o = 1 modulo 8: 3 bits
    for (int i = 0; i < 5; ++i) x *= 2 - o * x;  // Newton: 6, 12, 24, 48, 96 bits
    return Divisor{den, k, x};
  }
  static Int128 diff(T a, T b, T c, T d) {
    return static_cast<Int128>(a) * b - static_cast<Int128>(c) * d;
  }
  static void cross_div(T& x, T p, T c, T d, const Divisor& den) {
    const Int128 v = diff(x, p, c, d);
    const T low = static_cast<T>(v);
    if (static_cast<Int128>(low) == v) {
      x = static_cast<T>(static_cast<std::uint64_t>(low >> den.shift) * den.inverse);
      return;
    }
    const T q = static_cast<T>(static_cast<std::uint64_t>(v >> den.shift) * den.inverse);
    if (static_cast<Int128>(q) * den.den != v) throw Overflow{};  // does not fit in 64 bits
    x = q;
  }
  static int cross_sign(T a, T b, T c, T d) {
    const Int128 v = diff(a, b, c, d);
    return (v > 0) - (v < 0);
  }
};
template <>
struct PivotOps<Int128> : CheckedPivotOps<Int128, Int128> {};

template <>
struct PivotOps<mpz_class> {
  using T = mpz_class;
  using Divisor = const T&;
  static const T& divisor(const T& den) { return den; }
  static void cross_div(T& x, const T& p, const T& c, const T& d, const T& den) {
    mpz_mul(x.get_mpz_t(), x.get_mpz_t(), p.get_mpz_t());
    if (sgn(c) != 0) mpz_submul(x.get_mpz_t(), c.get_mpz_t(), d.get_mpz_t());
    mpz_divexact(x.get_mpz_t(), x.get_mpz_t(), den.get_mpz_t());
  }
  static int cross_sign(const T& a, const T& b, const T& c, const T& d) {
    thread_local T ab, cd;
    mpz_mul(ab.get_mpz_t(), a.get_mpz_t(), b.get_mpz_t());
    mpz_mul(cd.get_mpz_t(), c.get_mpz_t(), d.get_mpz_t());
    const int cmp = mpz_cmp(ab.get_mpz_t(), cd.get_mpz_t());
    return (cmp > 0) - (cmp < 0);
  }
  static void negate(T& x) { mpz_neg(x.get_mpz_t(), x.get_mpz_t()); }
  static int sign(const T& x) { return sgn(x); }
  static void add(T& x, const T& a) { x += a; }
};

}  // namespace polycone::detail
