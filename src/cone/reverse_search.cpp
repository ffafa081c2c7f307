// Reverse search for the extreme rays of a pointed cone (see reverse_search.hpp).
#include "reverse_search.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "pivot_ops.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/core/parallel.hpp"

namespace polycone::detail {
namespace {

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

// The estimate's constants (reverse_search.hpp, ReverseSearchLimits): k probes, a stop when
// h of them reach M times the limit (P <= C(20, 10) 100^-10 < 1.9e-15 for an answer within
// it), the bases visited before the first probe, and the probes' share of the work (their
// nodes at most 1/16 of the bases visited when each starts).
constexpr std::size_t kProbes = 20, kProbesHigh = 10, kProbeStart = 1024, kProbeShare = 16;
constexpr double kMargin = 100;

// The walk's cache of dictionaries: at most this many entries in all (32 MB of 64-bit ones),
// and at most 64 levels.
constexpr std::size_t kCacheEntries = std::size_t(1) << 22;

// Threads over subtrees: the bases of one piece at most (each costs about a pivot and the
// children tests; a round's pieces are many, so the workers stay busy but for the first).
constexpr std::size_t kThreadPiece = 2000;

// splitmix64 (Steele, Lea, Flood 2014), our own so that the probes, from a fixed seed, are
// the same with every standard library; below(n) is exactly uniform (by rejection), as
// the estimate's expectation needs.
struct Random {
  std::uint64_t state = 0x706f6c79636f6e65;  // "polycone"
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15u);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
  }
  std::size_t below(std::size_t n) {
    const std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
    const std::uint64_t accept = max - max % n;  // a multiple of n
    for (;;)
      if (const std::uint64_t x = next(); x < accept) return static_cast<std::size_t>(x % n);
  }
};

// "3.1e9" for a message.
std::string about(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2g", x);
  std::string s = buf;
  if (const auto e = s.find('e'); e != std::string::npos) {
    std::size_t k = e + 1;
    while (k < s.size() && (s[k] == '+' || s[k] == '0')) ++k;
    s.erase(e + 1, k - e - 1);
  }
  return s;
}

// The dictionary x_B = (A_0 + A_N x_N) / delta: row 0 the objective, column 0 the constant
// terms. Variables: the inequalities' slacks 0..m-1 (their index is their place in the
// lexicographic order), the coordinates y_t as m + t, the linearities (the equalities and
// s . y = -1) as m + n + l.
template <class T>
class Dictionary {
  using Ops = PivotOps<T>;

 public:
  Dictionary(const Rows<T>& rows, const ReverseSearchLimits& limits)
      : n_(rows.dd_dim), m_(rows.count - rows.equalities), limits_(limits) {
    const std::size_t e = rows.equalities;
    // The first tableau, delta = 1: x_i = b_i - g_i . y for each row (b = 0 but for the
    // normalization row s . y = -1, whose slack is -1 - s . y).
    cols_ = 1 + n_;
    row_var_.push_back(kNone);  // the objective
    A_.assign(cols_, T(0));
    const auto add_row = [&](const T* g, T b, std::size_t var) {
      row_var_.push_back(var);
      A_.push_back(b);
      for (std::size_t t = 0; t < n_; ++t) {
        T v = g[t];
        Ops::negate(v);
        A_.push_back(v);
      }
    };
    std::vector<T> s(n_, T(0));
    for (std::size_t i = 0; i < m_; ++i) {
      const T* a = rows.data.data() + (e + i) * n_;
      add_row(a, T(0), i);
      for (std::size_t t = 0; t < n_; ++t) Ops::add(s[t], a[t]);
    }
    for (std::size_t l = 0; l < e; ++l) add_row(rows.data.data() + l * n_, T(0), m_ + n_ + l);
    add_row(s.data(), T(-1), m_ + n_ + e);
    col_var_.push_back(kNone);
    for (std::size_t t = 0; t < n_; ++t) col_var_.push_back(m_ + t);
    delta_ = T(1);
    linearities_ = e + 1;
  }

  /// The set-up (set_up, below) from the first tableau: false when P is empty.
  bool make_root() { return set_up(); }

  /// The cobasis, increasing.
  SearchBasis cobasis() const {
    SearchBasis c;
    c.reserve(cols_ - 1);
    for (std::size_t j = 1; j < cols_; ++j) c.push_back(static_cast<std::uint32_t>(col_var_[j]));
    std::sort(c.begin(), c.end());
    return c;
  }

  /// From this dictionary to the one of the basis with cobasis `target`: while a target
  /// cobasic variable v is basic (its row r), pivot it out for the cobasic variable of least
  /// index not in the target with A_rj != 0 (there is one when the target is a basis: else
  /// x_v would be a combination of the target's other cobasic variables). Each pivot adds
  /// one target variable to the cobasis and removes none of them.
  void move_to(const SearchBasis& target) {
    if (target.size() != cols_ - 1)
      throw std::invalid_argument("reverse search: a basis of " + std::to_string(target.size()) +
                                  " cobasic variables, not " + std::to_string(cols_ - 1));
    in_target_.assign(m_, 0);
    for (std::size_t q = 0; q < target.size(); ++q) {
      if (target[q] >= m_ || (q > 0 && target[q] <= target[q - 1]))
        throw std::invalid_argument(
            "reverse search: a basis's variables must be increasing "
            "slack indices below " +
            std::to_string(m_));
      in_target_[target[q]] = 1;
    }
    for (const std::uint32_t v : target) {
      const std::size_t r = row_of(v);
      if (r == kNone) continue;  // cobasic already
      std::size_t s = kNone;
      for (std::size_t j = 1; j < cols_; ++j)
        if (!in_target_[col_var_[j]] && Ops::sign(at(r, j)) != 0 &&
            (s == kNone || col_var_[j] < col_var_[s]))
          s = j;
      if (s == kNone) throw std::invalid_argument("reverse search: not a basis (singular)");
      pivot(r, s);
    }
    coordinate_rows_.clear();
  }

