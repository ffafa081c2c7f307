#pragma once
// The results table: one row per instance, counts and times of every tool, ratios to
// polycone; geometric-mean ratios per family and direction; the list of disagreements.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "instances.hpp"
#include "tool_result.hpp"

namespace polycone::bench {

struct Row {
  std::string name;
  std::string family;
  Direction direction = Direction::h_to_v;
  std::size_t dim = 0;
  std::size_t input_rows = 0;
  std::optional<std::size_t> expected;
  std::array<ToolResult, kToolCount> results;  ///< indexed by Tool
  /// polycone and cddlib GMP gave the same counts but different rows (see ToolResult::rows).
  bool rows_differ = false;
  /// Both gave rows to compare (no lineality / equations, same counts).
  bool rows_compared = false;

  const ToolResult& of(Tool t) const { return results[static_cast<std::size_t>(t)]; }
  ToolResult& of(Tool t) { return results[static_cast<std::size_t>(t)]; }
};

/// "30.1us", "1.37ms", "14.8s": three significant digits, like the yardstick's summary.
std::string format_time(double seconds);

/// The counts every tool is compared with: polycone exact, or cddlib GMP where polycone
/// did not finish. Empty when neither did.
std::optional<Counts> reference_counts(const Row& row);

/// Markdown table header (two lines) and one row.
std::string table_header();
std::string table_row(const Row& row);

/// Geometric means of cdd_gmp/polycone and cdd_f/polycone per family and direction, over
/// the rows where both tools finished with the reference counts.
std::string geomean_table(const std::vector<Row>& rows);

/// Every count that differs from the reference or the closed form, rows that differ,
/// and every error, one bullet each ("none" if there is nothing); then how many instances
/// had polycone's rows compared with cddlib GMP's.
std::string disagreements(const std::vector<Row>& rows);

}  // namespace polycone::bench
