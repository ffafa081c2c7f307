#pragma once
// The double description method (Motzkin, Raiffa, Thompson, Thrall 1953; Fukuda & Prodon
// 1996), generic in the arithmetic. Internal: the public entry points are in
// polycone/cone/conversion.hpp.
//
// Invariant after each processed row: the current cone C_k = {x | rows 1..k hold} equals
// lin(lines) + cone(rays), `lines` is a basis of its lineality space and `rays` holds one
// vector per extreme ray of C_k modulo that space, each with its zero set (the processed
// rows it satisfies with equality) as a bitset.
//
// A row a that is not orthogonal to every line is absorbed by a line ("pivot"): that line
// becomes the ray on the side a < 0 and everything else is moved onto a = 0 along it. This
// handles the lineality space, lower-dimensional and full cones uniformly, and the first
// rank-many independent rows build the initial simplicial cone.
// Otherwise the classical step keeps the rays with a.r <= 0 and adds the combination of
// every adjacent pair (r+, r-) across a = 0. Adjacency is decided combinatorially: r+ and
// r- are adjacent iff no third ray's zero set contains Z(r+) & Z(r-), after the necessary
// count test |Z(r+) & Z(r-)| >= dim(C_k / lin) - 2; a pair with a "simple" ray (exactly
// dim(C_k / lin) - 1 tight rows) needs no test (see find_adjacent_pairs).
//
// The pairs passing the count test are found, by cost: one-word zero sets (<= 64 rows)
// tested inline, or looked up by their common subsets when both sides are large; several
// words tested inline, or through inverted row lists when the zero sets are sparse.
//
// Every step is all-or-nothing (but for the zero rays' bit of the row, which a retry sets
// again), so that an Overflow in checked machine arithmetic leaves the cone before the row:
// the caller carries it over to a wider arithmetic and goes on from that row.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <limits>
#include <numeric>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "arithmetic.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/core/parallel.hpp"

namespace polycone::detail {

// x86: the bit counts are compiled twice, with and without the POPCNT instruction, and
// chosen by the CPU at run time (GCC's target attributes). Other CPUs (aarch64: Jetson,
// Apple silicon, Graviton) count bits with an instruction of their base set: one copy.
// POLYCONE_PORTABLE (CMake -DPOLYCONE_PORTABLE=ON) builds that one copy on x86 too, so
// that the portable path is tested where CI runs.
#if (defined(__x86_64__) || defined(__i386__)) && !defined(POLYCONE_PORTABLE)
#define POLYCONE_X86_FAST_PATHS 1
#define POLYCONE_POPCNT_TARGET __attribute__((target("popcnt")))
#else
#define POLYCONE_POPCNT_TARGET
#endif

/// The number of set bits in `words` words (x86: with the POPCNT instruction where the CPU
/// has it, chosen at run time by cpu_has_popcnt()).
long popcount_words(const std::uint64_t* a, std::size_t words);
/// Whether that number is below `bound`, counting only until it is not (the column
/// index's cost tests: cube_d12.ext's 4,096-bit zero sets, counted whole at every step,
/// were 7% of its conversion).
bool popcount_below(const std::uint64_t* a, std::size_t words, double bound);
/// Whether the CPU has the POPCNT instruction (asked once; true off x86, where the base
/// instruction set counts bits).
bool cpu_has_popcnt();

/// The method's own limit: more than max_rays rays held at some step (a LimitError, as
/// every limit). `at_last_row` says whether it was reached at the last row (then the answer
/// itself is about that large), which the driver fills in (conversion.cpp).
struct RaysLimit : LimitError {
  using LimitError::LimitError;
  bool at_last_row = false;
};

/// A ray limit for the first rows only: more than `rays` rays while fewer than `rows` rows
/// are processed is a RaysLimit too (0 rays: none). automatic's first order gives up so
/// when its intermediate cones grow early (conversion.cpp, exact_two_orders).
struct EarlyRaysLimit {
  std::size_t rays = 0;
  std::size_t rows = 0;
};

/// v in the wider arithmetic W (exact: machine integers to wider ones or to GMP). A GMP
/// zero is default-constructed, which allocates nothing (mpz_init_set_si allocates a limb):
/// the lines and rows carried over to GMP are mostly zeros (lrslib's vol1.ext: 2/3 of
/// them; 61 -> 60 us).
template <class W, class T>
std::vector<W> widened(const std::vector<T>& v) {
  std::vector<W> out;
  out.reserve(v.size());
  for (const T& x : v) {
    if constexpr (std::is_same_v<W, mpz_class>) {
      if (x == 0)
        out.emplace_back();
      else
        out.push_back(Arith<T>::to_integer(x));
    } else {
      out.push_back(static_cast<W>(x));
    }
  }
  return out;
}

/// The cone at the end: `rays` (count x dim) and `lines` (a basis of the lineality space,
/// line_count x dim), row-major.
template <class T>
struct DDResult {
  std::size_t dim = 0;
  std::vector<T> rays;
  std::vector<T> lines;
  std::size_t peak_rays = 0;
  // Whether every ray is primitive (the double description's are: each is formed by
  // combine_normalized or is a line, which is too), so that the canonical form need not
  // divide them by their gcds again.
  bool primitive_rays = false;
  std::size_t ray_count() const { return dim == 0 ? 0 : rays.size() / dim; }
  std::size_t line_count() const { return dim == 0 ? 0 : lines.size() / dim; }
};

/// Two words of zero set as one key (the subsets search of up to 128 rows).
__extension__ typedef unsigned __int128 Wide128;

template <class T>
class DoubleDescription {
 public:
  DoubleDescription(std::size_t dim, std::size_t rows, const Arith<T>& ar, std::size_t max_rays,
                    unsigned threads = 1) {
    reset(dim, rows, ar, max_rays, threads);
  }
  DoubleDescription() = default;

  /// The work (in word tests) from which a step's loop is split over the threads; 0: the
  /// default, kParallelPairs (ConversionOptions::parallel_grain).
  void set_parallel_grain(double grain) {
    parallel_grain_ = grain > 0 ? grain : kParallelPairs;
    grain_given_ = grain > 0;
  }

  /// A new run (the object's buffers keep their capacity: a thread can reuse one object for
  /// many small conversions without allocating).
  void reset(std::size_t dim, std::size_t rows, const Arith<T>& ar, std::size_t max_rays,
             unsigned threads = 1) {
    threads_ = std::max(1u, threads);
    parallel_grain_ = kParallelPairs;
    grain_given_ = false;
    dim_ = dim;
    zero_set_words_ = std::max<std::size_t>(1, (rows + 63) / 64);
    arith_ = ar;
    max_rays_ = max_rays;
    early_ = {};
    rays_limit_ = max_rays;
    rows_added_ = 0;
    peak_rays_ = 0;
    parallel_loops_ = 0;
    work_ = 0;
    line_storage_.assign(dim_ * dim_, T(0));
    for (std::size_t i = 0; i < dim_; ++i) line_storage_[i * dim_ + i] = T(1);
    line_slot_.resize(dim_);
    std::iota(line_slot_.begin(), line_slot_.end(), std::size_t(0));
    lineality_dim_ = dim_;
    ray_coords_.clear();
    ray_approx_.clear();
    approx_valid_ = false;
    last_new_rays_ = 0;
    signs_from_doubles_ = 0;
    zero_sets_.clear();
    column_sizes_.clear();  // no column index
    index_wanted_ = false;
    common_zero_set_.resize(zero_set_words_);
    pivot_line_.resize(dim_);
  }

  /// See EarlyRaysLimit (reset() clears it).
  void set_early_limit(const EarlyRaysLimit& early) {
    early_ = early;
    rays_limit_ = early_.rays > 0 && early_.rows > 0 ? std::min(max_rays_, early_.rays) : max_rays_;
  }

  /// Drops buffers grown past `bytes` (after a large run, so that a reused object does not
  /// hold on to its memory).
  void trim(std::size_t bytes) {
    auto trim_one = [&](auto& v) {
      if (v.capacity() * sizeof(v[0]) > bytes) std::decay_t<decltype(v)>().swap(v);
    };
    trim_one(ray_coords_), trim_one(zero_sets_), trim_one(new_coords_),
        trim_one(changed_ray_coords_), trim_one(new_zero_sets_), trim_one(ray_values_);
    trim_one(plus_rays_), trim_one(minus_rays_), trim_one(zero_rays_), trim_one(adjacent_pairs_),
        trim_one(pair_common_zero_sets_);
    trim_one(subset_candidates64_), trim_one(subset_keys64_), trim_one(subset_candidates128_),
        trim_one(subset_keys128_), trim_one(minus_rays_by_row_), trim_one(shared_row_count_),
        trim_one(subset_heads_), trim_one(subset_next_);
    trim_one(packed_minus_), trim_one(minus_simple_);
    trim_one(ray_approx_), trim_one(ray_signs_), trim_one(value_known_);
    trim_one(line_storage_), trim_one(line_slot_);
    for (PairChunk& c : pair_chunks_) trim_one(c.pairs), trim_one(c.commons), trim_one(c.state);
    column_sizes_.clear();
    trim_one(column_sizes_);
    tight_rays_by_row_.clear();
    tight_rays_by_row_.shrink_to_fit();
  }

  /// The state of a run in a narrower arithmetic S, continued in T (after an Overflow in
  /// S: every step is all-or-nothing, so the state is that before the failed row).
  template <class S>
  DoubleDescription(DoubleDescription<S>&& from, const Arith<T>& ar)
      : dim_(from.dim_),
        zero_set_words_(from.zero_set_words_),
        arith_(ar),
        max_rays_(from.max_rays_),
        early_(from.early_),
        rays_limit_(from.rays_limit_),
        threads_(from.threads_),
        parallel_grain_(from.parallel_grain_),
        grain_given_(from.grain_given_),
        rows_added_(from.rows_added_),
        peak_rays_(from.peak_rays_),
        parallel_loops_(from.parallel_loops_),
        work_(from.work_),
        lineality_dim_(from.lineality_dim_),
        line_slot_(std::move(from.line_slot_)),
        zero_sets_(std::move(from.zero_sets_)) {
    line_storage_ = widened<T>(from.line_storage_);
    ray_coords_ = widened<T>(from.ray_coords_);
    common_zero_set_.resize(zero_set_words_);
    pivot_line_.resize(dim_);
  }

  /// Adds the row a.x <= 0 (equality: a.x = 0); `a` holds dim entries. Throws Overflow
  /// (machine integers) with the cone as it was before the row.
  void add_row(const T* a, bool equality) {
    check_time_limit("the conversion");
    const std::size_t bit = rows_added_;
    if (!absorb_by_line(a, bit, equality)) cut(a, bit, equality);
    ++rows_added_;
    if (rows_added_ == early_.rows) rays_limit_ = max_rays_;  // the early limit ends
  }

  /// The loops run over threads so far (ConversionStats::parallel_loops).
  std::size_t parallel_loops() const { return parallel_loops_; }

  /// The GMP tier's signs of a.r proved in doubles so far (ConversionStats::signs_from_doubles).
  std::size_t signs_from_doubles() const { return signs_from_doubles_; }

