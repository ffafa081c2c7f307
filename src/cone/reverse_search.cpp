// Reverse search for the extreme rays of a pointed cone (see reverse_search.hpp).
#include "reverse_search.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"

namespace polycone::detail {
namespace {

// The two operations of fraction-free pivoting, per arithmetic:
//   x = (x * p - c * d) / den, exactly (den divides it), and sign(a * b - c * d).
template <class T>
struct PivotOps;

// Machine integers: the products in W (int128 for both widths), every step checked.
template <class T, class W>
struct CheckedPivotOps {
  static W diff(T a, T b, T c, T d) {
    W ab, cd, x;
    if (__builtin_mul_overflow(static_cast<W>(a), static_cast<W>(b), &ab) ||
        __builtin_mul_overflow(static_cast<W>(c), static_cast<W>(d), &cd) ||
        __builtin_sub_overflow(ab, cd, &x))
      throw Overflow{};
    return x;
  }
  static void cross_div(T& x, T p, T c, T d, T den) {
    const W v = diff(x, p, c, d);
    const W q = v / den;
    if (q * den != v) throw std::logic_error("reverse search: a pivot's division is not exact");
    if (q != static_cast<W>(static_cast<T>(q))) throw Overflow{};  // does not fit in T
    x = static_cast<T>(q);
  }
  static int cross_sign(T a, T b, T c, T d) {
    const W v = diff(a, b, c, d);
    return (v > 0) - (v < 0);
  }
  static void negate(T& x) {
    if (__builtin_sub_overflow(T(0), x, &x)) throw Overflow{};
  }
  static int sign(T x) { return (x > 0) - (x < 0); }
  static void add(T& x, T a) {
    if (__builtin_add_overflow(x, a, &x)) throw Overflow{};
  }
};

template <>
struct PivotOps<std::int64_t> : CheckedPivotOps<std::int64_t, Int128> {};
template <>
struct PivotOps<Int128> : CheckedPivotOps<Int128, Int128> {};

template <>
struct PivotOps<mpz_class> {
  using T = mpz_class;
  static void cross_div(T& x, const T& p, const T& c, const T& d, const T& den) {
    mpz_mul(x.get_mpz_t(), x.get_mpz_t(), p.get_mpz_t());
    if (sgn(c) != 0) mpz_submul(x.get_mpz_t(), c.get_mpz_t(), d.get_mpz_t());
    mpz_divexact(x.get_mpz_t(), x.get_mpz_t(), den.get_mpz_t());
  }
  static int cross_sign(const T& a, const T& b, const T& c, const T& d) {
    thread_local T ab, cd;
    mpz_mul(ab.get_mpz_t(), a.get_mpz_t(), b.get_mpz_t());
    mpz_mul(cd.get_mpz_t(), c.get_mpz_t(), d.get_mpz_t());
    const int cmp = mpz_cmp(ab.get_mpz_t(), cd.get_mpz_t());
    return (cmp > 0) - (cmp < 0);
  }
  static void negate(T& x) { mpz_neg(x.get_mpz_t(), x.get_mpz_t()); }
  static int sign(const T& x) { return sgn(x); }
  static void add(T& x, const T& a) { x += a; }
};

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

// The estimate's constants (reverse_search.hpp, ReverseSearchLimits): k probes, a stop when
// h of them reach M times the limit (P <= C(20, 10) 100^-10 < 1.9e-15 for an answer within
// it), the bases visited before the first probe, and the probes' share of the work (their
// nodes at most 1/16 of the bases visited when each starts).
constexpr std::size_t kProbes = 20, kProbesHigh = 10, kProbeStart = 1024, kProbeShare = 16;
constexpr double kMargin = 100;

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

