#pragma once
// The timing protocol of the shared yardstick (/work/shared/bench/src/bench_common.h),
// re-implemented, so that our numbers and the yardstick's mean the same thing:
//
//   one warm-up conversion (which also gives the output counts); if it took longer than
//   `long_seconds` it is the only sample. Otherwise a second call re-estimates the time t,
//   and the conversion is repeated in batches of 0.01/t + 1 calls (a batch lasts >= 10 ms)
//   until `target_seconds` have passed, at least 3 and at most 15 batches. Reported: the
//   median and the minimum over batches of the time per conversion.
#include <functional>

namespace polycone::bench {

struct TimingConfig {
  double target_seconds = 0.3;  ///< env BENCH_TARGET, as in the yardstick
  double long_seconds = 1.0;    ///< env BENCH_LONG
  /// The yardstick's defaults, overridden by BENCH_TARGET / BENCH_LONG when set.
  static TimingConfig from_environment();
};

struct Timing {
  double median_seconds = 0;
  double min_seconds = 0;
  long reps = 0;  ///< conversions in the batches (1 for a single sample)
};

/// Monotonic wall clock in seconds.
double now_seconds();

/// `conversion` performs one conversion and returns how long the conversion itself took
/// (set-up and tear-down excluded); `first_seconds` is what the warm-up call returned.
Timing measure(const std::function<double()>& conversion, double first_seconds,
               const TimingConfig& config);

}  // namespace polycone::bench
