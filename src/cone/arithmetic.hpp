#pragma once
// Scalar kernels for the double description method, one per arithmetic:
// checked int64 and int128 (throw Overflow, so the caller restarts wider), GMP, double.
// The method only needs: sign, dot product, the fraction-free combination
// w = a * x - b * y, and normalization of a vector (gcd for integers, max-abs for double).
#include <gmpxx.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numeric>

#include "polycone/numeric/integer.hpp"

namespace polycone::detail {

// GCC's 128-bit integer; __extension__ keeps -Wpedantic quiet about it.
__extension__ typedef __int128 Int128;
__extension__ typedef unsigned __int128 UInt128;

/// Thrown by the checked machine-integer kernels; caught by the conversion driver.
struct Overflow {};

template <class T>
struct Arith;

// ---- checked machine integers ------------------------------------------------------
template <class T>
struct CheckedArith {
  static T mul(T a, T b) {
    T r;
    if (__builtin_mul_overflow(a, b, &r)) throw Overflow{};
    return r;
  }
  static T add(T a, T b) {
    T r;
    if (__builtin_add_overflow(a, b, &r)) throw Overflow{};
    return r;
  }
  static T sub(T a, T b) {
    T r;
    if (__builtin_sub_overflow(a, b, &r)) throw Overflow{};
    return r;
  }
  static T neg(T a) { return sub(T(0), a); }
  int sign(const T& a) const { return (a > 0) - (a < 0); }
  bool lex_less(const T& a, const T& b) const { return a < b; }
  T dot(const T* a, const T* b, std::size_t n) const {
    T s = 0;
    for (std::size_t i = 0; i < n; ++i) s = add(s, mul(a[i], b[i]));
    return s;
  }
  // out = a * x - b * y
  void combine(T* out, const T& a, const T* x, const T& b, const T* y, std::size_t n) const {
    for (std::size_t i = 0; i < n; ++i) out[i] = sub(mul(a, x[i]), mul(b, y[i]));
  }
  // x = a * x - b * y, in place
  void combine_into(T* x, const T& a, const T& b, const T* y, std::size_t n) const {
    combine(x, a, x, b, y, n);
  }
  void negate(T* x, std::size_t n) const {
    for (std::size_t i = 0; i < n; ++i) x[i] = neg(x[i]);
  }
  static T abs(T a) { return a < 0 ? neg(a) : a; }
  void normalize(T* x, std::size_t n) const {
    T g = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (x[i] != 0) {
        g = gcd(g, abs(x[i]));
        if (g == 1) return;
      }
    }
    if (g > 1)
      for (std::size_t i = 0; i < n; ++i) x[i] /= g;
  }
  static T gcd(T a, T b) {
    while (b != 0) {
      T t = a % b;
      a = b;
      b = t;
    }
    return a;
  }
};

template <>
struct Arith<std::int64_t> : CheckedArith<std::int64_t> {
  static std::int64_t from_integer(const Integer& x) {
    if (!x.fits_slong_p()) throw Overflow{};
    return x.get_si();
  }
  static Integer to_integer(std::int64_t v) { return Integer(static_cast<long>(v)); }
};

template <>
struct Arith<Int128> : CheckedArith<Int128> {
  static Int128 from_integer(const Integer& x) {
    if (mpz_sizeinbase(x.get_mpz_t(), 2) > 120) throw Overflow{};
    Integer a = x < 0 ? Integer(-x) : x;
    Integer hi = a >> 64;
    Integer lo = a - (hi << 64);
    UInt128 v = (static_cast<UInt128>(mpz_get_ui(hi.get_mpz_t())) << 64) |
                          mpz_get_ui(lo.get_mpz_t());
    Int128 r = static_cast<Int128>(v);
    return x < 0 ? -r : r;
  }
  static Integer to_integer(Int128 v) {
    const bool negative = v < 0;
    UInt128 u = negative ? -static_cast<UInt128>(v)
                                   : static_cast<UInt128>(v);
    Integer hi(static_cast<unsigned long>(u >> 64));
    Integer lo(static_cast<unsigned long>(u & ~std::uint64_t(0)));
    Integer r = (hi << 64) + lo;
    return negative ? Integer(-r) : r;
  }
};

