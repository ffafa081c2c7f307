#pragma once
// Scalar kernels for the double description method, one per arithmetic:
// checked int64 and int128 (a step whose intermediates overflow is formed wider, in 128
// bits or in GMP, and throws Overflow only when its result does not fit, so the caller
// goes on wider), GMP, double.
// The method only needs: sign, dot product, the fraction-free combination
// w = a * x - b * y made primitive, and normalization of a vector (gcd for integers, max-abs for
// double).
#include <gmpxx.h>

#include <algorithm>
#include <bit>
#include <climits>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <type_traits>
#include <utility>
#include <vector>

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

/// Binary (Stein) gcd of unsigned machine integers: shifts and subtractions, no division,
/// which for 128 bits would be a slow library call.
inline std::uint64_t gcd_u64(std::uint64_t a, std::uint64_t b) {
  if (a == 0) return b;
  if (b == 0) return a;
  const int shift = std::countr_zero(a | b);
  a >>= std::countr_zero(a);
  do {
    b >>= std::countr_zero(b);
    if (a > b) std::swap(a, b);
    b -= a;
  } while (b != 0);
  return a << shift;
}

inline int ctz_u128(UInt128 x) {
  const auto lo = static_cast<std::uint64_t>(x);
  return lo != 0 ? std::countr_zero(lo)
                 : 64 + std::countr_zero(static_cast<std::uint64_t>(x >> 64));
}

inline UInt128 gcd_u128(UInt128 a, UInt128 b) {
  if (a == 0) return b;
  if (b == 0) return a;
  if ((a >> 64) == 0 && (b >> 64) == 0)
    return gcd_u64(static_cast<std::uint64_t>(a), static_cast<std::uint64_t>(b));
  const int shift = ctz_u128(a | b);
  a >>= ctz_u128(a);
  do {
    b >>= ctz_u128(b);
    if (a > b) std::swap(a, b);
    b -= a;
    if ((a >> 64) == 0 && (b >> 64) == 0)
      return static_cast<UInt128>(
                 gcd_u64(static_cast<std::uint64_t>(a), static_cast<std::uint64_t>(b)))
             << shift;
  } while (b != 0);
  return a << shift;
}

// n numbers of scratch for one combination: on the stack up to 64 (the common case: no
// allocation per ray), else on the heap.
template <class W>
class ScratchNumbers {
 public:
  explicit ScratchNumbers(std::size_t n) {
    if (n > kStack) {
      heap_.resize(n);
      data_ = heap_.data();
    }
  }
  ScratchNumbers(const ScratchNumbers&) = delete;
  ScratchNumbers& operator=(const ScratchNumbers&) = delete;
  W* data() { return data_; }

 private:
  static constexpr std::size_t kStack = 64;
  W stack_[kStack];
  std::vector<W> heap_;
  W* data_ = stack_;
};