  /// The walk of the subtree under this basis (reverse_search.hpp), depth first; its rays
  /// appended to `out`, the children left by the budget to `frontier`. on_node() after
  /// each node visited (the stats' bases already counted). With `from` (SearchJob) this
  /// basis is not visited, and only its children whose entering variable is >= *from are.
  /// `split` (null: none) is polled every kSplitPoll steps; the parts given away are
  /// appended to `cuts` (null: not kept), and those in `cuts` on entry are skipped.
  template <class OnNode>
  void walk(const SubtreeBudget& budget, std::optional<std::uint32_t> from, SubtreeSplit* split,
            std::vector<WalkCut>* cuts, std::vector<T>& out, std::vector<SearchBasis>& frontier,
            ReverseSearchStats& st, OnNode&& on_node) {
    const std::size_t pivots_before = pivots_;
    std::size_t visited = 0;
    const auto visit = [&] {
      ++st.bases;
      ++visited;
      if (lexmin()) {
        if (out.size() / std::max<std::size_t>(n_, 1) >= limits_.max_rays)
          throw LimitError("conversion (reverse search) has more than " +
                           std::to_string(limits_.max_rays) + " " + limits_.what +
                           "; raise the limit (" + option_key("max_rays") + ") if memory allows");
        write_vertex(out);
      }
      if ((st.bases & 255u) == 0) check_time_limit("the conversion");
      on_node();
    };
    // The dictionaries of the path's last levels (lrs's cache): saved on the way down (a
    // copy into buffers reused), restored on the way back (a swap) instead of a pivot. Slot
    // depth % slots holds the last dictionary saved at that depth, which is the path's
    // ancestor there as long as the walk is deeper (only a descent from that depth writes
    // it); `depth` tags it, so a slot overwritten by a deeper level is not taken.
    const std::size_t entries = A_.size();
    const std::size_t slots =
        std::clamp<std::size_t>(kCacheEntries / std::max<std::size_t>(entries, 1), 1, 64);
    if (cache_.size() < slots) cache_.resize(slots);
    for (Saved& c : cache_) c.depth = kNone;
    std::size_t depth = 0;
    std::size_t last = kNone;  // the cobasic variable last tried at this basis (none yet)
    // Per depth of the path: the bound on its node's children (those entering a variable of
    // index below it are walked; kNone: all; lowered when the rest is given away) and the
    // pivot down from it (down_), by which the path's cobases are rebuilt (give_away).
    const std::size_t cuts_on_entry = cuts ? cuts->size() : 0;
    down_.clear();
    const auto enter = [&] {  // a node entered at `depth`: its bound
      if (bound_.size() <= depth) bound_.resize(depth + 1);
      bound_[depth] = kNone;
      if (cuts_on_entry == 0) return;
      SearchBasis here;
      for (std::size_t q = 0; q < cuts_on_entry; ++q) {
        const WalkCut& c = (*cuts)[q];
        if (c.depth != depth) continue;
        if (here.empty()) here = cobasis();
        if (c.job.basis == here) bound_[depth] = std::min<std::size_t>(bound_[depth], *c.job.from);
      }
    };
    if (from)
      last = *from == 0 ? kNone : *from - 1;
    else
      visit();
    enter();
    std::size_t steps = 0;
    for (;;) {
      if (split != nullptr && ++steps % SubtreeSplit::kSplitPoll == 0)
        while (split->wanted()) split->give(give_away(depth, last, slots, cuts));
      bool descended = false;
      for (std::size_t j = next_column(last); j != kNone; j = next_column(col_var_[j])) {
        if (col_var_[j] >= bound_[depth]) break;  // the rest given away
        const std::size_t r = child_row(j);
        if (r == kNone) continue;
        if ((budget.max_depth != 0 && depth >= budget.max_depth) ||
            (budget.max_bases != 0 && visited >= budget.max_bases)) {
          frontier.push_back(cobasis_after(r, j));
          continue;
        }
        Saved& c = cache_[depth % slots];
        c.A = A_;
        c.delta = delta_;
        c.row_var = row_var_;
        c.col_var = col_var_;
        c.depth = depth;
        c.entered = col_var_[j];
        if (down_.size() <= depth) down_.resize(depth + 1);
        down_[depth] = {col_var_[j], row_var_[r]};
        pivot(r, j);
        ++depth;
        last = kNone;
        visit();
        enter();
        descended = true;
        break;
      }
      if (descended) continue;
      if (depth == 0) break;
      if (Saved& c = cache_[(depth - 1) % slots]; c.depth == depth - 1) {
        A_.swap(c.A);
        std::swap(delta_, c.delta);
        row_var_.swap(c.row_var);
        col_var_.swap(c.col_var);
        c.depth = kNone;
        --depth;
        last = c.entered;
        continue;
      }
      // Back to the parent by the rule itself; the variable that leaves the basis there is
      // the one that entered it on the way down, and the search goes on after it.
      const std::size_t e = bland_column();
      const std::size_t r = e == kNone ? kNone : ratio_row(e);
      if (r == kNone) throw std::logic_error("reverse search: a basis has no parent");
      pivot(r, e);
      --depth;
      last = col_var_[e];
    }
    st.pivots += pivots_ - pivots_before;
  }

