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
// count test |Z(r+) & Z(r-)| >= dim(C_k / lin) - 2.
#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <string>
#include <vector>

#include "arithmetic.hpp"
#include "polycone/errors.hpp"

namespace polycone::detail {

/// common = a & b over `words` words; returns the number of set bits. Compiled twice and
/// chosen at load time (GCC function multiversioning): with the POPCNT instruction where
/// the CPU has it, portable code elsewhere. It is the innermost loop of the method.
long and_popcount(const std::uint64_t* a, const std::uint64_t* b, std::uint64_t* common,
                  std::size_t words);

template <class T>
struct DDResult {
  std::vector<std::vector<T>> rays;
  std::vector<std::vector<T>> lines;
  std::size_t peak_rays = 0;
};

template <class T>
class DoubleDescription {
 public:
  DoubleDescription(std::size_t dim, std::size_t rows, const Arith<T>& ar, std::size_t max_rays)
      : d_(dim), words_((rows + 63) / 64 + 1), ar_(ar), max_rays_(max_rays) {
    lines_.assign(d_, std::vector<T>(d_, T(0)));
    for (std::size_t i = 0; i < d_; ++i) lines_[i][i] = T(1);
  }

  /// Adds the row a.x <= 0 (equality: a.x = 0).
  void add_row(const std::vector<T>& a, bool equality) {
    const std::size_t bit = step_++;
    if (absorb_by_line(a, bit, equality)) return;
    cut(a, bit, equality);
  }

  DDResult<T> result() && {
    DDResult<T> r;
    r.lines = std::move(lines_);
    r.rays.reserve(count());
    for (std::size_t i = 0; i < count(); ++i)
      r.rays.emplace_back(x_.begin() + i * d_, x_.begin() + (i + 1) * d_);
    r.peak_rays = peak_;
    return r;
  }

 private:
  std::size_t count() const { return d_ == 0 ? 0 : x_.size() / d_; }
  T* ray(std::size_t i) { return x_.data() + i * d_; }
  const std::uint64_t* zset(std::size_t i) const { return z_.data() + i * words_; }
  std::uint64_t* zset(std::size_t i) { return z_.data() + i * words_; }
  static void set_bit(std::uint64_t* z, std::size_t b) { z[b / 64] |= std::uint64_t(1) << (b % 64); }

  // Pivot on a line with a.l != 0, if there is one.
  bool absorb_by_line(const std::vector<T>& a, std::size_t bit, bool equality) {
    std::size_t best = lines_.size();
    std::vector<T> vals(lines_.size());
    for (std::size_t i = 0; i < lines_.size(); ++i) {
      vals[i] = ar_.dot(a.data(), lines_[i].data(), d_);
      if (best == lines_.size() && ar_.sign(vals[i]) != 0) best = i;
    }
    if (best == lines_.size()) return false;
    std::vector<T> l = std::move(lines_[best]);
    T t = vals[best];
    if (ar_.sign(t) > 0) {  // orient so that a.l < 0: l becomes the new ray
      ar_.negate(l.data(), d_);
      t = ar_.neg(t);
    }
    const T minus_t = ar_.neg(t);  // > 0
    std::vector<std::vector<T>> kept;
    kept.reserve(lines_.size() - 1);
    for (std::size_t i = 0; i < lines_.size(); ++i) {
      if (i == best) continue;
      std::vector<T> li = std::move(lines_[i]);
      if (ar_.sign(vals[i]) != 0) {
        // li := (-t) li + (a.li) l, so a.li = 0
        ar_.combine_into(li.data(), minus_t, ar_.neg(vals[i]), l.data(), d_);
        ar_.normalize(li.data(), d_);
      }
      kept.push_back(std::move(li));
    }
    lines_ = std::move(kept);
    for (std::size_t i = 0; i < count(); ++i) {
      T v = ar_.dot(a.data(), ray(i), d_);
      if (ar_.sign(v) != 0) {
        // r := (-t) r + (a.r) l, a positive multiple of r plus a line: still in the cone
        ar_.combine_into(ray(i), minus_t, ar_.neg(v), l.data(), d_);
        ar_.normalize(ray(i), d_);
      }
      set_bit(zset(i), bit);
    }
    if (!equality) {
      // l itself is the new extreme ray; it is tight on every earlier row but this one.
      x_.insert(x_.end(), l.begin(), l.end());
      z_.insert(z_.end(), words_, 0);
      std::uint64_t* z = zset(count() - 1);
      for (std::size_t b = 0; b < bit; ++b) set_bit(z, b);
      note_peak();
    }
    return true;
  }

