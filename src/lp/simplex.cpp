#include "polycone/lp/simplex.hpp"

#include <string>

#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "standard_form.hpp"

namespace polycone::lp {

namespace {

// The two-phase simplex on a dense tableau [B^-1 M' | B^-1 | B^-1 c'], where M' and c' are
// M and c with rows negated so that c' >= 0, and the identity block is the artificials'.
// Free variables are split as y = y+ - y-.
class Tableau {
 public:
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  explicit Tableau(const StandardProblem& p) : n_(p.c.size()), orig_(p.w.size()) {
    // columns: for each original variable j its + part, and a - part when free
    plus_.resize(orig_);
    minus_.assign(orig_, npos);
    for (std::size_t j = 0; j < orig_; ++j) {
      plus_[j] = cols_++;
      if (!p.free.empty() && p.free[j]) minus_[j] = cols_++;
    }
    sign_.assign(n_, 1);
    t_.assign(n_, RVector(cols_ + n_ + 1, Rational(0)));
    for (std::size_t i = 0; i < n_; ++i) {
      if (p.c[i] < 0) sign_[i] = -1;
      for (std::size_t j = 0; j < orig_; ++j) {
        t_[i][plus_[j]] = sign_[i] * p.M[i][j];
        if (minus_[j] != npos) t_[i][minus_[j]] = -t_[i][plus_[j]];
      }
      t_[i][cols_ + i] = 1;
      t_[i][cols_ + n_] = sign_[i] * p.c[i];
    }
    basis_.resize(n_);
    for (std::size_t i = 0; i < n_; ++i) basis_[i] = cols_ + i;
    cost_.assign(cols_ + n_, Rational(0));
  }

  // Phase 1: minimize the sum of artificials. Returns its optimal value.
  Rational phase1() {
    for (std::size_t i = 0; i < n_; ++i) cost_[cols_ + i] = 1;
    run(/*allow_artificial=*/true);
    Rational v = 0;
    for (std::size_t i = 0; i < n_; ++i) v += cost_[basis_[i]] * rhs(i);
    return v;
  }

  // Phase 2 with the true costs; artificials (at zero) never re-enter.
  // Returns the entering column of an unbounded direction, or npos when optimal.
  std::size_t phase2(const StandardProblem& p) {
    drive_out_artificials();
    cost_.assign(cols_ + n_, Rational(0));
    for (std::size_t j = 0; j < orig_; ++j) {
      cost_[plus_[j]] = p.w[j];
      if (minus_[j] != npos) cost_[minus_[j]] = -p.w[j];
    }
    return run(/*allow_artificial=*/false);
  }

  // y in the original variables.
  RVector primal() const {
    RVector col(cols_, Rational(0));
    for (std::size_t i = 0; i < n_; ++i)
      if (basis_[i] < cols_) col[basis_[i]] = rhs(i);
    return to_original(col);
  }

  // The simplex multipliers x = S (cost_B^T B^-1): B^-1 is the artificials' block.
  RVector multipliers() const {
    RVector x(n_, Rational(0));
    for (std::size_t k = 0; k < n_; ++k) {
      Rational s = 0;
      for (std::size_t i = 0; i < n_; ++i) s += cost_[basis_[i]] * t_[i][cols_ + k];
      x[k] = sign_[k] * s;
    }
    return x;
  }

  // The unbounded direction for entering column e: d_e = 1, d_B = -B^-1 M'_e.
  RVector direction(std::size_t e) const {
    RVector col(cols_, Rational(0));
    col[e] = 1;
    for (std::size_t i = 0; i < n_; ++i)
      if (basis_[i] < cols_) col[basis_[i]] = -t_[i][e];
    return to_original(col);
  }

 private:
  const Rational& rhs(std::size_t i) const { return t_[i][cols_ + n_]; }

  RVector to_original(const RVector& col) const {
    RVector y(orig_, Rational(0));
    for (std::size_t j = 0; j < orig_; ++j) {
      y[j] = col[plus_[j]];
      if (minus_[j] != npos) y[j] -= col[minus_[j]];
    }
    return y;
  }

  Rational reduced_cost(std::size_t j) const {
    Rational r = cost_[j];
    for (std::size_t i = 0; i < n_; ++i)
      if (t_[i][j] != 0) r -= cost_[basis_[i]] * t_[i][j];
    return r;
  }

  void pivot(std::size_t row, std::size_t col) {
    check_time_limit("the linear program");
    const Rational inv = 1 / t_[row][col];
    for (auto& v : t_[row]) v *= inv;
    for (std::size_t i = 0; i < n_; ++i) {
      if (i == row || t_[i][col] == 0) continue;
      const Rational f = t_[i][col];
      for (std::size_t j = 0; j < t_[i].size(); ++j)
        if (t_[row][j] != 0) t_[i][j] -= f * t_[row][j];
    }
    basis_[row] = col;
  }