  /// The work done so far, in rough units of one entry's product (see count_work): a
  /// measure that depends on the input and the row order only, not on the machine or the
  /// threads. automatic's race of two orders reads no clock until it passes a bound
  /// (RivalOrder, exact_rows.hpp), so that small conversions pay nothing for the race.
  std::uint64_t work() const { return work_; }

  DDResult<T> result() && {
    DDResult<T> r;
    r.dim = dim_;
    r.lines.reserve(lineality_dim_ * dim_);
    for (std::size_t i = 0; i < lineality_dim_; ++i)
      r.lines.insert(r.lines.end(), line(i), line(i) + dim_);
    if (std::is_trivially_copyable_v<T> && ray_coords_.size() < 4096) {
      // small machine numbers: copied, the buffer stays for reuse (GMP numbers are moved:
      // a copy allocates each one again)
      r.rays.assign(ray_coords_.begin(), ray_coords_.end());
    } else {
      r.rays = std::move(ray_coords_);
      ray_coords_ = {};
    }
    r.peak_rays = peak_rays_;
    r.primitive_rays =
        std::is_integral_v<T> || std::is_same_v<T, Int128> || std::is_same_v<T, mpz_class>;
    return r;
  }

 private:
  template <class S>
  friend class DoubleDescription;

  std::size_t ray_count() const { return dim_ == 0 ? 0 : ray_coords_.size() / dim_; }
  T* ray(std::size_t i) { return ray_coords_.data() + i * dim_; }
  T* line(std::size_t i) { return line_storage_.data() + line_slot_[i] * dim_; }
  const std::uint64_t* zero_set(std::size_t i) const {
    return zero_sets_.data() + i * zero_set_words_;
  }
  std::uint64_t* zero_set(std::size_t i) { return zero_sets_.data() + i * zero_set_words_; }
  static void set_bit(std::uint64_t* z, std::size_t b) {
    z[b / 64] |= std::uint64_t(1) << (b % 64);
  }

  // Pivot on a line with a.l != 0, if there is one. All-or-nothing: the changed lines and
  // rays are formed in scratch and committed at the end. Only the lines and rays with
  // a.v != 0 change, and the pivot line leaves the order without moving any other: with a
  // large lineality space (d lines at the start) a sparse row costs O(lines * nonzeros),
  // not O(lines * d).
  //
  // Exact arithmetic pivots on the line of least |a.l| (the first of those): every changed
  // vector is multiplied by |a.l|, so the numbers grow least. Which line is taken changes
  // only the rays' representatives modulo the lineality space, not the rays, their zero
  // sets or their order, and the canonical form projects that space out: the answer is the
  // same. On lrslib's vol1.ext (51-bit entries) the rays after its 8 pivots have at most
  // 69 bits instead of 103 and the machine tiers take 5 rows instead of 1: 95 -> 83 us
  // (alone); with the 128-bit tier's wide steps (arithmetic.hpp), which then carry the run
  // through row 9, and the GMP kernels' zero tests in place, 84 -> 59 us. Double precision
  // keeps the first line, as it always did.
  bool absorb_by_line(const T* a, std::size_t bit, bool equality) {
    find_support(a);
    std::size_t best = lineality_dim_;
    line_values_.resize(lineality_dim_);
    for (std::size_t i = 0; i < lineality_dim_; ++i) {
      row_dot(line_values_[i], a, line(i));
      if (arith_.sign(line_values_[i]) == 0) continue;
      if (best == lineality_dim_ ||
          (!std::is_same_v<T, double> && abs_less(line_values_[i], line_values_[best])))
        best = i;
    }
    if (best == lineality_dim_) return false;
    const std::size_t n = ray_count();
    count_work((lineality_dim_ + n) * dim_);
    ray_values_.resize(n);
    for (std::size_t i = 0; i < n; ++i) row_dot(ray_values_[i], a, ray(i));
    T* l = pivot_line_.data();
    for (std::size_t j = 0; j < dim_; ++j) l[j] = line(best)[j];
    T t = line_values_[best];
    if (arith_.sign(t) > 0) {  // orient so that a.l < 0: l becomes the new ray
      arith_.negate(l, dim_);
      t = arith_.neg(t);
    }
    const T minus_t = arith_.neg(t);  // > 0
    // The other lines: li := (-t) li + (a.li) l, so a.li = 0.
    changed_lines_.clear();
    for (std::size_t i = 0; i < lineality_dim_; ++i)
      if (i != best && arith_.sign(line_values_[i]) != 0) changed_lines_.push_back(i);
    new_coords_.resize(changed_lines_.size() * dim_);
    // (the values negated in place, scratch: no temporary per vector)
    for (std::size_t k = 0; k < changed_lines_.size(); ++k) {
      const std::size_t i = changed_lines_[k];
      arith_.negate(&line_values_[i], 1);
      arith_.combine_normalized(new_coords_.data() + k * dim_, minus_t, line(i), line_values_[i], l,
                                dim_);
    }
    // r := (-t) r + (a.r) l, a positive multiple of r plus a line: still in the cone
    changed_rays_.clear();
    for (std::size_t i = 0; i < n; ++i)
      if (arith_.sign(ray_values_[i]) != 0) changed_rays_.push_back(i);
    changed_ray_coords_.resize(changed_rays_.size() * dim_);
    for (std::size_t k = 0; k < changed_rays_.size(); ++k) {
      const std::size_t i = changed_rays_[k];
      arith_.negate(&ray_values_[i], 1);
      arith_.combine_normalized(changed_ray_coords_.data() + k * dim_, minus_t, ray(i),
                                ray_values_[i], l, dim_);
    }
    // commit
    for (std::size_t k = 0; k < changed_lines_.size(); ++k)
      std::swap_ranges(new_coords_.begin() + static_cast<std::ptrdiff_t>(k * dim_),
                       new_coords_.begin() + static_cast<std::ptrdiff_t>((k + 1) * dim_),
                       line(changed_lines_[k]));
    for (std::size_t k = 0; k < changed_rays_.size(); ++k)
      std::swap_ranges(changed_ray_coords_.begin() + static_cast<std::ptrdiff_t>(k * dim_),
                       changed_ray_coords_.begin() + static_cast<std::ptrdiff_t>((k + 1) * dim_),
                       ray(changed_rays_[k]));
    line_slot_.erase(line_slot_.begin() + static_cast<std::ptrdiff_t>(best));
    --lineality_dim_;
    for (std::size_t i = 0; i < n; ++i) set_bit(zero_set(i), bit);
    if constexpr (std::is_same_v<T, mpz_class>) {
      if (approx_valid_)  // else classify makes them all, when they pay
        for (const std::size_t i : changed_rays_)
          approximate(ray(i), ray_approx_.data() + i * dim_, dim_);
    }
    if (!equality) {
      // l itself is the new extreme ray; it is tight on every earlier row but this one.
      ray_coords_.insert(ray_coords_.end(), l, l + dim_);
      zero_sets_.insert(zero_sets_.end(), zero_set_words_, 0);
      std::uint64_t* z = zero_set(ray_count() - 1);
      for (std::size_t b = 0; b < bit; ++b) set_bit(z, b);
      if constexpr (std::is_same_v<T, mpz_class>) {
        if (approx_valid_) approximate_rays(n);
      }
      note_peak();
    }
    return true;
  }

  // |x| < |y| (exact arithmetic)
  static bool abs_less(const T& x, const T& y) {
    if constexpr (std::is_same_v<T, mpz_class>)
      return mpz_cmpabs(x.get_mpz_t(), y.get_mpz_t()) < 0;
    else if constexpr (std::is_same_v<T, double>)
      return false;  // not used: double precision keeps the first line
    else
      return CheckedArith<T>::uabs(x) < CheckedArith<T>::uabs(y);
  }

  // The nonzero columns of a row, kept when they are few (at most half the entries): the
  // products with the lines and rays then skip the zeros (in the same order, so that a
  // double-precision sum is the same to the bit).
  void find_support(const T* a) {
    support_.clear();
    for (std::size_t j = 0; j < dim_; ++j)
      if (a[j] != 0) {
        if (2 * (support_.size() + 1) > dim_) {
          support_.clear();
          sparse_row_ = false;
          return;
        }
        support_.push_back(static_cast<std::uint32_t>(j));
      }
    sparse_row_ = true;
  }

  // out := a . v (GMP: in out's limbs)
  void row_dot(T& out, const T* a, const T* v) const {
    if (sparse_row_)
      dot_at_into(arith_, out, a, v, support_.data(), support_.size());
    else
      dot_into(arith_, out, a, v, dim_);
  }

  // The classical step: C_k = C_{k-1} n {a.x <= 0} (or = 0). All-or-nothing but for the
  // zero rays' bit of this row, which a retry sets again: the new rays are formed in
  // scratch (new_coords_, new_zero_sets_), and the rays change only in the last step.
  void cut(const T* a, std::size_t bit, bool equality) {
    classify_rays_by_sign(a, bit);
    count_work(ray_count() * dim_);
    if (plus_rays_.empty() && (!equality || minus_rays_.empty())) return;  // a redundant row
    // the rays that stay: those on the row, and for an inequality those with a.r < 0
    const std::size_t kept = zero_rays_.size() + (equality ? 0 : minus_rays_.size());
    count_work(plus_rays_.size() * minus_rays_.size() * zero_set_words_);
    find_adjacent_pairs(bit, kept);
    exact_values_for_pairs(a);
    form_new_rays(bit);
    count_work(adjacent_pairs_.size() * dim_);
    replace_cut_rays(equality);
  }

  // work(): the products a.r (rays x entries), the pairs' zero sets (plus x minus x
  // words: what the brute force would read; the searches that skip pairs do less, and
  // the adjacency tests more, so a rough measure), the new rays (pairs x entries).
  void count_work(std::size_t units) { work_ += units; }

  // Step 1 of cut: the values a.r into ray_values_, the rays by the sign of a.r into
  // plus_rays_, minus_rays_ and zero_rays_ (each in the rays' order), and the row's bit set
  // in the zero rays' zero sets.
  void classify_rays_by_sign(const T* a, std::size_t bit) {
    const std::size_t n = ray_count();
    ray_values_.resize(n);
    plus_rays_.clear();
    minus_rays_.clear();
    zero_rays_.clear();
    if constexpr (std::is_same_v<T, mpz_class>) {
      classify_by_approximations(a, n, bit);
      return;
    }
    if (loop_threads() > 1 && static_cast<double>(n * dim_) * kProductCost >= parallel_grain_) {
      // the products over threads (each into its own value), then the signs in order
      const std::size_t parts = std::min<std::size_t>(4 * threads_, n);
      split(parts, [&](std::size_t c, std::size_t) {
        for (std::size_t i = c * n / parts; i < (c + 1) * n / parts; ++i)
          dot_into(arith_, ray_values_[i], a, ray(i), dim_);
      });
      for (std::size_t i = 0; i < n; ++i) {
        const int s = arith_.sign(ray_values_[i]);
        (s > 0 ? plus_rays_ : s < 0 ? minus_rays_ : zero_rays_).push_back(i);
      }
    } else {
      for (std::size_t i = 0; i < n; ++i) {
        dot_into(arith_, ray_values_[i], a, ray(i), dim_);
        const int s = arith_.sign(ray_values_[i]);
        (s > 0 ? plus_rays_ : s < 0 ? minus_rays_ : zero_rays_).push_back(i);
      }
    }
    for (auto i : zero_rays_) set_bit(zero_set(i), bit);
  }

