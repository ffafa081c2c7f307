#pragma once
// The inequality form (maximize c.x, A x <= b) solved through its dual standard form, with
// any standard-form solver: the exact simplex or the verified float one. Internal.
#include <functional>

#include "polycone/lp/simplex.hpp"

namespace polycone::lp::detail {

using StandardSolver = std::function<StandardSolution(const StandardProblem&)>;

/// See solve(const Problem&): the same mapping, with `standard` for the standard forms.
Solution solve_inequality_form(const Problem& p, const StandardSolver& standard);

}  // namespace polycone::lp::detail