  // Bland's rule: the lowest-index improving column enters; ties in the ratio test go to
  // the lowest basic index. Returns npos at optimum, or the column of an unbounded ray.
  std::size_t run(bool allow_artificial) {
    const std::size_t limit = allow_artificial ? cols_ + n_ : cols_;
    for (;;) {
      std::size_t enter = npos;
      for (std::size_t j = 0; j < limit && enter == npos; ++j) {
        if (is_basic(j)) continue;
        if (reduced_cost(j) < 0) enter = j;
      }
      if (enter == npos) return npos;
      std::size_t leave = npos;
      Rational best;
      for (std::size_t i = 0; i < n_; ++i) {
        if (t_[i][enter] <= 0) continue;
        const Rational ratio = rhs(i) / t_[i][enter];
        if (leave == npos || ratio < best || (ratio == best && basis_[i] < basis_[leave])) {
          leave = i;
          best = ratio;
        }
      }
      if (leave == npos) return enter;
      pivot(leave, enter);
    }
  }

  bool is_basic(std::size_t j) const {
    for (auto b : basis_)
      if (b == j) return true;
    return false;
  }

  // After phase 1 at value 0, replace basic artificials by original columns where the
  // row allows; a row with no original entry is redundant and keeps its artificial at 0.
  void drive_out_artificials() {
    for (std::size_t i = 0; i < n_; ++i) {
      if (basis_[i] < cols_) continue;
      for (std::size_t j = 0; j < cols_; ++j) {
        if (t_[i][j] != 0 && !is_basic(j)) {
          pivot(i, j);
          break;
        }
      }
    }
  }

