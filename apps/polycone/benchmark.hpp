#pragma once
// `polycone convert --benchmark`: the timing protocol and output line of the benchmark
// drivers in the project's bench/ (README there), so that polycone sits in their table.
//
// Protocol: one warm-up conversion, which also gives the output counts. If it took more
// than BENCH_LONG seconds (default 1.0) it is the only sample. Otherwise a second call
// re-estimates the time t, and the conversion is repeated in batches of 0.01 / t + 1 calls
// (a batch lasts at least about 10 ms) until BENCH_TARGET seconds (default 0.3) have passed,
// with at least 3 and at most 15 batches. Reported are the median and the minimum over
// batches of the time per conversion.
#include <cstddef>
#include <functional>
#include <string>

#include "polycone/io/cdd_file.hpp"

namespace polycone::cli {

struct BenchmarkSettings {
  double target_seconds = 0.3;  ///< BENCH_TARGET: how long to repeat the batches
  double long_seconds = 1.0;    ///< BENCH_LONG: a warm-up longer than this is the only sample
  /// The defaults, overridden by the environment variables (read as atof does).
  static BenchmarkSettings from_environment();
};

struct BenchmarkTimes {
  double median_us = 0;
  double min_us = 0;
  long reps = 0;  ///< conversions timed, the warm-up excluded unless it is the only sample
};

/// Times `conversion`, which performs one conversion and returns the seconds it took (its
/// set-up and tear-down excluded), given the warm-up's duration `first_seconds`.
BenchmarkTimes run_benchmark(const std::function<double()>& conversion, double first_seconds,
                             const BenchmarkSettings& settings);

/// The drivers' output counts of a converted matrix. Rows whose homogeneous part (all
/// columns but the first) is zero, such as "1 >= 0", are not counted.
struct OutputCounts {
  long n_out = 0;       ///< extreme rays (V output) or facets (H output)
  long n_lin = 0;       ///< lineality basis (V) or equations (H): the linearity rows
  long n_vertices = 0;  ///< V rows with a nonzero first entry, counted apart as cddlib does
};
OutputCounts count_output(const io::CddMatrix& output);

/// The drivers' line "tool file dir n_out n_lin median_us min_us reps", tab-separated,
/// with the file's base name, ending in a newline.
std::string benchmark_line(const std::string& file, const std::string& direction,
                           const OutputCounts& counts, const BenchmarkTimes& times);

}  // namespace polycone::cli