  // ---- The GMP tier's signs from doubles --------------------------------------------------
  // In the GMP tier most of a step's products a.r only give a sign: the rays that stay are
  // the zero and minus rays, and a new ray needs the exact values of its pair alone (on
  // lrslib-sized cwc_box_k48_e8.ine, 36 plus and 1,486 minus rays at a typical step, 35
  // pairs; the products were half the conversion). Each ray keeps a copy in doubles, scaled
  // by a power of 2 (ray_approx_: entry j is r_j 2^-e, e the bit length of the ray's largest
  // entry, so nothing overflows), made when the ray is made. A step then computes
  // s = sum a~_j r~_j and m = sum |a~_j r~_j| in doubles. Each a~_j and r~_j is within a
  // relative 2^-52 of the exact scaled entry (mpz_get_d_2exp truncates; ldexp is exact but
  // where it underflows, below 2^-1022 of the largest entry), and the sum of d products is
  // within d 2^-53 m (1 + small) of the sum of those products. So |s| > (d + 4) 2^-50 m +
  // d 2^-1000 proves the sign of a.r; only the other rays get their exact product here, and
  // the rays of the pairs theirs before their new rays are formed (exact_values_for_pairs).

  // The ray's scaled copy (see above) into out[0..dim).
  static void approximate(const mpz_class* r, double* out, std::size_t dim) {
    long top = 0;
    bool any = false;
    for (std::size_t j = 0; j < dim; ++j) {
      if (sgn(r[j]) == 0) continue;
      const long bits = static_cast<long>(mpz_sizeinbase(r[j].get_mpz_t(), 2));
      top = any ? std::max(top, bits) : bits;
      any = true;
    }
    for (std::size_t j = 0; j < dim; ++j) {
      if (sgn(r[j]) == 0) {
        out[j] = 0;
        continue;
      }
      long e = 0;
      const double mant =
          mpz_get_d_2exp(&e, r[j].get_mpz_t());  // r_j = mant 2^e, |mant| in [1/2, 1)
      const long shift = std::max(e - top, -2000L);
      out[j] = std::ldexp(mant, static_cast<int>(shift));
    }
  }
  // ray_approx_ for rays [from, ray_count()) (the others kept).
  void approximate_rays(std::size_t from) {
    if constexpr (std::is_same_v<T, mpz_class>) {
      const std::size_t n = ray_count();
      ray_approx_.resize(n * dim_);
      for (std::size_t i = from; i < n; ++i)
        approximate(ray(i), ray_approx_.data() + i * dim_, dim_);
    }
  }

  // The doubles pay where the rays outnumber the new ones, whose copies cost about as much
  // as the exact products saved. Where the last step made more than half as many new rays as
  // there are rays now, or there are fewer than 32 rays, every product is exact and the
  // copies lapse (made again, all at once, when they pay again). With the doubles at every
  // step, lrslib's vol1.ext took 1.06 times as long; with a quarter instead of half,
  // randhs_d6_m032.ext gained 1.01 instead of 1.08.
  void classify_by_approximations(const T* a, std::size_t n, std::size_t bit) {
    value_known_.assign(n, 0);
    ray_signs_.resize(n);
    const bool doubles = n >= 32 && n >= 2 * last_new_rays_;
    if (!doubles) {
      approx_valid_ = false;
    } else {
      if (!approx_valid_) {
        approximate_rays(0);
        approx_valid_ = true;
      }
      row_approx_.resize(dim_);
      approximate(a, row_approx_.data(), dim_);
    }
    const double rel = static_cast<double>(dim_ + 4) * 0x1p-50;
    const double abs_slack = static_cast<double>(dim_) * 0x1p-1000;
    const double* ah = row_approx_.data();
    for (std::size_t i = 0; i < n; ++i) {
      int sign = 0;
      if (doubles) {
        const double* r = ray_approx_.data() + i * dim_;
        double sum = 0, mag = 0;
        for (std::size_t j = 0; j < dim_; ++j) {
          const double p = ah[j] * r[j];
          sum += p;
          mag += std::fabs(p);
        }
        if (std::fabs(sum) > rel * mag + abs_slack) {
          sign = sum > 0 ? 1 : -1;
          ++signs_from_doubles_;
        }
      }
      if (sign == 0) {  // not proved in doubles: the exact product
        dot_into(arith_, ray_values_[i], a, ray(i), dim_);
        value_known_[i] = 1;
        sign = arith_.sign(ray_values_[i]);
      }
      ray_signs_[i] = static_cast<signed char>(sign);
      (sign > 0 ? plus_rays_ : sign < 0 ? minus_rays_ : zero_rays_).push_back(i);
    }
    for (auto i : zero_rays_) set_bit(zero_set(i), bit);
  }

  // The exact a.r of every ray in a pair (GMP tier; the other tiers have them all).
  void exact_values_for_pairs(const T* a) {
    if constexpr (std::is_same_v<T, mpz_class>) {
      for (const auto& [p, m] : adjacent_pairs_) {
        for (const std::size_t i : {std::size_t(p), std::size_t(m)}) {
          if (value_known_[i]) continue;
          dot_into(arith_, ray_values_[i], a, ray(i), dim_);
          value_known_[i] = 1;
        }
      }
    }
  }

  // The sign of a.r for ray i at this step (after classify_rays_by_sign).
  int ray_sign(std::size_t i) const {
    if constexpr (std::is_same_v<T, mpz_class>)
      return ray_signs_[i];
    else
      return arith_.sign(ray_values_[i]);
  }

  // Step 2 of cut: the adjacent pairs (p, m), p a plus ray and m a minus ray, with their
  // common zero sets, into adjacent_pairs_ and pair_common_zero_sets_ (in the brute-force
  // order: by p, then by m), by the search that costs least here (see the comment at the
  // top of the file). `kept` rays stay besides the new ones: the ray limit counts both.
  //
  // Every search first applies the count test |Z(p) & Z(m)| >= min_common = pointed_dim - 2
  // (pointed_dim = d - dim lin C_k), then the combinatorial test (adjacent: by a scan, or
  // through the column index), except when p or m is simple. The simple-ray shortcut: the
  // rows tight at an extreme ray r of C_k have rank pointed_dim - 1. When there are exactly
  // that many (|Z(r)| = simple_zero_count_ = min_common + 1, a "simple" ray) they are
  // independent. If p is simple and |Z(p) & Z(m)| >= min_common, the common rows are
  // min_common independent rows of Z(p) (all of Z(p) would make m = p), so the face they
  // cut out is 2-dimensional modulo the lineality space: it has exactly two extreme rays, p
  // and m, which are therefore adjacent. The combinatorial test is needed only when neither
  // ray is simple (degenerate cones).
  void find_adjacent_pairs(std::size_t bit, std::size_t kept) {
    const std::size_t n = ray_count();
    const long pointed_dim = static_cast<long>(dim_) - static_cast<long>(lineality_dim_);
    const long min_common = pointed_dim - 2;
    adjacent_pairs_.clear();
    pair_common_zero_sets_.clear();
    const double np = static_cast<double>(plus_rays_.size());
    const double nm = static_cast<double>(minus_rays_.size());
    column_sizes_.clear();  // no column index
    index_wanted_ = false;
    index_shared_only_ = false;
    // The simple-ray shortcut needs exact zero sets: in double precision (tolerance) every
    // pair is tested, as the method always did.
    simple_zero_count_ = std::is_same_v<T, double> ? -1 : min_common + 1;
    if (!std::is_same_v<T, double> && zero_set_words_ <= 2 && np * nm > 16.0 * (np + nm) &&
        min_common >= 1) {
      // its work: a key or a lookup per ray and row of its zero set (s + 1 of them), about
      // kSubsetCost word tests each (with the keys in a hash index, no longer np nm: that
      // sent steps of a few microseconds to the threads, two of them slower than one)
      const double subsets_work = (np + nm) * static_cast<double>(min_common + 1) * kSubsetCost;
      if (pairs_in_parallel(subsets_work))
        find_pairs_by_subsets_parallel_any(min_common, kept, bit, n);
      else if (cpu_has_popcnt())
        find_pairs_by_subsets_popcnt(min_common, kept, bit, n);
      else
        find_pairs_by_subsets(min_common, kept, bit, n);
      return;
    }
    // The column index costs one pass over every set bit of every zero set; it pays off
    // only when the pairs' brute force scans (each over all n rays) would cost more.
    // Built on first use: pairs with a simple ray need no test at all.
    index_wanted_ = popcount_below(zero_sets_.data(), n * zero_set_words_,
                                   np * nm * static_cast<double>(n) / 4.0);
    index_rows_ = bit;
    // The count test on the shared rows only, where they take at most half the words.
    const std::size_t key_words =
        std::is_same_v<T, double> ? zero_set_words_ : shared_key_words(plus_rays_.size());
    if (inverted_lists_pay(bit, key_words)) {
      find_pairs_inverted(min_common, kept, bit);
    } else if (pairs_in_parallel(np * nm * static_cast<double>(key_words))) {
      find_pairs_parallel(min_common, kept, key_words);
    } else if (key_words < zero_set_words_) {
      find_pairs_compressed(min_common, kept, key_words);
    } else if (zero_set_words_ == 1) {
      if (cpu_has_popcnt())
        find_pairs_1w_popcnt(min_common, kept);
      else
        find_pairs_1w(min_common, kept);
    } else {
      if (cpu_has_popcnt())
        find_pairs_popcnt(min_common, kept);
      else
        find_pairs(min_common, kept);
    }
  }

  // Step 3 of cut: one new ray per adjacent pair, on the row, into new_coords_ and
  // new_zero_sets_ (its zero set: the pair's common one and this row).
  void form_new_rays(std::size_t bit) {
    new_coords_.clear();
    new_zero_sets_.clear();
    const std::size_t words = zero_set_words_;
    if (loop_threads() > 1 &&
        static_cast<double>(adjacent_pairs_.size() * dim_) * kCombineCost >= parallel_grain_) {
      form_new_rays_parallel(bit);
      return;
    }
    for (std::size_t k = 0; k < adjacent_pairs_.size(); ++k) {
      const std::size_t p = adjacent_pairs_[k].first, m = adjacent_pairs_[k].second;
      const std::size_t off = new_coords_.size();
      new_coords_.resize(off + dim_);
      // w = (a.p) m - (a.m) p with a.p > 0 > a.m: a positive combination on a.w = 0
      arith_.combine_normalized(new_coords_.data() + off, ray_values_[p], ray(m), ray_values_[m],
                                ray(p), dim_);
      const auto common = pair_common_zero_sets_.begin() + static_cast<std::ptrdiff_t>(k * words);
      new_zero_sets_.insert(new_zero_sets_.end(), common,
                            common + static_cast<std::ptrdiff_t>(words));
      set_bit(new_zero_sets_.data() + new_zero_sets_.size() - words, bit);
    }
  }

