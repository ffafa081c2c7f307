#pragma once
// The canonical span form of a double description result, computed in the arithmetic of
// the run (internal): checked machine integers, or GMP integers. It gives exactly what canonical_span (canonical.hpp)
// gives on the same rays and lines, without a GMP number per entry along the way: the RREF
// of the lines by fraction-free Gauss-Jordan, the orthogonal reduction of each ray by a
// fraction-free solve of its Gram system, and the sort, all in T. Throws Overflow when a number does
// not fit; the caller then falls back to canonical_span.
#include <algorithm>
#include <cstddef>
#include <numeric>
#include <vector>

#include "arithmetic.hpp"
#include "double_description.hpp"
#include "polycone/cone/forms.hpp"

namespace polycone::detail {

/// The operations MachineCanonical needs: checked machine integers...
template <class T>
struct CanonicalOps : CheckedArith<T> {};

/// ... and GMP integers, the last tier, fraction-free too (no rational canonicalized after
/// every operation).
template <>
struct CanonicalOps<mpz_class> {
  using T = mpz_class;
  static T mul(const T& a, const T& b) { return a * b; }
  static T add(const T& a, const T& b) { return a + b; }
  static T sub(const T& a, const T& b) { return a - b; }
  static T neg(const T& a) { return -a; }
  static T uabs(const T& a) { return abs(a); }
  static T gcd_u(const T& a, const T& b) { return gcd(a, b); }
  static void normalize(T* x, std::size_t n) { Arith<mpz_class>{}.normalize(x, n); }
};

template <class T>
class MachineCanonical {
  using A = CanonicalOps<T>;

 public:
  explicit MachineCanonical(std::size_t dim = 0) : d_(dim) {}
  void set_dim(std::size_t dim) { d_ = dim; }

