#include "timing.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <vector>

namespace polycone::bench {
namespace {

double env_or(const char* name, double fallback) {
  const char* s = std::getenv(name);
  return s ? std::atof(s) : fallback;
}

}  // namespace

TimingConfig TimingConfig::from_environment() {
  TimingConfig c;
  c.target_seconds = env_or("BENCH_TARGET", c.target_seconds);
  c.long_seconds = env_or("BENCH_LONG", c.long_seconds);
  return c;
}

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

Timing measure(const std::function<double()>& conversion, double first_seconds,
               const TimingConfig& config) {
  if (first_seconds > config.long_seconds || config.target_seconds <= 0)
    return Timing{first_seconds, first_seconds, 1};
  // The first call is often cold (caches, allocator): a second call gives a better
  // estimate of the batch size.
  const double t = std::max(std::min(first_seconds, conversion()), 1e-8);
  const long batch = static_cast<long>(0.01 / t) + 1;
  constexpr std::size_t kMinBatches = 3, kMaxBatches = 15;
  std::vector<double> per_call;
  long reps = 0;
  const double start = now_seconds();
  while (per_call.size() < kMaxBatches &&
         (per_call.size() < kMinBatches || now_seconds() - start < config.target_seconds)) {
    double sum = 0;
    for (long j = 0; j < batch; ++j) sum += conversion();
    per_call.push_back(sum / static_cast<double>(batch));
    reps += batch;
  }
  std::sort(per_call.begin(), per_call.end());
  const std::size_t n = per_call.size();
  const double median = n % 2 ? per_call[n / 2] : 0.5 * (per_call[n / 2 - 1] + per_call[n / 2]);
  return Timing{median, per_call.front(), reps};
}

}  // namespace polycone::bench