  // The part of the walk given away (SubtreeSplit::give): at the shallowest depth i of the
  // path (at `depth` now, `last` tried there) whose node has children not yet walked, the
  // children after the one the path went down by (after `last` at `depth`); the bound there
  // lowered so that the walk skips them. A node's dictionary is this one at `depth`, the
  // cache's above, or unknown (then its rest is given away unseen, perhaps empty).
  std::optional<SearchJob> give_away(std::size_t depth, std::size_t last, std::size_t slots,
                                     std::vector<WalkCut>* cuts) {
    for (std::size_t i = 0; i <= depth; ++i) {
      if (bound_[i] != kNone) continue;  // given away already
      const std::size_t after = i < depth ? down_[i].first : last;
      int any = -1;  // unknown
      if (i == depth) {
        any = has_child_after(after);
      } else if (Saved& c = cache_[i % slots]; c.depth == i) {
        A_.swap(c.A);
        std::swap(delta_, c.delta);
        row_var_.swap(c.row_var);
        col_var_.swap(c.col_var);
        any = has_child_after(after);
        A_.swap(c.A);
        std::swap(delta_, c.delta);
        row_var_.swap(c.row_var);
        col_var_.swap(c.col_var);
      }
      const auto first = static_cast<std::uint32_t>(after == kNone ? 0 : after + 1);
      bound_[i] = first;
      if (any == 0) continue;  // nothing left there
      // The node's cobasis: this one's, with the pivots below depth i undone.
      SearchBasis basis = cobasis();
      for (std::size_t t = depth; t-- > i;) {
        *std::find(basis.begin(), basis.end(), static_cast<std::uint32_t>(down_[t].second)) =
            static_cast<std::uint32_t>(down_[t].first);
      }
      std::sort(basis.begin(), basis.end());
      SearchJob job{std::move(basis), first};
      if (cuts) cuts->push_back(WalkCut{i, job});
      return job;
    }
    return std::nullopt;
  }

  // 1 when this basis has a child entering a variable of index above `after` (kNone: any).
  int has_child_after(std::size_t after) {
    for (std::size_t j = next_column(after); j != kNone; j = next_column(col_var_[j]))
      if (child_row(j) != kNone) return 1;
    return 0;
  }

  /// One run from the root (this dictionary), with the estimate's probes (reverse_search.hpp):
  /// the extreme rays, each once, primitive (unsorted).
  std::vector<T> run(ReverseSearchStats& st) {
    std::vector<T> out;
    std::vector<SearchBasis> frontier;
    // the estimate's probes start from a copy of the root (reverse_search.hpp)
    std::optional<Dictionary> root;
    if (limits_.estimate) root.emplace(*this);
    std::vector<double> probes;
    std::size_t probe_nodes = 0;
    Random random;
    // progress (budget.hpp): the bases visited, of an unknown number
    const ProgressStage progress("conversion (reverse search)");
    walk(SubtreeBudget{}, std::nullopt, nullptr, nullptr, out, frontier, st, [&] {
      if ((st.bases & 255u) == 0) progress.set_done(st.bases);
      if (root && probes.size() < kProbes &&
          (limits_.probe_at_once ||
           (st.bases >= kProbeStart && kProbeShare * probe_nodes <= st.bases))) {
        probes.push_back(root->probe(random, probe_nodes));
        ++st.probes;
        if (probes.size() == kProbes) stop_if_estimate_far_above(probes);
      }
    });
    return out;
  }

  std::size_t pivots() const { return pivots_; }

  /// The estimate's probes alone, `count` of them from the root (probe_estimates).
  std::vector<double> probes_only(std::size_t count) {
    if (!set_up()) return std::vector<double>(count, 0.0);
    std::vector<double> out;
    Random random;
    std::size_t nodes = 0;
    for (std::size_t i = 0; i < count; ++i) out.push_back(probe(random, nodes));
    return out;
  }

 private:
  T& at(std::size_t i, std::size_t j) { return A_[i * cols_ + j]; }
  const T& at(std::size_t i, std::size_t j) const { return A_[i * cols_ + j]; }
  std::size_t rows() const { return row_var_.size(); }
  bool slack_row(std::size_t i) const { return row_var_[i] < m_; }