template <class T>
struct CheckedArith {
  using U = std::conditional_t<sizeof(T) == 8, std::uint64_t, UInt128>;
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
  T dot(const T* a, const T* b, std::size_t n) const {
    T s = 0;
    for (std::size_t i = 0; i < n; ++i) s = add(s, mul(a[i], b[i]));
    return s;
  }
  // the dot product over the entries at[0..n) only (the others of a are zero)
  T dot_at(const T* a, const T* b, const std::uint32_t* at, std::size_t n) const {
    T s = 0;
    for (std::size_t i = 0; i < n; ++i) s = add(s, mul(a[at[i]], b[at[i]]));
    return s;
  }
  // out = a * x - b * y, made primitive (out may be x)
  void combine_normalized(T* out, const T& a, const T* x, const T& b, const T* y,
                          std::size_t n) const {
    for (std::size_t i = 0; i < n; ++i) out[i] = sub(mul(a, x[i]), mul(b, y[i]));
    normalize(out, n);
  }
  void negate(T* x, std::size_t n) const {
    for (std::size_t i = 0; i < n; ++i) x[i] = neg(x[i]);
  }
  static U uabs(T a) { return a < 0 ? U(0) - static_cast<U>(a) : static_cast<U>(a); }
  static T abs(T a) { return a < 0 ? neg(a) : a; }
  static U gcd_u(U a, U b) {
    if constexpr (sizeof(T) == 8)
      return gcd_u64(a, b);
    else
      return gcd_u128(a, b);
  }
  /// Divides x by the gcd of its entries.
  // u mod g, in 64 bits when both fit
  static U mod_u(U u, U g) {
    if constexpr (sizeof(T) > 8) {
      if ((u >> 64) == 0 && (g >> 64) == 0)
        return static_cast<std::uint64_t>(u) % static_cast<std::uint64_t>(g);
    }
    return u % g;
  }
  static void normalize(T* x, std::size_t n) {
    // Start from the smallest entry and reduce every other one modulo the running gcd
    // before the binary gcd: the gcd runs on numbers no larger than the smallest entry.
    U g = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const U u = uabs(x[i]);
      if (u != 0 && (g == 0 || u < g)) g = u;
    }
    if (g <= 1) return;
    for (std::size_t i = 0; i < n; ++i) {
      if (x[i] == 0) continue;
      const U u = uabs(x[i]);
      // (a division only where u is much larger than g: else the binary gcd's few steps
      // cost less than one)
      g = gcd_u(g, u < (g << 4) ? u : mod_u(u, g));
      if (g == 1) return;
    }
    {
      // g = 2^(bits-1) only for entries T's minimum, whose negation overflows
      if (g > (~U(0) >> 1)) throw Overflow{};
      if constexpr (sizeof(T) > 8) {
        if ((g >> 64) == 0) {
          // most entries fit in 64 bits: divide those in 64 bits
          const auto g64 = static_cast<std::uint64_t>(g);
          for (std::size_t i = 0; i < n; ++i) {
            const U u = uabs(x[i]);
            const U q = (u >> 64) == 0 ? U(static_cast<std::uint64_t>(u) / g64) : u / g;
            x[i] = x[i] < 0 ? -static_cast<T>(q) : static_cast<T>(q);
          }
          return;
        }
      }
      for (std::size_t i = 0; i < n; ++i) x[i] /= static_cast<T>(g);
    }
  }
};

/// 64-bit arithmetic whose products and combinations are formed in 128 bits and made
/// primitive before they are narrowed: a combination overflows only if its primitive form
/// does not fit in 64 bits (the plain checked kernel would also give up on the larger
/// unreduced intermediate).
template <>
struct Arith<std::int64_t> : CheckedArith<std::int64_t> {
  using T = std::int64_t;
  static T narrow(Int128 v) {
    if (v > INT64_MAX || v < -INT64_MAX) throw Overflow{};  // symmetric range: -v fits
    return static_cast<T>(v);
  }
  T dot(const T* a, const T* b, std::size_t n) const {
    Int128 s = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (__builtin_add_overflow(s, static_cast<Int128>(a[i]) * b[i], &s)) throw Overflow{};
    return narrow(s);
  }
  T dot_at(const T* a, const T* b, const std::uint32_t* at, std::size_t n) const {
    Int128 s = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (__builtin_add_overflow(s, static_cast<Int128>(a[at[i]]) * b[at[i]], &s)) throw Overflow{};
    return narrow(s);
  }
  void combine_normalized(T* out, const T& a, const T* x, const T& b, const T* y,
                          std::size_t n) const {
    ScratchNumbers<Int128> scratch(n);
    Int128* w = scratch.data();
    bool wide = false;
    for (std::size_t i = 0; i < n; ++i) {
      // |a x|, |b y| <= 2^126: the difference fits in 128 bits
      w[i] = static_cast<Int128>(a) * x[i] - static_cast<Int128>(b) * y[i];
      wide |= w[i] > INT64_MAX || w[i] < -INT64_MAX;
    }
    if (!wide) {
      for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<T>(w[i]);
      normalize(out, n);
      return;
    }
    CheckedArith<Int128>::normalize(w, n);
    for (std::size_t i = 0; i < n; ++i) out[i] = narrow(w[i]);
  }
  // |x| < 2^63 (the symmetric range), read off the limbs: no library call (mpz_fits_slong_p
  // and mpz_get_si were 6% of the small conversions' time)
  static std::int64_t from_integer(const Integer& x) {
    const mpz_srcptr z = x.get_mpz_t();
    const std::size_t limbs = mpz_size(z);
    if (limbs == 0) return 0;
    const mp_limb_t v = mpz_getlimbn(z, 0);
    if (limbs > 1 || v > static_cast<mp_limb_t>(INT64_MAX)) throw Overflow{};
    return mpz_sgn(z) < 0 ? -static_cast<std::int64_t>(v) : static_cast<std::int64_t>(v);
  }
  static Integer to_integer(std::int64_t v) { return Integer(static_cast<long>(v)); }
};

