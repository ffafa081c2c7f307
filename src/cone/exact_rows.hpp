#pragma once
// The rows of an exact conversion in the integers of one arithmetic tier, the lineality
// space projected out when it is large, and the canonical form of an answer (internal:
// shared by the conversion and its double-precision check, float_verification.cpp).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "arithmetic.hpp"
#include "canonical_machine.hpp"
#include "double_description.hpp"
#include "polycone/cone/conversion.hpp"

namespace polycone::detail {

// The rows in arithmetic T, row-major, each divided by the gcd of its entries (smaller
// numbers, same cone). Throws Overflow when an entry does not fit.
template <class T>
std::vector<T> primitive_rows(const Matrix& m, std::size_t dim) {
  std::vector<T> out(m.size() * dim);
  const Arith<T> ar{};
  for (std::size_t i = 0; i < m.size(); ++i) {
    if (m[i].size() != dim)  // (the callers validate the rows first)
      throw std::logic_error("conversion: a row of the wrong length");
    T* o = out.data() + i * dim;
    for (std::size_t j = 0; j < dim; ++j) o[j] = Arith<T>::from_integer(m[i][j]);
    ar.normalize(o, dim);
  }
  return out;
}

// Row order for the double description method. lex_min is cddlib's default: its rows are
// the cdd rows c = -a, so ascending c is descending face vectors a. min_norm: by ascending
// sum of absolute values, ties in lex_min order (the sums in doubles: an order for speed
// only, the same on every machine; the answer does not depend on it).
template <class T>
std::vector<std::size_t> insertion_order(const std::vector<T>& rows, std::size_t dim,
                                         RowOrder order) {
  std::vector<std::size_t> idx(dim == 0 ? 0 : rows.size() / dim);
  std::iota(idx.begin(), idx.end(), 0);
  if (order == RowOrder::lex_min || order == RowOrder::min_norm) {
    const auto before = [&](std::size_t a, std::size_t b) {
      const T* ra = rows.data() + a * dim;
      const T* rb = rows.data() + b * dim;
      return std::lexicographical_compare(rb, rb + dim, ra, ra + dim);
    };
    if (idx.size() <= 24) {
      // a stable insertion sort in place: std::stable_sort would allocate its buffer first
      // (a tenth of a small conversion's ordering)
      for (std::size_t i = 1; i < idx.size(); ++i) {
        const std::size_t x = idx[i];
        std::size_t j = i;
        for (; j > 0 && before(x, idx[j - 1]); --j) idx[j] = idx[j - 1];
        idx[j] = x;
      }
    } else {
      std::stable_sort(idx.begin(), idx.end(), before);
    }
  }
  if (order == RowOrder::min_norm) {
    std::vector<double> norm(idx.size(), 0.0);
    for (std::size_t i = 0; i < idx.size(); ++i)
      for (std::size_t j = 0; j < dim; ++j) {
        const T& x = rows[i * dim + j];
        if constexpr (std::is_same_v<T, mpz_class>)
          norm[i] += std::abs(x.get_d());
        else
          norm[i] += std::abs(static_cast<double>(x));
      }
    std::stable_sort(idx.begin(), idx.end(),
                     [&](std::size_t a, std::size_t b) { return norm[a] < norm[b]; });
  }
  return idx;
}

// The next wider arithmetic, and what ConversionStats calls each.
template <class T>
struct Wider;
template <>
struct Wider<std::int64_t> {
  using type = Int128;
};
template <>
struct Wider<Int128> {
  using type = mpz_class;
};

/// The input rows in processing order (equalities, then the inequalities in insertion
/// order), primitive, row-major, in arithmetic T: `data` holds what the double description
/// processes, count rows of dd_dim entries.
///
/// With fewer rows than half the dimension d, the lineality space L = ker(rows) has
/// dimension k > d/2, and the double description would carry k lines of d entries through
/// every row (and the canonical form would reduce them, cubic in k). So L is projected out
/// first (project_out_lineality): with the rows' echelon form (rank r, pivot columns P),
/// x = embed(y), the vector with y at the columns P and zeros elsewhere, satisfies
/// a . x = a[P] . y for every row a, and embed is an isomorphism of R^r onto R^d / L (its
/// image meets L only at 0: the rows restricted to P have rank r). So the cone is
/// embed(C') + L with C' = {y | a[P] . y <= 0 (= 0 for equalities)}, a pointed cone in R^r
/// that the double description converts with the same rays at every step; its extreme rays,
/// embedded, are those of the cone modulo L, and the canonical form takes L from the
/// echelon form (MachineCanonical). Then `columns` holds P, ascending, `echelon` the
/// echelon form of the whole rows, and dd_dim = r.
template <class T>
struct Rows {
  std::vector<T> data;
  std::size_t equalities = 0;
  std::size_t count = 0;
  std::size_t dd_dim = 0;
  std::vector<std::size_t> columns;
  std::optional<RowEchelon<T>> echelon;
};

template <class W, class T>
Rows<W> widened_rows(const Rows<T>& rows) {
  Rows<W> w{widened<W>(rows.data), rows.equalities, rows.count,
            rows.dd_dim,           rows.columns,    std::nullopt};
  if (rows.echelon) w.echelon = widened<W>(*rows.echelon);
  return w;
}

/// The rows of a face form, by reference: {x | a.x <= 0 for a in ineq, e.x = 0 for e in eq}
/// (a span form's rays and lines are read as such rows for its polar).
struct RowsRef {
  std::size_t dim;
  const Matrix& inequalities;
  const Matrix& equalities;
};

/// automatic's rival order (conversion.cpp, exact_two_orders). A run's clock starts where
/// its work (DoubleDescription::work) passes `clock_after` (below that no clock is read).
/// Once its time passes `after_seconds`, after each of its rows the same rows in `order`
/// get a trial: the rival run (kept from trial to trial) adds rows while its
/// time for its first k rows stays within `share` times the first run's for its first k,
/// until it has as many rows as the first run. If it gets there, the first run is given up
/// and the rival finishes alone; else the first run goes on. The answer is the same either
/// way (the canonical form does not depend on the order); the rival costs at most `share`
/// times the first run's time. Which run finishes may depend on the machine's speed where
/// the two paces are close. The rival gives up on an overflow or a ray limit of its own.
/// No face: no rival.
struct RivalOrder {
  const RowsRef* face = nullptr;
  RowOrder order = RowOrder::max_index;
  std::uint64_t clock_after = 0;
  double after_seconds = 0;
  double share = 0.5;
};

// See Rows: with fewer rows than half the dimension, or always (then also when no row is
// nonzero, dd_dim = 0). Throws Overflow when the echelon form does not fit in T.
template <class T>
void project_out_lineality(Rows<T>& rows, std::size_t dim, bool always = false) {
  if (!always && (rows.count == 0 || 2 * rows.count >= dim)) return;
  RowEchelon<T> e = MachineCanonical<T>::row_echelon_from_right(rows.data.data(), rows.count, dim);
  const std::size_t r = e.rank();
  if (r == 0 && !always) return;  // every row is zero: nothing to project out
  rows.columns = e.pivots;
  std::sort(rows.columns.begin(), rows.columns.end());
  std::vector<T> restricted(rows.count * r);
  const Arith<T> ar{};
  for (std::size_t i = 0; i < rows.count; ++i) {
    for (std::size_t j = 0; j < r; ++j)
      restricted[i * r + j] = rows.data[i * dim + rows.columns[j]];
    ar.normalize(restricted.data() + i * r, r);
  }
  rows.data = std::move(restricted);
  rows.dd_dim = r;
  rows.echelon = std::move(e);
}

// The rows of f in T, in processing order, with the lineality space projected out when
// it is large (or always). Throws Overflow when a number does not fit in T.
template <class T>
Rows<T> prepare(const RowsRef& f, RowOrder row_order, bool project_always = false) {
  const std::size_t dim = f.dim;
  Rows<T> rows;
  rows.equalities = f.equalities.size();
  rows.count = f.equalities.size() + f.inequalities.size();
  rows.dd_dim = dim;
  // (rows.data not reserved to its final size: on lrslib's c30-15.ext, one conversion of
  // 2.3 s, that moved later blocks so that 46,000 more pages were faulted in, 1 s on this
  // virtual machine; bench/RESULTS.md section 29)
  rows.data = primitive_rows<T>(f.equalities, dim);
  const std::vector<T> ineq = primitive_rows<T>(f.inequalities, dim);
  for (std::size_t i : insertion_order(ineq, dim, row_order))
    rows.data.insert(rows.data.end(), ineq.begin() + static_cast<std::ptrdiff_t>(i * dim),
                     ineq.begin() + static_cast<std::ptrdiff_t>((i + 1) * dim));
  project_out_lineality(rows, dim, project_always);
  return rows;
}

// The rays of a run on rows projected as in Rows, embedded in R^dim.
template <class T>
DDResult<T> embedded(const DDResult<T>& r, const std::vector<std::size_t>& columns,
                     std::size_t dim) {
  DDResult<T> out;
  out.dim = dim;
  out.primitive_rays = r.primitive_rays;
  const std::size_t n = r.ray_count();
  out.rays.assign(n * dim, T(0));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < columns.size(); ++j)
      out.rays[i * dim + columns[j]] = r.rays[i * columns.size() + j];
  return out;
}

