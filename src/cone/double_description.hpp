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
// dim(C_k / lin) - 1 tight rows) needs no test (see simple_pair_is_adjacent).
//
// The pairs passing the count test are found, by cost: one-word zero sets (<= 64 rows)
// tested inline, or looked up by their common subsets when both sides are large; several
// words tested inline, or through inverted row lists when the zero sets are sparse.
//
// Every step is all-or-nothing (but for the zero rays' bit of the row, which a retry sets
// again), so that an Overflow in checked machine arithmetic leaves the cone before the row:
// the caller carries it over to a wider arithmetic and goes on from that row.
#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <numeric>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include "arithmetic.hpp"
#include "polycone/errors.hpp"
#include "polycone/time_limit.hpp"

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
/// has it, chosen at load time by function multiversioning).
long popcount_words(const std::uint64_t* a, std::size_t words);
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

/// The cone at the end: `rays` (count x dim) and `lines` (a basis of the lineality space,
/// line_count x dim), row-major.
/// v in the wider arithmetic W (exact: machine integers to wider ones or to GMP).
template <class W, class T>
std::vector<W> widened(const std::vector<T>& v) {
  std::vector<W> out;
  out.reserve(v.size());
  for (const T& x : v) {
    if constexpr (std::is_same_v<W, mpz_class>)
      out.push_back(Arith<T>::to_integer(x));
    else
      out.push_back(static_cast<W>(x));
  }
  return out;
}

template <class T>
struct DDResult {
  std::size_t dim = 0;
  std::vector<T> rays;
  std::vector<T> lines;
  std::size_t peak_rays = 0;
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

  /// A new run (the object's buffers keep their capacity: a thread can reuse one object for
  /// many small conversions without allocating).
  void reset(std::size_t dim, std::size_t rows, const Arith<T>& ar, std::size_t max_rays,
             unsigned threads = 1) {
    threads_ = std::max(1u, threads);
    d_ = dim;
    words_ = std::max<std::size_t>(1, (rows + 63) / 64);
    ar_ = ar;
    max_rays_ = max_rays;
    step_ = 0;
    peak_ = 0;
    lines_.assign(d_ * d_, T(0));
    for (std::size_t i = 0; i < d_; ++i) lines_[i * d_ + i] = T(1);
    line_slot_.resize(d_);
    std::iota(line_slot_.begin(), line_slot_.end(), std::size_t(0));
    nl_ = d_;
    x_.clear();
    z_.clear();
    columns_.clear();
    index_wanted_ = false;
    common_.resize(words_);
    lbuf_.resize(d_);
  }

  /// Drops buffers grown past `bytes` (after a large run, so that a reused object does not
  /// hold on to its memory).
  void trim(std::size_t bytes) {
    auto trim_one = [&](auto& v) {
      if (v.capacity() * sizeof(v[0]) > bytes) std::decay_t<decltype(v)>().swap(v);
    };
    trim_one(x_), trim_one(z_), trim_one(nx_), trim_one(kx_), trim_one(nz_), trim_one(val_);
    trim_one(plus_), trim_one(minus_), trim_one(zero_), trim_one(pairs_), trim_one(commons_);
    trim_one(candidates_), trim_one(keys_), trim_one(candidates2_), trim_one(keys2_), trim_one(col_rays_), trim_one(hits_);
    trim_one(lines_), trim_one(line_slot_);
    columns_.clear();
    columns_.shrink_to_fit();
  }

  /// The state of a run in a narrower arithmetic S, continued in T (after an Overflow in
  /// S: every step is all-or-nothing, so the state is that before the failed row).
  template <class S>
  DoubleDescription(DoubleDescription<S>&& from, const Arith<T>& ar)
      : d_(from.d_),
        words_(from.words_),
        ar_(ar),
        max_rays_(from.max_rays_),
        threads_(from.threads_),
        step_(from.step_),
        peak_(from.peak_),
        nl_(from.nl_),
        line_slot_(std::move(from.line_slot_)),
        z_(std::move(from.z_)) {
    lines_ = widened<T>(from.lines_);
    x_ = widened<T>(from.x_);
    common_.resize(words_);
    lbuf_.resize(d_);
  }

