// bench_analysis: per call, in the same run, polycone's form-closure test (4 to 12 contacts,
// planar and spatial), its analysis of scenes with 0 to 12 "any" contacts, and the contact
// wrench cone of 2 to 6 contacts with 4- and 8-edge pyramids, each against the same question
// answered through cddlib (its LP, and the plain expansion and conversion of every piece).
//
// Benchmarks record; they never fail on time. The exit code is nonzero only for a usage
// error or an unwritable --markdown file. Disagreements are printed loudly.
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "analysis_sections.hpp"
#include "bench_util.hpp"
#include "report.hpp"

namespace polycone::bench {
namespace {

constexpr const char* kUsage =
    "usage: bench_analysis [options]\n"
    "  --quick            fewer sizes and cases (a smoke test)\n"
    "  --sections LIST    comma-separated subset of closure,any,cwc (all)\n"
    "  --filter REGEX     only rows whose name matches (e.g. \"spatial\", \"any0[0-6]\",\n"
    "                     \"cwc_k[23]\"; form-closure rows are named \"planar k7\")\n"
    "  --max-seconds S    skip a tool on the larger sizes of a family once its warm-up took\n"
    "                     more than S seconds on a smaller one (3: the costs grow 2-10x\n"
    "                     per size, so the next one would take 6-30 s)\n"
    "  --cdd-solver S     dual (dd_DualSimplex, cddlib's default) or criss (dd_CrissCross)\n"
    "  --markdown FILE    also write the tables and the disagreements to FILE\n"
    "env: BENCH_TARGET (seconds of timed batches, 0.3), BENCH_LONG (single sample above, 1.0)\n";

struct Options {
  Options() { ctx.max_seconds = 3; }
  SectionContext ctx;
  std::string filter;
  std::set<std::string> sections{"closure", "any", "cwc"};
  std::string markdown;
};

[[noreturn]] void usage_error(const std::string& why) {
  std::cerr << "bench_analysis: " << why << "\n" << kUsage;
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  auto value = [&](int& i) -> std::string {
    if (i + 1 >= argc) usage_error(std::string(argv[i]) + " needs a value");
    return argv[++i];
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") {
      o.ctx.quick = true;
    } else if (a == "--sections") {
      o.sections.clear();
      std::stringstream ss(value(i));
      for (std::string s; std::getline(ss, s, ',');) {
        if (s != "closure" && s != "any" && s != "cwc") usage_error("unknown section " + s);
        o.sections.insert(s);
      }
    } else if (a == "--filter") {
      o.filter = value(i);
    } else if (a == "--max-seconds") {
      o.ctx.max_seconds = std::atof(value(i).c_str());
    } else if (a == "--cdd-solver") {
      const std::string s = value(i);
      if (s != "dual" && s != "criss") usage_error("--cdd-solver is dual or criss");
      o.ctx.solver = s == "dual" ? CddSolver::dual_simplex : CddSolver::criss_cross;
    } else if (a == "--markdown") {
      o.markdown = value(i);
    } else if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      std::exit(0);
    } else {
      usage_error("unknown option " + a);
    }
  }
  return o;
}

int run(int argc, char** argv, Options& opt) {
  opt.ctx.config = TimingConfig::from_environment();
  opt.ctx.filter = std::regex(opt.filter);
  const std::string head = run_header(argc, argv, opt.ctx.config, opt.ctx.max_seconds);
  std::cout << head << std::flush;
  const double start = now_seconds();
  std::vector<SectionOutput> parts;
  if (opt.sections.count("closure")) parts.push_back(run_closure_section(opt.ctx));
  if (opt.sections.count("any")) parts.push_back(run_any_section(opt.ctx));
  if (opt.sections.count("cwc")) parts.push_back(run_cwc_section(opt.ctx));
  std::ostringstream md;
  md << head;
  std::vector<std::string> problems;
  for (const auto& p : parts) {
    md << "### " << p.title << "\n\n"
       << p.notes << "\n"
       << p.table << "\n"
       << "Geometric-mean time ratios, (n) = number of rows:\n\n"
       << p.geomeans << "\n";
    problems.insert(problems.end(), p.problems.begin(), p.problems.end());
  }
  std::ostringstream tail;
  tail << "Wall time of the run: " << format_time(now_seconds() - start) << "\n\n"
       << "Disagreements and errors:\n\n";
  if (problems.empty()) tail << "none\n";
  for (const auto& p : problems) tail << "- " << p << "\n";
  std::cout << "\n";
  for (const auto& p : parts)
    std::cout << p.title << ", geometric-mean time ratios:\n\n" << p.geomeans << "\n";
  std::cout << tail.str();
  for (const auto& p : problems)
    if (p.rfind("**EXACT", 0) == 0) std::cerr << "bench_analysis: " << p << "\n";
  if (!opt.markdown.empty()) {
    std::ofstream f(opt.markdown);
    f << md.str() << tail.str();
    if (!f) {
      std::cerr << "bench_analysis: cannot write " << opt.markdown << "\n";
      return 1;
    }
  }
  return 0;
}

}  // namespace
}  // namespace polycone::bench

int main(int argc, char** argv) {
  auto options = polycone::bench::parse(argc, argv);
  try {
    return polycone::bench::run(argc, argv, options);
  } catch (const std::regex_error& e) {
    std::cerr << "bench_analysis: bad --filter: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "bench_analysis: " << e.what() << "\n";
    return 1;
  }
}