  // form_new_rays over threads: each pair's ray into its own place (the same values, in
  // the same order, as one thread forms them).
  void form_new_rays_parallel(std::size_t bit) {
    const std::size_t words = zero_set_words_, count = adjacent_pairs_.size();
    new_coords_.resize(count * dim_);
    new_zero_sets_.resize(count * words);
    const std::size_t parts = std::min<std::size_t>(4 * threads_, count);
    split(parts, [&](std::size_t c, std::size_t) {
      for (std::size_t k = c * count / parts; k < (c + 1) * count / parts; ++k) {
        const std::size_t p = adjacent_pairs_[k].first, m = adjacent_pairs_[k].second;
        arith_.combine_normalized(new_coords_.data() + k * dim_, ray_values_[p], ray(m),
                                  ray_values_[m], ray(p), dim_);
        std::uint64_t* z = new_zero_sets_.data() + k * words;
        std::copy(pair_common_zero_sets_.data() + k * words,
                  pair_common_zero_sets_.data() + (k + 1) * words, z);
        set_bit(z, bit);
      }
    });
  }

  // Step 4 of cut, the commit: drops the plus rays (and for an equality the minus rays),
  // keeps the others in their order (compacted in place), then appends the new rays.
  void replace_cut_rays(bool equality) {
    const std::size_t n = ray_count();
    std::size_t kept = 0;
    constexpr bool approximated = std::is_same_v<T, mpz_class>;
    for (std::size_t i = 0; i < n; ++i) {
      const int s = ray_sign(i);
      if (s > 0 || (s < 0 && equality)) continue;
      if (kept != i) {
        for (std::size_t j = 0; j < dim_; ++j)
          ray_coords_[kept * dim_ + j] = std::move(ray_coords_[i * dim_ + j]);
        std::copy(zero_set(i), zero_set(i) + zero_set_words_, zero_set(kept));
        if (approximated && approx_valid_)
          std::copy(ray_approx_.begin() + static_cast<std::ptrdiff_t>(i * dim_),
                    ray_approx_.begin() + static_cast<std::ptrdiff_t>((i + 1) * dim_),
                    ray_approx_.begin() + static_cast<std::ptrdiff_t>(kept * dim_));
      }
      ++kept;
    }
    ray_coords_.resize(kept * dim_);
    zero_sets_.resize(kept * zero_set_words_);
    ray_coords_.insert(ray_coords_.end(), std::make_move_iterator(new_coords_.begin()),
                       std::make_move_iterator(new_coords_.end()));
    zero_sets_.insert(zero_sets_.end(), new_zero_sets_.begin(), new_zero_sets_.end());
    if constexpr (approximated) {
      last_new_rays_ = ray_count() - kept;
      if (approx_valid_) approximate_rays(kept);
    }
    note_peak();
  }

  // Records the adjacent pair (p, m) with its common zero set; the ray limit counts the
  // `kept` rays that stay and the new ones.
  void note_pair(std::size_t p, std::size_t m, const std::uint64_t* common, std::size_t kept) {
    adjacent_pairs_.emplace_back(static_cast<std::uint32_t>(p), static_cast<std::uint32_t>(m));
    pair_common_zero_sets_.insert(pair_common_zero_sets_.end(), common, common + zero_set_words_);
    if (kept + adjacent_pairs_.size() > rays_limit_) throw_limit(kept + adjacent_pairs_.size());
  }

  // Several words per zero set: the same with the words' loop inlined (compiled twice too),
  // over the plus rays plus_rays_[begin..end), into `pairs` and `commons`. Serial: into the
  // step's own pairs, building the column index on first use (use_index); else a chunk of
  // find_pairs_parallel, whose index is built before the threads only read it.
  template <bool Serial>
  [[gnu::always_inline]] inline void scan_plus_body(
      std::size_t begin, std::size_t end, long min_common, std::size_t kept,
      std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs,
      std::vector<std::uint64_t>& commons, std::uint64_t* common) {
    const std::size_t words = zero_set_words_;
    for (std::size_t k = begin; k < end; ++k) {
      const std::size_t p = plus_rays_[k];
      check_time_limit("the conversion");  // one step can be long: check per ray
      const std::uint64_t* zp = zero_set(p);
      long pop_p = 0;
      for (std::size_t w = 0; w < words; ++w) pop_p += __builtin_popcountll(zp[w]);
      const bool p_simple = pop_p == simple_zero_count_;
      for (auto m : minus_rays_) {
        const std::uint64_t* zm = zero_set(m);
        long pop = 0;
        for (std::size_t w = 0; w < words; ++w) {
          common[w] = zp[w] & zm[w];
          pop += __builtin_popcountll(common[w]);
        }
        if (pop < min_common) continue;
        bool simple = p_simple;
        if (!simple) {
          long pop_m = 0;
          for (std::size_t w = 0; w < words; ++w) pop_m += __builtin_popcountll(zm[w]);
          simple = pop_m == simple_zero_count_;
        }
        if constexpr (Serial) {
          if (!simple) use_index();
        }
        if (simple || adjacent(common, p, m)) {
          pairs.emplace_back(static_cast<std::uint32_t>(p), static_cast<std::uint32_t>(m));
          commons.insert(commons.end(), common, common + words);
          if (kept + pairs.size() > rays_limit_) throw_limit(kept + pairs.size());
        }
      }
    }
  }
  POLYCONE_POPCNT_TARGET void find_pairs_popcnt(long min_common, std::size_t kept) {
    scan_plus_body<true>(0, plus_rays_.size(), min_common, kept, adjacent_pairs_,
                         pair_common_zero_sets_, common_zero_set_.data());
  }
  void find_pairs(long min_common, std::size_t kept) {
    scan_plus_body<true>(0, plus_rays_.size(), min_common, kept, adjacent_pairs_,
                         pair_common_zero_sets_, common_zero_set_.data());
  }

  // ---- The pair search split over threads (ConversionOptions::threads > 1) -------------
  // Steps of at least kParallelPairs word tests. The plus rays in contiguous chunks (a few
  // per thread, taken as they come), each into its own candidates: the pairs passing the
  // count test, with their common zero sets and a state. A pair with a simple ray is
  // accepted at once; the others are tested in the scan when the column index is built or
  // not wanted, else after the scan, once the index is built (only if some pair needs it,
  // as one thread builds it on first use). The chunks' accepted pairs are joined in chunk
  // order: the pairs, their order and the error at the ray limit are those of one thread,
  // to the byte. The threads only read the rays, zero sets and index; each writes its chunk.
  // word tests (~50 us): below, threads cost more. It was 2e4 until the steps got faster
  // (the subsets search's hash index): then two threads took 1.30 times one thread's time
  // on the ten largest yardstick conversions, and with 1e5 1.13 (bench/RESULTS.md section
  // 26; no threshold made two threads faster than one there on this machine).
  static constexpr double kParallelPairs = 1e5;
  // a product of two entries against a word test, for the same threshold (GMP: more)
  static constexpr double kProductCost = std::is_same_v<T, mpz_class> ? 30.0 : 3.0;
  static constexpr double kSubsetCost = 8.0;  // a key, or a lookup, of the subsets search
  // an entry of a new ray (two products and the gcd that normalizes it) against a word test
  static constexpr double kCombineCost = std::is_same_v<T, mpz_class> ? 300.0 : 40.0;
  static constexpr unsigned char kAccepted = 0, kPending = 1, kRejected = 2;

  struct PairChunk {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    std::vector<std::uint64_t> commons;      // their common zero sets
    std::vector<unsigned char> state;        // kAccepted, kPending (not tested yet), kRejected
    std::vector<std::uint64_t> packed_plus;  // the packed search: the plus ray's packed set
    std::vector<std::uint64_t> common;       // the pair's common zero set, while tested
    std::size_t accepted = 0, pending = 0;
  };

  // The threads a step's loops may use. The GMP tier's stay on one unless the grain was
  // given (ConversionOptions::parallel_grain): split, its loops took as long on two threads
  // as on one (cwc_box_k48_e8.ine: 71 ms inside them either way), every number's limbs
  // being allocated, grown and freed across the threads, and the whole conversion took
  // 1.1-1.3 times longer (bench/RESULTS.md section 27).
  unsigned loop_threads() const {
    return std::is_same_v<T, mpz_class> && !grain_given_ ? 1u : threads_;
  }

  // One loop of a step over the threads (parallel_for), counted.
  void split(std::size_t items, const std::function<void(std::size_t, std::size_t)>& body) {
    ++parallel_loops_;
    parallel_for(items, threads_, body);
  }

  bool pairs_in_parallel(double word_tests) const {
    return loop_threads() > 1 && word_tests >= parallel_grain_ && !std::is_same_v<T, double>;
  }

  // The error one thread throws at the ray limit: at the first pair past it.
  [[noreturn]] void throw_pairs_limit(std::size_t kept) const {
    throw_limit(std::max(kept + 1, rays_limit_ + 1));
  }