  /// Adds the row a.x <= 0 (equality: a.x = 0); `a` holds dim entries. Throws Overflow
  /// (machine integers) with the cone as it was before the row.
  void add_row(const T* a, bool equality) {
    check_time_limit("the conversion");
    const std::size_t bit = step_;
    if (!absorb_by_line(a, bit, equality)) cut(a, bit, equality);
    ++step_;
  }

  DDResult<T> result() && {
    DDResult<T> r;
    r.dim = d_;
    r.lines.reserve(nl_ * d_);
    for (std::size_t i = 0; i < nl_; ++i) r.lines.insert(r.lines.end(), line(i), line(i) + d_);
    if (x_.size() < 4096) {
      r.rays.assign(x_.begin(), x_.end());  // small: copied, the buffer stays for reuse
    } else {
      r.rays = std::move(x_);
      x_ = {};
    }
    r.peak_rays = peak_;
    return r;
  }

 private:
  template <class S>
  friend class DoubleDescription;

  std::size_t count() const { return d_ == 0 ? 0 : x_.size() / d_; }
  T* ray(std::size_t i) { return x_.data() + i * d_; }
  T* line(std::size_t i) { return lines_.data() + line_slot_[i] * d_; }
  const std::uint64_t* zset(std::size_t i) const { return z_.data() + i * words_; }
  std::uint64_t* zset(std::size_t i) { return z_.data() + i * words_; }
  static void set_bit(std::uint64_t* z, std::size_t b) { z[b / 64] |= std::uint64_t(1) << (b % 64); }

  // Pivot on a line with a.l != 0, if there is one. All-or-nothing: the changed lines and
  // rays are formed in scratch and committed at the end. Only the lines and rays with
  // a.v != 0 change, and the pivot line leaves the order without moving any other: with a
  // large lineality space (d lines at the start) a sparse row costs O(lines * nonzeros),
  // not O(lines * d).
  bool absorb_by_line(const T* a, std::size_t bit, bool equality) {
    find_support(a);
    std::size_t best = nl_;
    vals_.resize(nl_);
    for (std::size_t i = 0; i < nl_; ++i) {
      vals_[i] = row_dot(a, line(i));
      if (best == nl_ && ar_.sign(vals_[i]) != 0) best = i;
    }
    if (best == nl_) return false;
    const std::size_t n = count();
    val_.resize(n);
    for (std::size_t i = 0; i < n; ++i) val_[i] = row_dot(a, ray(i));
    T* l = lbuf_.data();
    for (std::size_t j = 0; j < d_; ++j) l[j] = line(best)[j];
    T t = vals_[best];
    if (ar_.sign(t) > 0) {  // orient so that a.l < 0: l becomes the new ray
      ar_.negate(l, d_);
      t = ar_.neg(t);
    }
    const T minus_t = ar_.neg(t);  // > 0
    // The other lines: li := (-t) li + (a.li) l, so a.li = 0.
    changed_lines_.clear();
    for (std::size_t i = 0; i < nl_; ++i)
      if (i != best && ar_.sign(vals_[i]) != 0) changed_lines_.push_back(i);
    nx_.resize(changed_lines_.size() * d_);
    for (std::size_t k = 0; k < changed_lines_.size(); ++k) {
      const std::size_t i = changed_lines_[k];
      ar_.combine_normalized(nx_.data() + k * d_, minus_t, line(i), ar_.neg(vals_[i]), l, d_);
    }
    // r := (-t) r + (a.r) l, a positive multiple of r plus a line: still in the cone
    changed_rays_.clear();
    for (std::size_t i = 0; i < n; ++i)
      if (ar_.sign(val_[i]) != 0) changed_rays_.push_back(i);
    kx_.resize(changed_rays_.size() * d_);
    for (std::size_t k = 0; k < changed_rays_.size(); ++k) {
      const std::size_t i = changed_rays_[k];
      ar_.combine_normalized(kx_.data() + k * d_, minus_t, ray(i), ar_.neg(val_[i]), l, d_);
    }
    // commit
    for (std::size_t k = 0; k < changed_lines_.size(); ++k)
      std::swap_ranges(nx_.begin() + static_cast<std::ptrdiff_t>(k * d_),
                       nx_.begin() + static_cast<std::ptrdiff_t>((k + 1) * d_),
                       line(changed_lines_[k]));
    for (std::size_t k = 0; k < changed_rays_.size(); ++k)
      std::swap_ranges(kx_.begin() + static_cast<std::ptrdiff_t>(k * d_),
                       kx_.begin() + static_cast<std::ptrdiff_t>((k + 1) * d_),
                       ray(changed_rays_[k]));
    line_slot_.erase(line_slot_.begin() + static_cast<std::ptrdiff_t>(best));
    --nl_;
    for (std::size_t i = 0; i < n; ++i) set_bit(zset(i), bit);
    if (!equality) {
      // l itself is the new extreme ray; it is tight on every earlier row but this one.
      x_.insert(x_.end(), l, l + d_);
      z_.insert(z_.end(), words_, 0);
      std::uint64_t* z = zset(count() - 1);
      for (std::size_t b = 0; b < bit; ++b) set_bit(z, b);
      note_peak();
    }
    return true;
  }