  // Edmonds' fraction-free pivot: x_{row r} leaves the basis, x_{column s} enters.
  void pivot(std::size_t r, std::size_t s) {
    ++pivots_;
    T& p = pivot_value_;  // a member: no allocation per pivot in GMP either
    p = at(r, s);
    const bool same = p == delta_;
    const typename Ops::Divisor den = Ops::divisor(delta_);
    for (std::size_t i = 0; i < rows(); ++i) {
      if (i == r) continue;
      const T& c = at(i, s);  // column s is not written in this row
      const bool zero = Ops::sign(c) == 0;
      if (zero && same) continue;
      for (std::size_t j = 0; j < cols_; ++j)
        if (j != s) Ops::cross_div(at(i, j), p, c, at(r, j), den);
    }
    for (std::size_t j = 0; j < cols_; ++j)
      if (j != s) Ops::negate(at(r, j));
    at(r, s) = delta_;
    delta_ = p;
    if (Ops::sign(delta_) < 0) {
      for (T& x : A_) Ops::negate(x);
      Ops::negate(delta_);
    }
    std::swap(row_var_[r], col_var_[s]);
  }

  void delete_column(std::size_t s) {
    std::vector<T> b;
    b.reserve(rows() * (cols_ - 1));
    for (std::size_t i = 0; i < rows(); ++i)
      for (std::size_t j = 0; j < cols_; ++j)
        if (j != s) b.push_back(std::move(at(i, j)));
    A_ = std::move(b);
    --cols_;
    col_var_.erase(col_var_.begin() + static_cast<std::ptrdiff_t>(s));
  }

  void delete_row(std::size_t r) {
    A_.erase(A_.begin() + static_cast<std::ptrdiff_t>(r * cols_),
             A_.begin() + static_cast<std::ptrdiff_t>((r + 1) * cols_));
    row_var_.erase(row_var_.begin() + static_cast<std::ptrdiff_t>(r));
  }

  // The cobasis after the pivot (r, s), increasing.
  SearchBasis cobasis_after(std::size_t r, std::size_t s) const {
    SearchBasis c;
    c.reserve(cols_ - 1);
    for (std::size_t j = 1; j < cols_; ++j)
      c.push_back(static_cast<std::uint32_t>(j == s ? row_var_[r] : col_var_[j]));
    std::sort(c.begin(), c.end());
    return c;
  }

  std::size_t row_of(std::size_t var) const {
    for (std::size_t i = 1; i < rows(); ++i)
      if (row_var_[i] == var) return i;
    return kNone;
  }

  // The root: linearities out, coordinates in, a feasible basis, lexmin. False when P is
  // empty (the cone is {0}).
  bool set_up() {
    for (std::size_t l = 0; l < linearities_; ++l) {
      const std::size_t r = row_of(m_ + n_ + l);
      std::size_t s = kNone;
      for (std::size_t j = 1; j < cols_ && s == kNone; ++j)
        if (Ops::sign(at(r, j)) != 0) s = j;
      if (s == kNone) {
        if (Ops::sign(at(r, 0)) != 0) return false;  // 0 = -1: P is empty
        delete_row(r);                               // a dependent equality
        continue;
      }
      pivot(r, s);
      delete_column(s);
    }
    // The coordinates are free and P is bounded: each enters the basis for some slack.
    for (std::size_t j = 1; j < cols_; ++j) {
      std::size_t r = kNone;
      for (std::size_t i = 1; i < rows() && r == kNone; ++i)
        if (slack_row(i) && Ops::sign(at(i, j)) != 0) r = i;
      if (r == kNone) throw std::logic_error("reverse search: the cone is not pointed");
      pivot(r, j);
    }
    // Feasibility by the criss-cross rule with least indices (finite; Terlaky 1985).
    for (;;) {
      std::size_t r = kNone;
      for (std::size_t i = 1; i < rows(); ++i)
        if (slack_row(i) && Ops::sign(at(i, 0)) < 0 && (r == kNone || row_var_[i] < row_var_[r]))
          r = i;
      if (r == kNone) break;
      std::size_t s = kNone;
      for (std::size_t j = 1; j < cols_; ++j)
        if (Ops::sign(at(r, j)) > 0 && (s == kNone || col_var_[j] < col_var_[s])) s = j;
      if (s == kNone) return false;  // x_r < 0 on all of the affine hull: P is empty
      pivot(r, s);
      if ((pivots_ & 255u) == 0) check_time_limit("the conversion");
    }
    // Lexmin by degenerate pivots (each one lowers the basis in the lexicographic order).
    for (bool again = true; again;) {
      again = false;
      for (std::size_t i = 1; i < rows() && !again; ++i) {
        if (!slack_row(i) || Ops::sign(at(i, 0)) != 0) continue;
        for (std::size_t j = 1; j < cols_; ++j)
          if (col_var_[j] < row_var_[i] && Ops::sign(at(i, j)) != 0) {
            pivot(i, j);
            again = true;
            break;
          }
      }
    }
    // The objective: maximize -(the sum of the root's cobasic slacks).
    at(0, 0) = T(0);
    for (std::size_t j = 1; j < cols_; ++j) {
      at(0, j) = delta_;
      Ops::negate(at(0, j));
    }
    where_.assign(m_ + n_, kNone);
    return true;
  }

  // The column of the cobasic variable with the least index above `after` (kNone: the
  // first), or kNone.
  std::size_t next_column(std::size_t after) const {
    std::size_t best = kNone;
    for (std::size_t j = 1; j < cols_; ++j) {
      const std::size_t v = col_var_[j];
      if ((after == kNone || v > after) && (best == kNone || v < col_var_[best])) best = j;
    }
    return best;
  }

