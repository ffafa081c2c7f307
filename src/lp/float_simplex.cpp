#include "float_simplex.hpp"

#include <algorithm>
#include <cmath>

namespace polycone::lp::detail {

ExpandedColumns expand(const StandardProblem& p) {
  ExpandedColumns e;
  const std::size_t N = p.w.size();
  for (std::size_t j = 0; j < N; ++j) {
    e.variable.push_back(j);
    e.sense.push_back(1);
    if (!p.free.empty() && p.free[j]) {
      e.variable.push_back(j);
      e.sense.push_back(-1);
    }
  }
  e.row_sign.resize(p.c.size());
  for (std::size_t i = 0; i < p.c.size(); ++i) e.row_sign[i] = p.c[i] < 0 ? -1 : 1;
  return e;
}

namespace {

constexpr double kPivot = 1e-9;     // smallest pivot element accepted
constexpr double kCost = 1e-9;      // a reduced cost below -kCost improves
constexpr double kFeasible = 1e-8;  // phase 1 above this: infeasible
constexpr int kDegenerateRun = 50;  // degenerate pivots in a row before Bland's rule

class FloatTableau {
 public:
  explicit FloatTableau(const FloatProblem& p)
      : n_(p.rows), cols_(p.columns), width_(cols_ + n_ + 1) {
    t_.assign(n_ * width_, 0.0);
    obj_.assign(width_, 0.0);
    for (std::size_t i = 0; i < n_; ++i) {
      double* row = &t_[i * width_];
      double scale = std::fabs(p.c[i]);
      for (std::size_t k = 0; k < cols_; ++k) {
        row[k] = p.m[i * cols_ + k];
        scale = std::max(scale, std::fabs(row[k]));
      }
      row[cols_ + n_] = p.c[i];
      if (scale > 0)
        for (std::size_t k = 0; k < width_; ++k) row[k] /= scale;
      row[cols_ + i] = 1.0;
    }
    basis_.resize(n_);
    for (std::size_t i = 0; i < n_; ++i) basis_[i] = cols_ + i;
  }

  // Phase 1: minimize the artificials' sum. Returns false when it did not finish.
  bool phase1(double& value) {
    std::fill(obj_.begin(), obj_.end(), 0.0);
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t k = 0; k < width_; ++k)
        if (k < cols_ || k == cols_ + n_) obj_[k] -= at(i, k);
    std::size_t entering = 0;
    if (run(entering) != Run::optimal) return false;
    value = -obj_[cols_ + n_];
    return true;
  }

  enum class Run { optimal, unbounded, failed };

  Run phase2(const FloatProblem& p, std::size_t& entering) {
    drive_out_artificials();
    std::fill(obj_.begin(), obj_.end(), 0.0);
    for (std::size_t k = 0; k < cols_; ++k) obj_[k] = p.cost[k];
    for (std::size_t i = 0; i < n_; ++i) {
      const std::size_t b = basis_[i];
      const double cb = b < cols_ ? obj_[b] : 0.0;
      if (cb == 0.0) continue;
      for (std::size_t k = 0; k < width_; ++k) obj_[k] -= cb * at(i, k);
    }
    return run(entering);
  }

  const std::vector<std::size_t>& basis() const { return basis_; }

 private:
  double& at(std::size_t i, std::size_t k) { return t_[i * width_ + k]; }

  void pivot(std::size_t r, std::size_t e) {
    double* row = &t_[r * width_];
    const double inv = 1.0 / row[e];
    for (std::size_t k = 0; k < width_; ++k) row[k] *= inv;
    row[e] = 1.0;
    for (std::size_t i = 0; i <= n_; ++i) {
      if (i == r) continue;
      double* other = i == n_ ? obj_.data() : &t_[i * width_];
      const double f = other[e];
      if (f == 0.0) continue;
      for (std::size_t k = 0; k < width_; ++k) other[k] -= f * row[k];
      other[e] = 0.0;
    }
    basis_[r] = e;
  }

  // Only variables' columns enter (artificials that leave never return).
  Run run(std::size_t& entering) {
    const std::size_t cap = 20 * (n_ + width_) + 100;
    int degenerate = 0;
    for (std::size_t iter = 0; iter < cap; ++iter) {
      const bool bland = degenerate >= kDegenerateRun;
      std::size_t e = cols_;
      double best = -kCost;
      for (std::size_t k = 0; k < cols_; ++k) {
        if (obj_[k] < best) {
          e = k;
          if (bland) break;
          best = obj_[k];
        }
      }
      if (e == cols_) return Run::optimal;
      std::size_t r = n_;
      double ratio = 0;
      for (std::size_t i = 0; i < n_; ++i) {
        const double a = at(i, e);
        if (a <= kPivot) continue;
        const double q = std::max(0.0, at(i, cols_ + n_)) / a;
        if (r == n_ || q < ratio - 1e-12 ||
            (q <= ratio + 1e-12 && (bland ? basis_[i] < basis_[r] : a > at(r, e)))) {
          r = i;
          ratio = q;
        }
      }
      if (r == n_) {
        entering = e;
        return Run::unbounded;
      }
      degenerate = ratio <= 1e-12 ? degenerate + 1 : 0;
      pivot(r, e);
    }
    return Run::failed;
  }

  void drive_out_artificials() {
    for (std::size_t i = 0; i < n_; ++i) {
      if (basis_[i] < cols_) continue;
      std::size_t best = cols_;
      for (std::size_t k = 0; k < cols_; ++k)
        if (std::fabs(at(i, k)) > kPivot &&
            std::find(basis_.begin(), basis_.end(), k) == basis_.end() &&
            (best == cols_ || std::fabs(at(i, k)) > std::fabs(at(i, best))))
          best = k;
      if (best != cols_) pivot(i, best);
    }
  }

  std::size_t n_, cols_, width_;
  std::vector<double> t_, obj_;
  std::vector<std::size_t> basis_;
};

}  // namespace

FloatProblem float_problem(const StandardProblem& p, const ExpandedColumns& cols) {
  FloatProblem f;
  f.rows = p.c.size();
  f.columns = cols.count();
  f.m.resize(f.rows * f.columns);
  f.c.resize(f.rows);
  for (std::size_t i = 0; i < f.rows; ++i) {
    for (std::size_t k = 0; k < f.columns; ++k)
      f.m[i * f.columns + k] = cols.row_sign[i] * cols.sense[k] * p.M[i][cols.variable[k]].get_d();
    f.c[i] = cols.row_sign[i] * p.c[i].get_d();
  }
  f.cost.resize(f.columns);
  for (std::size_t k = 0; k < f.columns; ++k)
    f.cost[k] = cols.sense[k] * p.w[cols.variable[k]].get_d();
  return f;
}

FloatBasis float_simplex(const FloatProblem& p) {
  FloatBasis out;
  FloatTableau t(p);
  double v = 0;
  if (!t.phase1(v)) return out;
  if (v > kFeasible) {
    out.outcome = FloatBasis::Outcome::infeasible;
    out.basis = t.basis();
    return out;
  }
  if (p.cost.empty()) {
    out.outcome = FloatBasis::Outcome::optimal;
    out.basis = t.basis();
    return out;
  }
  std::size_t e = 0;
  switch (t.phase2(p, e)) {
    case FloatTableau::Run::optimal:
      out.outcome = FloatBasis::Outcome::optimal;
      break;
    case FloatTableau::Run::unbounded:
      out.outcome = FloatBasis::Outcome::unbounded;
      out.entering = e;
      break;
    case FloatTableau::Run::failed:
      return out;
  }
  out.basis = t.basis();
  return out;
}

}  // namespace polycone::lp::detail
