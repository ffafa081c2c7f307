#pragma once
// Pieces shared by the exact simplex (simplex.cpp) and the verified float LP (verified.cpp):
// the standard form's checks and defaults, and the inequality form solved through its dual
// standard form with either standard-form solver. Internal to the lp module.
#include <functional>

#include "polycone/lp/simplex.hpp"

namespace polycone::lp::detail {

/// @throws InputError if the sizes of M, c, w and free do not match.
void check_sizes(const StandardProblem& p);

/// p after check_sizes, with w of full length (empty w: zero costs).
StandardProblem with_full_costs(const StandardProblem& p);

using StandardSolver = std::function<StandardSolution(const StandardProblem&)>;

/// See solve(const Problem&): the same mapping, with `standard` for the standard forms.
Solution solve_inequality_form(const Problem& p, const StandardSolver& standard);

}  // namespace polycone::lp::detail