  // Bland's rule: the improving column of least index, or kNone at the optimum.
  std::size_t bland_column() const {
    std::size_t best = kNone;
    for (std::size_t j = 1; j < cols_; ++j)
      if (Ops::sign(at(0, j)) > 0 && (best == kNone || col_var_[j] < col_var_[best])) best = j;
    return best;
  }

  // The lexicographic minimum ratio test for column s: among the slack rows that decrease
  // as x_s grows (A_is < 0), the least (A_i0, perturbation) / -A_is, where the
  // perturbation of basic slack i is +1 at its own index and -A_ik at each cobasic k (all
  // over delta). Unique, because each row's own index separates it.
  std::size_t ratio_row(std::size_t s) {
    ties_.clear();
    for (std::size_t i = 1; i < rows(); ++i) {
      if (!slack_row(i) || Ops::sign(at(i, s)) >= 0) continue;
      if (ties_.empty()) {
        ties_.push_back(i);
        continue;
      }
      // A_i0 / -A_is against A_b0 / -A_bs: less when A_i0 A_bs - A_b0 A_is > 0
      const std::size_t b = ties_.front();
      const int c = Ops::cross_sign(at(i, 0), at(b, s), at(b, 0), at(i, s));
      if (c > 0) ties_.clear();
      if (c >= 0) ties_.push_back(i);
    }
    if (ties_.size() <= 1) return ties_.empty() ? kNone : ties_.front();
    // Ties (a degenerate step): the perturbation's coordinates in index order.
    for (std::size_t i = 1; i < rows(); ++i)
      if (slack_row(i)) where_[row_var_[i]] = i;
    for (std::size_t j = 1; j < cols_; ++j) where_[col_var_[j]] = kNone - j;
    for (std::size_t k = 0; k < m_ && ties_.size() > 1; ++k) {
      const std::size_t w = where_[k];
      if (w < rows()) {  // basic: +1 (over -A_ws > 0) for row w alone, 0 for the others
        const auto it = std::find(ties_.begin(), ties_.end(), w);
        if (it != ties_.end()) ties_.erase(it);
        continue;
      }
      const std::size_t j = kNone - w;  // cobasic: A_ij / A_is for each row i
      kept_.clear();
      kept_.push_back(ties_.front());
      for (std::size_t q = 1; q < ties_.size(); ++q) {
        const std::size_t i = ties_[q], b = kept_.front();
        // A_ij / A_is < A_bj / A_bs  <=>  A_ij A_bs - A_bj A_is < 0 (A_is A_bs > 0)
        const int c = Ops::cross_sign(at(i, j), at(b, s), at(b, j), at(i, s));
        if (c < 0) kept_.clear();
        if (c <= 0) kept_.push_back(i);
      }
      ties_.swap(kept_);
    }
    return ties_.front();
  }

  // The row r such that pivoting (r, s) gives a child: a basis whose parent by Bland's
  // rule is this one. kNone if there is none.
  std::size_t child_row(std::size_t s) {
    if (Ops::sign(at(0, s)) >= 0) return kNone;  // x_s must not improve here
    const std::size_t r = ratio_row(s);
    if (r == kNone) return kNone;
    // After the pivot x_r (now cobasic) improves; the rule picks it only if no cobasic
    // column of smaller index improves too: c'_j = (A_0j A_rs - A_0s A_rj) / (delta A_rs),
    // positive when A_0j A_rs - A_0s A_rj < 0 (A_rs < 0).
    for (std::size_t j = 1; j < cols_; ++j)
      if (j != s && col_var_[j] < row_var_[r] &&
          Ops::cross_sign(at(0, j), at(r, s), at(0, s), at(r, j)) < 0)
        return kNone;
    return r;
  }

  // The vertex's lexmin basis: no degenerate slack row with a nonzero entry in a column of
  // smaller index.
  bool lexmin() const {
    for (std::size_t i = 1; i < rows(); ++i) {
      if (!slack_row(i) || Ops::sign(at(i, 0)) != 0) continue;
      for (std::size_t j = 1; j < cols_; ++j)
        if (col_var_[j] < row_var_[i] && Ops::sign(at(i, j)) != 0) return false;
    }
    return true;
  }

  // The vertex y = A_0 / delta of the coordinates' rows: its numerators, made primitive.
  void write_vertex(std::vector<T>& out) {
    if (coordinate_rows_.empty())
      for (std::size_t t = 0; t < n_; ++t) coordinate_rows_.push_back(row_of(m_ + t));
    const std::size_t at0 = out.size();
    for (std::size_t t = 0; t < n_; ++t) out.push_back(at(coordinate_rows_[t], 0));
    Arith<T>{}.normalize(out.data() + at0, n_);
  }

  // One probe of the estimate from this basis (the root), on a copy: a random path down the
  // tree, X = the sum over its nodes that output a ray of the product of their ancestors'
  // numbers of children (reverse_search.hpp). `nodes` counts the path's nodes.
  double probe(Random& random, std::size_t& nodes) const {
    Dictionary d(*this);
    double weight = 1, x = 0;
    std::vector<std::pair<std::size_t, std::size_t>> children;
    for (;;) {
      if ((++nodes & 255u) == 0) check_time_limit("the conversion");
      if (d.lexmin()) x += weight;
      children.clear();
      for (std::size_t j = 1; j < d.cols_; ++j)
        if (const std::size_t r = d.child_row(j); r != kNone) children.emplace_back(r, j);
      if (children.empty()) return x;
      const auto [r, j] = children[random.below(children.size())];
      weight *= static_cast<double>(children.size());
      d.pivot(r, j);
    }
  }

