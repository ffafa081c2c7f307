#include "bench_util.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

namespace polycone::bench {

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      return colon == std::string::npos ? line : line.substr(colon + 2);
    }
  return "unknown";
}

std::string run_header(int argc, char** argv, const TimingConfig& config, double max_seconds) {
  std::ostringstream head;
  head << "Command: `";
  for (int i = 0; i < argc; ++i) head << (i ? " " : "") << argv[i];
  head << "`\n\nMachine: " << std::thread::hardware_concurrency() << " hardware threads, "
       << cpu_model() << "; BENCH_TARGET=" << config.target_seconds
       << " s, BENCH_LONG=" << config.long_seconds << " s, --max-seconds " << max_seconds << "\n\n";
  return head.str();
}

std::string format_ratio(double r) {
  if (!(r > 0) || !std::isfinite(r)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", r);
  return buf;
}

std::string counts_text(const Counts& c) {
  return std::to_string(c.out) + (c.lin ? "+" + std::to_string(c.lin) : "");
}

bool ToolRun::failed() const {
  for (const auto& a : answers)
    if (!a.ok) return true;
  return false;
}

ToolRun run_cases(std::size_t cases, const std::function<CddAnswer(std::size_t, double*)>& ask,
                  const TimingConfig& config) {
  ToolRun run;
  run.ran = true;
  double first = 0;
  for (std::size_t i = 0; i < cases; ++i) run.answers.push_back(ask(i, &first));
  run.first_seconds = first;
  if (run.failed()) return run;  // its time would mean nothing
  run.timing = measure(
      [&] {
        double s = 0;
        for (std::size_t i = 0; i < cases; ++i) ask(i, &s);
        return s;
      },
      first, config);
  return run;
}

}  // namespace polycone::bench