/// 128-bit arithmetic whose products, sums and combinations that overflow 128 bits are
/// formed in GMP numbers and narrowed back when the result (the combination made
/// primitive) fits: as the 64-bit tier does in 128 bits, a step overflows only if its
/// result does not fit, not when an intermediate does. On lrslib's vol1.ext the
/// combinations of the rows 5 to 9 reach 157 bits before they are made primitive (at most
/// 111 after), so that the run went on in GMP from row 5 (allocations, a GMP call per
/// entry); now from row 10 (its values have 129 bits): 70 -> 59 us.
template <>
struct Arith<Int128> : CheckedArith<Int128> {
  using T = Int128;
  T dot(const T* a, const T* b, std::size_t n) const {
    T s = 0;
    for (std::size_t i = 0; i < n; ++i) {
      T p;
      if (__builtin_mul_overflow(a[i], b[i], &p) || __builtin_add_overflow(s, p, &s))
        return wide_dot(a, b, nullptr, n);
    }
    return s;
  }
  T dot_at(const T* a, const T* b, const std::uint32_t* at, std::size_t n) const {
    T s = 0;
    for (std::size_t i = 0; i < n; ++i) {
      T p;
      if (__builtin_mul_overflow(a[at[i]], b[at[i]], &p) || __builtin_add_overflow(s, p, &s))
        return wide_dot(a, b, at, n);
    }
    return s;
  }
  // out = a * x - b * y, made primitive (out may be x; on an Overflow it is unchanged)
  void combine_normalized(T* out, const T& a, const T* x, const T& b, const T* y,
                          std::size_t n) const {
    ScratchNumbers<T> scratch(n);
    T* w = scratch.data();
    for (std::size_t i = 0; i < n; ++i) {
      T p, q;
      // (the symmetric range: normalize negates entries)
      if (__builtin_mul_overflow(a, x[i], &p) || __builtin_mul_overflow(b, y[i], &q) ||
          __builtin_sub_overflow(p, q, &w[i]) || w[i] == std::numeric_limits<T>::min()) {
        wide_combine(out, a, x, b, y, n);
        return;
      }
    }
    normalize(w, n);
    std::copy(w, w + n, out);
  }
  // the same in GMP numbers (defined below, after Arith<mpz_class>)
  static T wide_dot(const T* a, const T* b, const std::uint32_t* at, std::size_t n);
  static void wide_combine(T* out, const T& a, const T* x, const T& b, const T* y, std::size_t n);
  static Int128 from_integer(const Integer& x) {
    if (mpz_sizeinbase(x.get_mpz_t(), 2) > 120) throw Overflow{};
    if (x.fits_slong_p()) return x.get_si();
    Integer a = x < 0 ? Integer(-x) : x;
    Integer hi = a >> 64;
    Integer lo = a - (hi << 64);
    UInt128 v =
        (static_cast<UInt128>(mpz_get_ui(hi.get_mpz_t())) << 64) | mpz_get_ui(lo.get_mpz_t());
    Int128 r = static_cast<Int128>(v);
    return x < 0 ? -r : r;
  }
  // (below, after set_mpz)
  static Integer to_integer(Int128 v);
};