  // The classical step: C_k = C_{k-1} n {a.x <= 0} (or = 0).
  void cut(const std::vector<T>& a, std::size_t bit, bool equality) {
    const std::size_t n = count();
    std::vector<T> val(n);
    std::vector<std::size_t> plus, minus, zero;
    for (std::size_t i = 0; i < n; ++i) {
      val[i] = ar_.dot(a.data(), ray(i), d_);
      const int s = ar_.sign(val[i]);
      (s > 0 ? plus : s < 0 ? minus : zero).push_back(i);
    }
    for (auto i : zero) set_bit(zset(i), bit);
    if (plus.empty() && (!equality || minus.empty())) return;

    // Adjacent pairs across the hyperplane give the new rays. The column index costs one
    // pass over every set bit of every zero set; it pays off only when the pairs' brute
    // force scans (each over all n rays) would cost more.
    std::size_t set_bits = 0;
    for (std::size_t r = 0; r < n; ++r)
      for (std::size_t w = 0; w < words_; ++w) set_bits += static_cast<std::size_t>(std::popcount(zset(r)[w]));
    const double brute = static_cast<double>(plus.size()) * static_cast<double>(minus.size()) *
                         static_cast<double>(n);
    columns_.clear();
    if (brute > 4.0 * static_cast<double>(set_bits)) index_columns(bit, n);
    std::vector<T> nx;
    std::vector<std::uint64_t> nz;
    const long pointed_dim = static_cast<long>(d_) - static_cast<long>(lines_.size());
    const long need = pointed_dim - 2;
    std::vector<std::uint64_t> common(words_);
    std::size_t made = 0;
    const std::size_t base = zero.size() + (equality ? 0 : minus.size());
    for (auto p : plus) {
      const std::uint64_t* zp = zset(p);
      for (auto m : minus) {
        const std::uint64_t* zm = zset(m);
        if (and_popcount(zp, zm, common.data(), words_) < need) continue;
        if (!adjacent(common.data(), p, m)) continue;
        if (base + ++made > max_rays_) throw_limit(base + made);
        const std::size_t off = nx.size();
        nx.resize(off + d_);
        // w = (a.p) m - (a.m) p with a.p > 0 > a.m: a positive combination on a.w = 0
        ar_.combine(nx.data() + off, val[p], ray(m), val[m], ray(p), d_);
        ar_.normalize(nx.data() + off, d_);
        nz.insert(nz.end(), common.begin(), common.end());
        set_bit(nz.data() + nz.size() - words_, bit);
      }
    }
    // Keep zero rays, the minus side (for an inequality), and the new rays.
    std::vector<T> kx;
    std::vector<std::uint64_t> kz;
    kx.reserve((base + made) * d_);
    kz.reserve((base + made) * words_);
    auto keep = [&](std::size_t i) {
      for (std::size_t j = 0; j < d_; ++j) kx.push_back(std::move(x_[i * d_ + j]));
      kz.insert(kz.end(), zset(i), zset(i) + words_);
    };
    // keep the original relative order of old rays
    std::size_t zi = 0, mi = 0;
    while (zi < zero.size() || (!equality && mi < minus.size())) {
      if (equality || mi >= minus.size() || (zi < zero.size() && zero[zi] < minus[mi]))
        keep(zero[zi++]);
      else
        keep(minus[mi++]);
    }
    for (auto& v : nx) kx.push_back(std::move(v));
    kz.insert(kz.end(), nz.begin(), nz.end());
    x_ = std::move(kx);
    z_ = std::move(kz);
    note_peak();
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
    for (std::size_t r = 0; r < count(); ++r) {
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
    throw LimitError("conversion needs more than " + std::to_string(max_rays_) +
                     " rays (reached " + std::to_string(n) + " at row " +
                     std::to_string(step_) + "); raise the limit (--max-rays) if memory allows");
  }

  std::size_t d_;
  std::size_t words_;
  Arith<T> ar_;
  std::size_t max_rays_;
  std::size_t step_ = 0;
  std::size_t peak_ = 0;
  std::vector<std::vector<T>> lines_;
  std::vector<std::vector<std::uint32_t>> columns_;  // see index_columns
  std::vector<T> x_;               // rays, row-major, count() x d_
  std::vector<std::uint64_t> z_;   // zero sets, count() x words_
};

/// Runs the method on equalities (first) and inequalities in the given order.
template <class T>
DDResult<T> double_description(std::size_t dim, const std::vector<std::vector<T>>& equalities,
                               const std::vector<std::vector<T>>& inequalities,
                               const std::vector<std::size_t>& order, const Arith<T>& ar,
                               std::size_t max_rays) {
  DoubleDescription<T> dd(dim, equalities.size() + inequalities.size(), ar, max_rays);
  for (const auto& e : equalities) dd.add_row(e, true);
  for (auto i : order) dd.add_row(inequalities[i], false);
  return std::move(dd).result();
}

}  // namespace polycone::detail
