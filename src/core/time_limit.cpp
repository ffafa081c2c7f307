#include "polycone/core/time_limit.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>

#include "polycone/core/errors.hpp"

namespace polycone {
namespace {

using Clock = std::chrono::steady_clock;

// Nanoseconds since the clock's epoch; 0 means no deadline.
std::atomic<std::int64_t> deadline_ns{0};
std::atomic<double> limit_seconds{0};
// 0: no stop requested; else the signal's number, or -1 for a request without one.
std::atomic<int> stop_request{0};
static_assert(std::atomic<std::int64_t>::is_always_lock_free &&
                  std::atomic<int>::is_always_lock_free,
              "request_stop must be async-signal-safe");

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch())
      .count();
}

}  // namespace

void set_time_limit(double seconds) {
  if (!(seconds > 0) || !std::isfinite(seconds) || seconds > 1e9)
    throw InputError("--time-limit: expected a positive number of seconds (at most 1e9)");
  limit_seconds.store(seconds, std::memory_order_relaxed);
  if (stop_request.load(std::memory_order_relaxed) != 0) return;  // the stop stands
  deadline_ns.store(now_ns() + static_cast<std::int64_t>(seconds * 1e9), std::memory_order_relaxed);
}

void clear_time_limit() {
  limit_seconds.store(0, std::memory_order_relaxed);
  if (stop_request.load(std::memory_order_relaxed) != 0) return;
  deadline_ns.store(0, std::memory_order_relaxed);
}

void request_stop(int signal) noexcept {
  stop_request.store(signal != 0 ? signal : -1, std::memory_order_relaxed);
  deadline_ns.store(1, std::memory_order_relaxed);  // long past: the next check throws
}

bool stop_requested() noexcept { return stop_request.load(std::memory_order_relaxed) != 0; }

int stop_signal() noexcept {
  const int s = stop_request.load(std::memory_order_relaxed);
  return s > 0 ? s : 0;
}

void clear_stop_request() noexcept {
  stop_request.store(0, std::memory_order_relaxed);
  const double seconds = limit_seconds.load(std::memory_order_relaxed);
  deadline_ns.store(seconds > 0 ? now_ns() + static_cast<std::int64_t>(seconds * 1e9) : 0,
                    std::memory_order_relaxed);
}

double time_limit_seconds() { return limit_seconds.load(std::memory_order_relaxed); }

void check_time_limit(const char* what) {
  const std::int64_t deadline = deadline_ns.load(std::memory_order_relaxed);
  if (deadline == 0) return;
  if (stop_request.load(std::memory_order_relaxed) != 0) {
    throw Interrupted(std::string(what) + " was interrupted before it finished; no answer");
  }
  if (now_ns() < deadline) return;
  std::ostringstream msg;
  msg << what << " ran past the time limit of " << time_limit_seconds()
      << " s; raise it (--time-limit SECONDS) to go on";
  throw LimitError(msg.str());
}

}  // namespace polycone