// ---- GMP -----------------------------------------------------------------------------
template <>
struct Arith<mpz_class> {
  using T = mpz_class;
  static T from_integer(const Integer& x) { return x; }
  static Integer to_integer(const T& v) { return v; }
  T neg(const T& a) const { return -a; }
  int sign(const T& a) const { return sgn(a); }
  T dot(const T* a, const T* b, std::size_t n) const {
    T s;
    dot_into(s, a, b, n);
    return s;
  }
  T dot_at(const T* a, const T* b, const std::uint32_t* at, std::size_t n) const {
    T s;
    dot_at_into(s, a, b, at, n);
    return s;
  }
  // s := a . b in s's own limbs: once they have grown, no allocation (dot_into below).
  // Here and below a zero entry costs no GMP call: the rows and rays of lrslib's vol1.ext
  // are half zeros (the zero tests, the divisibility test in normalize and the canonical
  // form's sparse products: 64 -> 59 us).
  void dot_into(T& s, const T* a, const T* b, std::size_t n) const {
    mpz_set_ui(s.get_mpz_t(), 0);
    for (std::size_t i = 0; i < n; ++i)
      if (sgn(a[i]) != 0 && sgn(b[i]) != 0)
        mpz_addmul(s.get_mpz_t(), a[i].get_mpz_t(), b[i].get_mpz_t());
  }
  void dot_at_into(T& s, const T* a, const T* b, const std::uint32_t* at, std::size_t n) const {
    mpz_set_ui(s.get_mpz_t(), 0);
    for (std::size_t i = 0; i < n; ++i)
      if (sgn(b[at[i]]) != 0) mpz_addmul(s.get_mpz_t(), a[at[i]].get_mpz_t(), b[at[i]].get_mpz_t());
  }
  // out = a * x - b * y, made primitive (out may be x)
  void combine_normalized(T* out, const T& a, const T* x, const T& b, const T* y,
                          std::size_t n) const {
    for (std::size_t i = 0; i < n; ++i) {
      if (sgn(y[i]) == 0) {
        // (mpz_set_ui allocates a limb for a fresh number, even for 0: a new ray's zeros)
        if (sgn(x[i]) == 0) {
          if (sgn(out[i]) != 0) mpz_set_ui(out[i].get_mpz_t(), 0);
        } else {
          mpz_mul(out[i].get_mpz_t(), a.get_mpz_t(), x[i].get_mpz_t());
        }
      } else if (sgn(x[i]) == 0) {
        mpz_mul(out[i].get_mpz_t(), b.get_mpz_t(), y[i].get_mpz_t());
        mpz_neg(out[i].get_mpz_t(), out[i].get_mpz_t());
      } else {
        mpz_mul(out[i].get_mpz_t(), a.get_mpz_t(), x[i].get_mpz_t());
        mpz_submul(out[i].get_mpz_t(), b.get_mpz_t(), y[i].get_mpz_t());
      }
    }
    normalize(out, n);
  }
  void negate(T* x, std::size_t n) const {
    for (std::size_t i = 0; i < n; ++i) mpz_neg(x[i].get_mpz_t(), x[i].get_mpz_t());
  }
  void normalize(T* x, std::size_t n) const {
    // Start from the entry of fewest limbs: the gcds then run on numbers no larger than it,
    // and once the gcd fits in one limb, against a limb (mpz_gcd_ui: a remainder, then a
    // word gcd) instead of two long numbers (half of lrslib's truss2.ine went to mpz_gcd).
    // The gcd in a scratch number of the thread's, which keeps its limbs from call to call
    // (a local one allocated on every call: a fifth of the GMP tier's time on lrslib's
    // vol1.ext went to malloc). Once the gcd is that of the entries seen (mostly after one
    // or two), the others are multiples of it: a divisibility test (14 ns for two limbs)
    // before a gcd (100 ns) that would not change it.
    std::size_t small = n;
    for (std::size_t i = 0; i < n; ++i)
      if (sgn(x[i]) != 0 &&
          (small == n || mpz_size(x[i].get_mpz_t()) < mpz_size(x[small].get_mpz_t()))) {
        small = i;
        if (mpz_size(x[i].get_mpz_t()) == 1) break;
      }
    if (small == n) return;
    if (mpz_size(x[small].get_mpz_t()) == 1) {
      auto g = static_cast<unsigned long>(mpz_getlimbn(x[small].get_mpz_t(), 0));
      for (std::size_t i = 0; i < n && g > 1; ++i)
        if (i != small && sgn(x[i]) != 0) g = mpz_gcd_ui(nullptr, x[i].get_mpz_t(), g);
      if (g > 1)
        for (std::size_t i = 0; i < n; ++i)
          if (sgn(x[i]) != 0) mpz_divexact_ui(x[i].get_mpz_t(), x[i].get_mpz_t(), g);
      return;
    }
    thread_local mpz_class g;
    mpz_abs(g.get_mpz_t(), x[small].get_mpz_t());
    for (std::size_t i = 0; i < n; ++i) {
      if (i == small || sgn(x[i]) == 0) continue;
      if (mpz_divisible_p(x[i].get_mpz_t(), g.get_mpz_t()) != 0) continue;
      if (mpz_size(g.get_mpz_t()) == 1) {
        const unsigned long h = mpz_gcd_ui(
            nullptr, x[i].get_mpz_t(), static_cast<unsigned long>(mpz_getlimbn(g.get_mpz_t(), 0)));
        mpz_set_ui(g.get_mpz_t(), h);
      } else {
        mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), x[i].get_mpz_t());
      }
      if (g == 1) return;
    }
    if (g > 1)
      for (std::size_t i = 0; i < n; ++i)
        if (sgn(x[i]) != 0) mpz_divexact(x[i].get_mpz_t(), x[i].get_mpz_t(), g.get_mpz_t());
  }
};