// The canonical form in T, or in the next wider arithmetic when a number does not fit.
// With many lines (canonical_from_rows) or the lineality space projected out, it comes
// from the rows' echelon form, else from the lines. Without lines it needs no arithmetic
// but gcds. (With lines, 64-bit numbers went to 128 bits at once while each ray's projection
// solved its own system; with the system solved once, MachineCanonical::solve_once, they
// are tried first: lrslib's tsp5.ext spent 63% of its time in the 128-bit projections.)
template <class T>
SpanForm canonical(std::size_t dim, DDResult<T>& r, const Rows<T>& rows) {
  using Canonical = MachineCanonical<T>;
  const bool from_rows = rows.echelon || canonical_from_rows(r.line_count(), dim);
  const auto attempt = [&](Canonical& canon) -> std::optional<SpanForm> {
    canon.set_dim(dim);
    if (rows.echelon) {
      DDResult<T> rays = embedded(r, rows.columns, dim);
      return canon(rays, *rows.echelon);
    }
    if (!from_rows) return canon(r);
    const RowEchelon<T> e = Canonical::row_echelon_from_right(rows.data.data(), rows.count, dim);
    if (e.rank() + r.line_count() != dim)
      throw std::logic_error("conversion: the rows' kernel is not the lineality space");
    return canon(r, e);
  };
  if constexpr (std::is_same_v<T, mpz_class>) {
    thread_local Canonical canon;  // its numbers keep their limbs from call to call
    return *attempt(canon);        // GMP numbers always fit
  } else {
    thread_local Canonical canon;  // its buffers reused, as the DD's
    using W = typename Wider<T>::type;
    try {
      if (std::optional<SpanForm> s = attempt(canon)) return std::move(*s);
    } catch (const Overflow&) {
    }
    DDResult<W> wide;
    wide.dim = r.dim;
    wide.rays = widened<W>(r.rays);
    wide.lines = widened<W>(r.lines);
    wide.primitive_rays = r.primitive_rays;
    return canonical<W>(dim, wide, widened_rows<W>(rows));
  }
}