// ---- GMP -----------------------------------------------------------------------------
template <>
struct Arith<mpz_class> {
  using T = mpz_class;
  static T from_integer(const Integer& x) { return x; }
  static Integer to_integer(const T& v) { return v; }
  T neg(const T& a) const { return -a; }
  int sign(const T& a) const { return sgn(a); }
  bool lex_less(const T& a, const T& b) const { return a < b; }
  T dot(const T* a, const T* b, std::size_t n) const {
    T s = 0;
    for (std::size_t i = 0; i < n; ++i) mpz_addmul(s.get_mpz_t(), a[i].get_mpz_t(), b[i].get_mpz_t());
    return s;
  }
  void combine(T* out, const T& a, const T* x, const T& b, const T* y, std::size_t n) const {
    for (std::size_t i = 0; i < n; ++i) {
      mpz_mul(out[i].get_mpz_t(), a.get_mpz_t(), x[i].get_mpz_t());
      mpz_submul(out[i].get_mpz_t(), b.get_mpz_t(), y[i].get_mpz_t());
    }
  }
  void combine_into(T* x, const T& a, const T& b, const T* y, std::size_t n) const {
    for (std::size_t i = 0; i < n; ++i) {
      mpz_mul(x[i].get_mpz_t(), a.get_mpz_t(), x[i].get_mpz_t());
      mpz_submul(x[i].get_mpz_t(), b.get_mpz_t(), y[i].get_mpz_t());
    }
  }
  void negate(T* x, std::size_t n) const {
    for (std::size_t i = 0; i < n; ++i) mpz_neg(x[i].get_mpz_t(), x[i].get_mpz_t());
  }
  void normalize(T* x, std::size_t n) const {
    mpz_class g = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (sgn(x[i]) != 0) {
        mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), x[i].get_mpz_t());
        if (g == 1) return;
      }
    }
    if (g > 1)
      for (std::size_t i = 0; i < n; ++i) mpz_divexact(x[i].get_mpz_t(), x[i].get_mpz_t(), g.get_mpz_t());
  }
};

// ---- double, with a tolerance --------------------------------------------------------
template <>
struct Arith<double> {
  using T = double;
  double eps = 1e-9;  // zero test on values of vectors scaled to max-abs 1
  double neg(double a) const { return -a; }
  int sign(double a) const { return a > eps ? 1 : (a < -eps ? -1 : 0); }
  bool lex_less(double a, double b) const { return a < b - eps; }
  double dot(const double* a, const double* b, std::size_t n) const {
    double s = 0;
    for (std::size_t i = 0; i < n; ++i) s += a[i] * b[i];
    return s;
  }
  void combine(double* out, double a, const double* x, double b, const double* y,
               std::size_t n) const {
    for (std::size_t i = 0; i < n; ++i) out[i] = a * x[i] - b * y[i];
  }
  void combine_into(double* x, double a, double b, const double* y, std::size_t n) const {
    combine(x, a, x, b, y, n);
  }
  void negate(double* x, std::size_t n) const {
    for (std::size_t i = 0; i < n; ++i) x[i] = -x[i];
  }
  void normalize(double* x, std::size_t n) const {
    double m = 0;
    for (std::size_t i = 0; i < n; ++i) m = std::fmax(m, std::fabs(x[i]));
    if (m == 0) return;
    // No snapping of small entries to zero: a row like a cyclic polytope's facet holds
    // entries 1e-15 of its largest that are exact, not noise.
    for (std::size_t i = 0; i < n; ++i) x[i] /= m;
  }
};

}  // namespace polycone::detail
