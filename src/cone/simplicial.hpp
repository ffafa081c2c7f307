#pragma once
// The closed form of a face form whose rows are linearly independent (internal; automatic's
// first step, conversion.cpp). Few contacts give such cones: m < d independent rows a_i
// (inequalities and equalities together, A the m x d matrix) make
//   C = {x | a_i . x <= 0 (inequalities), e_j . x = 0 (equalities)} = L + cone(w_i),
// L = ker A the lineality space, one extreme ray w_i per inequality: the vector of the row
// space with A w_i = -e_i, that is w_i = -A^T G^-1 e_i with G = A A^T (positive definite).
// Each w_i lies in L's orthogonal complement already, so it is the canonical form's ray
// itself (MachineCanonical::in_row_space); L's basis comes from the rows' echelon form, as
// the canonical form of every other route takes it. The same answer as the double
// description's, by one m x m solve (randsph_d6_m004.ine, 4 rows in R^6: the double
// description carried 6 lines through 4 rows, then projected the rays off the 2 left).
#include <algorithm>
#include <climits>
#include <cmath>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "canonical_machine.hpp"
#include "exact_rows.hpp"
#include "pivot_ops.hpp"

namespace polycone::detail {

/// Whether the closed form pays for the m rows of d entries at a (row-major): log2 of
/// Hadamard's bound on the m x m minors of [G | I] (the product of its rows' Euclidean
/// norms; in doubles), the size of the numbers its solve ends with, within 61 bits, so that
/// it runs in 64 bits. With wider rows the double description is cheaper: its elimination
/// works on the rows themselves, not on their squares (randsph_d6_m004.ext, 6 rows of
/// 27-bit entries in R^6: 2 us, and 23 us by the closed form in GMP). A cost rule only:
/// either way the answer is the same.
template <class T>
bool simplicial_pays(const T* a, std::size_t m, std::size_t d) {
  return gram_system_bits(a, m, d, /*with_rows=*/false) <= 61;  // (false for NaN)
}

/// The canonical span form of the face form when its rows are linearly independent (at
/// least one row) and the closed form pays, else nothing. In T: throws Overflow when a
/// number does not fit.
template <class T>
std::optional<SpanForm> simplicial_in(const RowsRef& face) {
  const std::size_t d = face.dim, eq = face.equalities.size();
  const std::size_t m = eq + face.inequalities.size();
  std::vector<T> a = primitive_rows<T>(face.equalities, d);
  {
    const std::vector<T> ineq = primitive_rows<T>(face.inequalities, d);
    a.insert(a.end(), ineq.begin(), ineq.end());
  }
  if (!simplicial_pays(a.data(), m, d)) return std::nullopt;
  using Canonical = MachineCanonical<T>;
  using A = CanonicalOps<T>;
  // Bareiss-Jordan on [G | I] (m x 2m): after step k every entry is a minor of [G | I]
  // (so within the bound of simplicial_pays), each division exact; it ends as
  // [det(G) I | adj(G)]. The pivots are G's leading principal minors: positive (G is
  // positive semidefinite), zero at the first row dependent on those before it.
  using Ops = PivotOps<T>;
  const std::size_t w = 2 * m;
  std::vector<T> aug(m * w, T(0));
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = 0; j <= i; ++j) {
      T s = 0;
      for (std::size_t c = 0; c < d; ++c) s = A::add(s, A::mul(a[i * d + c], a[j * d + c]));
      aug[i * w + j] = s;
      aug[j * w + i] = s;
    }
    aug[i * w + m + i] = 1;
  }
  T previous = 1;
  for (std::size_t k = 0; k < m; ++k) {
    const T p = aug[k * w + k];
    if (p == 0) return std::nullopt;  // dependent rows
    if (p < 0) throw std::logic_error("simplicial: a Gram matrix's leading minor is negative");
    const auto den = Ops::divisor(previous);
    for (std::size_t i = 0; i < m; ++i) {
      if (i == k) continue;
      T* ri = aug.data() + i * w;
      const T e = ri[k];
      for (std::size_t j = 0; j < w; ++j) Ops::cross_div(ri[j], p, e, aug[k * w + j], den);
    }
    previous = p;
  }
  // w_j = -A^T G^-1 e_j = -(1 / det G) sum_i adj(G)_ji a_i (adj(G) symmetric): its direction
  // -sum_i adj_ji a_i, in 64 bits summed in 128 and made primitive before it is narrowed
  DDResult<T> r;
  r.dim = d;
  r.primitive_rays = true;
  r.rays.assign((m - eq) * d, T(0));
  using Sum = std::conditional_t<std::is_same_v<T, std::int64_t>, Int128, T>;
  using S = CanonicalOps<Sum>;
  std::vector<Sum> sum(d);
  for (std::size_t j = eq; j < m; ++j) {
    const T* adj = aug.data() + j * w + m;
    std::fill(sum.begin(), sum.end(), Sum(0));
    for (std::size_t i = 0; i < m; ++i) {
      if (adj[i] == 0) continue;
      const Sum f = S::neg(Sum(adj[i]));
      for (std::size_t c = 0; c < d; ++c) sum[c] = S::add(sum[c], S::mul(f, Sum(a[i * d + c])));
    }
    T* ray = r.rays.data() + (j - eq) * d;
    if constexpr (std::is_same_v<T, std::int64_t>) {
      const bool narrow = std::all_of(
          sum.begin(), sum.end(), [](const Sum& x) { return x <= INT64_MAX && x >= -INT64_MAX; });
      if (!narrow) S::normalize(sum.data(), d);  // (else in 64 bits, below)
      for (std::size_t c = 0; c < d; ++c) ray[c] = Arith<T>::narrow(sum[c]);
      if (narrow) A::normalize(ray, d);
    } else {
      S::normalize(sum.data(), d);
      for (std::size_t c = 0; c < d; ++c) ray[c] = std::move(sum[c]);
    }
  }
  const RowEchelon<T> echelon = Canonical::row_echelon_from_right(a.data(), m, d);
  if (echelon.rank() != m)
    throw std::logic_error("simplicial: independent rows of a singular echelon form");
  Canonical canon(d);
  return canon.in_row_space(r, echelon);
}