// The tier's name for ConversionStats.
template <class T>
constexpr ArithmeticUsed arithmetic_name() {
  if constexpr (std::is_same_v<T, std::int64_t>)
    return ArithmeticUsed::int64;
  else if constexpr (std::is_same_v<T, Int128>)
    return ArithmeticUsed::int128;
  else
    return ArithmeticUsed::gmp;
}

/// The double description method on `rows` in T from the first row (conversion.cpp's exact
/// path): an Overflow carries the state over to the next wider arithmetic, which goes on
/// from the failed row; the answer in canonical form, `dim` its dimension. Compiled once,
/// in double_description.cpp, with the method itself. `early`: a smaller ray limit for the
/// first rows (EarlyRaysLimit, double_description.hpp); `rival`: the same rows in another
/// order, run beside it past a work bound (RivalOrder).
template <class T>
SpanForm run_double_description(const Rows<T>& rows, std::size_t dim,
                                const ConversionOptions& options, ConversionStats& st,
                                const EarlyRaysLimit& early = {}, const RivalOrder& rival = {});
extern template SpanForm run_double_description<std::int64_t>(const Rows<std::int64_t>&,
                                                              std::size_t, const ConversionOptions&,
                                                              ConversionStats&,
                                                              const EarlyRaysLimit&,
                                                              const RivalOrder&);
extern template SpanForm run_double_description<Int128>(const Rows<Int128>&, std::size_t,
                                                        const ConversionOptions&, ConversionStats&,
                                                        const EarlyRaysLimit&, const RivalOrder&);
extern template SpanForm run_double_description<mpz_class>(const Rows<mpz_class>&, std::size_t,
                                                           const ConversionOptions&,
                                                           ConversionStats&, const EarlyRaysLimit&,
                                                           const RivalOrder&);

}  // namespace polycone::detail