  // One chunk, plus_rays_[begin..end): on packed zero sets (Packed: KW words, 0: kw) or on
  // whole ones (KW words, 0: zero_set_words_).
  template <bool Packed, std::size_t KW>
  [[gnu::always_inline]] inline void scan_chunk_body(std::size_t begin, std::size_t end,
                                                     long min_common, std::size_t kept,
                                                     std::size_t kw, bool test_now,
                                                     PairChunk& out) const {
    const std::size_t words = !Packed && KW > 0 ? KW : zero_set_words_;
    const std::size_t stride = Packed ? (KW > 0 ? KW : kw) : 0;
    const std::size_t nm = minus_rays_.size();
    out.pairs.clear();
    out.commons.clear();
    out.state.clear();
    out.accepted = out.pending = 0;
    if constexpr (Packed) out.packed_plus.resize(stride);
    out.common.resize(words);
    std::uint64_t* kp = out.packed_plus.data();
    std::uint64_t* common = out.common.data();
    for (std::size_t j = begin; j < end; ++j) {
      const std::size_t p = plus_rays_[j];
      check_time_limit("the conversion");  // one step can be long: check per ray
      const std::uint64_t* zp = zero_set(p);
      if constexpr (Packed) pack_zero_set(p, kp, stride);
      long pop_p = 0;
      for (std::size_t w = 0; w < words; ++w) pop_p += __builtin_popcountll(zp[w]);
      const bool p_simple = pop_p == simple_zero_count_;
      // the count test as the serial scans run it (scan_packed_body): the minus ray and
      // its whole zero set read only for a pair that passes
      const std::uint64_t* km = Packed ? packed_minus_.data() : nullptr;
      for (std::size_t k = 0; k < nm; ++k, km += stride) {
        long pop = 0;
        if constexpr (Packed) {
          for (std::size_t w = 0; w < stride; ++w) pop += __builtin_popcountll(kp[w] & km[w]);
        } else {
          const std::uint64_t* zm = zero_set(minus_rays_[k]);
          for (std::size_t w = 0; w < words; ++w) pop += __builtin_popcountll(zp[w] & zm[w]);
        }
        if (pop < min_common) continue;
        const std::size_t m = minus_rays_[k];
        const std::uint64_t* zm = zero_set(m);
        for (std::size_t w = 0; w < words; ++w) common[w] = zp[w] & zm[w];
        unsigned char state = kAccepted;
        if (!p_simple && minus_simple_[k] == 0)
          state = !test_now ? kPending : adjacent(common, p, m) ? kAccepted : kRejected;
        if (state == kRejected) continue;
        out.commons.insert(out.commons.end(), common, common + words);
        out.pairs.emplace_back(static_cast<std::uint32_t>(p), static_cast<std::uint32_t>(m));
        out.state.push_back(state);
        if (state == kPending) {
          ++out.pending;
        } else if (kept + ++out.accepted > rays_limit_) {
          throw_pairs_limit(kept);
        }
      }
    }
  }
  template <bool Packed>
  POLYCONE_POPCNT_TARGET void scan_chunk_popcnt(std::size_t begin, std::size_t end, long min_common,
                                                std::size_t kept, std::size_t kw, bool test_now,
                                                PairChunk& out) const {
    if ((Packed ? kw : zero_set_words_) == 1)
      scan_chunk_body<Packed, 1>(begin, end, min_common, kept, kw, test_now, out);
    else if ((Packed ? kw : zero_set_words_) == 2)
      scan_chunk_body<Packed, 2>(begin, end, min_common, kept, kw, test_now, out);
    else
      scan_chunk_body<Packed, 0>(begin, end, min_common, kept, kw, test_now, out);
  }
  template <bool Packed>
  void scan_chunk(std::size_t begin, std::size_t end, long min_common, std::size_t kept,
                  std::size_t kw, bool test_now, PairChunk& out) const {
    if ((Packed ? kw : zero_set_words_) == 1)
      scan_chunk_body<Packed, 1>(begin, end, min_common, kept, kw, test_now, out);
    else if ((Packed ? kw : zero_set_words_) == 2)
      scan_chunk_body<Packed, 2>(begin, end, min_common, kept, kw, test_now, out);
    else
      scan_chunk_body<Packed, 0>(begin, end, min_common, kept, kw, test_now, out);
  }

  // The minus rays minus_rays_[begin..end): packed into kw words each (kw > 0), and
  // whether each is simple; compiled with and without POPCNT, as the scans are.
  [[gnu::always_inline]] inline void prepare_minus_body(std::size_t begin, std::size_t end,
                                                        std::size_t kw) {
    for (std::size_t k = begin; k < end; ++k) {
      if (kw > 0) pack_zero_set(minus_rays_[k], packed_minus_.data() + k * kw, kw);
      const std::uint64_t* z = zero_set(minus_rays_[k]);
      long pop = 0;
      for (std::size_t w = 0; w < zero_set_words_; ++w) pop += __builtin_popcountll(z[w]);
      minus_simple_[k] = pop == simple_zero_count_;
    }
  }
  POLYCONE_POPCNT_TARGET void prepare_minus_popcnt(std::size_t begin, std::size_t end,
                                                   std::size_t kw) {
    prepare_minus_body(begin, end, kw);
  }
  void prepare_minus(std::size_t begin, std::size_t end, std::size_t kw) {
    prepare_minus_body(begin, end, kw);
  }

  // The pairs of this step over threads: on zero sets packed into kw words (kw <
  // zero_set_words_: see shared_key_words) or on whole ones (kw = zero_set_words_).
  void find_pairs_parallel(long min_common, std::size_t kept, std::size_t kw) {
    const bool packed = kw < zero_set_words_;
    const std::size_t np = plus_rays_.size(), nm = minus_rays_.size();
    const std::size_t t = threads_;
    // the minus rays: packed, and whether each is simple
    packed_minus_.resize(packed ? nm * kw : 0);
    minus_simple_.resize(nm);
    const std::size_t minus_parts = std::min<std::size_t>(t, (nm + 255) / 256);
    const bool popcnt = cpu_has_popcnt();
    split(minus_parts, [&](std::size_t c, std::size_t) {
      const std::size_t begin = c * nm / minus_parts, end = (c + 1) * nm / minus_parts;
      if (popcnt)
        prepare_minus_popcnt(begin, end, packed ? kw : 0);
      else
        prepare_minus(begin, end, packed ? kw : 0);
    });
    if (packed) index_shared_only_ = true;  // every common row is a shared one
    const bool test_now = !index_wanted_ || columns_built();
    const std::size_t parts = std::min<std::size_t>(np, 4 * t);
    if (pair_chunks_.size() < parts) pair_chunks_.resize(parts);
    split(parts, [&](std::size_t c, std::size_t) {
      const std::size_t begin = c * np / parts, end = (c + 1) * np / parts;
      PairChunk& out = pair_chunks_[c];
      if (popcnt) {
        if (packed)
          scan_chunk_popcnt<true>(begin, end, min_common, kept, kw, test_now, out);
        else
          scan_chunk_popcnt<false>(begin, end, min_common, kept, kw, test_now, out);
      } else {
        if (packed)
          scan_chunk<true>(begin, end, min_common, kept, kw, test_now, out);
        else
          scan_chunk<false>(begin, end, min_common, kept, kw, test_now, out);
      }
    });
    std::size_t pending = 0;
    for (std::size_t c = 0; c < parts; ++c) pending += pair_chunks_[c].pending;
    if (pending > 0) {  // the column index, then the deferred tests
      use_index();
      split(parts, [&](std::size_t c, std::size_t) {
        PairChunk& out = pair_chunks_[c];
        if (out.pending == 0) return;
        for (std::size_t i = 0; i < out.pairs.size(); ++i) {
          if (out.state[i] != kPending) continue;
          if (adjacent(out.commons.data() + i * zero_set_words_, out.pairs[i].first,
                       out.pairs[i].second)) {
            out.state[i] = kAccepted;
            ++out.accepted;
          } else {
            out.state[i] = kRejected;
          }
        }
      });
    }
    join_pair_chunks(parts, kept);
  }

  // The chunks' accepted pairs, in chunk order, into the step's pairs (the ray limit as one
  // thread meets it).
  void join_pair_chunks(std::size_t parts, std::size_t kept) {
    std::size_t accepted = 0;
    for (std::size_t c = 0; c < parts; ++c) accepted += pair_chunks_[c].accepted;
    if (kept + accepted > rays_limit_) throw_pairs_limit(kept);
    adjacent_pairs_.reserve(accepted);
    pair_common_zero_sets_.reserve(accepted * zero_set_words_);
    for (std::size_t c = 0; c < parts; ++c) {
      const PairChunk& out = pair_chunks_[c];
      for (std::size_t i = 0; i < out.pairs.size(); ++i) {
        if (out.state[i] != kAccepted) continue;
        adjacent_pairs_.push_back(out.pairs[i]);
        const auto common = out.commons.begin() + static_cast<std::ptrdiff_t>(i * zero_set_words_);
        pair_common_zero_sets_.insert(pair_common_zero_sets_.end(), common,
                                      common + static_cast<std::ptrdiff_t>(zero_set_words_));
      }
    }
  }

  // The rows a pair can share: those tight on some plus ray and on some minus ray
  // (shared_rows_). A pair's common zero set lies in them, so the count test can run on the
  // zero sets restricted to them, packed into fewer words (each ray's packed once), and only
  // the pairs that pass it are tested on their whole zero sets. In cones with many rows, the
  // rays cut off by a row often touch few of them (lrslib's Mit.ext in the order by norm:
  // 20 to 130 of 700 rows). The number of words of the packed zero sets, or zero_set_words_
  // when packing does not pay: where it does not halve the words, or where the plus rays are
  // too few for the packing of every minus ray to pay back (each costs about one word test
  // per row of it packed).
  std::size_t shared_key_words(std::size_t plus_count) {
    const std::size_t words = zero_set_words_;
    if (words < 2 || plus_count * words < 32) return words;
    shared_rows_.assign(words, 0);
    minus_union_.assign(words, 0);
    for (auto p : plus_rays_)
      for (std::size_t w = 0; w < words; ++w) shared_rows_[w] |= zero_set(p)[w];
    for (auto m : minus_rays_)
      for (std::size_t w = 0; w < words; ++w) minus_union_[w] |= zero_set(m)[w];
    std::size_t shared = 0;
    shared_rank_.resize(words);
    for (std::size_t w = 0; w < words; ++w) {
      shared_rows_[w] &= minus_union_[w];
      shared_rank_[w] = shared;  // the packed index of word w's first shared row
      shared += static_cast<std::size_t>(__builtin_popcountll(shared_rows_[w]));
    }
    const std::size_t key_words = std::max<std::size_t>(1, (shared + 63) / 64);
    return 2 * key_words <= words ? key_words : words;
  }

  // Ray i's zero set restricted to shared_rows_, packed in the rows' order, into kw words.
  [[gnu::always_inline]] inline void pack_zero_set(std::size_t i, std::uint64_t* out,
                                                   std::size_t kw) const {
    std::fill(out, out + kw, 0);
    const std::uint64_t* z = zero_set(i);
    for (std::size_t w = 0; w < zero_set_words_; ++w) {
      const std::uint64_t mask = shared_rows_[w];
      for (std::uint64_t bits = z[w] & mask; bits; bits &= bits - 1) {
        const std::uint64_t below = (bits & (~bits + 1)) - 1;  // the bits under the lowest
        const std::size_t at =
            shared_rank_[w] + static_cast<std::size_t>(__builtin_popcountll(mask & below));
        out[at / 64] |= std::uint64_t(1) << (at % 64);
      }
    }
  }

