// bench_decisions: the paper's decisions NONZERO, ELEMENT and SUBSET on robotics sizes (R^3
// and R^6, 4 to 50 rows), per call: polycone's LP path against its conversion path, and
// against cddlib's LP (dd_LPSolve, GMP and double) on the same questions in the same run.
//
// Benchmarks record; they never fail on time. The exit code is nonzero only for a usage
// error or an unwritable --markdown file. Disagreements are printed loudly.
#include <array>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "bench_util.hpp"
#include "cdd_questions.hpp"
#include "decision_instances.hpp"
#include "polycone/cone/decisions.hpp"
#include "report.hpp"
#include "timing.hpp"

namespace polycone::bench {
namespace {

constexpr const char* kUsage =
    "usage: bench_decisions [options]\n"
    "  --quick            three sizes, three cases each (a smoke test, a few seconds)\n"
    "  --filter REGEX     only sets whose \"QUESTION D m\" (e.g. \"ELEMENT 6 50\") matches\n"
    "  --cdd-solver S     dual (dd_DualSimplex, cddlib's default) or criss (dd_CrissCross)\n"
    "  --cdd-element F    cddlib's ELEMENT LP (also in SUBSET f-s): feasibility (in the\n"
    "                     multipliers, the default) or farkas (in R^n, over the polar)\n"
    "  --max-seconds S    skip a tool on the larger sets of a question and dimension once its\n"
    "                     warm-up took more than S seconds on a smaller one (10)\n"
    "  --markdown FILE    also write the tables and the disagreements to FILE\n"
    "env: BENCH_TARGET (seconds of timed batches, 0.3), BENCH_LONG (single sample above, 1.0)\n";

// The compared tools, in table order; the first is the reference for the answers.
enum class DTool { pc_lp, pc_conversion, cdd_gmp, cdd_float };
constexpr std::array<DTool, 4> kDTools{DTool::pc_lp, DTool::pc_conversion, DTool::cdd_gmp,
                                       DTool::cdd_float};
const char* dtool_name(DTool t) {
  constexpr const char* names[] = {"pc_lp", "pc_conv", "cdd_gmp", "cdd_f"};
  return names[static_cast<int>(t)];
}

struct Options {
  bool quick = false;
  std::string filter;
  CddSolver solver = CddSolver::dual_simplex;
  ElementLp element = ElementLp::feasibility;
  double max_seconds = 10;
  std::string markdown;
};

[[noreturn]] void usage_error(const std::string& why) {
  std::cerr << "bench_decisions: " << why << "\n" << kUsage;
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
      o.quick = true;
    } else if (a == "--filter") {
      o.filter = value(i);
    } else if (a == "--cdd-solver") {
      const std::string s = value(i);
      if (s != "dual" && s != "criss") usage_error("--cdd-solver is dual or criss");
      o.solver = s == "dual" ? CddSolver::dual_simplex : CddSolver::criss_cross;
    } else if (a == "--cdd-element") {
      const std::string s = value(i);
      if (s != "feasibility" && s != "farkas")
        usage_error("--cdd-element is feasibility or farkas");
      o.element = s == "farkas" ? ElementLp::farkas : ElementLp::feasibility;
    } else if (a == "--max-seconds") {
      o.max_seconds = std::atof(value(i).c_str());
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

// polycone's answer to case c with `method`, on cones built fresh (outside the clock), so
// that no cached conversion of an earlier call is reused. The result (with its certificate)
// is freed after the clock stops, as cddlib's LP data is.
CddAnswer ask_polycone(const DecisionSet& set, const DecisionCase& c, Method method,
                       double* seconds) {
  CddAnswer out;
  try {
    switch (set.question) {
      case Question::nonzero: {
        const Cone a = Cone::from_face(c.face);
        const double t0 = now_seconds();
        const auto r = is_nonzero(a, method);
        *seconds += now_seconds() - t0;
        out.yes = r.nonzero;
        break;
      }
      case Question::element: {
        const Cone a = Cone::from_span(c.span);
        const double t0 = now_seconds();
        const auto r = contains(a, c.point, method);
        *seconds += now_seconds() - t0;
        out.yes = r.contains;
        break;
      }
      case Question::subset_face_face:
      case Question::subset_face_span: {
        const Cone a = Cone::from_face(c.face);
        const Cone b = set.question == Question::subset_face_face ? Cone::from_face(c.face_b)
                                                                  : Cone::from_span(c.span);
        const double t0 = now_seconds();
        const auto r = is_subset(a, b, method);
        *seconds += now_seconds() - t0;
        out.yes = r.subset;
        break;
      }
    }
  } catch (const std::exception& e) {
    out.ok = false;
    out.note = e.what();
  }
  return out;
}

std::vector<CddQuestionPtr> cdd_questions(const DecisionSet& set, bool gmp, CddSolver solver,
                                          ElementLp lp) {
  std::vector<CddQuestionPtr> qs;
  for (const auto& c : set.cases) switch (set.question) {
      case Question::nonzero:
        qs.push_back(gmp ? cdd_gmp::nonzero(c.face, solver) : cdd_float::nonzero(c.face, solver));
        break;
      case Question::element:
        qs.push_back(gmp ? cdd_gmp::element(c.span, c.point, solver, lp)
                         : cdd_float::element(c.span, c.point, solver, lp));
        break;
      case Question::subset_face_face:
        qs.push_back(gmp ? cdd_gmp::subset(c.face, c.face_b, solver)
                         : cdd_float::subset(c.face, c.face_b, solver));
        break;
      case Question::subset_face_span:
        qs.push_back(gmp ? cdd_gmp::subset(c.face, c.span, solver, lp)
                         : cdd_float::subset(c.face, c.span, solver, lp));
        break;
    }
  return qs;
}

ToolRun run_tool(DTool t, const DecisionSet& set, const Options& opt, const TimingConfig& config) {
  const std::size_t n = set.cases.size();
  if (t == DTool::pc_lp || t == DTool::pc_conversion) {
    const Method method = t == DTool::pc_lp ? Method::lp : Method::conversion;
    return run_cases(
        n, [&](std::size_t i, double* s) { return ask_polycone(set, set.cases[i], method, s); },
        config);
  }
  const std::vector<CddQuestionPtr> qs =
      cdd_questions(set, t == DTool::cdd_gmp, opt.solver, opt.element);
  return run_cases(
      n, [&](std::size_t i, double* s) { return qs[i]->answer(s); }, config);
}

struct SetResult {
  const DecisionSet* set = nullptr;
  std::array<ToolRun, 4> runs;
  std::size_t yes = 0, no = 0;  ///< by the reference (pc_lp)
  std::array<bool, 4> wrong{};  ///< some answer differs from the reference, or an error
  const ToolRun& of(DTool t) const { return runs[static_cast<std::size_t>(t)]; }
};

std::string set_label(const DecisionSet& s) {
  return std::string(question_name(s.question)) + " " + std::to_string(s.dim) + " " +
         std::to_string(s.rows);
}

// Compares every tool's answers with pc_lp's; one line per disagreement or error.
void check(SetResult& r, std::vector<std::string>& problems) {
  const ToolRun& ref = r.of(DTool::pc_lp);
  for (std::size_t i = 0; i < ref.answers.size(); ++i)
    if (ref.answers[i].ok) (ref.answers[i].yes ? r.yes : r.no)++;
  for (DTool t : kDTools) {
    const ToolRun& run = r.of(t);
    if (!run.ran) continue;
    for (std::size_t i = 0; i < run.answers.size(); ++i) {
      const CddAnswer& a = run.answers[i];
      const CddAnswer& b = ref.answers[i];
      std::string what;
      if (!a.ok)
        what = std::string("error: ") + a.note;
      else if (b.ok && a.yes != b.yes)
        what = std::string(a.yes ? "yes" : "no") + ", pc_lp " + (b.yes ? "yes" : "no");
      if (what.empty()) continue;
      r.wrong[static_cast<std::size_t>(t)] = true;
      const bool exact = t != DTool::cdd_float;
      problems.push_back(std::string(exact ? "**EXACT DISAGREEMENT** " : "") + set_label(*r.set) +
                         " case " + std::to_string(i) + " (" + r.set->cases[i].kind +
                         "): " + dtool_name(t) + " " + what);
    }
  }
}

std::string time_cell(const SetResult& r, DTool t) {
  const ToolRun& run = r.of(t);
  if (!run.ran) return "skip";
  if (run.failed()) return "error";
  return format_time(run.per_question()) + (r.wrong[static_cast<std::size_t>(t)] ? "!" : "");
}

double ratio(const SetResult& r, DTool num, DTool den) {
  const ToolRun& a = r.of(num);
  const ToolRun& b = r.of(den);
  if (!a.ran || !b.ran || r.wrong[static_cast<std::size_t>(num)] ||
      r.wrong[static_cast<std::size_t>(den)] || b.per_question() <= 0)
    return 0;
  return a.per_question() / b.per_question();
}

constexpr std::array<std::pair<DTool, DTool>, 4> kRatios{
    std::pair{DTool::pc_conversion, DTool::pc_lp}, std::pair{DTool::cdd_gmp, DTool::pc_lp},
    std::pair{DTool::cdd_float, DTool::pc_lp}, std::pair{DTool::cdd_gmp, DTool::pc_conversion}};

std::string table_header() {
  return "| question | D | m | yes/no | pc_lp | pc_conv | cdd_gmp | cdd_f | conv/lp | gmp/lp | "
         "f/lp | gmp/conv |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
}

std::string table_row(const SetResult& r) {
  std::ostringstream s;
  s << "| " << question_name(r.set->question) << " | " << r.set->dim << " | " << r.set->rows
    << " | " << r.yes << "/" << r.no;
  for (DTool t : kDTools) s << " | " << time_cell(r, t);
  for (const auto& [num, den] : kRatios) s << " | " << format_ratio(ratio(r, num, den));
  s << " |\n";
  return s.str();
}

// Geometric means per question and dimension, per question, and over everything.
std::string geomean_table(const std::vector<SetResult>& results) {
  std::map<std::tuple<int, std::size_t>, std::array<GeoMean, 4>> by;  // (question, dim); dim 0: all
  for (const auto& r : results)
    for (std::size_t d : {r.set->dim, std::size_t{0}})
      for (int q : {static_cast<int>(r.set->question), 99})
        for (std::size_t k = 0; k < kRatios.size(); ++k)
          by[{q, d}][k].add(ratio(r, kRatios[k].first, kRatios[k].second));
  std::ostringstream s;
  s << "| question | D | conv/lp (n) | gmp/lp (n) | f/lp (n) | gmp/conv (n) |\n"
       "|---|---|---|---|---|---|\n";
  for (const auto& [key, means] : by) {
    const auto [q, d] = key;
    s << "| " << (q == 99 ? "all" : question_name(static_cast<Question>(q))) << " | "
      << (d ? std::to_string(d) : "all");
    for (const auto& g : means) s << " | " << g.cell();
    s << " |\n";
  }
  return s.str();
}

int run(int argc, char** argv, const Options& opt) {
  const TimingConfig config = TimingConfig::from_environment();
  const std::regex filter(opt.filter);
  std::vector<DecisionSet> sets;
  for (auto& s : decision_sets(opt.quick))
    if (std::regex_search(set_label(s), filter)) sets.push_back(std::move(s));

  const std::string head =
      run_header(argc, argv, config, opt.max_seconds) + "cddlib LP solver: " +
      (opt.solver == CddSolver::dual_simplex ? "dd_DualSimplex" : "dd_CrissCross") +
      "; ELEMENT LP: " + (opt.element == ElementLp::farkas ? "farkas" : "feasibility") + "\n\n";
  std::cout << head << table_header() << std::flush;
  std::map<std::tuple<DTool, int, std::size_t>, std::string> over_limit;  // -> where
  std::vector<SetResult> results;
  std::vector<std::string> problems;
  const double start = now_seconds();
  for (std::size_t k = 0; k < sets.size(); ++k) {
    const DecisionSet& set = sets[k];
    std::cerr << "[" << k + 1 << "/" << sets.size() << "] " << set_label(set) << std::endl;
    SetResult r;
    r.set = &set;
    for (DTool t : kDTools) {
      const auto key = std::make_tuple(t, static_cast<int>(set.question), set.dim);
      ToolRun& run = r.runs[static_cast<std::size_t>(t)];
      if (over_limit.count(key)) continue;  // skipped: over --max-seconds on a smaller set
      run = run_tool(t, set, opt, config);
      if (run.first_seconds > opt.max_seconds) over_limit[key] = set_label(set);
    }
    check(r, problems);
    std::cout << table_row(r) << std::flush;
    results.push_back(std::move(r));
  }
  std::ostringstream tail;
  tail << "\nWall time of the run: " << format_time(now_seconds() - start) << "\n\n"
       << "Times are per question (one call answering every case of the set, divided by the "
          "number of cases); `!` marks a tool with a wrong answer or an error in the set, "
          "whose ratios are left out. Geometric-mean time ratios (> 1: the denominator is "
          "faster), (n) = number of sets:\n\n"
       << geomean_table(results) << "\nDisagreements with pc_lp and errors:\n\n";
  std::size_t yes = 0, no = 0;
  for (const auto& r : results) yes += r.yes, no += r.no;
  if (problems.empty()) tail << "none\n";
  for (const auto& p : problems) tail << "- " << p << "\n";
  tail << "\nAnswers (by pc_lp): " << yes << " yes, " << no << " no, over " << results.size()
       << " sets.\n";
  std::cout << tail.str();
  for (const auto& p : problems)
    if (p.rfind("**EXACT", 0) == 0) std::cerr << "bench_decisions: " << p << "\n";
  if (!opt.markdown.empty()) {
    std::ofstream md(opt.markdown);
    md << head << table_header();
    for (const auto& r : results) md << table_row(r);
    md << tail.str();
    if (!md) {
      std::cerr << "bench_decisions: cannot write " << opt.markdown << "\n";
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
    return polycone::bench::run(argc, argv, options);
  } catch (const std::regex_error& e) {
    std::cerr << "bench_decisions: bad --filter: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "bench_decisions: " << e.what() << "\n";
    return 1;
  }
}