// ---- the 128-bit tier's wide steps ---------------------------------------------------
// In GMP numbers of the thread's, which keep their limbs from call to call (no allocation
// once grown).

/// z := v (64-bit limbs: two for a 128-bit number).
inline void set_mpz(mpz_t z, Int128 v) {
  static_assert(GMP_NUMB_BITS == 64, "two limbs per 128-bit number");
  const UInt128 u = v < 0 ? UInt128(0) - static_cast<UInt128>(v) : static_cast<UInt128>(v);
  const auto lo = static_cast<std::uint64_t>(u), hi = static_cast<std::uint64_t>(u >> 64);
  if (hi == 0) {
    mpz_set_ui(z, lo);
  } else {
    mp_limb_t* p = mpz_limbs_write(z, 2);
    p[0] = lo;
    p[1] = hi;
    mpz_limbs_finish(z, 2);
  }
  if (v < 0) mpz_neg(z, z);
}

/// z as a 128-bit number of the symmetric range (|z| < 2^127), else Overflow.
inline Int128 narrow_mpz(const mpz_t z) {
  if (mpz_sgn(z) == 0) return 0;
  if (mpz_sizeinbase(z, 2) > 127) throw Overflow{};
  UInt128 u = mpz_getlimbn(z, 0);
  if (mpz_size(z) > 1) u |= static_cast<UInt128>(mpz_getlimbn(z, 1)) << 64;
  const auto r = static_cast<Int128>(u);
  return mpz_sgn(z) < 0 ? -r : r;
}

// The limbs written at once: one allocation (the shifts and sums of two halves made five
// numbers). With the zeros that allocate nothing (Arith<mpz_class>::combine_normalized),
// lrslib's vol1.ext, whose run carries some 150 numbers of up to 111 bits over to GMP:
// 57 -> 54 us.
inline Integer Arith<Int128>::to_integer(Int128 v) {
  Integer r;
  if (v != 0) set_mpz(r.get_mpz_t(), v);
  return r;
}