  /// Leaves r a valid result (its rays may be made primitive), so that a wider arithmetic
  /// can start over from it after an Overflow.
  SpanForm operator()(DDResult<T>& r) {
    SpanForm s;
    s.dim = d_;
    basis_ = r.lines;
    k_ = r.line_count();
    row_echelon();
    const std::size_t n = r.ray_count();
    // without lines the rays are only made primitive, in place; with lines they are
    // projected, which an Overflow could leave half done: on a copy
    if (r.line_count() > 0) {
      copy_ = r.rays;
      rays_ = &copy_;
    } else {
      rays_ = &r.rays;
    }
    if (k_ > 0) {
      gram();
      for (std::size_t i = 0; i < n; ++i) reduce(rays_->data() + i * d_);
    } else {
      for (std::size_t i = 0; i < n; ++i) A::normalize(rays_->data() + i * d_, d_);
    }
    // sort, drop zero rows and duplicates
    order_.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const T* v = rays_->data() + i * d_;
      if (std::any_of(v, v + d_, [](const T& x) { return x != 0; })) order_.push_back(i);
    }
    std::sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) {
      return std::lexicographical_compare(row(a), row(a) + d_, row(b), row(b) + d_);
    });
    order_.erase(std::unique(order_.begin(), order_.end(),
                             [&](std::size_t a, std::size_t b) {
                               return std::equal(row(a), row(a) + d_, row(b));
                             }),
                 order_.end());
    s.lines = to_matrix(basis_.data(), k_);
    s.rays.reserve(order_.size());
    for (std::size_t i : order_) s.rays.push_back(to_vector(row(i)));
    if (copy_.capacity() * sizeof(T) > (std::size_t(1) << 20)) std::vector<T>().swap(copy_);
    if (order_.capacity() * sizeof(std::size_t) > (std::size_t(1) << 20))
      std::vector<std::size_t>().swap(order_);
    return s;
  }

 private:
  const T* row(std::size_t i) const { return rays_->data() + i * d_; }
  T* brow(std::size_t i) { return basis_.data() + i * d_; }

  // x := a x - b y (checked), made primitive
  static void combine(T* x, T a, const T* y, T b, std::size_t n) {
    for (std::size_t j = 0; j < n; ++j) x[j] = A::sub(A::mul(a, x[j]), A::mul(b, y[j]));
    A::normalize(x, n);
  }

  // Fraction-free Gauss-Jordan on the k x n rows at m: every pivot column is zero but in
  // its row. Returns the rank (the rows past it are zero) and the pivot columns.
  static std::size_t gauss_jordan(T* m, std::size_t k, std::size_t n, std::size_t cols,
                                  std::vector<std::size_t>& pivots) {
    pivots.clear();
    std::size_t rank = 0;
    for (std::size_t c = 0; c < cols && rank < k; ++c) {
      std::size_t p = rank;
      while (p < k && m[p * n + c] == 0) ++p;
      if (p == k) continue;
      if (p != rank) std::swap_ranges(m + p * n, m + (p + 1) * n, m + rank * n);
      T* pr = m + rank * n;
      for (std::size_t i = 0; i < k; ++i) {
        T* ri = m + i * n;
        if (i == rank || ri[c] == 0) continue;
        const T e = ri[c];
        combine(ri, pr[c], pr, e, n);
      }
      pivots.push_back(c);
      ++rank;
    }
    return rank;
  }

  // The lines' RREF, each row primitive with a positive pivot.
  void row_echelon() {
    k_ = gauss_jordan(basis_.data(), k_, d_, d_, pivots_);
    for (std::size_t i = 0; i < k_; ++i) {
      T* b = brow(i);
      A::normalize(b, d_);
      if (b[pivots_[i]] < 0)
        for (std::size_t j = 0; j < d_; ++j) b[j] = A::neg(b[j]);
    }
    basis_.resize(k_ * d_);
  }

  // The Gram matrix G = B B^T of the lines.
  void gram() {
    gram_.assign(k_ * k_, T(0));
    for (std::size_t i = 0; i < k_; ++i)
      for (std::size_t j = 0; j < k_; ++j) gram_[i * k_ + j] = dot(brow(i), brow(j));
  }

  T dot(const T* a, const T* b) const {
    T s = 0;
    for (std::size_t c = 0; c < d_; ++c) s = A::add(s, A::mul(a[c], b[c]));
    return s;
  }

  // v := its orthogonal projection off span(B), primitive: v - B^T c with G c = B v. The
  // system is solved per ray, fraction-free with the rows kept primitive, so c's common
  // denominator L is as small as this ray allows (not det G): w = L v - B^T (L c).
  void reduce(T* v) {
    const std::size_t w = k_ + 1;
    aug_.assign(k_ * w, T(0));
    for (std::size_t i = 0; i < k_; ++i) {
      std::copy(gram_.begin() + static_cast<std::ptrdiff_t>(i * k_),
                gram_.begin() + static_cast<std::ptrdiff_t>((i + 1) * k_), aug_.begin() + static_cast<std::ptrdiff_t>(i * w));
      aug_[i * w + k_] = dot(brow(i), v);
    }
    if (gauss_jordan(aug_.data(), k_, w, k_, pivots_) != k_) throw Overflow{};  // G is invertible
    // row i is [g_i e_i | g_i c_i]
    T lcm = 1;
    for (std::size_t i = 0; i < k_; ++i) {
      T* a = aug_.data() + i * w;
      if (a[i] < 0) {
        a[i] = A::neg(a[i]);
        a[k_] = A::neg(a[k_]);
      }
      const T common = static_cast<T>(A::gcd_u(A::uabs(lcm), A::uabs(a[i])));
      lcm = A::mul(T(lcm / common), a[i]);
    }
    for (std::size_t c = 0; c < d_; ++c) v[c] = A::mul(lcm, v[c]);
    for (std::size_t i = 0; i < k_; ++i) {
      const T* a = aug_.data() + i * w;
      if (a[k_] == 0) continue;
      const T f = A::mul(T(lcm / a[i]), a[k_]);  // L c_i
      const T* b = brow(i);
      for (std::size_t c = 0; c < d_; ++c) v[c] = A::sub(v[c], A::mul(f, b[c]));
    }
    A::normalize(v, d_);
  }

  Vector to_vector(const T* v) const {
    Vector out;
    out.reserve(d_);
    for (std::size_t j = 0; j < d_; ++j) out.push_back(Arith<T>::to_integer(v[j]));
    return out;
  }

  Matrix to_matrix(const T* m, std::size_t rows) const {
    Matrix out;
    out.reserve(rows);
    for (std::size_t i = 0; i < rows; ++i) out.push_back(to_vector(m + i * d_));
    return out;
  }

  std::size_t d_;
  std::size_t k_ = 0;
  std::vector<T> basis_, copy_, gram_, aug_;
  std::vector<T>* rays_ = nullptr;
  std::vector<std::size_t> pivots_, order_;
};

}  // namespace polycone::detail
