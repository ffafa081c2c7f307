// bench_convert: times polycone's cone conversion in-process against cddlib's own library,
// double and GMP, on the same inputs in the same run, and prints the ratios.
//
// Benchmarks record; they never fail on time. The exit code is nonzero only for a usage
// error, an unwritable --markdown file, or (--float-check) a verified answer that differs
// from the exact one.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "cdd_runner.hpp"
#include "instances.hpp"
#include "polycone/cone/float_verification.hpp"
#include "polycone/io/cdd_cone.hpp"
#include "polycone/io/cdd_file.hpp"
#include "polycone_runner.hpp"
#include "report.hpp"
#include "timing.hpp"

namespace polycone::bench {
namespace {

constexpr const char* kUsage =
    "usage: bench_convert [options]\n"
    "  --quick              small sizes only (a smoke test, well under a minute)\n"
    "  --filter REGEX       only instances whose \"name dir\" (e.g. \"cube_d06 HtoV\")\n"
    "                       matches REGEX (std::regex, ECMAScript, searched)\n"
    "  --max-seconds S      skip a tool on the larger sizes of a family and direction once\n"
    "                       its warm-up took more than S seconds on a smaller one (10)\n"
    "  --tools LIST         comma-separated subset of polycone,polycone_f,cdd_f,cdd_gmp\n"
    "  --markdown FILE      also write the table, geometric means and disagreements\n"
    "  --write-instances DIR  write the selected inputs as cdd .ine/.ext files and exit\n"
    "  --list               list the selected instances and exit\n"
    "  --float-check        instead: the exact conversion, the double path, and the double\n"
    "                       path verified exactly (float_verification.hpp) on each instance:\n"
    "                       times, and whether the double answer was certified or why not\n"
    "env: BENCH_TARGET (seconds of timed batches, 0.3), BENCH_LONG (single sample above,\n"
    "     1.0), CDD_ROWSCALE=0 (no row scaling for cdd_f), as in /work/shared/bench.\n";

struct Options {
  bool quick = false;
  std::string filter;
  double max_seconds = 10;
  std::set<Tool> tools{Tool::polycone, Tool::polycone_float, Tool::cdd_float, Tool::cdd_gmp};
  std::string markdown;
  std::string write_dir;
  bool list = false;
  bool float_check = false;
  std::string command_line;
};

[[noreturn]] void usage_error(const std::string& why) {
  std::cerr << "bench_convert: " << why << "\n" << kUsage;
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 0; i < argc; ++i) o.command_line += (i ? " " : "") + std::string(argv[i]);
  auto value = [&](int& i) -> std::string {
    if (i + 1 >= argc) usage_error(std::string(argv[i]) + " needs a value");
    return argv[++i];
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") {
      o.quick = true;
    } else if (a == "--filter") {
      o.filter = value(i);
    } else if (a == "--max-seconds") {
      o.max_seconds = std::atof(value(i).c_str());
    } else if (a == "--markdown") {
      o.markdown = value(i);
    } else if (a == "--write-instances") {
      o.write_dir = value(i);
    } else if (a == "--list") {
      o.list = true;
    } else if (a == "--float-check") {
      o.float_check = true;
    } else if (a == "--tools") {
      o.tools.clear();
      std::stringstream ss(value(i));
      for (std::string name; std::getline(ss, name, ',');) {
        bool found = false;
        for (Tool t : kTools)
          if (name == tool_name(t)) o.tools.insert(t), found = true;
        if (!found) usage_error("unknown tool " + name);
      }
    } else if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      std::exit(0);
    } else {
      usage_error("unknown option " + a);
    }
  }
  return o;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      return colon == std::string::npos ? line : line.substr(colon + 2);
    }
  return "unknown";
}

ToolResult run_tool(Tool t, const Instance& in, const TimingConfig& config) {
  switch (t) {
    case Tool::polycone:
      return run_polycone(in, config);
    case Tool::polycone_float:
      return run_polycone_float(in, config);
    case Tool::cdd_float:
      return run_cdd_float(in, config);
    case Tool::cdd_gmp:
      return run_cdd_gmp(in, config);
  }
  return {};
}

void write_instance(const std::string& dir, const InstanceSpec& spec, const Instance& in) {
  const bool h = in.direction == Direction::h_to_v;
  io::CddMatrix m = h ? io::cdd_matrix_of(in.face, true) : io::cdd_matrix_of(in.span, true);
  m.number_type = io::NumberType::integer;
  const std::string path = dir + "/" + spec.name + (h ? ".ine" : ".ext");
  std::ofstream out(path);
  io::write_cdd(out, m);
  if (!out) usage_error("cannot write " + path);
}