  static double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return (v[(v.size() - 1) / 2] + v[v.size() / 2]) / 2;
  }

  // After the k probes: LimitError when h of them reach M times the limit.
  void stop_if_estimate_far_above(const std::vector<double>& probes) const {
    const double far = kMargin * static_cast<double>(limits_.max_rays);
    const auto high = static_cast<std::size_t>(
        std::count_if(probes.begin(), probes.end(), [far](double x) { return x >= far; }));
    if (high < kProbesHigh) return;
    throw LimitError("conversion stopped early: by an estimate the answer has far more than " +
                     std::to_string(limits_.max_rays) + " " + limits_.what + " (" +
                     std::to_string(kProbes) +
                     " random probes of the reverse-search tree, Knuth's estimate as in lrs: "
                     "median " +
                     about(median(probes)) + ", " + std::to_string(high) +
                     " of them at 100 times the limit or more, which an answer within the limit "
                     "gives with probability below 2e-15); raise the limit (" +
                     option_key("max_rays") +
                     ") if "
                     "memory allows");
  }

  std::size_t n_, m_;
  ReverseSearchLimits limits_;

  std::size_t cols_ = 0, linearities_ = 0, pivots_ = 0;
  std::vector<T> A_;
  T delta_;
  std::vector<std::size_t> row_var_, col_var_;
  std::vector<std::size_t> where_, ties_, kept_, coordinate_rows_;
  std::vector<char> in_target_;
  T pivot_value_;
  // the walk's cache of the path's dictionaries (walk)
  struct Saved {
    std::vector<T> A;
    T delta;
    std::vector<std::size_t> row_var, col_var;
    std::size_t depth = kNone, entered = kNone;
  };
  std::vector<Saved> cache_;
  // the walk's path: each depth's bound on its children and the pivot down (entered, left)
  std::vector<std::size_t> bound_;
  std::vector<std::pair<std::size_t, std::size_t>> down_;
};

// The pieces' rays as bytes (SubtreePiece::rays): each number in base 16, a space after
// each, a newline after each ray. The same bytes from every arithmetic.
template <class T>
std::string encode_rays(const std::vector<T>& rays, std::size_t n) {
  std::string out;
  std::vector<char> buf;
  mpz_class x;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    if constexpr (std::is_same_v<T, mpz_class>)
      x = rays[i];
    else
      x = Arith<T>::to_integer(rays[i]);
    buf.resize(mpz_sizeinbase(x.get_mpz_t(), 16) + 2);
    out += mpz_get_str(buf.data(), 16, x.get_mpz_t());
    out += (i + 1) % n == 0 ? '\n' : ' ';
  }
  return out;
}

void decode_rays(const std::string& bytes, std::vector<mpz_class>& out) {
  std::string token;
  for (const char c : bytes) {
    if (c != ' ' && c != '\n') {
      token += c;
      continue;
    }
    mpz_class& x = out.emplace_back();
    if (token.empty() || mpz_set_str(x.get_mpz_t(), token.c_str(), 16) != 0)
      throw std::invalid_argument("reverse search: a piece's rays are not as encode_rays writes");
    token.clear();
  }
  if (!token.empty())
    throw std::invalid_argument("reverse search: a piece's rays end in the middle of a number");
}

// The next wider arithmetic (GMP's own for GMP, never used).
template <class T>
struct NextTier {
  using type = typename Wider<T>::type;
};
template <>
struct NextTier<mpz_class> {
  using type = mpz_class;
};

// The conversion's tree for a SubtreeDriver: explored in T, and a piece that overflows T
// again in the next wider integers (kept for the pieces after).
template <class T>
class TreeSearch final : public SubtreeSearch {
 public:
  TreeSearch(const Rows<T>& rows, const ReverseSearchLimits& limits)
      : rows_(rows), limits_(limits), tree_(rows, limits) {}
  TreeSearch(const TreeSearch& o) : rows_(o.rows_), limits_(o.limits_), tree_(o.tree_) {
    if (o.wider_) wider_ = std::make_unique<TreeSearch<Wide>>(*o.wider_);
  }

  bool empty() const { return tree_.empty(); }
  SearchBasis root() const override { return tree_.root(); }

  SubtreePiece explore(const SearchJob& job, const SubtreeBudget& budget,
                       SubtreeSplit* split) override {
    std::vector<WalkCut> cuts;
    return explore(job, budget, split, cuts);
  }

  // `cuts`: the parts given away by the walks of this piece so far (in narrower integers).
  SubtreePiece explore(const SearchJob& job, const SubtreeBudget& budget, SubtreeSplit* split,
                       std::vector<WalkCut>& cuts) {
    if (wider_) return wider_->explore(job, budget, split, cuts);
    try {
      SubtreeRays<T> r = tree_.explore(job, budget, split, &cuts);
      SubtreePiece p;
      p.rays = encode_rays(r.rays, rows_.dd_dim);
      p.frontier = std::move(r.frontier);
      p.bases = r.stats.bases;
      p.pivots = r.stats.pivots;
      p.arithmetic = arithmetic_name<T>();
      return p;
    } catch (const Overflow&) {
      if constexpr (std::is_same_v<T, mpz_class>) {
        throw;  // not thrown by GMP arithmetic
      } else {
        wider_ = std::make_unique<TreeSearch<Wide>>(widened_rows<Wide>(rows_), limits_);
        return wider_->explore(job, budget, split, cuts);
      }
    }
  }

