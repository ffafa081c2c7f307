#pragma once
// Small helpers shared by bench_decisions and bench_analysis: the machine line, ratios and
// their geometric means, markdown cells.
#include <cmath>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "cdd_questions.hpp"
#include "timing.hpp"
#include "tool_result.hpp"

namespace polycone::bench {

/// The CPU's model name from /proc/cpuinfo ("unknown" elsewhere).
std::string cpu_model();

/// "Command: `...`" and "Machine: ..." lines, as bench_convert writes them.
std::string run_header(int argc, char** argv, const TimingConfig& config, double max_seconds);

/// A ratio with three significant digits ("12.3", "0.456"); "-" if not finite or <= 0.
std::string format_ratio(double r);

/// "12" or, with lineality / equations, "12+1".
std::string counts_text(const Counts& c);

/// Geometric mean of positive ratios.
class GeoMean {
 public:
  void add(double ratio) {
    if (ratio > 0 && std::isfinite(ratio)) {
      log_sum_ += std::log(ratio);
      ++count_;
    }
  }
  std::size_t count() const { return count_; }
  double value() const { return count_ ? std::exp(log_sum_ / static_cast<double>(count_)) : 0; }
  /// "12.3 (7)", or "-" when empty.
  std::string cell() const {
    return count_ ? format_ratio(value()) + " (" + std::to_string(count_) + ")" : "-";
  }

 private:
  double log_sum_ = 0;
  std::size_t count_ = 0;
};

/// One tool on a set of yes/no questions: the answers of the warm-up call and the timing of
/// one call answering all of them.
struct ToolRun {
  bool ran = false;
  std::vector<CddAnswer> answers;
  Timing timing;
  double first_seconds = 0;  ///< the warm-up call, which --max-seconds looks at
  bool failed() const;       ///< some answer is an error
  /// Median seconds per question.
  double per_question() const {
    return answers.empty() ? 0 : timing.median_seconds / static_cast<double>(answers.size());
  }
};

/// One call answers every case: `ask(i, seconds)` answers case i and adds the seconds it
/// took (its own set-up excluded). Warm-up, then the yardstick's protocol (timing.hpp); not
/// timed when an answer is an error.
ToolRun run_cases(std::size_t cases, const std::function<CddAnswer(std::size_t, double*)>& ask,
                  const TimingConfig& config);

}  // namespace polycone::bench
