#include "benchmark.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace polycone::cli {
namespace {

using Clock = std::chrono::steady_clock;  // monotonic, as CLOCK_MONOTONIC in the drivers

constexpr double kBatchSeconds = 0.01;
constexpr std::size_t kMinBatches = 3;
constexpr std::size_t kMaxBatches = 15;
// Floor of the time estimate, so that a conversion too fast for the clock cannot make the
// batch size overflow.
constexpr double kMinEstimateSeconds = 1e-8;

double environment_seconds(const char* name, double fallback) {
  const char* text = std::getenv(name);
  // atof semantics, as the drivers: garbage reads as 0.
  return text != nullptr ? std::strtod(text, nullptr) : fallback;
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

BenchmarkSettings BenchmarkSettings::from_environment() {
  BenchmarkSettings settings;
  settings.target_seconds = environment_seconds("BENCH_TARGET", settings.target_seconds);
  settings.long_seconds = environment_seconds("BENCH_LONG", settings.long_seconds);
  return settings;
}

BenchmarkTimes run_benchmark(const std::function<double()>& conversion, double first_seconds,
                             const BenchmarkSettings& settings) {
  if (first_seconds > settings.long_seconds || settings.target_seconds <= 0) {
    return {first_seconds * 1e6, first_seconds * 1e6, 1};
  }
  // The first call is often cold (caches, allocator): re-estimate with a second one.
  const double estimate = std::max(std::min(first_seconds, conversion()), kMinEstimateSeconds);
  const long batch = static_cast<long>(kBatchSeconds / estimate) + 1;
  std::vector<double> per_call;
  long reps = 0;
  const Clock::time_point start = Clock::now();
  while (per_call.size() < kMaxBatches &&
         (per_call.size() < kMinBatches || seconds_since(start) < settings.target_seconds)) {
    double total = 0;
    for (long j = 0; j < batch; ++j) total += conversion();
    per_call.push_back(total / static_cast<double>(batch));
    reps += batch;
  }
  std::sort(per_call.begin(), per_call.end());
  const std::size_t k = per_call.size();
  const double median =
      k % 2 == 1 ? per_call[k / 2] : 0.5 * (per_call[k / 2 - 1] + per_call[k / 2]);
  return {median * 1e6, per_call.front() * 1e6, reps};
}

OutputCounts count_output(const io::CddMatrix& output) {
  OutputCounts counts;
  std::vector<bool> in_linearity(output.rows.size(), false);
  for (const std::size_t i : output.linearity) {
    if (i < in_linearity.size()) in_linearity[i] = true;
  }
  for (std::size_t i = 0; i < output.rows.size(); ++i) {
    const std::vector<Rational>& row = output.rows[i];
    if (row.empty()) continue;
    const bool trivial =
        std::all_of(row.begin() + 1, row.end(), [](const Rational& x) { return sgn(x) == 0; });
    if (trivial) continue;
    if (in_linearity[i]) {
      ++counts.n_lin;
    } else if (output.representation == io::Representation::V && sgn(row.front()) != 0) {
      ++counts.n_vertices;
    } else {
      ++counts.n_out;
    }
  }
  return counts;
}

std::string benchmark_line(const std::string& file, const std::string& direction,
                           const OutputCounts& counts, const BenchmarkTimes& times) {
  const std::size_t slash = file.rfind('/');
  const std::string base = slash == std::string::npos ? file : file.substr(slash + 1);
  char numbers[160];
  std::snprintf(numbers, sizeof numbers, "\t%ld\t%ld\t%.3f\t%.3f\t%ld\n", counts.n_out,
                counts.n_lin, times.median_us, times.min_us, times.reps);
  return "polycone\t" + base + "\t" + direction + numbers;
}

}  // namespace polycone::cli
