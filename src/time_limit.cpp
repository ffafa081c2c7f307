#include "polycone/time_limit.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <sstream>

#include "polycone/errors.hpp"

namespace polycone {
namespace {

using Clock = std::chrono::steady_clock;

// Nanoseconds since the clock's epoch; 0 means no deadline.
std::atomic<std::int64_t> deadline_ns{0};
std::atomic<double> limit_seconds{0};

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch())
      .count();
}

}  // namespace

void set_time_limit(double seconds) {
  if (!(seconds > 0) || !std::isfinite(seconds) || seconds > 1e9)
    throw InputError("--time-limit: expected a positive number of seconds (at most 1e9)");
  limit_seconds.store(seconds, std::memory_order_relaxed);
  deadline_ns.store(now_ns() + static_cast<std::int64_t>(seconds * 1e9), std::memory_order_relaxed);
}

void clear_time_limit() {
  deadline_ns.store(0, std::memory_order_relaxed);
  limit_seconds.store(0, std::memory_order_relaxed);
}

double time_limit_seconds() { return limit_seconds.load(std::memory_order_relaxed); }

void check_time_limit(const char* what) {
  const std::int64_t deadline = deadline_ns.load(std::memory_order_relaxed);
  if (deadline == 0) return;
  if (now_ns() < deadline) return;
  std::ostringstream msg;
  msg << what << " ran past the time limit of " << time_limit_seconds()
      << " s; raise it (--time-limit SECONDS) to go on";
  throw LimitError(msg.str());
}

}  // namespace polycone