/// The same in 64 bits (else, after an Overflow, the next tiers), where it pays (gmp_only:
/// in GMP alone). Not with m = d rows: without a lineality space the double description
/// ends with nothing to project and was cheaper (lrslib's simp15.ext, 16 rows in R^16: 6.2 us
/// against 18 us; 6 random rows in R^6: 2.4 against 2.9 us). At once nothing where the rows'
/// norms alone show that it does not pay: row i of [G | I] has norm at least
/// G_ii = |a_i|^2, so Hadamard's bound is at least the product of the |a_i|^2 (a refusal
/// then costs about 0.5 us: 8 random rows of entries up to 9 in R^10, 12.4 us against 11.8
/// us for the double description alone; lrslib's lcube.ine 2.3 us as before).
inline std::optional<SpanForm> simplicial(const RowsRef& face, bool gmp_only) {
  const std::size_t m = face.equalities.size() + face.inequalities.size();
  if (m == 0 || m >= face.dim) return std::nullopt;
  double at_least = 0;  // log2 of the bound
  for (const Matrix* rows : {&face.equalities, &face.inequalities})
    for (const Vector& row : *rows) {
      double norm2 = 0;
      for (const Integer& x : row) {
        if (sgn(x) == 0) continue;
        const double v = x.get_d();
        norm2 += v * v;
      }
      if (norm2 == 0) return std::nullopt;  // a zero row: dependent
      at_least += std::log2(norm2);
      if (!(at_least <= 61)) return std::nullopt;  // (also infinity)
    }
  if (!gmp_only) {
    try {
      return simplicial_in<std::int64_t>(face);
    } catch (const Overflow&) {
    }
    try {
      return simplicial_in<Int128>(face);
    } catch (const Overflow&) {
    }
  }
  return simplicial_in<mpz_class>(face);
}

}  // namespace polycone::detail
