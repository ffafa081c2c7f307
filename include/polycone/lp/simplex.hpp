#pragma once
// A small exact linear programming solver with certificates (module `lp`).
//
// Exact rational simplex (Dantzig's two phases, Bland's rule so it never cycles) on a dense
// tableau whose height is the number of equality constraints. Cone questions in R^3 and
// R^6 have few equations and many variables in this form, so the tableau stays tiny.
// Every answer carries a certificate that `verify` checks exactly. "Infeasible" and
// "unbounded" are results, not errors.
#include <cstddef>
#include <vector>

#include "polycone/numeric/integer.hpp"

namespace polycone::lp {

using RVector = std::vector<Rational>;
using RMatrix = std::vector<RVector>;

enum class Status { optimal, infeasible, unbounded };

// ---- standard form: minimize w.y subject to M y = c, y_j >= 0 unless free -----------------
struct StandardProblem {
  RMatrix M;               ///< n rows (equations) of N entries (variables)
  RVector c;               ///< n right-hand sides
  RVector w;               ///< N costs; empty means all zero (a feasibility question)
  std::vector<bool> free;  ///< N flags; empty means every variable is >= 0
};

struct StandardSolution {
  Status status = Status::infeasible;
  RVector y;       ///< optimal: a feasible y of least cost
  Rational value;  ///< optimal: w.y
  /// optimal: multipliers x with x.M_j <= w_j for every column (= for free columns) and
  /// c.x = value (LP duality). infeasible: the Farkas certificate x with x.M_j <= 0 for
  /// every column (= 0 for free columns) and c.x > 0.
  RVector x;
  /// unbounded: a direction d >= 0 (free entries any sign) with M d = 0 and w.d < 0.
  RVector direction;
};

/// Solves a standard-form problem exactly.
/// @throws InputError if the sizes do not match.
StandardSolution solve(const StandardProblem& p);

/// Checks the solution's certificate exactly: the claims above hold.
bool verify(const StandardProblem& p, const StandardSolution& s);

// ---- inequality form: maximize c.x subject to a_i . x <= b_i (or = b_i), x free -----------
struct Problem {
  std::size_t num_vars = 0;
  RMatrix A;                   ///< rows a_i, each of length num_vars
  RVector b;                   ///< right-hand sides
  std::vector<bool> equality;  ///< empty means every row is an inequality
  RVector c;                   ///< objective; empty means 0
};

struct Solution {
  Status status = Status::infeasible;
  RVector x;       ///< optimal: a maximizer; unbounded: a feasible point
  Rational value;  ///< optimal: c.x
  /// optimal: dual multipliers y (>= 0 on inequalities) with A^T y = c and b.y = value.
  /// infeasible: y (>= 0 on inequalities) with A^T y = 0 and b.y < 0 (Farkas).
  RVector y;
  RVector ray;  ///< unbounded: a_i . ray <= 0 (= 0 on equalities) and c.ray > 0
};

/// Solves maximize c.x subject to A x <= b (equality rows: = b), x free, through the
/// dual standard-form problem min b.y, A^T y = c, y >= 0 on inequality rows.
Solution solve(const Problem& p);

/// Checks the solution's certificate exactly.
bool verify(const Problem& p, const Solution& s);

}  // namespace polycone::lp