  std::unique_ptr<SubtreeSearch> clone() const override {
    return std::make_unique<TreeSearch>(*this);
  }

 private:
  using Wide = typename NextTier<T>::type;
  Rows<T> rows_;
  ReverseSearchLimits limits_;
  ReverseSearchTree<T> tree_;
  std::unique_ptr<TreeSearch<Wide>> wider_;
};

}  // namespace

template <class T>
struct ReverseSearchTree<T>::Impl {
  Impl(const Rows<T>& rows, const ReverseSearchLimits& limits) : root(rows, limits), work(root) {}
  Dictionary<T> root, work;
  SearchBasis root_basis;
  bool empty = true;
  std::size_t setup_pivots = 0;
};

template <class T>
ReverseSearchTree<T>::ReverseSearchTree(const Rows<T>& rows, const ReverseSearchLimits& limits)
    : impl_(std::make_unique<Impl>(rows, limits)) {
  if (rows.dd_dim == 0 || !impl_->root.make_root()) return;
  impl_->empty = false;
  impl_->root_basis = impl_->root.cobasis();
  impl_->setup_pivots = impl_->root.pivots();
}

template <class T>
ReverseSearchTree<T>::ReverseSearchTree(const ReverseSearchTree& other)
    : impl_(std::make_unique<Impl>(*other.impl_)) {}

template <class T>
ReverseSearchTree<T>::~ReverseSearchTree() = default;

template <class T>
bool ReverseSearchTree<T>::empty() const {
  return impl_->empty;
}

template <class T>
const SearchBasis& ReverseSearchTree<T>::root() const {
  if (impl_->empty) throw std::logic_error("reverse search: the tree is empty (the cone is {0})");
  return impl_->root_basis;
}

template <class T>
SubtreeRays<T> ReverseSearchTree<T>::explore(const SearchBasis& start,
                                             const SubtreeBudget& budget) {
  return explore(SearchJob{start, std::nullopt}, budget, nullptr);
}

template <class T>
SubtreeRays<T> ReverseSearchTree<T>::explore(const SearchJob& job, const SubtreeBudget& budget,
                                             SubtreeSplit* split, std::vector<WalkCut>* cuts) {
  SubtreeRays<T> out;
  if (impl_->empty) throw std::logic_error("reverse search: the tree is empty (the cone is {0})");
  Dictionary<T>& d = impl_->work;
  d = impl_->root;  // the buffers reused
  const std::size_t before = d.pivots();
  d.move_to(job.basis);
  out.stats.pivots += d.pivots() - before;
  d.walk(budget, job.from, split, cuts, out.rays, out.frontier, out.stats, [] {});
  return out;
}

template <class T>
DDResult<T> merge_pieces(std::size_t n, const std::vector<const std::vector<T>*>& pieces) {
  DDResult<T> out;
  out.dim = n;
  if (n == 0) return out;
  // Each vertex is output at its lexmin basis, which is unique (Avis 2000); sorting the
  // rays and dropping repeats costs little and makes the order canonical.
  std::vector<const T*> idx;
  for (const std::vector<T>* p : pieces)
    for (std::size_t i = 0; i + n <= p->size(); i += n) idx.push_back(p->data() + i);
  const auto less = [n](const T* a, const T* b) {
    return std::lexicographical_compare(a, a + n, b, b + n);
  };
  std::sort(idx.begin(), idx.end(), less);
  out.rays.reserve(idx.size() * n);
  for (std::size_t q = 0; q < idx.size(); ++q) {
    if (q > 0 && !less(idx[q - 1], idx[q])) continue;
    out.rays.insert(out.rays.end(), idx[q], idx[q] + n);
  }
  out.peak_rays = out.ray_count();
  return out;
}