  std::size_t n_;
  std::size_t orig_;
  std::size_t cols_ = 0;
  std::vector<std::size_t> plus_, minus_;  // tableau columns of y_j+ and y_j- (npos: not free)
  std::vector<int> sign_;
  RMatrix t_;
  std::vector<std::size_t> basis_;
  RVector cost_;
};

std::size_t num_columns(const StandardProblem& p) {
  return p.M.empty() ? p.w.size() : p.M[0].size();
}

}  // namespace

void detail::check_sizes(const StandardProblem& p) {
  const std::size_t n = p.c.size();
  if (p.M.size() != n)
    throw InputError("lp: M has " + std::to_string(p.M.size()) + " rows but c has " +
                     std::to_string(n) + " entries");
  const std::size_t N = n == 0 ? p.w.size() : p.M[0].size();
  for (std::size_t i = 0; i < n; ++i)
    if (p.M[i].size() != N)
      throw InputError("lp: row " + std::to_string(i) + " of M has the wrong length");
  if (!p.w.empty() && p.w.size() != N) throw InputError("lp: w has the wrong length");
  if (!p.free.empty() && p.free.size() != N) throw InputError("lp: free has the wrong length");
}

StandardProblem detail::with_full_costs(const StandardProblem& in) {
  check_sizes(in);
  StandardProblem p = in;
  if (p.w.empty()) p.w.assign(num_columns(p), Rational(0));
  return p;
}

StandardSolution solve(const StandardProblem& in) {
  const StandardProblem p = detail::with_full_costs(in);
  Tableau t(p);
  StandardSolution s;
  if (t.phase1() > 0) {
    s.status = Status::infeasible;
    s.x = t.multipliers();  // x.M_j <= 0, c.x = phase-1 value > 0
    return s;
  }
  const std::size_t e = t.phase2(p);
  if (e != Tableau::npos) {
    s.status = Status::unbounded;
    s.direction = t.direction(e);
    s.y = t.primal();
    return s;
  }
  s.status = Status::optimal;
  s.y = t.primal();
  s.x = t.multipliers();
  s.value = dot(p.w, s.y);
  return s;
}

bool verify(const StandardProblem& p, const StandardSolution& s) {
  const std::size_t n = p.c.size(), N = num_columns(p);
  auto is_free = [&](std::size_t j) { return !p.free.empty() && p.free[j]; };
  auto cost = [&](std::size_t j) { return p.w.empty() ? Rational(0) : p.w[j]; };
  auto column_dot = [&](const RVector& x, std::size_t j) {
    Rational v = 0;
    for (std::size_t i = 0; i < n; ++i) v += x[i] * p.M[i][j];
    return v;
  };
  auto feasible = [&](const RVector& y) {
    if (y.size() != N) return false;
    for (std::size_t j = 0; j < N; ++j)
      if (!is_free(j) && y[j] < 0) return false;
    for (std::size_t i = 0; i < n; ++i)
      if (dot(p.M[i], y) != p.c[i]) return false;
    return true;
  };
  switch (s.status) {
    case Status::infeasible: {
      if (s.x.size() != n) return false;
      for (std::size_t j = 0; j < N; ++j) {
        const Rational v = column_dot(s.x, j);
        if (is_free(j) ? v != 0 : v > 0) return false;
      }
      return dot(p.c, s.x) > 0;
    }
    case Status::unbounded: {
      if (!feasible(s.y) || s.direction.size() != N) return false;
      Rational wd = 0;
      for (std::size_t j = 0; j < N; ++j) {
        if (!is_free(j) && s.direction[j] < 0) return false;
        wd += cost(j) * s.direction[j];
      }
      for (std::size_t i = 0; i < n; ++i)
        if (dot(p.M[i], s.direction) != 0) return false;
      return wd < 0;
    }
    case Status::optimal: {
      if (!feasible(s.y) || s.x.size() != n) return false;
      for (std::size_t j = 0; j < N; ++j) {
        const Rational v = column_dot(s.x, j);
        if (is_free(j) ? v != cost(j) : v > cost(j)) return false;
      }
      Rational wy = 0;
      for (std::size_t j = 0; j < N; ++j) wy += cost(j) * s.y[j];
      return wy == s.value && dot(p.c, s.x) == s.value;
    }
  }
  return false;
}

// ---- inequality form through its dual ------------------------------------------------------
namespace {

void check_inequality_sizes(const Problem& p) {
  if (p.b.size() != p.A.size()) throw InputError("lp: b and A have different numbers of rows");
  for (std::size_t i = 0; i < p.A.size(); ++i)
    if (p.A[i].size() != p.num_vars)
      throw InputError("lp: row " + std::to_string(i) + " of A has the wrong length");
  if (!p.c.empty() && p.c.size() != p.num_vars) throw InputError("lp: c has the wrong length");
  if (!p.equality.empty() && p.equality.size() != p.A.size())
    throw InputError("lp: equality flags have the wrong length");
}

// The dual: min b.y subject to A^T y = c, y_i >= 0 on inequality rows.
StandardProblem dual_of(const Problem& p, const RVector& c) {
  StandardProblem d;
  d.M.assign(p.num_vars, RVector(p.A.size()));
  for (std::size_t i = 0; i < p.A.size(); ++i)
    for (std::size_t j = 0; j < p.num_vars; ++j) d.M[j][i] = p.A[i][j];
  d.c = c;
  d.w = p.b;
  if (!p.equality.empty()) d.free = p.equality;
  if (p.A.empty()) d.w.clear();
  return d;
}

}  // namespace

Solution detail::solve_inequality_form(const Problem& p, const StandardSolver& standard) {
  check_inequality_sizes(p);
  const RVector c = p.c.empty() ? RVector(p.num_vars, Rational(0)) : p.c;
  Solution s;
  const StandardSolution d = standard(dual_of(p, c));
  if (d.status == Status::optimal) {  // strong duality
    s.status = Status::optimal;
    s.x = d.x;
    s.y = d.y;
    s.value = d.value;
    return s;
  }
  if (d.status == Status::unbounded) {  // the dual's ray is the Farkas certificate
    s.status = Status::infeasible;
    s.y = d.direction;
    return s;
  }
  // The dual is infeasible: d.x is a ray (A ray <= 0, c.ray > 0). The primal is unbounded
  // if it is feasible at all, which the dual with c = 0 decides.
  const StandardSolution f = standard(dual_of(p, RVector(p.num_vars, Rational(0))));
  if (f.status == Status::optimal) {
    s.status = Status::unbounded;
    s.x = f.x;
    s.ray = d.x;
    return s;
  }
  s.status = Status::infeasible;
  s.y = f.direction;
  return s;
}

Solution solve(const Problem& p) {
  return detail::solve_inequality_form(p, [](const StandardProblem& d) { return solve(d); });
}

bool verify(const Problem& p, const Solution& s) {
  const std::size_t m = p.A.size();
  auto is_eq = [&](std::size_t i) { return !p.equality.empty() && p.equality[i]; };
  const RVector c = p.c.empty() ? RVector(p.num_vars, Rational(0)) : p.c;
  auto feasible = [&](const RVector& x) {
    if (x.size() != p.num_vars) return false;
    for (std::size_t i = 0; i < m; ++i) {
      const Rational v = dot(p.A[i], x);
      if (is_eq(i) ? v != p.b[i] : v > p.b[i]) return false;
    }
    return true;
  };
  auto combination = [&](const RVector& y, RVector& aty) {
    if (y.size() != m) return false;
    aty.assign(p.num_vars, Rational(0));
    for (std::size_t i = 0; i < m; ++i) {
      if (!is_eq(i) && y[i] < 0) return false;
      for (std::size_t j = 0; j < p.num_vars; ++j) aty[j] += y[i] * p.A[i][j];
    }
    return true;
  };
  RVector aty;
  switch (s.status) {
    case Status::optimal:
      return feasible(s.x) && combination(s.y, aty) && aty == c && dot(c, s.x) == s.value &&
             dot(p.b, s.y) == s.value;
    case Status::infeasible:
      return combination(s.y, aty) && aty == RVector(p.num_vars, Rational(0)) && dot(p.b, s.y) < 0;
    case Status::unbounded: {
      if (!feasible(s.x) || s.ray.size() != p.num_vars) return false;
      for (std::size_t i = 0; i < m; ++i) {
        const Rational v = dot(p.A[i], s.ray);
        if (is_eq(i) ? v != 0 : v > 0) return false;
      }
      return dot(c, s.ray) > 0;
    }
  }
  return false;
}

}  // namespace polycone::lp
