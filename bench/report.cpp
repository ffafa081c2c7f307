#include "report.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <utility>

namespace polycone::bench {

const char* tool_name(Tool t) {
  switch (t) {
    case Tool::polycone:
      return "polycone";
    case Tool::polycone_float:
      return "polycone_f";
    case Tool::cdd_float:
      return "cdd_f";
    case Tool::cdd_gmp:
      return "cdd_gmp";
  }
  return "?";
}

namespace {

std::string printf_string(const char* fmt, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, x);
  return buf;
}

std::string format_counts(const Counts& c) {
  std::string s = std::to_string(c.out);
  if (c.lin) s += '+' + std::to_string(c.lin);  // lineality dimension / equations, as "4+2"
  return s;
}

bool matches_expected(const Row& row, const Counts& c) {
  return !row.expected || (c.out == *row.expected && c.lin == 0);
}

// A tool's count, with '!' where it differs from the reference (for polycone exact: from
// the closed form) or, for cddlib GMP, where the rows themselves differ from polycone's.
std::string count_cell(const Row& row, Tool t) {
  const ToolResult& r = row.of(t);
  if (r.status == Status::skipped) return "skip";
  if (r.status == Status::error) return "error";
  const auto ref = reference_counts(row);
  bool wrong = ref && r.counts != *ref;
  if (t == Tool::polycone) wrong = !matches_expected(row, r.counts);
  if (t == Tool::cdd_gmp && row.rows_differ) wrong = true;
  return format_counts(r.counts) + (wrong ? "!" : "");
}

std::string time_cell(const ToolResult& r) {
  if (r.status == Status::skipped) return "skip";
  if (r.status == Status::error) return "error";
  return format_time(r.timing.median_seconds);
}

bool usable(const Row& row, Tool t) {
  const ToolResult& r = row.of(t);
  const auto ref = reference_counts(row);
  return r.status == Status::ok && ref && r.counts == *ref && r.timing.median_seconds > 0;
}

std::optional<double> ratio(const Row& row, Tool t) {
  if (!usable(row, Tool::polycone) || !usable(row, t)) return std::nullopt;
  return row.of(t).timing.median_seconds / row.of(Tool::polycone).timing.median_seconds;
}

std::string format_ratio(std::optional<double> r) {
  if (!r) return "-";
  return printf_string(*r < 10 ? "%.2f" : (*r < 100 ? "%.1f" : "%.0f"), *r);
}

struct GeoMean {
  double log_sum = 0;
  std::size_t n = 0;
  void add(std::optional<double> r) {
    if (!r) return;
    log_sum += std::log(*r);
    ++n;
  }
  std::string str() const {
    return n ? format_ratio(std::exp(log_sum / n)) + " (" + std::to_string(n) + ")" : "-";
  }
};

}  // namespace

std::string format_time(double s) {
  if (s < 1e-3) return printf_string("%.3g", s * 1e6) + "us";
  if (s < 1) return printf_string("%.3g", s * 1e3) + "ms";
  return printf_string("%.3g", s) + "s";
}

std::optional<Counts> reference_counts(const Row& row) {
  for (Tool t : {Tool::polycone, Tool::cdd_gmp})
    if (row.of(t).status == Status::ok) return row.of(t).counts;
  return std::nullopt;
}

std::string table_header() {
  return "| instance | dir | D | m_in | exp | n_out | n pc_f | n cdd_f | n cdd_gmp | polycone "
         "| arith | peak | pc_f | cdd_f | cdd_gmp | gmp/pc | f/pc |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
}

std::string table_row(const Row& row) {
  const ToolResult& pc = row.of(Tool::polycone);
  std::ostringstream o;
  o << "| " << row.name << " | " << direction_name(row.direction) << " | " << row.dim << " | "
    << row.input_rows << " | " << (row.expected ? std::to_string(*row.expected) : "-");
  for (Tool t : kTools) o << " | " << count_cell(row, t);
  o << " | " << time_cell(pc) << " | " << (pc.status == Status::ok ? pc.arithmetic : "-") << " | "
    << (pc.status == Status::ok ? std::to_string(pc.peak_rays) : "-");
  for (Tool t : {Tool::polycone_float, Tool::cdd_float, Tool::cdd_gmp})
    o << " | " << time_cell(row.of(t));
  o << " | " << format_ratio(ratio(row, Tool::cdd_gmp)) << " | "
    << format_ratio(ratio(row, Tool::cdd_float)) << " |\n";
  return o.str();
}

std::string geomean_table(const std::vector<Row>& rows) {
  // Families keep the order of their first appearance; "all" sums up each direction.
  std::vector<std::pair<std::string, Direction>> keys;
  std::map<std::pair<std::string, Direction>, std::array<GeoMean, 3>> means;
  auto add = [&](const std::string& family, const Row& row) {
    const auto key = std::make_pair(family, row.direction);
    if (!means.count(key)) keys.push_back(key);
    auto& m = means[key];
    m[0].add(ratio(row, Tool::cdd_gmp));
    m[1].add(ratio(row, Tool::cdd_float));
    m[2].add(ratio(row, Tool::polycone_float));
  };
  for (const Row& row : rows) add(row.family, row);
  for (Direction d : {Direction::h_to_v, Direction::v_to_h})
    for (const Row& row : rows)
      if (row.direction == d) add("all", row);
  std::ostringstream o;
  o << "| family | dir | cdd_gmp/polycone (n) | cdd_f/polycone (n) | polycone_f/polycone (n) |\n"
    << "|---|---|---|---|---|\n";
  for (const auto& key : keys) {
    const auto& m = means[key];
    o << "| " << key.first << " | " << direction_name(key.second) << " | " << m[0].str() << " | "
      << m[1].str() << " | " << m[2].str() << " |\n";
  }
  return o.str();
}

std::string disagreements(const std::vector<Row>& rows) {
  std::ostringstream o;
  for (const Row& row : rows) {
    const std::string where = row.name + " " + direction_name(row.direction);
    const ToolResult& pc = row.of(Tool::polycone);
    if (pc.status == Status::ok && !matches_expected(row, pc.counts))
      o << "- " << where << " polycone: got " << format_counts(pc.counts) << ", closed form "
        << *row.expected << "\n";
    const auto ref = reference_counts(row);
    for (Tool t : kTools) {
      const ToolResult& r = row.of(t);
      if (r.status == Status::error)
        o << "- " << where << " " << tool_name(t) << ": error (" << r.note << ")\n";
      else if (r.status == Status::ok && t != Tool::polycone && ref && r.counts != *ref)
        o << "- " << where << " " << tool_name(t) << ": got " << format_counts(r.counts)
          << ", polycone " << format_counts(*ref) << "\n";
    }
    if (row.rows_differ)
      o << "- " << where << " cdd_gmp: same count as polycone but different rows\n";
  }
  std::string s = o.str();
  if (s.empty()) s = "none\n";
  std::size_t compared = 0, differ = 0;
  for (const Row& row : rows) {
    compared += row.rows_compared;
    differ += row.rows_differ;
  }
  return s +
         "\nRow by row (pointed outputs, no equations): polycone exact and cdd_gmp compared on " +
         std::to_string(compared) + " of " + std::to_string(rows.size()) + " instances, " +
         std::to_string(differ) + " differ.\n";
}

}  // namespace polycone::bench
