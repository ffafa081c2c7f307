#include "preprocess.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "arithmetic.hpp"
#include "polycone/linalg/elimination.hpp"

namespace polycone::detail {
namespace {

// the time limit's message: these LPs are part of the conversion
constexpr const char* kTask = "the conversion";

bool certified_zero_cone(const RowsRef& f, const lp::ConeMembership& cone) {
  const std::size_t d = f.dim;
  if (d == 0) return true;
  Vector target(d, Integer(0));
  for (const auto& a : f.inequalities)
    for (std::size_t j = 0; j < d; ++j) target[j] -= a[j];
  bool spans = false;
  if (!cone.certify_member(target, &spans)) return false;
  if (spans) return true;
  Matrix all = f.inequalities;
  all.insert(all.end(), f.equalities.begin(), f.equalities.end());
  return rank(std::move(all), d) == d;
}

}  // namespace

// Float screens in front of the LPs: each looks, in O(m d), for the direction that would
// make an LP's answer "no", and where it finds one the LP is not asked. They prove nothing
// and need not: a skipped LP could only have proved (the cone {0}, a row redundant), and
// what is not proved is left to the double description, so no answer changes; only which
// LPs run does. With equalities they find nothing (their directions would have to lie in
// the equalities' null space), and every LP runs as before.
//
// The rows a_j (each scaled to max-abs 1) and a center g with a_j . g > 0 on every row,
// found from g = the rows' sum by a few rounds of the perceptron (each adds the rows not
// yet strictly positive on g): then x = -g has a_j . x < 0 on every row, so the cone is more
// than {0}. Row i is irredundant when some x has a_i . x > 0 >= a_j . x for every other row
// j (no nonnegative combination of the others is a_i); the screen tries x = a_i - mu g over
// all mu at once: each row bounds mu on one side, and an open interval left means a witness.
// The LP steps' sample spent 16 LPs on cones whose rows are all facets (prodsimp_10x10.ext:
// 61% of its conversion), where this witness exists for every row.
class FloatScreen {
 public:
  explicit FloatScreen(const lp::ConeMembership& cone)
      : rows_(cone.scaled_generators()),
        m_(cone.line_count() == 0 ? rows_.size() / std::max<std::size_t>(cone.dim(), 1) : 0),
        d_(cone.dim()),
        g_(d_, 0.0),
        ag_(m_, 0.0) {
    for (std::size_t j = 0; j < m_; ++j)
      for (std::size_t k = 0; k < d_; ++k) g_[k] += rows_[j * d_ + k];
    for (int round = 0; round < kRounds && m_ > 0; ++round) {
      double size = 0;
      for (double x : g_) size += std::fabs(x);
      tolerance_ = 1e-9 * std::max(size, 1.0);
      std::vector<double> step(d_, 0.0);
      bool all = true;
      for (std::size_t j = 0; j < m_; ++j) {
        ag_[j] = dot(j, g_.data());
        if (ag_[j] > tolerance_) continue;
        all = false;
        for (std::size_t k = 0; k < d_; ++k) step[k] += rows_[j * d_ + k];
      }
      if (all) {
        centered_ = true;
        break;
      }
      for (std::size_t k = 0; k < d_; ++k) g_[k] += step[k];
    }
  }

  // -g is strictly inside every row: the cone is not {0} (in doubles).
  bool interior_found() const { return centered_; }

  // Row i has the witness x = a_i - mu g against the other active rows (in doubles).
  bool looks_irredundant(std::size_t i, const lp::ConeMembership& cone) const {
    if (!centered_) return false;
    const double* ai = rows_.data() + i * d_;
    const double inf = std::numeric_limits<double>::infinity();
    double lo = -inf, hi = inf;
    // a_i . x = a_i . a_i - mu a_i . g > 0
    const double aii = dot(i, ai);
    if (!bound_mu(aii, ag_[i], false, lo, hi)) return false;
    for (std::size_t j = 0; j < m_; ++j) {
      if (j == i || !cone.active(j)) continue;
      // a_j . x = a_j . a_i - mu a_j . g <= 0
      if (!bound_mu(dot(j, ai), ag_[j], true, lo, hi)) return false;
    }
    return lo + 1e-9 * std::max({1.0, std::fabs(lo), std::fabs(hi)}) < hi;
  }