inline Int128 Arith<Int128>::wide_dot(const T* a, const T* b, const std::uint32_t* at,
                                      std::size_t n) {
  thread_local mpz_class s, u, v;
  mpz_set_ui(s.get_mpz_t(), 0);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = at ? at[k] : k;
    if (a[i] == 0 || b[i] == 0) continue;
    set_mpz(u.get_mpz_t(), a[i]);
    set_mpz(v.get_mpz_t(), b[i]);
    mpz_addmul(s.get_mpz_t(), u.get_mpz_t(), v.get_mpz_t());
  }
  return narrow_mpz(s.get_mpz_t());
}

inline void Arith<Int128>::wide_combine(T* out, const T& a, const T* x, const T& b, const T* y,
                                        std::size_t n) {
  thread_local std::vector<mpz_class> w;
  thread_local mpz_class ma, mb, u;
  if (w.size() < n) w.resize(n);
  set_mpz(ma.get_mpz_t(), a);
  set_mpz(mb.get_mpz_t(), b);
  for (std::size_t i = 0; i < n; ++i) {
    mpz_set_ui(w[i].get_mpz_t(), 0);
    if (x[i] != 0) {
      set_mpz(u.get_mpz_t(), x[i]);
      mpz_mul(w[i].get_mpz_t(), ma.get_mpz_t(), u.get_mpz_t());
    }
    if (y[i] != 0) {
      set_mpz(u.get_mpz_t(), y[i]);
      mpz_submul(w[i].get_mpz_t(), mb.get_mpz_t(), u.get_mpz_t());
    }
  }
  Arith<mpz_class>{}.normalize(w.data(), n);
  // every entry narrowed before out is written: on an Overflow out (maybe x) is unchanged
  constexpr std::size_t stack = 64;
  T buf[stack];
  std::vector<T> heap;
  T* r = buf;
  if (n > stack) {
    heap.resize(n);
    r = heap.data();
  }
  for (std::size_t i = 0; i < n; ++i) r[i] = narrow_mpz(w[i].get_mpz_t());
  std::copy(r, r + n, out);
}

/// s := a . b (n entries); GMP: into s's own limbs, so that a scratch value reused from
/// call to call allocates nothing once grown.
template <class T>
void dot_into(const Arith<T>& ar, T& s, const T* a, const T* b, std::size_t n) {
  if constexpr (std::is_same_v<T, mpz_class>)
    ar.dot_into(s, a, b, n);
  else
    s = ar.dot(a, b, n);
}
/// The same on the entries at[0..n).
template <class T>
void dot_at_into(const Arith<T>& ar, T& s, const T* a, const T* b, const std::uint32_t* at,
                 std::size_t n) {
  if constexpr (std::is_same_v<T, mpz_class>)
    ar.dot_at_into(s, a, b, at, n);
  else
    s = ar.dot_at(a, b, at, n);
}

// ---- double, with a tolerance --------------------------------------------------------
template <>
struct Arith<double> {
  using T = double;
  double eps = 1e-9;  // zero test on values of vectors scaled to max-abs 1
  double neg(double a) const { return -a; }
  int sign(double a) const { return a > eps ? 1 : (a < -eps ? -1 : 0); }
  double dot(const double* a, const double* b, std::size_t n) const {
    double s = 0;
    for (std::size_t i = 0; i < n; ++i) s += a[i] * b[i];
    return s;
  }
  double dot_at(const double* a, const double* b, const std::uint32_t* at, std::size_t n) const {
    double s = 0;
    for (std::size_t i = 0; i < n; ++i) s += a[at[i]] * b[at[i]];
    return s;
  }
  // out = a * x - b * y, scaled to max-abs 1 (out may be x)
  void combine_normalized(double* out, double a, const double* x, double b, const double* y,
                          std::size_t n) const {
    for (std::size_t i = 0; i < n; ++i) out[i] = a * x[i] - b * y[i];
    normalize(out, n);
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