  // The brute force on packed zero sets (see shared_key_words), in its order: by plus ray,
  // then by minus ray. A pair's common zero set is whole before its adjacency test, whose
  // column index needs only the shared rows' columns (every common row is one).
  template <std::size_t KW>
  [[gnu::always_inline]] inline void scan_packed_body(long min_common, std::size_t kept,
                                                      std::size_t kw) {
    const std::size_t words = zero_set_words_;
    const std::size_t nm = minus_rays_.size();
    const std::size_t stride = KW > 0 ? KW : kw;
    packed_minus_.resize(nm * stride);
    minus_simple_.resize(nm);
    prepare_minus_body(0, nm, stride);
    index_shared_only_ = true;
    packed_plus_.resize(stride);
    std::uint64_t* kp = packed_plus_.data();
    std::uint64_t* common = common_zero_set_.data();
    for (auto p : plus_rays_) {
      check_time_limit("the conversion");  // one step can be long: check per ray
      pack_zero_set(p, kp, stride);
      const std::uint64_t* zp = zero_set(p);
      const bool p_simple = popcount_words(zp, words) == simple_zero_count_;
      const std::uint64_t* km = packed_minus_.data();
      for (std::size_t k = 0; k < nm; ++k, km += stride) {
        long pop = 0;
        for (std::size_t w = 0; w < stride; ++w) pop += __builtin_popcountll(kp[w] & km[w]);
        if (pop < min_common) continue;
        const std::size_t m = minus_rays_[k];
        const std::uint64_t* zm = zero_set(m);
        for (std::size_t w = 0; w < words; ++w) common[w] = zp[w] & zm[w];
        if (p_simple || minus_simple_[k] || (use_index(), adjacent(common, p, m)))
          note_pair(p, m, common, kept);
      }
    }
  }
  // one and two packed words unrolled, more in a loop; each compiled with and without POPCNT
  POLYCONE_POPCNT_TARGET void scan_packed_popcnt(long min_common, std::size_t kept,
                                                 std::size_t kw) {
    if (kw == 1)
      scan_packed_body<1>(min_common, kept, kw);
    else if (kw == 2)
      scan_packed_body<2>(min_common, kept, kw);
    else
      scan_packed_body<0>(min_common, kept, kw);
  }
  void scan_packed(long min_common, std::size_t kept, std::size_t kw) {
    if (kw == 1)
      scan_packed_body<1>(min_common, kept, kw);
    else if (kw == 2)
      scan_packed_body<2>(min_common, kept, kw);
    else
      scan_packed_body<0>(min_common, kept, kw);
  }
  void find_pairs_compressed(long min_common, std::size_t kept, std::size_t kw) {
    if (cpu_has_popcnt())
      scan_packed_popcnt(min_common, kept, kw);
    else
      scan_packed(min_common, kept, kw);
  }

  // Up to 64 rows (one word per zero set), the common case: inlined, and compiled twice,
  // with and without the POPCNT instruction, chosen by the CPU at run time.
  [[gnu::always_inline]] inline void find_pairs_1w_body(long min_common, std::size_t kept) {
    const std::uint64_t* z = zero_sets_.data();
    for (auto p : plus_rays_) {
      check_time_limit("the conversion");  // one step can be long: check per ray
      const std::uint64_t zp = z[p];
      const bool p_simple = __builtin_popcountll(zp) == simple_zero_count_;
      for (auto m : minus_rays_) {
        const std::uint64_t c = zp & z[m];
        if (__builtin_popcountll(c) < min_common) continue;
        // a simple ray: adjacent without a test (see find_adjacent_pairs)
        if (p_simple || __builtin_popcountll(z[m]) == simple_zero_count_ ||
            (use_index(), this->adjacent(&c, p, m)))
          note_pair(p, m, &c, kept);
      }
    }
  }
  POLYCONE_POPCNT_TARGET void find_pairs_1w_popcnt(long min_common, std::size_t kept) {
    find_pairs_1w_body(min_common, kept);
  }
  void find_pairs_1w(long min_common, std::size_t kept) { find_pairs_1w_body(min_common, kept); }

  // The pairs by their common zero sets, for one-word zero sets and many pairs. A ray whose
  // zero set has the least possible size s = min_common + 1 (a "simple" ray, every ray of a
  // cone in general position) can only pair with another simple ray on a common set of
  // exactly s - 1 rows: its own zero set less one row. So every simple minus ray is listed
  // under each of its s subsets of size s - 1, and every simple plus ray looks its own up:
  // (|plus| + |minus|) s lookups instead of |plus| |minus| tests. Pairs with a ray of a
  // larger zero set are tested one by one. The candidates are then tested for adjacency in
  // the brute-force order.
  // Zero sets of one or two words as one integer key (K = uint64_t or Wide128), so that the
  // subsets search below serves up to 128 rows.
  template <class K>
  K key_of(std::size_t i) const {
    if constexpr (std::is_same_v<K, std::uint64_t>) {
      return zero_sets_[i];
    } else {
      return static_cast<K>(zero_sets_[2 * i]) | (static_cast<K>(zero_sets_[2 * i + 1]) << 64);
    }
  }
  template <class K>
  static long popcount_key(K k) {
    if constexpr (std::is_same_v<K, std::uint64_t>) {
      return __builtin_popcountll(k);
    } else {
      return __builtin_popcountll(static_cast<std::uint64_t>(k)) +
             __builtin_popcountll(static_cast<std::uint64_t>(k >> 64));
    }
  }
  template <class K>
  static void words_of(K k, std::uint64_t* w) {
    w[0] = static_cast<std::uint64_t>(k);
    if constexpr (!std::is_same_v<K, std::uint64_t>) w[1] = static_cast<std::uint64_t>(k >> 64);
  }

  template <class K>
  struct KeyedCandidate {
    std::uint32_t p, m;
    K common;
  };

  // The subsets search's keys: each simple minus ray's zero set with one bit dropped, once per
  // bit (unsorted); the other minus rays go to nonsimple_minus_rays_.
  template <class K>
  [[gnu::always_inline]] inline void collect_subset_keys(
      std::vector<std::pair<K, std::uint32_t>>& keys) {
    const long simple = simple_zero_count_;
    keys.clear();
    nonsimple_minus_rays_.clear();
    for (auto m : minus_rays_) {
      const K zm = key_of<K>(m);
      if (popcount_key(zm) != simple) {
        nonsimple_minus_rays_.push_back(m);
        continue;
      }
      for (K bits = zm; bits; bits &= bits - 1)
        keys.emplace_back(zm & ~(bits & (~bits + 1)), static_cast<std::uint32_t>(m));
    }
  }

  // The subsets search's hash index over its keys: 2^b >= 2 |keys| buckets, each the first
  // key (its index + 1; 0: none) of a chain through subset_next_, in the keys' order. It
  // replaced a sort of the keys and a binary search per lookup: the sort was 74% of
  // cyclic_d4_n100.ext's time (4,850 facets of 100 points in R^5, about 5,000 keys a
  // step). The candidates are sorted by (p, m) after the lookups, as before: the same
  // pairs in the same order.
  template <class K>
  static std::size_t subset_hash(K key, int shift) {
    auto h = static_cast<std::uint64_t>(key);
    if constexpr (!std::is_same_v<K, std::uint64_t>)
      h ^= static_cast<std::uint64_t>(key >> 64) * 0x9E3779B97F4A7C15ULL;
    return static_cast<std::size_t>((h * 0xD6E8FEB86659FD93ULL) >> shift);
  }
  template <class K>
  void index_subset_keys(const std::vector<std::pair<K, std::uint32_t>>& keys) {
    int bits = 1;
    while ((std::size_t(1) << bits) < 2 * keys.size()) ++bits;
    subset_shift_ = 64 - bits;
    subset_heads_.assign(std::size_t(1) << bits, 0);
    subset_next_.resize(keys.size());
    for (std::size_t i = keys.size(); i-- > 0;) {
      std::uint32_t& head = subset_heads_[subset_hash(keys[i].first, subset_shift_)];
      subset_next_[i] = head;
      head = static_cast<std::uint32_t>(i + 1);
    }
  }

  template <class K>
  [[gnu::always_inline]] inline void find_pairs_by_subsets_body(long min_common, std::size_t kept,
                                                                std::size_t bit, std::size_t n) {
    const long simple = simple_zero_count_;
    std::vector<std::pair<K, std::uint32_t>>& keys = subset_keys<K>();
    std::vector<KeyedCandidate<K>>& candidates = subset_candidates<K>();
    collect_subset_keys(keys);
    index_subset_keys(keys);
    // every plus ray's candidates, as one chunk of the threaded search
    std::size_t tested = 0;  // candidates that need the combinatorial test
    subsets_chunk_body<K>(0, plus_rays_.size(), min_common, candidates, tested);
    if (popcount_below(zero_sets_.data(), n * zero_set_words_,
                       static_cast<double>(tested) * static_cast<double>(n) / 4.0))
      index_columns(bit, n);
    std::uint64_t common[2];
    for (const auto& c : candidates) {
      words_of(c.common, common);
      // a simple ray: adjacent without a test (see find_adjacent_pairs)
      if (popcount_key(key_of<K>(c.p)) == simple || popcount_key(key_of<K>(c.m)) == simple ||
          adjacent(common, c.p, c.m))
        note_pair(c.p, c.m, common, kept);
    }
  }
  template <class K>
  std::vector<std::pair<K, std::uint32_t>>& subset_keys() {
    if constexpr (std::is_same_v<K, std::uint64_t>)
      return subset_keys64_;
    else
      return subset_keys128_;
  }
  template <class K>
  std::vector<KeyedCandidate<K>>& subset_candidates() {
    if constexpr (std::is_same_v<K, std::uint64_t>)
      return subset_candidates64_;
    else
      return subset_candidates128_;
  }
  POLYCONE_POPCNT_TARGET void find_pairs_by_subsets_popcnt(long min_common, std::size_t kept,
                                                           std::size_t bit, std::size_t n) {
    if (zero_set_words_ == 1)
      find_pairs_by_subsets_body<std::uint64_t>(min_common, kept, bit, n);
    else
      find_pairs_by_subsets_body<Wide128>(min_common, kept, bit, n);
  }
  void find_pairs_by_subsets(long min_common, std::size_t kept, std::size_t bit, std::size_t n) {
    if (zero_set_words_ == 1)
      find_pairs_by_subsets_body<std::uint64_t>(min_common, kept, bit, n);
    else
      find_pairs_by_subsets_body<Wide128>(min_common, kept, bit, n);
  }

  // The subsets search (find_pairs_by_subsets_body) over threads: the keys sorted in parts
  // and merged, the plus rays' candidates in chunks (each sorted by (p, m): the chunks
  // follow each other in p), then the adjacency tests of each chunk. The keys and
  // candidates are unique, so every sort gives the one order; the pairs are joined in chunk
  // order: those of one thread, to the byte.
  template <class K>
  [[gnu::always_inline]] inline void subsets_chunk_body(std::size_t begin, std::size_t end,
                                                        long min_common,
                                                        std::vector<KeyedCandidate<K>>& out,
                                                        std::size_t& tested) const {
    const long simple = simple_zero_count_;
    const std::vector<std::pair<K, std::uint32_t>>& keys = subset_keys_of<K>();
    out.clear();
    for (std::size_t j = begin; j < end; ++j) {
      const std::size_t p = plus_rays_[j];
      check_time_limit("the conversion");  // one step can be long: check per ray
      const K zp = key_of<K>(p);
      const bool p_simple = popcount_key(zp) == simple;
      if (p_simple) {
        for (K bits = zp; bits; bits &= bits - 1) {
          const K key = zp & ~(bits & (~bits + 1));
          for (std::uint32_t e = subset_heads_[subset_hash(key, subset_shift_)]; e != 0;
               e = subset_next_[e - 1])
            if (keys[e - 1].first == key)
              out.push_back({static_cast<std::uint32_t>(p), keys[e - 1].second, key});
        }
      }
      for (auto m : (p_simple ? nonsimple_minus_rays_ : minus_rays_)) {
        const K c = zp & key_of<K>(m);
        if (popcount_key(c) >= min_common)
          out.push_back({static_cast<std::uint32_t>(p), static_cast<std::uint32_t>(m), c});
      }
    }
    std::sort(out.begin(), out.end(), [](const KeyedCandidate<K>& a, const KeyedCandidate<K>& b) {
      return a.p != b.p ? a.p < b.p : a.m < b.m;
    });
    tested = 0;
    for (const auto& c : out)
      tested += popcount_key(key_of<K>(c.p)) != simple && popcount_key(key_of<K>(c.m)) != simple;
  }
  template <class K>
  POLYCONE_POPCNT_TARGET void subsets_chunk_popcnt(std::size_t begin, std::size_t end,
                                                   long min_common,
                                                   std::vector<KeyedCandidate<K>>& out,
                                                   std::size_t& tested) const {
    subsets_chunk_body<K>(begin, end, min_common, out, tested);
  }
  template <class K>
  void subsets_chunk(std::size_t begin, std::size_t end, long min_common,
                     std::vector<KeyedCandidate<K>>& out, std::size_t& tested) const {
    subsets_chunk_body<K>(begin, end, min_common, out, tested);
  }