 private:
  double dot(std::size_t j, const double* x) const {
    return Arith<double>{}.dot(rows_.data() + j * d_, x, d_);
  }
  // Narrows [lo, hi] to the mu with c - mu b <= 0 (at_most_zero) or c - mu b > 0; false
  // where no mu is left for sure (b about 0 and c of the wrong sign).
  bool bound_mu(double c, double b, bool at_most_zero, double& lo, double& hi) const {
    if (std::fabs(b) <= tolerance_) return at_most_zero ? c < -tolerance_ : c > tolerance_;
    const double r = c / b;  // c - mu b changes sign at mu = r
    // c - mu b <= 0: mu >= r for b > 0, mu <= r for b < 0; > 0 the other way round
    if ((b > 0) == at_most_zero)
      lo = std::max(lo, r);
    else
      hi = std::min(hi, r);
    return lo < hi;
  }

  const std::vector<double>& rows_;
  std::size_t m_, d_;
  static constexpr int kRounds = 8;  // of the perceptron (each O(m d))
  std::vector<double> g_, ag_;       // g, and a_j . g
  double tolerance_ = 0;
  bool centered_ = false;  // a_j . g > 0 on every row
};

namespace {

// A sample of 8 rows, evenly spaced, of which at least 2 look redundant (an estimate
// only: what is dropped is proved). On cones whose rows are all facets (cyclic_d6_n020:
// 800 rows in R^7) the sample costs about 1% of the conversion, where testing every row
// would cost 30%. A row the screen shows irredundant costs no LP, and the count stops as
// soon as it is decided. (16 rows and 4 until bench/RESULTS.md section 29: on cones of few
// rows the sample's LPs were most of the conversion, cyclic_d6_n010.ine 96 -> 68 us with 8;
// 1.02 over the 251 inputs, no decision changed on them.)
bool sample_looks_redundant(const RowsRef& f, lp::ConeMembership& cone, const FloatScreen& screen,
                            std::size_t& spared) {
  constexpr std::size_t kSample = 8, kEnough = 2;
  const std::size_t m = f.inequalities.size();
  std::size_t redundant = 0;
  for (std::size_t k = 0; k < kSample && redundant < kEnough; ++k) {
    if (redundant + (kSample - k) < kEnough) return false;
    const std::size_t i = k * m / kSample;
    cone.set_active(i, false);
    if (screen.looks_irredundant(i, cone))
      ++spared;
    else
      redundant += cone.looks_member(f.inequalities[i]);
    cone.set_active(i, true);
  }
  return redundant >= kEnough;
}

std::vector<std::size_t> irredundant_inequalities(const RowsRef& f, lp::ConeMembership& cone,
                                                  const FloatScreen& screen, std::size_t& spared) {
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < f.inequalities.size(); ++i) {
    cone.set_active(i, false);
    const bool witness = screen.looks_irredundant(i, cone);
    spared += witness;
    if (witness || !cone.certify_member(f.inequalities[i])) {
      cone.set_active(i, true);
      kept.push_back(i);
    }
  }
  return kept;
}

constexpr std::size_t kNoColumn = std::numeric_limits<std::size_t>::max();

// The split of f's rows at the hub column `hub` (see ProductSplit), or none.
std::optional<ProductSplit> split_at(const RowsRef& f, std::size_t hub) {
  const std::size_t d = f.dim;
  // union-find over the columns: two columns are joined when a row has both (the hub aside)
  std::vector<std::size_t> parent(d);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  const auto find = [&](std::size_t j) {
    while (parent[j] != j) j = parent[j] = parent[parent[j]];
    return j;
  };
  std::vector<char> used(d, 0);
  bool hub_used = false;
  const auto scan = [&](const Vector& row) {
    std::size_t first = kNoColumn;
    for (std::size_t j = 0; j < d; ++j) {
      if (sgn(row[j]) == 0) continue;
      if (j == hub) {
        hub_used = true;
        continue;
      }
      used[j] = 1;
      if (first == kNoColumn)
        first = j;
      else
        parent[find(j)] = find(first);
    }
  };
  for (const auto& row : f.inequalities) scan(row);
  for (const auto& row : f.equalities) scan(row);
  if (!hub_used) return std::nullopt;
  std::vector<std::size_t> factor_of_root(d, kNoColumn), local(d, 0);
  ProductSplit split;
  for (std::size_t j = 0; j < d; ++j) {
    if (j == hub || !used[j]) continue;
    std::size_t& k = factor_of_root[find(j)];
    if (k == kNoColumn) {
      k = split.factors.size();
      split.factors.push_back(FaceForm{1, {}, {}});
    }
    local[j] = split.factors[k].dim++;
  }
  if (split.factors.size() < 2) return std::nullopt;
  std::vector<char> touches_hub(split.factors.size(), 0);
  const auto place = [&](const Vector& row, bool equality) {
    std::size_t j = 0;
    while (j < d && (j == hub || sgn(row[j]) == 0)) ++j;
    const int t = sgn(row[hub]);
    if (j == d) {  // on the hub alone: a . y = a_hub t <= 0 (= 0)
      if (t != 0) {
        split.positive_side = split.positive_side && !equality && t < 0;
        split.negative_side = split.negative_side && !equality && t > 0;
      }
      return;
    }
    const std::size_t k = factor_of_root[find(j)];
    FaceForm& factor = split.factors[k];
    Vector v(factor.dim, Integer(0));
    v[0] = row[hub];
    touches_hub[k] = touches_hub[k] || t != 0;
    for (; j < d; ++j)
      if (j != hub && sgn(row[j]) != 0) v[local[j]] = row[j];
    (equality ? factor.equalities : factor.inequalities).push_back(std::move(v));
  };
  for (const auto& row : f.inequalities) place(row, false);
  for (const auto& row : f.equalities) place(row, true);
  // a factor whose rows never see the hub holds the line of t: not pointed, no bound
  if (std::find(touches_hub.begin(), touches_hub.end(), 0) != touches_hub.end())
    return std::nullopt;
  return split;
}

}  // namespace