namespace {

// Threads over subtrees (ReverseSearchLimits::threads): rounds of pieces of at most
// kThreadPiece bases, the first the root's, each next one the frontier of the one before
// in the order found; each worker explores its items on its own copy of the tree.
template <class T>
DDResult<T> reverse_search_in_threads(const Rows<T>& rows, const ReverseSearchLimits& limits,
                                      ReverseSearchStats& st) {
  const ReverseSearchTree<T> tree(rows, limits);
  if (tree.empty()) return merge_pieces<T>(rows.dd_dim, {});
  std::vector<std::unique_ptr<ReverseSearchTree<T>>> trees(
      workers(std::numeric_limits<std::size_t>::max(), limits.threads));
  std::vector<SearchBasis> work{tree.root()};
  std::vector<std::vector<T>> found;
  std::vector<SubtreeRays<T>> out;
  const ProgressStage progress("conversion (reverse search)");
  while (!work.empty()) {
    out.assign(work.size(), SubtreeRays<T>{});
    parallel_for(work.size(), limits.threads, [&](std::size_t i, std::size_t w) {
      if (!trees[w]) trees[w] = std::make_unique<ReverseSearchTree<T>>(tree);
      out[i] = trees[w]->explore(work[i], SubtreeBudget{kThreadPiece, 0});
    });
    std::vector<SearchBasis> next;
    for (SubtreeRays<T>& o : out) {
      st.bases += o.stats.bases;
      st.pivots += o.stats.pivots;
      if (!o.rays.empty()) found.push_back(std::move(o.rays));
      for (SearchBasis& f : o.frontier) next.push_back(std::move(f));
    }
    work = std::move(next);
    progress.set_done(st.bases);
    std::size_t rays = 0;
    for (const std::vector<T>& f : found) rays += f.size() / rows.dd_dim;
    if (rays > limits.max_rays)
      throw LimitError("conversion (reverse search) has more than " +
                       std::to_string(limits.max_rays) + " " + limits.what + "; raise the limit (" +
                       option_key("max_rays") + ") if memory allows");
  }
  std::vector<const std::vector<T>*> refs;
  refs.reserve(found.size());
  for (const std::vector<T>& f : found) refs.push_back(&f);
  return merge_pieces<T>(rows.dd_dim, refs);
}

}  // namespace

template <class T>
DDResult<T> reverse_search(const Rows<T>& rows, const ReverseSearchLimits& limits,
                           ReverseSearchStats* stats) {
  ReverseSearchStats local;
  ReverseSearchStats& st = stats ? *stats : local;
  if (rows.dd_dim == 0) return merge_pieces<T>(0, {});
  if (limits.threads != 1 && !limits.estimate && workers(2, limits.threads) > 1)
    return reverse_search_in_threads(rows, limits, st);
  Dictionary<T> dict(rows, limits);
  if (!dict.make_root()) return merge_pieces<T>(rows.dd_dim, {});
  const std::size_t setup = dict.pivots();
  const std::vector<T> rays = dict.run(st);
  st.pivots += setup;
  return merge_pieces<T>(rows.dd_dim, {&rays});
}

template <class T>
SpanForm reverse_search_in_pieces(std::size_t dim, const Rows<T>& rows,
                                  const ReverseSearchLimits& limits, ConversionStats& st) {
  if (limits.driver == nullptr) throw std::logic_error("reverse search in pieces: no driver");
  TreeSearch<T> search(rows, limits);
  std::vector<mpz_class> rays;
  st.reverse_search = true;
  st.bases = 0;
  st.arithmetic = arithmetic_name<T>();
  if (!search.empty()) {
    const std::vector<SubtreePiece> pieces = limits.driver->run(search);
    for (const SubtreePiece& p : pieces) {
      decode_rays(p.rays, rays);
      st.bases += p.bases;
      st.arithmetic = std::max(st.arithmetic, p.arithmetic);
    }
  }
  const std::size_t n = rows.dd_dim;
  DDResult<mpz_class> r = merge_pieces<mpz_class>(n, {&rays});
  if (r.ray_count() > limits.max_rays)
    throw LimitError("conversion (reverse search) has more than " +
                     std::to_string(limits.max_rays) + " " + limits.what + "; raise the limit (" +
                     option_key("max_rays") + ") if memory allows");
  st.double_description_dim = n;
  st.max_intermediate_rays = r.ray_count();
  return canonical<mpz_class>(dim, r, widened_rows<mpz_class>(rows));
}

template <class T>
std::vector<double> probe_estimates(const Rows<T>& rows, std::size_t count) {
  if (rows.dd_dim == 0) return std::vector<double>(count, 0.0);
  Dictionary<T> dict(rows, ReverseSearchLimits{});
  return dict.probes_only(count);
}

template DDResult<std::int64_t> reverse_search(const Rows<std::int64_t>&,
                                               const ReverseSearchLimits&, ReverseSearchStats*);
template DDResult<Int128> reverse_search(const Rows<Int128>&, const ReverseSearchLimits&,
                                         ReverseSearchStats*);
template DDResult<mpz_class> reverse_search(const Rows<mpz_class>&, const ReverseSearchLimits&,
                                            ReverseSearchStats*);

template class ReverseSearchTree<std::int64_t>;
template class ReverseSearchTree<Int128>;
template class ReverseSearchTree<mpz_class>;
template DDResult<std::int64_t> merge_pieces(std::size_t,
                                             const std::vector<const std::vector<std::int64_t>*>&);
template DDResult<Int128> merge_pieces(std::size_t, const std::vector<const std::vector<Int128>*>&);
template DDResult<mpz_class> merge_pieces(std::size_t,
                                          const std::vector<const std::vector<mpz_class>*>&);
template SpanForm reverse_search_in_pieces(std::size_t, const Rows<std::int64_t>&,
                                           const ReverseSearchLimits&, ConversionStats&);
template SpanForm reverse_search_in_pieces(std::size_t, const Rows<Int128>&,
                                           const ReverseSearchLimits&, ConversionStats&);
template SpanForm reverse_search_in_pieces(std::size_t, const Rows<mpz_class>&,
                                           const ReverseSearchLimits&, ConversionStats&);

template std::vector<double> probe_estimates(const Rows<std::int64_t>&, std::size_t);
template std::vector<double> probe_estimates(const Rows<mpz_class>&, std::size_t);

}  // namespace polycone::detail