  template <class K>
  void find_pairs_by_subsets_parallel(long min_common, std::size_t kept, std::size_t bit,
                                      std::size_t n) {
    const long simple = simple_zero_count_;
    std::vector<std::pair<K, std::uint32_t>>& keys = subset_keys<K>();
    collect_subset_keys(keys);
    index_subset_keys(keys);  // (one pass: the lookups below are split)
    const std::size_t np = plus_rays_.size();
    const std::size_t parts = std::min<std::size_t>(np, 4 * threads_);
    auto& chunks = subset_chunks<K>();
    if (chunks.size() < parts) chunks.resize(parts);
    if (pair_chunks_.size() < parts) pair_chunks_.resize(parts);
    const bool popcnt = cpu_has_popcnt();
    split(parts, [&](std::size_t c, std::size_t) {
      const std::size_t begin = c * np / parts, end = (c + 1) * np / parts;
      if (popcnt)
        subsets_chunk_popcnt<K>(begin, end, min_common, chunks[c], pair_chunks_[c].pending);
      else
        subsets_chunk<K>(begin, end, min_common, chunks[c], pair_chunks_[c].pending);
    });
    std::size_t tested = 0;  // candidates that need the combinatorial test
    for (std::size_t c = 0; c < parts; ++c) tested += pair_chunks_[c].pending;
    if (popcount_below(zero_sets_.data(), n * zero_set_words_,
                       static_cast<double>(tested) * static_cast<double>(n) / 4.0))
      index_columns(bit, n);
    split(parts, [&](std::size_t c, std::size_t) {
      PairChunk& out = pair_chunks_[c];
      out.pairs.clear();
      out.commons.clear();
      out.state.clear();
      out.accepted = out.pending = 0;
      std::uint64_t common[2];
      for (const auto& cand : chunks[c]) {
        words_of(cand.common, common);
        // a simple ray: adjacent without a test (see find_adjacent_pairs)
        if (popcount_key(key_of<K>(cand.p)) == simple ||
            popcount_key(key_of<K>(cand.m)) == simple || adjacent(common, cand.p, cand.m)) {
          out.pairs.emplace_back(cand.p, cand.m);
          out.commons.insert(out.commons.end(), common, common + zero_set_words_);
          out.state.push_back(kAccepted);
          ++out.accepted;
        }
      }
    });
    join_pair_chunks(parts, kept);
  }
  void find_pairs_by_subsets_parallel_any(long min_common, std::size_t kept, std::size_t bit,
                                          std::size_t n) {
    if (zero_set_words_ == 1)
      find_pairs_by_subsets_parallel<std::uint64_t>(min_common, kept, bit, n);
    else
      find_pairs_by_subsets_parallel<Wide128>(min_common, kept, bit, n);
  }
  template <class K>
  std::vector<std::vector<KeyedCandidate<K>>>& subset_chunks() {
    if constexpr (std::is_same_v<K, std::uint64_t>)
      return subset_chunks64_;
    else
      return subset_chunks128_;
  }
  template <class K>
  const std::vector<std::pair<K, std::uint32_t>>& subset_keys_of() const {
    if constexpr (std::is_same_v<K, std::uint64_t>)
      return subset_keys64_;
    else
      return subset_keys128_;
  }

  // The pairs through inverted lists, for sparse zero sets (many rows, few tight on each
  // ray): the minus rays tight on each row; a plus ray p counts, for every m, the rows of
  // Z(p) in m's zero set by walking the lists of its rows, so only the m sharing a row are
  // touched. Chosen when that walk is much shorter than |plus| |minus| word tests.
  bool inverted_lists_pay(std::size_t rows, std::size_t brute_words) {
    const double brute = static_cast<double>(plus_rays_.size()) *
                         static_cast<double>(minus_rays_.size()) * static_cast<double>(brute_words);
    // one word per zero set is tested faster than any list walk; and the estimate itself
    // costs a pass over the rows and the zero sets
    if (zero_set_words_ < 2 ||
        brute < 64.0 * static_cast<double>(rows + ray_count() * zero_set_words_))
      return false;
    minus_count_by_row_.assign(rows, 0);
    for (auto m : minus_rays_)
      for_each_bit(zero_set(m), [&](std::size_t b) { ++minus_count_by_row_[b]; });
    double walk = 0;
    for (auto p : plus_rays_)
      for_each_bit(zero_set(p),
                   [&](std::size_t b) { walk += static_cast<double>(minus_count_by_row_[b]); });
    return 32.0 * walk < brute;
  }

  template <class F>
  void for_each_bit(const std::uint64_t* z, F&& f) const {
    for (std::size_t w = 0; w < zero_set_words_; ++w)
      for (std::uint64_t bits = z[w]; bits; bits &= bits - 1)
        f(w * 64 + static_cast<std::size_t>(std::countr_zero(bits)));
  }

  void find_pairs_inverted(long min_common, std::size_t kept, std::size_t rows) {
    // minus rays by row, in CSR form (minus_count_by_row_ holds the counts)
    minus_row_start_.assign(rows + 1, 0);
    for (std::size_t b = 0; b < rows; ++b)
      minus_row_start_[b + 1] = minus_row_start_[b] + minus_count_by_row_[b];
    minus_row_fill_.assign(minus_row_start_.begin(), minus_row_start_.end() - 1);
    minus_rays_by_row_.resize(minus_row_start_[rows]);
    for (auto m : minus_rays_)
      for_each_bit(zero_set(m), [&](std::size_t b) {
        minus_rays_by_row_[minus_row_fill_[b]++] = static_cast<std::uint32_t>(m);
      });
    shared_row_count_.assign(ray_count(), 0);
    std::uint64_t* common = common_zero_set_.data();
    for (auto p : plus_rays_) {
      check_time_limit("the conversion");  // one step can be long: check per ray
      const std::uint64_t* zp = zero_set(p);
      touched_minus_rays_.clear();
      for_each_bit(zp, [&](std::size_t b) {
        for (std::size_t k = minus_row_start_[b]; k < minus_row_start_[b + 1]; ++k) {
          const std::uint32_t m = minus_rays_by_row_[k];
          if (shared_row_count_[m]++ == 0) touched_minus_rays_.push_back(m);
        }
      });
      std::sort(touched_minus_rays_.begin(), touched_minus_rays_.end());  // the brute-force order
      const bool p_simple = popcount_words(zp, zero_set_words_) == simple_zero_count_;
      for (std::uint32_t m : touched_minus_rays_) {
        const long shared = shared_row_count_[m];
        shared_row_count_[m] = 0;
        if (shared < min_common) continue;
        const std::uint64_t* zm = zero_set(m);
        for (std::size_t w = 0; w < zero_set_words_; ++w) common[w] = zp[w] & zm[w];
        if (p_simple || popcount_words(zm, zero_set_words_) == simple_zero_count_ ||
            (use_index(), adjacent(common, p, m)))
          note_pair(p, m, common, kept);
      }
    }
  }

  // Builds the column index if this step wants one and it is not built yet; true when
  // there is one.
  bool use_index() {
    if (index_wanted_ && !columns_built()) index_columns(index_rows_, ray_count());
    return columns_built();
  }

  // For each processed row b, the rays tight on it, in ray order (each row's list kept
  // from step to step and cleared, not freed: a vector per row allocated again at every
  // step cost cwc_box_k03_e4.ext 15% in malloc). A ray r that could block the pair (p, m)
  // has Z(r) containing Z(p) & Z(m), so it is in the column of every bit of the common
  // zero set: checking the shortest such column is enough.
  void index_columns(std::size_t rows, std::size_t n) {
    if (tight_rays_by_row_.size() < rows) tight_rays_by_row_.resize(rows);
    for (std::size_t b = 0; b < rows; ++b) tight_rays_by_row_[b].clear();
    const auto fill = [this](std::size_t r, std::size_t b) {
      tight_rays_by_row_[b].push_back(static_cast<std::uint32_t>(r));
    };
    if (loop_threads() > 1 && rows >= 16 &&
        static_cast<double>(n * (zero_set_words_ + dim_)) * 8.0 >= parallel_grain_) {
      // over threads by ranges of rows: each thread fills its own rows' lists, in ray order
      const std::size_t parts = std::min<std::size_t>(2 * threads_, rows / 8);
      split(parts, [&](std::size_t c, std::size_t) {
        for_each_tight(n, c * rows / parts, (c + 1) * rows / parts, fill);
      });
    } else {
      for_each_tight(n, 0, rows, fill);
    }
    // the lists' lengths packed, for adjacent's choice of the shortest (read per bit of
    // every pair's common zero set: a vector's two pointers each were 35% of prodst62.ext)
    column_sizes_.resize(rows);
    for (std::size_t b = 0; b < rows; ++b)
      column_sizes_[b] = static_cast<std::uint32_t>(tight_rays_by_row_[b].size());
  }
  // The index covers column_sizes_.size() rows; none: not built (this step).
  bool columns_built() const { return !column_sizes_.empty(); }
  // visit(r, b) for every ray r (in order) and row b in [r_begin, r_end) tight on it
  template <class Visit>
  void for_each_tight(std::size_t n, std::size_t r_begin, std::size_t r_end, const Visit& visit) {
    if (r_begin >= r_end) return;
    const std::size_t w_begin = r_begin / 64, w_end = (r_end + 63) / 64;
    for (std::size_t r = 0; r < n; ++r) {
      const std::uint64_t* z = zero_set(r);
      for (std::size_t w = w_begin; w < w_end; ++w) {
        std::uint64_t bits = index_shared_only_ ? z[w] & shared_rows_[w] : z[w];
        if (w == w_begin) bits &= ~std::uint64_t(0) << (r_begin % 64);
        if (w + 1 == w_end && r_end % 64 != 0) bits &= (std::uint64_t(1) << (r_end % 64)) - 1;
        while (bits) {
          const std::size_t b = w * 64 + static_cast<std::size_t>(std::countr_zero(bits));
          bits &= bits - 1;
          visit(r, b);
        }
      }
    }
  }