  // The nonzero columns of a row, kept when they are few (at most half the entries): the
  // products with the lines and rays then skip the zeros (in the same order, so that a
  // double-precision sum is the same to the bit).
  void find_support(const T* a) {
    support_.clear();
    for (std::size_t j = 0; j < d_; ++j)
      if (a[j] != 0) {
        if (2 * (support_.size() + 1) > d_) {
          support_.clear();
          sparse_row_ = false;
          return;
        }
        support_.push_back(static_cast<std::uint32_t>(j));
      }
    sparse_row_ = true;
  }

  T row_dot(const T* a, const T* v) const {
    return sparse_row_ ? ar_.dot_at(a, v, support_.data(), support_.size()) : ar_.dot(a, v, d_);
  }

  // The classical step: C_k = C_{k-1} n {a.x <= 0} (or = 0). All-or-nothing but for the
  // zero rays' bit of this row, which a retry sets again.
  void cut(const T* a, std::size_t bit, bool equality) {
    const std::size_t n = count();
    val_.resize(n);
    plus_.clear();
    minus_.clear();
    zero_.clear();
    for (std::size_t i = 0; i < n; ++i) {
      val_[i] = ar_.dot(a, ray(i), d_);
      const int s = ar_.sign(val_[i]);
      (s > 0 ? plus_ : s < 0 ? minus_ : zero_).push_back(i);
    }
    for (auto i : zero_) set_bit(zset(i), bit);
    if (plus_.empty() && (!equality || minus_.empty())) return;

    // Adjacent pairs across the hyperplane give the new rays.
    nx_.clear();
    nz_.clear();
    const long pointed_dim = static_cast<long>(d_) - static_cast<long>(nl_);
    const long need = pointed_dim - 2;
    const std::size_t base = zero_.size() + (equality ? 0 : minus_.size());
    pairs_.clear();
    commons_.clear();
    const double np = static_cast<double>(plus_.size()), nm = static_cast<double>(minus_.size());
    columns_.clear();
    index_wanted_ = false;
    // The shortcut of simple_pair_is_adjacent needs exact zero sets: in double precision
    // (tolerance) every pair is tested, as the method always did.
    simple_ = std::is_same_v<T, double> ? -1 : need + 1;
    if (!std::is_same_v<T, double> && words_ <= 2 && np * nm > 16.0 * (np + nm) && need >= 1) {
      if (cpu_has_popcnt())
        find_pairs_by_subsets_popcnt(need, base, bit, n);
      else
        find_pairs_by_subsets(need, base, bit, n);
    } else {
      // The column index costs one pass over every set bit of every zero set; it pays off
      // only when the pairs' brute force scans (each over all n rays) would cost more.
      // Built on first use: pairs with a simple ray need no test at all.
      index_wanted_ = np * nm * static_cast<double>(n) >
                      4.0 * static_cast<double>(popcount_words(z_.data(), n * words_));
      index_rows_ = bit;
      if (inverted_lists_pay(bit)) {
        find_pairs_inverted(need, base, bit);
      } else if (threads_ > 1 && np * nm * static_cast<double>(words_) >= kParallelPairs &&
                 !std::is_same_v<T, double>) {
        find_pairs_parallel(need, base);
      } else if (words_ == 1) {
        if (cpu_has_popcnt())
          find_pairs_1w_popcnt(need, base);
        else
          find_pairs_1w(need, base);
      } else {
        if (cpu_has_popcnt())
          find_pairs_popcnt(need, base);
        else
          find_pairs(need, base);
      }
    }
    for (std::size_t k = 0; k < pairs_.size(); ++k) {
      const std::size_t p = pairs_[k].first, m = pairs_[k].second;
      const std::size_t off = nx_.size();
      nx_.resize(off + d_);
      // w = (a.p) m - (a.m) p with a.p > 0 > a.m: a positive combination on a.w = 0
      ar_.combine_normalized(nx_.data() + off, val_[p], ray(m), val_[m], ray(p), d_);
      nz_.insert(nz_.end(), commons_.begin() + static_cast<std::ptrdiff_t>(k * words_),
                 commons_.begin() + static_cast<std::ptrdiff_t>((k + 1) * words_));
      set_bit(nz_.data() + nz_.size() - words_, bit);
    }
    // Keep zero rays and the minus side (for an inequality), in their original order
    // (compacted in place), then the new rays.
    std::size_t kept = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const int s = ar_.sign(val_[i]);
      if (s > 0 || (s < 0 && equality)) continue;
      if (kept != i) {
        for (std::size_t j = 0; j < d_; ++j) x_[kept * d_ + j] = std::move(x_[i * d_ + j]);
        std::copy(zset(i), zset(i) + words_, zset(kept));
      }
      ++kept;
    }
    x_.resize(kept * d_);
    z_.resize(kept * words_);
    x_.insert(x_.end(), std::make_move_iterator(nx_.begin()), std::make_move_iterator(nx_.end()));
    z_.insert(z_.end(), nz_.begin(), nz_.end());
    note_peak();
  }

  // The adjacent pairs (p, m) across the row, with their common zero sets, into pairs_ and
  // commons_: the count test |Z(p) & Z(m)| >= need, then the combinatorial test.
  //
  // simple_pair_is_adjacent: the rows tight at an extreme ray r of C_k have rank
  // pointed_dim - 1 (pointed_dim = d - dim lin C_k). When there are exactly that many
  // (|Z(r)| = need + 1, a "simple" ray) they are independent. If p is simple and
  // |Z(p) & Z(m)| >= need, the common rows are need independent rows of Z(p) (all of Z(p)
  // would make m = p), so the face they cut out is 2-dimensional modulo the lineality
  // space: it has exactly two extreme rays, p and m, which are therefore adjacent. The
  // combinatorial test is needed only when neither ray is simple (degenerate cones).
  void note_pair(std::size_t p, std::size_t m, const std::uint64_t* common, std::size_t base) {
    pairs_.emplace_back(static_cast<std::uint32_t>(p), static_cast<std::uint32_t>(m));
    commons_.insert(commons_.end(), common, common + words_);
    if (base + pairs_.size() > max_rays_) throw_limit(base + pairs_.size());
  }

  // Several words per zero set: the same with the words' loop inlined (compiled twice too),
  // over the plus rays plus_[begin..end), into `pairs` and `commons`. Serial: into the
  // step's own pairs, building the column index on first use (use_index); else a chunk of
  // find_pairs_parallel, whose index is built before the threads only read it.
  template <bool Serial>
  [[gnu::always_inline]] inline void scan_plus_body(
      std::size_t begin, std::size_t end, long need, std::size_t base,
      std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs,
      std::vector<std::uint64_t>& commons, std::uint64_t* common) {
    const std::size_t words = words_;
    for (std::size_t k = begin; k < end; ++k) {
      const std::size_t p = plus_[k];
      check_time_limit("the conversion");  // one step can be long: check per ray
      const std::uint64_t* zp = zset(p);
      long pop_p = 0;
      for (std::size_t w = 0; w < words; ++w) pop_p += __builtin_popcountll(zp[w]);
      const bool p_simple = pop_p == simple_;
      for (auto m : minus_) {
        const std::uint64_t* zm = zset(m);
        long pop = 0;
        for (std::size_t w = 0; w < words; ++w) {
          common[w] = zp[w] & zm[w];
          pop += __builtin_popcountll(common[w]);
        }
        if (pop < need) continue;
        bool simple = p_simple;
        if (!simple) {
          long pop_m = 0;
          for (std::size_t w = 0; w < words; ++w) pop_m += __builtin_popcountll(zm[w]);
          simple = pop_m == simple_;
        }
        if constexpr (Serial) {
          if (!simple) use_index();
        }
        if (simple || adjacent(common, p, m)) {
          pairs.emplace_back(static_cast<std::uint32_t>(p), static_cast<std::uint32_t>(m));
          commons.insert(commons.end(), common, common + words);
          if (base + pairs.size() > max_rays_) throw_limit(base + pairs.size());
        }
      }
    }
  }
  POLYCONE_POPCNT_TARGET void find_pairs_popcnt(long need, std::size_t base) {
    scan_plus_body<true>(0, plus_.size(), need, base, pairs_, commons_, common_.data());
  }
  void find_pairs(long need, std::size_t base) {
    scan_plus_body<true>(0, plus_.size(), need, base, pairs_, commons_, common_.data());
  }

  // The brute-force search split over threads (ConversionOptions::threads): the plus rays
  // in contiguous chunks, one per thread, each into its own pairs; the chunks' pairs are
  // then joined in order, so the answer is that of one thread, to the byte. The column
  // index, when this step wants one, is built before the threads only read it.
  static constexpr double kParallelPairs = 2e5;  // word tests (~0.2 ms): below, a thread costs more

  struct PairChunk {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    std::vector<std::uint64_t> commons;
    std::exception_ptr error;
  };

  POLYCONE_POPCNT_TARGET void scan_chunk_popcnt(std::size_t begin, std::size_t end,
                                                           long need, std::size_t base,
                                                           PairChunk& out) {
    std::vector<std::uint64_t> common(words_);
    scan_plus_body<false>(begin, end, need, base, out.pairs, out.commons, common.data());
  }
  void scan_chunk(std::size_t begin, std::size_t end, long need, std::size_t base,
                  PairChunk& out) {
    std::vector<std::uint64_t> common(words_);
    scan_plus_body<false>(begin, end, need, base, out.pairs, out.commons, common.data());
  }

  void find_pairs_parallel(long need, std::size_t base) {
    if (index_wanted_) use_index();
    const std::size_t t = std::min<std::size_t>(threads_, plus_.size());
    std::vector<PairChunk> chunks(t);
    const bool popcnt = cpu_has_popcnt();
    auto work = [&](std::size_t c) {
      try {
        const std::size_t begin = c * plus_.size() / t, end = (c + 1) * plus_.size() / t;
        if (popcnt)
          scan_chunk_popcnt(begin, end, need, base, chunks[c]);
        else
          scan_chunk(begin, end, need, base, chunks[c]);
      } catch (...) {
        chunks[c].error = std::current_exception();
      }
    };
    std::vector<std::thread> pool;
    for (std::size_t c = 1; c < t; ++c) pool.emplace_back(work, c);
    work(0);
    for (auto& th : pool) th.join();
    for (auto& c : chunks)
      if (c.error) std::rethrow_exception(c.error);
    for (auto& c : chunks) {
      pairs_.insert(pairs_.end(), c.pairs.begin(), c.pairs.end());
      commons_.insert(commons_.end(), c.commons.begin(), c.commons.end());
      if (base + pairs_.size() > max_rays_) throw_limit(base + pairs_.size());
    }
  }

  // Up to 64 rows (one word per zero set), the common case: inlined, and compiled twice,
  // with and without the POPCNT instruction, chosen by the CPU at run time.
  [[gnu::always_inline]] inline void find_pairs_1w_body(long need, std::size_t base) {
    const std::uint64_t* z = z_.data();
    for (auto p : plus_) {
      check_time_limit("the conversion");  // one step can be long: check per ray
      const std::uint64_t zp = z[p];
      const bool p_simple = __builtin_popcountll(zp) == simple_;
      for (auto m : minus_) {
        const std::uint64_t c = zp & z[m];
        if (__builtin_popcountll(c) < need) continue;
        // a simple ray: adjacent without a test (see simple_pair_is_adjacent)
        if (p_simple || __builtin_popcountll(z[m]) == simple_ ||
            (use_index(), this->adjacent(&c, p, m)))
          note_pair(p, m, &c, base);
      }
    }
  }
  POLYCONE_POPCNT_TARGET void find_pairs_1w_popcnt(long need, std::size_t base) {
    find_pairs_1w_body(need, base);
  }
  void find_pairs_1w(long need, std::size_t base) { find_pairs_1w_body(need, base); }

  // The pairs by their common zero sets, for one-word zero sets and many pairs. A ray whose
  // zero set has the least possible size s = need + 1 (a "simple" ray, every ray of a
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
      return z_[i];
    } else {
      return static_cast<K>(z_[2 * i]) | (static_cast<K>(z_[2 * i + 1]) << 64);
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

  template <class K>
  [[gnu::always_inline]] inline void find_pairs_by_subsets_body(long need, std::size_t base,
                                                                std::size_t bit, std::size_t n) {
    const long simple = simple_;
    std::vector<std::pair<K, std::uint32_t>>& keys = subset_keys<K>();
    std::vector<KeyedCandidate<K>>& candidates = subset_candidates<K>();
    keys.clear();
    wide_minus_.clear();
    for (auto m : minus_) {
      const K zm = key_of<K>(m);
      if (popcount_key(zm) != simple) {
        wide_minus_.push_back(m);
        continue;
      }
      for (K bits = zm; bits; bits &= bits - 1)
        keys.emplace_back(zm & ~(bits & (~bits + 1)), static_cast<std::uint32_t>(m));
    }
    std::sort(keys.begin(), keys.end());
    candidates.clear();
    for (auto p : plus_) {
      check_time_limit("the conversion");  // one step can be long: check per ray
      const K zp = key_of<K>(p);
      const bool p_simple = popcount_key(zp) == simple;
      if (p_simple) {
        for (K bits = zp; bits; bits &= bits - 1) {
          const K key = zp & ~(bits & (~bits + 1));
          auto it = std::lower_bound(keys.begin(), keys.end(), std::pair<K, std::uint32_t>(key, 0));
          for (; it != keys.end() && it->first == key; ++it)
            candidates.push_back({static_cast<std::uint32_t>(p), it->second, key});
        }
      }
      for (auto m : (p_simple ? wide_minus_ : minus_)) {
        const K c = zp & key_of<K>(m);
        if (popcount_key(c) >= need)
          candidates.push_back({static_cast<std::uint32_t>(p), static_cast<std::uint32_t>(m), c});
      }
    }
    std::sort(candidates.begin(), candidates.end(),
              [](const KeyedCandidate<K>& a, const KeyedCandidate<K>& b) {
                return a.p != b.p ? a.p < b.p : a.m < b.m;
              });
    std::size_t tested = 0;  // candidates that need the combinatorial test
    for (const auto& c : candidates)
      tested += popcount_key(key_of<K>(c.p)) != simple && popcount_key(key_of<K>(c.m)) != simple;
    if (static_cast<double>(tested) * static_cast<double>(n) >
        4.0 * static_cast<double>(popcount_words(z_.data(), n * words_)))
      index_columns(bit, n);
    std::uint64_t common[2];
    for (const auto& c : candidates) {
      words_of(c.common, common);
      // a simple ray: adjacent without a test (see simple_pair_is_adjacent)
      if (popcount_key(key_of<K>(c.p)) == simple || popcount_key(key_of<K>(c.m)) == simple ||
          adjacent(common, c.p, c.m))
        note_pair(c.p, c.m, common, base);
    }
  }
  template <class K>
  std::vector<std::pair<K, std::uint32_t>>& subset_keys() {
    if constexpr (std::is_same_v<K, std::uint64_t>)
      return keys_;
    else
      return keys2_;
  }
  template <class K>
  std::vector<KeyedCandidate<K>>& subset_candidates() {
    if constexpr (std::is_same_v<K, std::uint64_t>)
      return candidates_;
    else
      return candidates2_;
  }
  POLYCONE_POPCNT_TARGET void find_pairs_by_subsets_popcnt(long need, std::size_t base,
                                                                      std::size_t bit,
                                                                      std::size_t n) {
    if (words_ == 1)
      find_pairs_by_subsets_body<std::uint64_t>(need, base, bit, n);
    else
      find_pairs_by_subsets_body<Wide128>(need, base, bit, n);
  }
  void find_pairs_by_subsets(long need, std::size_t base, std::size_t bit, std::size_t n) {
    if (words_ == 1)
      find_pairs_by_subsets_body<std::uint64_t>(need, base, bit, n);
    else
      find_pairs_by_subsets_body<Wide128>(need, base, bit, n);
  }

  // The pairs through inverted lists, for sparse zero sets (many rows, few tight on each
  // ray): the minus rays tight on each row; a plus ray p counts, for every m, the rows of
  // Z(p) in m's zero set by walking the lists of its rows, so only the m sharing a row are
  // touched. Chosen when that walk is much shorter than |plus| |minus| word tests.
  bool inverted_lists_pay(std::size_t rows) {
    const double brute = static_cast<double>(plus_.size()) * static_cast<double>(minus_.size()) *
                         static_cast<double>(words_);
    // one word per zero set is tested faster than any list walk; and the estimate itself
    // costs a pass over the rows and the zero sets
    if (words_ < 2 || brute < 64.0 * static_cast<double>(rows + count() * words_)) return false;
    minus_col_size_.assign(rows, 0);
    for (auto m : minus_) for_each_bit(zset(m), [&](std::size_t b) { ++minus_col_size_[b]; });
    double walk = 0;
    for (auto p : plus_)
      for_each_bit(zset(p), [&](std::size_t b) { walk += static_cast<double>(minus_col_size_[b]); });
    return 32.0 * walk < brute;
  }

  template <class F>
  void for_each_bit(const std::uint64_t* z, F&& f) const {
    for (std::size_t w = 0; w < words_; ++w)
      for (std::uint64_t bits = z[w]; bits; bits &= bits - 1)
        f(w * 64 + static_cast<std::size_t>(std::countr_zero(bits)));
  }

  void find_pairs_inverted(long need, std::size_t base, std::size_t rows) {
    // minus rays by row, in CSR form (minus_col_size_ holds the counts)
    col_start_.assign(rows + 1, 0);
    for (std::size_t b = 0; b < rows; ++b) col_start_[b + 1] = col_start_[b] + minus_col_size_[b];
    col_fill_.assign(col_start_.begin(), col_start_.end() - 1);
    col_rays_.resize(col_start_[rows]);
    for (auto m : minus_)
      for_each_bit(zset(m), [&](std::size_t b) { col_rays_[col_fill_[b]++] = static_cast<std::uint32_t>(m); });
    hits_.assign(count(), 0);
    std::uint64_t* common = common_.data();
    for (auto p : plus_) {
      check_time_limit("the conversion");  // one step can be long: check per ray
      const std::uint64_t* zp = zset(p);
      touched_.clear();
      for_each_bit(zp, [&](std::size_t b) {
        for (std::size_t k = col_start_[b]; k < col_start_[b + 1]; ++k) {
          const std::uint32_t m = col_rays_[k];
          if (hits_[m]++ == 0) touched_.push_back(m);
        }
      });
      std::sort(touched_.begin(), touched_.end());  // the brute-force order
      const bool p_simple = popcount_words(zp, words_) == simple_;
      for (std::uint32_t m : touched_) {
        const long shared = hits_[m];
        hits_[m] = 0;
        if (shared < need) continue;
        const std::uint64_t* zm = zset(m);
        for (std::size_t w = 0; w < words_; ++w) common[w] = zp[w] & zm[w];
        if (p_simple || popcount_words(zm, words_) == simple_ ||
            (use_index(), adjacent(common, p, m)))
          note_pair(p, m, common, base);
      }
    }
  }

  // Builds the column index if this step wants one and it is not built yet; true when
  // there is one.
  bool use_index() {
    if (index_wanted_ && columns_.empty()) index_columns(index_rows_, count());
    return !columns_.empty();
  }

  // For each processed row b, the rays tight on it. A ray r that could block the pair
  // (p, m) has Z(r) containing Z(p) & Z(m), so it is in the column of every bit of the
  // common zero set: checking the shortest such column is enough.
  void index_columns(std::size_t rows, std::size_t n) {
    columns_.assign(rows, {});
    for (std::size_t r = 0; r < n; ++r) {
      const std::uint64_t* z = zset(r);
      for (std::size_t w = 0; w < words_; ++w) {
        std::uint64_t bits = z[w];
        while (bits) {
          const std::size_t b = w * 64 + static_cast<std::size_t>(std::countr_zero(bits));
          bits &= bits - 1;
          if (b < rows) columns_[b].push_back(static_cast<std::uint32_t>(r));
        }
      }
    }
  }

  bool adjacent(const std::uint64_t* common, std::size_t p, std::size_t m) const {
    if (columns_.empty()) return adjacent_by_scan(common, p, m);
    const std::vector<std::uint32_t>* shortest = nullptr;
    for (std::size_t w = 0; w < words_; ++w) {
      std::uint64_t bits = common[w];
      while (bits) {
        const std::size_t b = w * 64 + static_cast<std::size_t>(std::countr_zero(bits));
        bits &= bits - 1;
        if (b < columns_.size() && (!shortest || columns_[b].size() < shortest->size()))
          shortest = &columns_[b];
      }
    }
    // No common tight row: every other ray "contains" the empty set, so p and m are
    // adjacent only when they are the only two rays.
    if (!shortest) return count() <= 2;
    for (std::uint32_t r : *shortest) {
      if (r == p || r == m) continue;
      if (zero_set_contains(r, common)) return false;
    }
    return true;
  }

  // Does ray r's zero set contain `common`? Then r blocks the pair (p, m).
  bool zero_set_contains(std::size_t r, const std::uint64_t* common) const {
    const std::uint64_t* zr = zset(r);
    for (std::size_t w = 0; w < words_; ++w)
      if (common[w] & ~zr[w]) return false;
    return true;
  }

  // The plain test: no other ray's zero set contains the common one.
  bool adjacent_by_scan(const std::uint64_t* common, std::size_t p, std::size_t m) const {
    const std::size_t n = count();
    if (words_ == 1) {  // up to 64 rows: the common case
      const std::uint64_t c = common[0];
      const std::uint64_t* z = z_.data();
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
    peak_ = std::max(peak_, count());
    if (count() > max_rays_) throw_limit(count());
  }

  [[noreturn]] void throw_limit(std::size_t n) const {
    throw RaysLimit("conversion needs more than " + std::to_string(max_rays_) +
                     " rays (reached " + std::to_string(n) + " at row " +
                     std::to_string(step_ + 1) + "); raise the limit (--max-rays) if memory allows");
  }

  std::size_t d_ = 0;
  std::size_t words_ = 1;
  Arith<T> ar_;
  std::size_t max_rays_ = 0;
  unsigned threads_ = 1;
  std::size_t step_ = 0;
  std::size_t peak_ = 0;
  std::vector<T> lines_;  // d_ slots of d_ entries
  std::size_t nl_ = 0;
  std::vector<std::size_t> line_slot_;  // the lines in their order: line i is slot line_slot_[i]
  std::vector<std::vector<std::uint32_t>> columns_;  // see index_columns
  bool index_wanted_ = false;
  std::size_t index_rows_ = 0;
  long simple_ = -1;  // |Z| of a simple ray in this step (-1: no shortcut)
  std::vector<T> x_;               // rays, row-major, count() x d_
  std::vector<std::uint64_t> z_;   // zero sets, count() x words_
  // Scratch reused from row to row (no allocation per row once grown).
  std::vector<T> vals_, val_, lbuf_, nx_, kx_;
  std::vector<std::uint64_t> common_, nz_;
  std::vector<std::size_t> plus_, minus_, zero_, changed_lines_, changed_rays_;
  std::vector<std::uint32_t> support_;  // see find_support
  bool sparse_row_ = false;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs_;
  std::vector<std::uint64_t> commons_;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keys_;  // see find_pairs_by_subsets
  std::vector<std::pair<Wide128, std::uint32_t>> keys2_;
  std::vector<std::size_t> wide_minus_;
  std::vector<KeyedCandidate<std::uint64_t>> candidates_;
  std::vector<KeyedCandidate<Wide128>> candidates2_;
  // see find_pairs_inverted
  std::vector<std::size_t> minus_col_size_, col_start_, col_fill_;
  std::vector<std::uint32_t> col_rays_, hits_, touched_;
};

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

}  // namespace polycone::detail
