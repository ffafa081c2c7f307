#pragma once
// A fast exact linear programming solver: the simplex method in double precision guesses
// the final basis, and exact rational arithmetic rebuilds the answer from that basis and
// checks its certificate (lp::verify). When the check fails (a wrong guess from rounding,
// or the float run gave up) the exact simplex of simplex.hpp solves the problem from the
// start. So the status and the optimal value are always exact and certified; only the
// certificate itself may differ from the exact simplex's (another optimal vertex).
//
// This is the approach of cddlib's GMP LP and SoPlex's exact mode (solve in floats, then
// verify and repair the basis exactly), in its simplest form: the repair is a restart.
#include <cstddef>

#include "polycone/lp/simplex.hpp"

namespace polycone::lp {

struct VerifiedStats {
  bool float_basis_certified = false;  ///< the answer came from the float basis
  bool fell_back = false;              ///< the exact simplex solved it
};

/// Same contract as solve(StandardProblem).
StandardSolution solve_verified(const StandardProblem& p, VerifiedStats* stats = nullptr);

/// Same contract as solve(Problem), through the dual standard form.
Solution solve_verified(const Problem& p, VerifiedStats* stats = nullptr);

}  // namespace polycone::lp