  bool adjacent(const std::uint64_t* common, std::size_t p, std::size_t m) const {
    if (!columns_built()) return adjacent_by_scan(common, p, m);
    const std::size_t rows = column_sizes_.size();
    std::size_t shortest_row = rows;
    std::uint32_t shortest_size = std::numeric_limits<std::uint32_t>::max();
    // The words where `common` has bits: with many rows (words) a common zero set of about
    // d rows has bits in few of them, and the containment tests below read those only
    // (cddlib's prodst62.ext: 55 words, bits in 13 of them on average, 1.3 times faster).
    std::array<std::uint32_t, kMaxBusyWords> busy;
    std::size_t busy_count = 0;
    const bool collect = zero_set_words_ >= kMinBusyWords;
    for (std::size_t w = 0; w < zero_set_words_; ++w) {
      std::uint64_t bits = common[w];
      if (collect && bits != 0 && busy_count <= kMaxBusyWords) {
        if (busy_count < kMaxBusyWords) busy[busy_count] = static_cast<std::uint32_t>(w);
        ++busy_count;
      }
      while (bits) {
        const std::size_t b = w * 64 + static_cast<std::size_t>(std::countr_zero(bits));
        bits &= bits - 1;
        if (b < rows && column_sizes_[b] < shortest_size) {
          shortest_size = column_sizes_[b];
          shortest_row = b;
        }
      }
    }
    // No common tight row: every other ray "contains" the empty set, so p and m are
    // adjacent only when they are the only two rays.
    if (shortest_row == rows) return ray_count() <= 2;
    const std::vector<std::uint32_t>& shortest = tight_rays_by_row_[shortest_row];
    if (collect && busy_count <= kMaxBusyWords) {
      for (std::uint32_t r : shortest) {
        if (r == p || r == m) continue;
        const std::uint64_t* zr = zero_set(r);
        std::size_t k = 0;
        while (k < busy_count && (common[busy[k]] & ~zr[busy[k]]) == 0) ++k;
        if (k == busy_count) return false;
      }
      return true;
    }
    for (std::uint32_t r : shortest) {
      if (r == p || r == m) continue;
      if (zero_set_contains(r, common)) return false;
    }
    return true;
  }
  static constexpr std::size_t kMaxBusyWords = 32;
  static constexpr std::size_t kMinBusyWords = 8;  // below, the plain test (4 words: 15% slower)

  // Does ray r's zero set contain `common`? Then r blocks the pair (p, m).
  bool zero_set_contains(std::size_t r, const std::uint64_t* common) const {
    const std::uint64_t* zr = zero_set(r);
    for (std::size_t w = 0; w < zero_set_words_; ++w)
      if (common[w] & ~zr[w]) return false;
    return true;
  }

  // The plain test: no other ray's zero set contains the common one.
  bool adjacent_by_scan(const std::uint64_t* common, std::size_t p, std::size_t m) const {
    const std::size_t n = ray_count();
    if (zero_set_words_ == 1) {  // up to 64 rows: the common case
      const std::uint64_t c = common[0];
      const std::uint64_t* z = zero_sets_.data();
      for (std::size_t r = 0; r < n; ++r)
        if ((c & ~z[r]) == 0 && r != p && r != m) return false;
      return true;
    }
    for (std::size_t r = 0; r < n; ++r) {
      if (r == p || r == m) continue;
      if (zero_set_contains(r, common)) return false;
    }
    return true;
  }

  void note_peak() {
    peak_rays_ = std::max(peak_rays_, ray_count());
    if (ray_count() > rays_limit_) throw_limit(ray_count());
  }

  [[noreturn]] void throw_limit(std::size_t n) const {
    throw RaysLimit("conversion needs more than " + std::to_string(rays_limit_) +
                    " rays (reached " + std::to_string(n) + " at row " +
                    std::to_string(rows_added_ + 1) + "); raise the limit (" +
                    option_key("max_rays") + ") if memory allows");
  }

  // The run's parameters.
  std::size_t dim_ = 0;             // the ambient dimension d: entries per row, ray and line
  std::size_t zero_set_words_ = 1;  // 64-bit words per zero set (one bit per row of the run)
  Arith<T> arith_;                  // the arithmetic (exact, or double with its tolerance)
  std::size_t max_rays_ = 0;        // the ray limit (RaysLimit past it)
  EarlyRaysLimit early_;            // a smaller limit for the first rows (none: rays 0)
  std::size_t rays_limit_ = 0;      // the limit for the current row: max_rays_ or early_'s
  unsigned threads_ = 1;            // threads for the brute-force pair search (>= 1)
  double parallel_grain_ = kParallelPairs;  // see set_parallel_grain
  bool grain_given_ = false;                // set by the caller (see loop_threads)
  std::size_t rows_added_ = 0;              // rows processed so far: also the next row's bit
  std::size_t peak_rays_ = 0;               // the most rays held after any row
  std::size_t parallel_loops_ = 0;          // loops run over threads (see split)
  std::uint64_t work_ = 0;                  // see work()
  // The current cone C_k: lin(lines) + cone(rays).
  std::vector<T> line_storage_;         // dim_ slots of dim_ entries; see line_slot_
  std::size_t lineality_dim_ = 0;       // the number of lines: dim lin C_k
  std::vector<std::size_t> line_slot_;  // the lines in their order: line i is slot line_slot_[i]
  // the column index (see index_columns): its rows' lists (the first column_sizes_.size()
  // of them, kept from step to step) and their lengths (empty: not built)
  std::vector<std::vector<std::uint32_t>> tight_rays_by_row_;
  std::vector<std::uint32_t> column_sizes_;
  bool index_wanted_ = false;             // this step would rather test adjacency by the index
  std::size_t index_rows_ = 0;            // the rows the index covers (those before this one)
  long simple_zero_count_ = -1;           // |Z| of a simple ray in this step (-1: no shortcut)
  std::vector<T> ray_coords_;             // the rays, row-major: ray_count() x dim_
  std::vector<std::uint64_t> zero_sets_;  // their zero sets: ray_count() x zero_set_words_
  // Scratch reused from row to row (no allocation per row once grown).
  std::vector<T> line_values_;         // absorb_by_line: a.l for each line
  std::vector<T> ray_values_;          // a.r for each ray (both steps; GMP: see value_known_)
  std::vector<T> pivot_line_;          // absorb_by_line: the pivot line, oriented a.l < 0
  std::vector<T> new_coords_;          // the vectors a step forms, dim_ entries each: the
                                       // changed lines (absorb_by_line), the new rays (cut)
  std::vector<T> changed_ray_coords_;  // absorb_by_line: the changed rays
  std::vector<std::uint64_t> common_zero_set_;  // one zero set: Z(p) & Z(m) of a pair
  std::vector<std::uint64_t> new_zero_sets_;    // cut: the new rays' zero sets
  std::vector<std::size_t> plus_rays_, minus_rays_, zero_rays_;  // cut: rays by sign of a.r
  std::vector<std::size_t> changed_lines_, changed_rays_;        // absorb_by_line: those a.v != 0
  std::vector<std::uint32_t> support_;                           // see find_support
  bool sparse_row_ = false;                                      // see find_support
  std::vector<std::pair<std::uint32_t, std::uint32_t>> adjacent_pairs_;  // cut: (plus, minus)
  std::vector<std::uint64_t> pair_common_zero_sets_;  // their common zero sets, in order
  // see find_pairs_by_subsets: the keys (a zero set less one row) of one and two words, the
  // minus rays that are not simple, and the candidate pairs
  std::vector<std::uint32_t> subset_heads_, subset_next_;  // see index_subset_keys
  int subset_shift_ = 63;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> subset_keys64_;
  std::vector<std::pair<Wide128, std::uint32_t>> subset_keys128_;
  std::vector<std::size_t> nonsimple_minus_rays_;
  // see shared_key_words: the rows pairs can share (and the minus rays' rows), the packed
  // index of each word's first shared row, the packed zero sets, whether each minus ray is
  // simple, and whether the column index holds the shared rows' columns only
  std::vector<std::uint64_t> shared_rows_, minus_union_;
  std::vector<std::size_t> shared_rank_;
  std::vector<std::uint64_t> packed_minus_, packed_plus_;
  std::vector<char> minus_simple_;
  bool index_shared_only_ = false;
  std::vector<KeyedCandidate<std::uint64_t>> subset_candidates64_;
  std::vector<KeyedCandidate<Wide128>> subset_candidates128_;
  std::vector<PairChunk> pair_chunks_;  // see find_pairs_parallel: each chunk's candidates
  std::vector<std::vector<KeyedCandidate<std::uint64_t>>> subset_chunks64_;  // and the subsets
  std::vector<std::vector<KeyedCandidate<Wide128>>> subset_chunks128_;       // search's
  // see find_pairs_inverted: the minus rays tight on each row (counts, CSR starts, fill
  // positions, the lists), and per plus ray the rows shared with each minus ray it touches
  std::vector<std::size_t> minus_count_by_row_, minus_row_start_, minus_row_fill_;
  std::vector<std::uint32_t> minus_rays_by_row_, shared_row_count_, touched_minus_rays_;
  // The GMP tier (see classify_by_approximations): each ray in doubles, scaled; the row's;
  // the signs of a.r; and which of ray_values_ are exact at this step.
  std::vector<double> ray_approx_, row_approx_;
  std::vector<signed char> ray_signs_;
  std::vector<unsigned char> value_known_;
  bool approx_valid_ = false;  // ray_approx_ holds every ray's copy
  std::size_t signs_from_doubles_ = 0;
  std::size_t last_new_rays_ = 0;  // the new rays of the last step
};

// The method is compiled once, in double_description.cpp (which does not see these
// declarations, POLYCONE_DD_INSTANTIATION, and says why): no other unit instantiates it
// (tests/cone: dd_compiled_once reads the objects' symbols with nm).
#ifndef POLYCONE_DD_INSTANTIATION
extern template class DoubleDescription<std::int64_t>;
extern template class DoubleDescription<Int128>;
extern template class DoubleDescription<mpz_class>;
extern template class DoubleDescription<double>;
#endif

/// Runs the method on the rows of `equalities` (first) and of `inequalities` in the given
/// order; both are row-major with `dim` entries per row. (One arithmetic, no widening: the
/// double-precision path.)
template <class T>
DDResult<T> double_description(std::size_t dim, const std::vector<T>& equalities,
                               const std::vector<T>& inequalities,
                               const std::vector<std::size_t>& order, const Arith<T>& ar,
                               std::size_t max_rays) {
  const std::size_t neq = dim == 0 ? 0 : equalities.size() / dim;
  const std::size_t nin = dim == 0 ? 0 : inequalities.size() / dim;
  DoubleDescription<T> dd(dim, neq + nin, ar, max_rays);
  for (std::size_t i = 0; i < neq; ++i) dd.add_row(equalities.data() + i * dim, true);
  for (auto i : order) dd.add_row(inequalities.data() + i * dim, false);
  return std::move(dd).result();
}

#ifndef POLYCONE_DD_INSTANTIATION
extern template DDResult<double> double_description<double>(std::size_t, const std::vector<double>&,
                                                            const std::vector<double>&,
                                                            const std::vector<std::size_t>&,
                                                            const Arith<double>&, std::size_t);
#endif

}  // namespace polycone::detail
