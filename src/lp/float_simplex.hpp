#pragma once
// The two-phase simplex method in double precision, used only to *guess* a basis that the
// exact code then checks (src/lp/verified.cpp). Internal to the lp module.
//
// The problem is the standard form of polycone/lp/simplex.hpp, with free variables split as
// y = y+ - y-, and rows negated so that the right-hand side is >= 0 ("M' = S M, c' = S c",
// S = diag(sign)). Columns of the expanded problem: for each variable j its + column, then
// its - column when free; then one artificial column per row (the identity in M').
//
// Pivoting: Dantzig's rule (most negative reduced cost), switching to Bland's rule after a
// run of degenerate pivots, with a pivot tolerance; an iteration cap ends hopeless runs.
// Whatever it returns is a guess: a wrong basis is caught by the exact check.
#include <cstddef>
#include <vector>

#include "polycone/lp/simplex.hpp"

namespace polycone::lp::detail {

struct FloatBasis {
  enum class Outcome { optimal, infeasible, unbounded, failed } outcome = Outcome::failed;
  /// One expanded column per row: < columns are variables' +/- columns, >= columns
  /// artificials (row = index - columns).
  std::vector<std::size_t> basis;
  std::size_t entering = 0;  ///< unbounded: the expanded column of the ray
};

/// The expanded columns of a problem: + and - columns of each variable.
struct ExpandedColumns {
  std::vector<std::size_t> variable;  ///< expanded column -> variable
  std::vector<int> sense;             ///< +1 or -1
  std::vector<int> row_sign;          ///< S: -1 where c_i < 0
  std::size_t count() const { return variable.size(); }
};

ExpandedColumns expand(const StandardProblem& p);

/// The expanded problem in doubles: M' (rows x columns, row-major), c' >= 0 and the
/// expanded columns' costs (empty: a feasibility question).
struct FloatProblem {
  std::size_t rows = 0, columns = 0;
  std::vector<double> m, c, cost;
};

/// The float image of p's expanded problem (sizes already checked, w of full length).
FloatProblem float_problem(const StandardProblem& p, const ExpandedColumns& cols);

/// Runs the float simplex: phase 1, then (with costs) phase 2.
FloatBasis float_simplex(const FloatProblem& p);

}  // namespace polycone::lp::detail