  /// The extreme rays, each once, primitive (unsorted).
  std::vector<T> run(ReverseSearchStats& st) {
    std::vector<T> out;
    if (!set_up()) return out;
    // the estimate's probes start from a copy of the root (reverse_search.hpp)
    std::optional<Dictionary> root;
    if (limits_.estimate) root.emplace(*this);
    std::vector<double> probes;
    std::size_t probe_nodes = 0;
    Random random;
    // progress (budget.hpp): the bases visited, of an unknown number
    const ProgressStage progress("conversion (reverse search)");
    const auto emit = [&] {
      ++st.bases;
      if (lexmin()) {
        if (out.size() / std::max<std::size_t>(n_, 1) >= limits_.max_rays)
          throw LimitError("conversion (reverse search) has more than " +
                           std::to_string(limits_.max_rays) + " " + limits_.what +
                           "; raise the limit (" + option_key("max_rays") + ") if memory allows");
        write_vertex(out);
      }
      if ((st.bases & 255u) == 0) {
        check_time_limit("the conversion");
        progress.set_done(st.bases);
      }
      if (root && probes.size() < kProbes &&
          (limits_.probe_at_once ||
           (st.bases >= kProbeStart && kProbeShare * probe_nodes <= st.bases))) {
        probes.push_back(root->probe(random, probe_nodes));
        ++st.probes;
        if (probes.size() == kProbes) stop_if_estimate_far_above(probes);
      }
    };
    emit();
    std::size_t depth = 0;
    std::size_t last = kNone;  // the cobasic variable last tried at this basis (none yet)
    for (;;) {
      bool descended = false;
      for (std::size_t j = next_column(last); j != kNone; j = next_column(col_var_[j])) {
        const std::size_t r = child_row(j);
        if (r == kNone) continue;
        pivot(r, j);
        ++depth;
        last = kNone;
        emit();
        descended = true;
        break;
      }
      if (descended) continue;
      if (depth == 0) break;
      // Back to the parent by the rule itself; the variable that leaves the basis there is
      // the one that entered it on the way down, and the search goes on after it.
      const std::size_t e = bland_column();
      const std::size_t r = e == kNone ? kNone : ratio_row(e);
      if (r == kNone) throw std::logic_error("reverse search: a basis has no parent");
      pivot(r, e);
      --depth;
      last = col_var_[e];
    }
    st.pivots += pivots_;
    return out;
  }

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
    const T p = at(r, s);
    const bool same = p == delta_;
    for (std::size_t i = 0; i < rows(); ++i) {
      if (i == r) continue;
      const T& c = at(i, s);  // column s is not written in this row
      const bool zero = Ops::sign(c) == 0;
      if (zero && same) continue;
      for (std::size_t j = 0; j < cols_; ++j)
        if (j != s) Ops::cross_div(at(i, j), p, c, at(r, j), delta_);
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
};

}  // namespace

template <class T>
DDResult<T> reverse_search(const Rows<T>& rows, const ReverseSearchLimits& limits,
                           ReverseSearchStats* stats) {
  ReverseSearchStats local;
  ReverseSearchStats& st = stats ? *stats : local;
  DDResult<T> out;
  out.dim = rows.dd_dim;
  if (rows.dd_dim == 0) return out;
  Dictionary<T> dict(rows, limits);
  out.rays = dict.run(st);
  // Each vertex is output at its lexmin basis, which is unique (Avis 2000); sorting the
  // rays and dropping repeats costs little and makes the order canonical.
  const std::size_t n = rows.dd_dim, k = out.rays.size() / n;
  std::vector<std::size_t> idx(k);
  for (std::size_t i = 0; i < k; ++i) idx[i] = i;
  const auto less = [&](std::size_t a, std::size_t b) {
    return std::lexicographical_compare(out.rays.begin() + a * n, out.rays.begin() + (a + 1) * n,
                                        out.rays.begin() + b * n, out.rays.begin() + (b + 1) * n);
  };
  std::sort(idx.begin(), idx.end(), less);
  std::vector<T> sorted;
  sorted.reserve(out.rays.size());
  for (std::size_t q = 0; q < k; ++q) {
    if (q > 0 && !less(idx[q - 1], idx[q])) continue;
    for (std::size_t t = 0; t < n; ++t) sorted.push_back(out.rays[idx[q] * n + t]);
  }
  out.rays = std::move(sorted);
  out.peak_rays = out.ray_count();
  return out;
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

template std::vector<double> probe_estimates(const Rows<std::int64_t>&, std::size_t);
template std::vector<double> probe_estimates(const Rows<mpz_class>&, std::size_t);

}  // namespace polycone::detail
