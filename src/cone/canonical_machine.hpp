#pragma once
// The canonical span form of a double description result, computed in the arithmetic of
// the run (internal): checked machine integers, or GMP integers. The lineality basis is
// the reduced row echelon form of the lineality space L (each row primitive, pivot > 0);
// each ray is its orthogonal projection off L, primitive; the rays are sorted. Throws
// Overflow when a number does not fit, or returns no answer when the numbers of the
// projection's system could not fit (solve_bits, tested before any work); the caller then
// goes on in a wider arithmetic.
//
// Two routes give these same vectors; the caller takes the cheaper (canonical_from_rows):
//  - from the lines (k of them): their RREF by fraction-free Gauss-Jordan, and for each
//    ray v - B^T c with G c = B v, G = B B^T (k x k), solved per ray. O(k^2 d + rays k^3).
//  - from the rows whose kernel L is (the conversion's input rows, of rank r = d - k):
//    the orthogonal projection off L is the projection onto the row space R = L^perp,
//    B_R^T c with G_R c = B_R v (r x r); and the RREF of L is read off the rows' echelon
//    form taken from the right (see kernel_basis_from_rows). O(m r d + k d + rays r^3).
// With a lineality space of dimension close to d (10 rows in R^200: k = 190, r = 10) the
// first route is cubic in k and the second costs little more than writing L's basis.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <optional>
#include <type_traits>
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

/// Which route MachineCanonical takes with k lines in R^d: the rows' when the lines
/// outnumber the rows' rank d - k.
inline bool canonical_from_rows(std::size_t lines, std::size_t dim) { return 2 * lines > dim; }

/// A basis of the row space of some rows in reduced echelon form taken from the right:
/// row i has a positive pivot at column pivots[i], is zero past it (at every column >
/// pivots[i]) and at the other rows' pivots, and is primitive.
template <class T>
struct RowEchelon {
  std::size_t dim = 0;
  std::vector<T> basis;  // rank() x dim, row-major
  std::vector<std::size_t> pivots;
  std::size_t rank() const { return pivots.size(); }
};

template <class W, class T>
RowEchelon<W> widened(const RowEchelon<T>& e) {
  return RowEchelon<W>{e.dim, widened<W>(e.basis), e.pivots};
}

/// log2 of Hadamard's bound on the k x k minors of [G | R], G = B B^T for the k rows of d
/// entries at b (row-major), R = B (with_rows) or the k x k identity: the sum of the logs
/// of the rows' Euclidean norms, in doubles (infinity, or NaN, where they overflow). The
/// size of the numbers a fraction-free elimination of that system ends with: the
/// canonical form's projection (R = B) and the closed form of independent rows (R = I,
/// simplicial.hpp) test it before they start.
template <class T>
double gram_system_bits(const T* b, std::size_t k, std::size_t d, bool with_rows) {
  const auto value = [](const T& x) {
    if constexpr (std::is_same_v<T, mpz_class>)
      return x.get_d();
    else
      return static_cast<double>(x);
  };
  const auto dot = [&](std::size_t i, std::size_t j) {
    double s = 0;
    for (std::size_t c = 0; c < d; ++c) s += value(b[i * d + c]) * value(b[j * d + c]);
    return s;
  };
  double bits = 0;
  for (std::size_t i = 0; i < k; ++i) {
    double norm2 = with_rows ? dot(i, i) : 1.0;  // the row of R
    for (std::size_t j = 0; j < k; ++j) {
      const double g = dot(i, j);
      norm2 += g * g;
    }
    bits += 0.5 * std::log2(norm2);
  }
  return bits;
}

template <class T>
class MachineCanonical {
  using A = CanonicalOps<T>;

 public:
  explicit MachineCanonical(std::size_t dim = 0) : d_(dim) {}
  void set_dim(std::size_t dim) { d_ = dim; }

  /// From the lines of r. Machine integers leave r a valid result (its rays may be made
  /// primitive), so that a wider arithmetic can start over from it after an Overflow; GMP,
  /// the last tier, takes r's numbers (projected in place and moved into the answer).
  std::optional<SpanForm> operator()(DDResult<T>& r) {
    basis_ = r.lines;
    k_ = r.line_count();
    row_echelon();
    return finish(r, basis_.data(), k_, false);
  }

  /// The same from the rows whose kernel the lineality space is, given by their echelon
  /// form (see row_echelon_from_right); r may have no lines (its rays then lie in any
  /// complement of the lineality space: they are projected onto the row space).
  std::optional<SpanForm> operator()(DDResult<T>& r, const RowEchelon<T>& rows) {
    kernel_basis_from_rows(rows);
    return finish(r, rows.basis.data(), rows.rank(), true);
  }

