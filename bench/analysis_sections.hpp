#pragma once
// The three parts of bench_analysis, each a table printed row by row as it runs:
// form closure, the analysis of scenes with "any" contacts, and contact wrench cones.
#include <regex>
#include <string>
#include <vector>

#include "cdd_questions.hpp"
#include "timing.hpp"

namespace polycone::bench {

struct SectionContext {
  TimingConfig config;
  bool quick = false;
  std::regex filter;  ///< searched in a row's name
  /// A tool whose warm-up took more than this on one size of a family is skipped on the
  /// larger sizes.
  double max_seconds = 10;
  CddSolver solver = CddSolver::dual_simplex;
};

struct SectionOutput {
  std::string title;
  std::string table;     ///< markdown, with its header
  std::string geomeans;  ///< markdown table of geometric-mean ratios
  std::string notes;     ///< what the columns mean
  /// Disagreements and errors, one line each; those of exact tools start "**EXACT".
  std::vector<std::string> problems;
};

SectionOutput run_closure_section(const SectionContext& ctx);
SectionOutput run_any_section(const SectionContext& ctx);
SectionOutput run_cwc_section(const SectionContext& ctx);

}  // namespace polycone::bench