// ---- --float-check ----------------------------------------------------------------

std::vector<std::vector<double>> as_double(const Matrix& m) {
  std::vector<std::vector<double>> out(m.size());
  for (std::size_t i = 0; i < m.size(); ++i)
    for (const auto& x : m[i]) out[i].push_back(x.get_d());
  return out;
}

// The kind of a failure message of the verification, for the summary.
std::string failure_kind(const std::string& failure) {
  for (const char* kind : {"degenerate", "not in the cone", "incomplete", "rank", "lineality",
                           "stopped", "found no", "cannot take"})
    if (failure.find(kind) != std::string::npos) return kind;
  return failure;
}

// The cost of the double path verified exactly against the exact conversion, and how often
// the verification declines (then the answer is the exact conversion's, after the double
// path and the check).
int run_float_check(const Options& opt, const std::vector<InstanceSpec>& specs,
                    const TimingConfig& config) {
  std::ostringstream out;
  out << "Command: `" << opt.command_line << "`\n\n"
      << "| instance | dir | D | m_in | n_out | exact | float | verified | verified/exact | "
         "verification |\n|---|---|---|---|---|---|---|---|---|---|\n";
  std::cout << out.str() << std::flush;
  std::map<std::string, int> outcomes;
  double log_all = 0, log_certified = 0;
  int n_all = 0, n_certified = 0, wrong = 0;
  for (std::size_t k = 0; k < specs.size(); ++k) {
    const InstanceSpec& spec = specs[k];
    std::cerr << "[" << k + 1 << "/" << specs.size() << "] " << spec.name << " "
              << direction_name(spec.direction) << std::endl;
    const Instance in = spec.build();
    const bool h = in.direction == Direction::h_to_v;
    const FloatFaceForm float_face{in.face.dim, as_double(in.face.inequalities),
                                   as_double(in.face.equalities)};
    const FloatSpanForm float_span{in.span.dim, as_double(in.span.rays), as_double(in.span.lines)};
    SpanForm exact_span, verified_span;
    FaceForm exact_face, verified_face;
    FloatVerification report;
    std::size_t n_out = 0;
    const auto timed = [](auto&& f) {
      const double start = now_seconds();
      f();
      return now_seconds() - start;
    };
    const auto exact = [&] {
      return timed([&] {
        if (h)
          exact_span = to_span_form(in.face);
        else
          exact_face = to_face_form(in.span);
      });
    };
    const auto floating = [&] {
      return timed([&] {
        if (h)
          n_out = to_span_form_float(float_face).rays.size();
        else
          n_out = to_face_form_float(float_span).inequalities.size();
      });
    };
    const auto verified = [&] {
      return timed([&] {
        if (h)
          verified_span = to_span_form_verified_float(in.face, {}, {}, &report);
        else
          verified_face = to_face_form_verified_float(in.span, {}, {}, &report);
      });
    };
    const Timing te = measure(exact, exact(), config);
    const Timing tf = measure(floating, floating(), config);
    const Timing tv = measure(verified, verified(), config);
    const bool same =
        h ? verified_span.rays == exact_span.rays && verified_span.lines == exact_span.lines
          : verified_face.inequalities == exact_face.inequalities &&
                verified_face.equalities == exact_face.equalities;
    wrong += !same;
    const std::string outcome = report.certified ? "certified" : failure_kind(report.failure);
    ++outcomes[outcome];
    const double ratio = tv.median_seconds / te.median_seconds;
    log_all += std::log(ratio);
    ++n_all;
    if (report.certified) log_certified += std::log(ratio), ++n_certified;
    std::ostringstream row;
    row << "| " << spec.name << " | " << direction_name(in.direction) << " | " << in.dim() << " | "
        << in.input_rows() << " | " << (h ? exact_span.rays.size() : exact_face.inequalities.size())
        << " | " << format_time(te.median_seconds) << " | " << format_time(tf.median_seconds)
        << " | " << format_time(tv.median_seconds) << " | " << std::setprecision(3) << ratio
        << " | " << (same ? "" : "ANSWER DIFFERS! ")
        << (report.certified ? "certified" : "declined: " + report.failure) << " |\n";
    std::cout << row.str() << std::flush;
    out << row.str();
  }
  std::ostringstream tail;
  tail << "\nOutcomes over " << n_all << " instances:";
  for (const auto& [what, count] : outcomes) tail << " " << what << " " << count << ";";
  tail << "\nGeometric mean of verified / exact: " << std::setprecision(3)
       << std::exp(log_all / std::max(n_all, 1)) << " over all, "
       << (n_certified ? std::exp(log_certified / n_certified) : 0.0) << " over the " << n_certified
       << " certified.\n"
       << "Answers different from the exact conversion's: " << wrong << "\n";
  std::cout << tail.str();
  out << tail.str();
  if (!opt.markdown.empty()) {
    std::ofstream md(opt.markdown);
    md << out.str();
    if (!md) {
      std::cerr << "bench_convert: cannot write " << opt.markdown << "\n";
      return 1;
    }
  }
  return wrong == 0 ? 0 : 1;
}