double ray_count_upper_bound(const RowsRef& f) {
  if (f.dim == 0) return 0;
  const std::size_t n = f.inequalities.size() + f.equalities.size();
  const std::size_t k = std::min(f.dim - 1, n / 2);
  double b = 1;  // C(n, i), i = 0..k: each step rounds once or twice (relative 2^-52)
  for (std::size_t i = 0; i < k; ++i) {
    b = b * static_cast<double>(n - i) / static_cast<double>(i + 1);
    if (b > 1e300) return std::numeric_limits<double>::infinity();
  }
  return b * (1 + 1e-6) + 1;  // 2k roundings of 2^-53 each, k < 2^40: far below 1e-6
}

std::optional<ProductSplit> product_split(const RowsRef& f) {
  if (f.dim < 3) return std::nullopt;
  if (auto s = split_at(f, 0)) return s;
  std::vector<std::size_t> count(f.dim, 0);
  for (const Matrix* m : {&f.inequalities, &f.equalities})
    for (const auto& row : *m)
      for (std::size_t j = 0; j < f.dim; ++j) count[j] += sgn(row[j]) != 0;
  const std::size_t densest =
      static_cast<std::size_t>(std::max_element(count.begin(), count.end()) - count.begin());
  if (densest == 0) return std::nullopt;
  return split_at(f, densest);
}

Preprocessor::Preprocessor(const RowsRef& f) : f_(f) {}
Preprocessor::~Preprocessor() = default;

lp::ConeMembership& Preprocessor::cone() {
  if (!cone_) cone_.emplace(f_.dim, f_.inequalities, f_.equalities, kTask);
  return *cone_;
}

const FloatScreen& Preprocessor::screen() {
  if (!screen_) screen_ = std::make_unique<FloatScreen>(cone());
  return *screen_;
}

bool Preprocessor::zero() {
  // (no inequality: the cone is a linear space, which the double description finds quickly)
  if (f_.inequalities.size() <= 2 * f_.dim + 2) return false;
  // In R^4 and below, a pointed cone of k rows is a polygon or a 3-polytope in section: at
  // most 2k - 4 rays at any step, so with up to 16 rows the double description finds {0}
  // itself in about the time of the screen and the LP, and is faster than both on a cone
  // that is not {0} (cddlib's sampleh7.ine, 11 rows in R^4: 3.1 -> 1.9 us). On random {0}
  // cones in R^4 the LP path and the double description cost the same at 16 rows (2.1 and
  // 2.3 us); at 20 rows the LP path is faster (2.5 and 3.3 us), at 12 slower (4.3 and 2.6).
  if (f_.dim <= 4 && f_.inequalities.size() <= 16) return false;
  if (screen().interior_found()) {
    ++spared_;
    return false;
  }
  return certified_zero_cone(f_, cone());
}

bool Preprocessor::removal_pays() {
  return f_.dim >= 5 && f_.inequalities.size() > 4 * f_.dim &&
         sample_looks_redundant(f_, cone(), screen(), spared_);
}

std::vector<std::size_t> Preprocessor::irredundant() {
  return irredundant_inequalities(f_, cone(), screen(), spared_);
}

}  // namespace polycone::detail