  /// Rays that already lie in the rows' space (the orthogonal complement of the lineality
  /// space, which is the rows' kernel) made canonical: primitive and sorted, beside the
  /// lineality basis read off the rows' echelon form. No projection (simplicial.hpp).
  std::optional<SpanForm> in_row_space(DDResult<T>& r, const RowEchelon<T>& rows) {
    kernel_basis_from_rows(rows);
    return finish(r, rows.basis.data(), rows.rank(), true, /*projected=*/false);
  }

  /// Fraction-free Gauss-Jordan on the k x n rows at m: every pivot column is zero but in
  /// its row. Returns the rank (the rows past it are zero) and the pivot columns. The first
  /// `cols` columns are taken from the left, or with from_right from column cols - 1 down.
  static std::size_t gauss_jordan(T* m, std::size_t k, std::size_t n, std::size_t cols,
                                  std::vector<std::size_t>& pivots, bool from_right = false) {
    pivots.clear();
    std::size_t rank = 0;
    for (std::size_t step = 0; step < cols && rank < k; ++step) {
      const std::size_t c = from_right ? cols - 1 - step : step;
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

  /// The echelon form of the count x dim rows at m (row-major), by fraction-free
  /// Gauss-Jordan from the last column to the first. O(count rank dim).
  static RowEchelon<T> row_echelon_from_right(const T* m, std::size_t count, std::size_t dim) {
    RowEchelon<T> e;
    e.dim = dim;
    e.basis.assign(m, m + count * dim);
    const std::size_t rank = gauss_jordan(e.basis.data(), count, dim, dim, e.pivots, true);
    e.basis.resize(rank * dim);
    primitive_with_positive_pivots(e.basis.data(), rank, dim, e.pivots);
    return e;
  }

 private:
  const T* row(std::size_t i) const { return rays_->data() + i * d_; }
  T* brow(std::size_t i) { return basis_.data() + i * d_; }

  // The rays projected (off span(basis) or, with onto, onto it; not with !projected: they
  // are there), sorted and unique, and the lineality basis basis_ (k_ rows). No answer,
  // before any work, when the projection's system has numbers too wide for T (solve_bits).
  std::optional<SpanForm> finish(DDResult<T>& r, const T* projector, std::size_t rank, bool onto,
                                 bool projected = true) {
    constexpr bool gmp = std::is_same_v<T, mpz_class>;
    const bool project_rays = projected && k_ > 0;
    if constexpr (!gmp) {
      // 2 bits of margin: the bound is computed in doubles, and the last elimination step
      // forms a difference of two such products
      if (project_rays && solve_bits(projector, rank) > static_cast<double>(8 * sizeof(T) - 3))
        return std::nullopt;
    }
    SpanForm s;
    s.dim = d_;
    const std::size_t n = r.ray_count();
    // without lines the rays are only made primitive, in place (unless they are); with
    // lines they are projected, which an Overflow could leave half done: on a copy (GMP
    // numbers do not overflow: in place)
    if (project_rays && !gmp) {
      copy_ = r.rays;
      rays_ = &copy_;
    } else {
      rays_ = &r.rays;
    }
    rays_primitive_ = r.primitive_rays;
    if (project_rays) {
      gram(projector, rank);
      solve_once(projector, rank);
      for (std::size_t i = 0; i < n; ++i) project(rays_->data() + i * d_, projector, rank, onto);
    } else if (!r.primitive_rays) {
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
    for (std::size_t i : order_) s.rays.push_back(to_vector(rays_->data() + i * d_));
    const auto release = [](auto& v) {
      if (v.capacity() * sizeof(v[0]) > (std::size_t(1) << 20)) std::decay_t<decltype(v)>().swap(v);
    };
    release(copy_), release(order_), release(basis_);
    return s;
  }

  // x := a x - b y, made primitive (GMP: in x's limbs, no temporaries)
  static void combine(T* x, const T& a, const T* y, const T& b, std::size_t n) {
    if constexpr (std::is_same_v<T, mpz_class>) {
      for (std::size_t j = 0; j < n; ++j) {
        mpz_mul(x[j].get_mpz_t(), x[j].get_mpz_t(), a.get_mpz_t());
        mpz_submul(x[j].get_mpz_t(), b.get_mpz_t(), y[j].get_mpz_t());
      }
      A::normalize(x, n);
    } else {
      // the products formed in the next wider numbers and made primitive before they are
      // narrowed (Arith<T>): an Overflow only when the primitive combination does not fit
      // (Gauss-Jordan without Bareiss's division: the unreduced products are the wide ones)
      Arith<T>{}.combine_normalized(x, a, x, b, y, n);
    }
  }

  // Each of the first k rows at m (of n entries) primitive, with a positive entry in its
  // pivot column.
  static void primitive_with_positive_pivots(T* m, std::size_t k, std::size_t n,
                                             const std::vector<std::size_t>& pivots) {
    for (std::size_t i = 0; i < k; ++i) {
      T* b = m + i * n;
      A::normalize(b, n);
      if (b[pivots[i]] < 0)
        for (std::size_t j = 0; j < n; ++j) b[j] = A::neg(b[j]);
    }
  }

  // The lines' RREF, each row primitive with a positive pivot.
  void row_echelon() {
    k_ = gauss_jordan(basis_.data(), k_, d_, d_, pivots_);
    primitive_with_positive_pivots(basis_.data(), k_, d_, pivots_);
    basis_.resize(k_ * d_);
  }

  // basis_ := the RREF of the kernel L of the rows. With the rows b_i of their echelon form
  // (pivot p_i > 0 at column P_i), the kernel vector of a free column f,
  // v_f = e_f - sum_i (b_i[f] / p_i) e_{P_i}, is nonzero only at f and at the P_i > f (b_i is
  // zero past P_i), and zero at every other free column: so the v_f, in the order of f, are
  // the RREF of L with pivots the free columns, up to the positive factor that makes each
  // an integer vector.
  void kernel_basis_from_rows(const RowEchelon<T>& rows) {
    const std::size_t rank = rows.rank();
    std::vector<bool> is_pivot(d_, false);
    for (std::size_t i = 0; i < rank; ++i) is_pivot[rows.pivots[i]] = true;
    k_ = d_ - rank;
    basis_.assign(k_ * d_, T(0));
    std::size_t next = 0;
    for (std::size_t f = 0; f < d_; ++f) {
      if (is_pivot[f]) continue;
      T* v = brow(next++);
      T lcm = 1;  // of the pivots p_i with b_i[f] != 0
      for (std::size_t i = 0; i < rank; ++i) {
        const T* b = rows.basis.data() + i * d_;
        if (b[f] == 0) continue;
        const T& p = b[rows.pivots[i]];
        const T common = static_cast<T>(A::gcd_u(A::uabs(lcm), A::uabs(p)));
        lcm = A::mul(T(lcm / common), p);
      }
      v[f] = lcm;
      for (std::size_t i = 0; i < rank; ++i) {
        const T* b = rows.basis.data() + i * d_;
        if (b[f] == 0) continue;
        v[rows.pivots[i]] = A::neg(A::mul(T(lcm / b[rows.pivots[i]]), b[f]));
      }
      A::normalize(v, d_);
    }
  }

  // log2 of Hadamard's bound on the k x k minors of [G | B], G = B B^T (gram_system_bits).
  // solve_once's fraction-free elimination ends with such minors (Cramer's rule) and passes
  // through numbers at least as wide, so past T's width it would only overflow, after most
  // of its work and an exception (randsph_d6_m004.ine, 4 rows in R^6: 40% of the
  // conversion). The bound only sends the work to a wider tier sooner: it never changes an
  // answer.
  double solve_bits(const T* b, std::size_t k) const { return gram_system_bits(b, k, d_, true); }

  // The Gram matrix G = B B^T of the k rows at b.
  void gram(const T* b, std::size_t k) {
    gram_.assign(k * k, T(0));
    for (std::size_t i = 0; i < k; ++i)
      for (std::size_t j = 0; j < k; ++j) dot(gram_[i * k + j], b + i * d_, b + j * d_);
  }

  // s := a . b (GMP: in s's limbs)
  void dot(T& s, const T* a, const T* b) const {
    if constexpr (std::is_same_v<T, mpz_class>) {
      mpz_set_ui(s.get_mpz_t(), 0);
      for (std::size_t c = 0; c < d_; ++c)
        if (sgn(a[c]) != 0 && sgn(b[c]) != 0)  // (sparse lines: see Arith<mpz_class>::dot_into)
          mpz_addmul(s.get_mpz_t(), a[c].get_mpz_t(), b[c].get_mpz_t());
    } else {
      s = 0;
      for (std::size_t c = 0; c < d_; ++c) s = A::add(s, A::mul(a[c], b[c]));
    }
  }

  // v := v + f b (add) or v - f b, d_ entries (checked; GMP: in v's limbs)
  void add_multiple(T* v, const T& f, const T* b, bool add) const {
    if constexpr (std::is_same_v<T, mpz_class>) {
      for (std::size_t c = 0; c < d_; ++c) {
        if (add)
          mpz_addmul(v[c].get_mpz_t(), f.get_mpz_t(), b[c].get_mpz_t());
        else
          mpz_submul(v[c].get_mpz_t(), f.get_mpz_t(), b[c].get_mpz_t());
      }
    } else {
      for (std::size_t c = 0; c < d_; ++c)
        v[c] = add ? A::add(v[c], A::mul(f, b[c])) : A::sub(v[c], A::mul(f, b[c]));
    }
  }

  // The solution of G X = B once for all rays, fraction-free: Gauss-Jordan on [G | B] leaves
  // row i as [g_i e_i | g_i x_i] with x_i row i of X = G^-1 B; with L the lcm of the g_i
  // (made positive), m_ = L X, an integer k x d matrix, and l_ = L > 0. (Solving G c = B v
  // per ray cost O(k^3) per ray, 78% of lrslib's tsp5.ext; now O(k d) per ray.)
  void solve_once(const T* b, std::size_t k) {
    const std::size_t w = k + d_;
    aug_.assign(k * w, T(0));
    for (std::size_t i = 0; i < k; ++i) {
      std::copy(gram_.begin() + static_cast<std::ptrdiff_t>(i * k),
                gram_.begin() + static_cast<std::ptrdiff_t>((i + 1) * k),
                aug_.begin() + static_cast<std::ptrdiff_t>(i * w));
      std::copy(b + i * d_, b + (i + 1) * d_,
                aug_.begin() + static_cast<std::ptrdiff_t>(i * w + k));
      A::normalize(aug_.data() + i * w, w);
    }
    if (gauss_jordan(aug_.data(), k, w, k, solve_pivots_) != k)
      throw Overflow{};  // G is invertible
    T lcm = 1;
    for (std::size_t i = 0; i < k; ++i) {
      T* a = aug_.data() + i * w;
      if (a[i] < 0)
        for (std::size_t j = 0; j < w; ++j) a[j] = A::neg(a[j]);
      const T common = static_cast<T>(A::gcd_u(A::uabs(lcm), A::uabs(a[i])));
      lcm = A::mul(T(lcm / common), a[i]);
    }
    m_.assign(k * d_, T(0));
    for (std::size_t i = 0; i < k; ++i) {
      const T* a = aug_.data() + i * w;
      const T f = T(lcm / a[i]);
      for (std::size_t c = 0; c < d_; ++c) m_[i * d_ + c] = A::mul(f, a[k + c]);
    }
    l_ = lcm;
  }

  // v := its orthogonal projection off span(B) (onto it, with onto), primitive: v - B^T c
  // with G c = B v, for the k independent rows B at b, G = B B^T. With L c = m_ v
  // (solve_once): w = L v - B^T (m_ v), or B^T (m_ v), a positive multiple of the
  // projection (L > 0), made primitive.
  void project(T* v, const T* b, std::size_t k, bool onto) {
    u_.resize(k);
    for (std::size_t i = 0; i < k; ++i) dot(u_[i], m_.data() + i * d_, v);
    if (onto) {
      std::fill(v, v + d_, T(0));
      for (std::size_t i = 0; i < k; ++i)
        if (u_[i] != 0) add_multiple(v, u_[i], b + i * d_, true);
    } else {
      // v already off span(B) and primitive: unchanged (lrslib's vol1.ext: its three lines
      // are unit vectors at zero columns of every ray; 61 -> 59 us)
      if (rays_primitive_ && std::all_of(u_.begin(), u_.end(), [](const T& x) { return x == 0; }))
        return;
      if (l_ != 1)
        for (std::size_t c = 0; c < d_; ++c) v[c] = A::mul(l_, v[c]);
      for (std::size_t i = 0; i < k; ++i)
        if (u_[i] != 0) add_multiple(v, u_[i], b + i * d_, false);
    }
    A::normalize(v, d_);
  }

  // (A zero is default-constructed: GMP allocates nothing for it, and a lineality basis
  // of dimension close to d is mostly zeros.)
  // GMP numbers are moved out (the rays and basis are not read again).
  Vector to_vector(T* v) const {
    Vector out(d_);
    for (std::size_t j = 0; j < d_; ++j) {
      if (v[j] == 0) continue;
      if constexpr (std::is_same_v<T, mpz_class>)
        out[j] = std::move(v[j]);
      else if constexpr (std::is_same_v<T, std::int64_t>)
        mpz_set_si(out[j].get_mpz_t(), v[j]);  // in place: no temporary number
      else
        out[j] = Arith<T>::to_integer(v[j]);
    }
    return out;
  }

  Matrix to_matrix(T* m, std::size_t rows) const {
    Matrix out;
    out.reserve(rows);
    for (std::size_t i = 0; i < rows; ++i) out.push_back(to_vector(m + i * d_));
    return out;
  }

  std::size_t d_;
  std::size_t k_ = 0;     // lines in basis_
  std::vector<T> basis_;  // the lineality space's RREF, k_ x d_
  std::vector<T> copy_, gram_, aug_, m_, u_;
  T l_ = 1;                      // see solve_once
  bool rays_primitive_ = false;  // see finish, project
  std::vector<T>* rays_ = nullptr;
  std::vector<std::size_t> pivots_, solve_pivots_, order_;
};

}  // namespace polycone::detail
