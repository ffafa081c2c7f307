#pragma once
// A wall-clock budget for long computations: the CLI's `--time-limit SECONDS`.
//
// The budget is process-wide (one deadline shared by every thread), because a command-line
// run or a batch job has one budget. The library's long loops (each step of the double
// description method, each node of the union tree, each simplex pivot, the union
// simplification) call check_time_limit(), which throws LimitError once the deadline has
// passed; the CLI maps that to exit code 3. With no limit set the check is one relaxed
// atomic load; with one, it also reads the steady clock (tens of nanoseconds), so a
// tight loop calls it every few hundred iterations. A stop request (Ctrl-C) rides on the
// same check: it moves the deadline to the past, so the common path costs nothing more.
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
/// has passed; Interrupted once request_stop() was called.
void check_time_limit(const char* what = "the computation");

/// Asks every running computation to stop at its next check_time_limit() with Interrupted
/// (the CLI calls it on Ctrl-C, SIGINT, and on SIGTERM). Async-signal-safe: it only stores
/// two lock-free atomics, so a signal handler may call it. `signal` is kept for the message.
void request_stop(int signal = 0) noexcept;
/// Whether request_stop() was called (and not cleared since), and with which signal.
bool stop_requested() noexcept;
int stop_signal() noexcept;
/// Forgets a request_stop(). A time limit set before it starts again from now.
void clear_stop_request() noexcept;

}  // namespace polycone
