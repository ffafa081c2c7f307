#pragma once
// A wall-clock budget for long computations: the CLI's `--time-limit SECONDS`.
//
// The budget is process-wide (one deadline shared by every thread), because a command-line
// run or a batch job has one budget. The library's long loops (each step of the double
// description method, each node of the union tree, each simplex pivot, the union
// simplification) call check_time_limit(), which throws LimitError once the deadline has
// passed; the CLI maps that to exit code 3. With no limit set the check is one relaxed
// atomic load; with one, it also reads the steady clock (tens of nanoseconds), so a
// tight loop calls it every few hundred iterations.
#include <string>

namespace polycone {

/// Sets the deadline `seconds` from now (seconds > 0), replacing any earlier one.
/// @throws InputError if seconds is not a positive finite number.
void set_time_limit(double seconds);
/// Removes the deadline.
void clear_time_limit();
/// The limit given to set_time_limit, in seconds (0: none).
double time_limit_seconds();
/// @throws LimitError naming the limit and `what` ("the conversion", ...) once the deadline
/// has passed.
void check_time_limit(const char* what = "the computation");

}  // namespace polycone