int run(const Options& opt) {
  const TimingConfig config = TimingConfig::from_environment();
  const std::regex filter(opt.filter);
  std::vector<InstanceSpec> specs;
  for (auto& s : all_instances(opt.quick))
    if (std::regex_search(s.name + " " + direction_name(s.direction), filter))
      specs.push_back(std::move(s));
  if (opt.list) {
    for (const auto& s : specs)
      std::cout << s.name << " " << direction_name(s.direction) << " " << s.family << "\n";
    return 0;
  }
  if (!opt.write_dir.empty()) {
    for (const auto& s : specs) write_instance(opt.write_dir, s, s.build());
    std::cout << "wrote " << specs.size() << " files to " << opt.write_dir << "\n";
    return 0;
  }

  if (opt.float_check) return run_float_check(opt, specs, config);

  std::ostringstream head;
  head << "Command: `" << opt.command_line << "`\n\n"
       << "Machine: " << std::thread::hardware_concurrency() << " hardware threads, " << cpu_model()
       << "; BENCH_TARGET=" << config.target_seconds << " s, BENCH_LONG=" << config.long_seconds
       << " s, --max-seconds " << opt.max_seconds << "\n\n";
  std::cout << head.str() << table_header() << std::flush;

  // (tool, family, direction) -> the instance on which the tool went over --max-seconds
  std::map<std::tuple<Tool, std::string, Direction>, std::string> over_limit;
  std::vector<Row> rows;
  const double start = now_seconds();
  for (std::size_t k = 0; k < specs.size(); ++k) {
    const InstanceSpec& spec = specs[k];
    std::cerr << "[" << k + 1 << "/" << specs.size() << "] " << spec.name << " "
              << direction_name(spec.direction) << std::endl;
    const Instance in = spec.build();
    Row row;
    row.name = spec.name;
    row.family = spec.family;
    row.direction = spec.direction;
    row.dim = in.dim();
    row.input_rows = in.input_rows();
    row.expected = spec.expected;
    for (Tool t : kTools) {
      ToolResult& r = row.of(t);
      const auto key = std::make_tuple(t, spec.family, spec.direction);
      if (!opt.tools.count(t)) {
        r.status = Status::skipped;
        r.note = "not selected";
      } else if (auto it = over_limit.find(key); it != over_limit.end()) {
        r.status = Status::skipped;
        r.note = "over --max-seconds on " + it->second;
      } else {
        r = run_tool(t, in, config);
        if (r.first_seconds > opt.max_seconds) over_limit[key] = spec.name;
      }
    }
    ToolResult& pc = row.of(Tool::polycone);
    ToolResult& gmp = row.of(Tool::cdd_gmp);
    if (pc.rows && gmp.rows && pc.counts == gmp.counts) {
      row.rows_compared = true;
      row.rows_differ = *pc.rows != *gmp.rows;
    }
    pc.rows.reset();  // the rows of the larger instances take memory; the verdict is kept
    gmp.rows.reset();
    std::cout << table_row(row) << std::flush;
    rows.push_back(std::move(row));
  }
  const double wall = now_seconds() - start;

  std::ostringstream tail;
  tail << "\nWall time of the run: " << format_time(wall) << "\n\n"
       << "Geometric-mean time ratios (> 1: polycone is faster), over the instances where "
          "both tools finished with polycone's counts; (n) = number of instances:\n\n"
       << geomean_table(rows) << "\nDisagreements and errors:\n\n"
       << disagreements(rows);
  std::cout << tail.str();
  if (!opt.markdown.empty()) {
    std::ofstream md(opt.markdown);
    md << head.str() << table_header();
    for (const Row& r : rows) md << table_row(r);
    md << tail.str();
    if (!md) {
      std::cerr << "bench_convert: cannot write " << opt.markdown << "\n";
      return 1;
    }
  }
  return 0;
}

}  // namespace
}  // namespace polycone::bench

int main(int argc, char** argv) {
  const auto options = polycone::bench::parse(argc, argv);
  try {
    return polycone::bench::run(options);
  } catch (const std::regex_error& e) {
    std::cerr << "bench_convert: bad --filter: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "bench_convert: " << e.what() << "\n";
    return 1;
  }
}
