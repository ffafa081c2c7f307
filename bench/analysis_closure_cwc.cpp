// bench_analysis: form closure (k frictionless contacts) and contact wrench cones.
#include <algorithm>
#include <array>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include "analysis_sections.hpp"
#include "bench_util.hpp"
#include "cdd_runner.hpp"
#include "polycone/analysis/displacements.hpp"
#include "polycone/analysis/forces.hpp"
#include "polycone/analysis/form_closure_test.hpp"
#include "report.hpp"
#include "scene_instances.hpp"

namespace polycone::bench {
namespace {

// ---- form closure -------------------------------------------------------------------------

enum class CTool { pc, pc_conversion, pc_test, pc_rows, cdd_dd, cdd_lp, cdd_f_lp };
constexpr std::array<CTool, 7> kCTools{CTool::pc,      CTool::pc_conversion, CTool::pc_test,
                                       CTool::pc_rows, CTool::cdd_dd,        CTool::cdd_lp,
                                       CTool::cdd_f_lp};
const char* ctool_name(CTool t) {
  constexpr const char* names[] = {"pc",         "pc_conv",    "pc_test", "pc_rows",
                                   "cdd_gmp_dd", "cdd_gmp_lp", "cdd_f_lp"};
  return names[static_cast<int>(t)];
}

// The rows d . dq <= 0 of a scene of single-normal contacts: cddlib's input.
FaceForm contact_rows(const Scene& scene) {
  FaceForm f{dof(scene.space), {}, {}};
  for (const auto& c : scene.contacts)
    for (const auto& n : c.normals)
      f.inequalities.push_back(contact_vector(scene.space, c.point, n));
  return f;
}

struct ClosureResult {
  const ClosureSet* set = nullptr;
  std::array<ToolRun, 7> runs;
  std::array<bool, 7> wrong{};
  std::size_t closed = 0, open = 0;
  const ToolRun& of(CTool t) const { return runs[static_cast<std::size_t>(t)]; }
};

std::string closure_label(const ClosureSet& s) {
  return std::string(space_name(s.space)) + " k" + std::to_string(s.contacts);
}

ToolRun run_closure_tool(CTool t, const ClosureSet& set, const std::vector<FaceForm>& rows,
                         const SectionContext& ctx) {
  const std::size_t n = set.cases.size();
  if (t == CTool::pc || t == CTool::pc_conversion) {
    AnalysisOptions options;
    if (t == CTool::pc_conversion) options.method = Method::conversion;
    return run_cases(
        n,
        [&](std::size_t i, double* s) {
          CddAnswer a;
          try {
            const double t0 = now_seconds();
            const FormClosure fc = form_closure(set.cases[i].scene, options);
            *s += now_seconds() - t0;
            a.yes = fc.closed;
          } catch (const std::exception& e) {
            a.ok = false;
            a.note = e.what();
          }
          return a;
        },
        ctx.config);
  }
  if (t == CTool::pc_test || t == CTool::pc_rows)
    return run_cases(
        n,
        [&](std::size_t i, double* s) {
          CddAnswer a;
          const double t0 = now_seconds();
          a.yes = t == CTool::pc_test ? is_form_closed(set.cases[i].scene)
                                      : is_form_closed(rows[i].inequalities, rows[i].dim);
          *s += now_seconds() - t0;
          return a;
        },
        ctx.config);
  if (t == CTool::cdd_dd)
    return run_cases(
        n,
        [&](std::size_t i, double* s) {
          const CddPieces p =
              cdd_gmp_pieces(rows[i].dim, rows[i].inequalities, {}, CddExpansion::form_closure);
          *s += p.seconds;
          return CddAnswer{p.ok, p.closed, p.note};
        },
        ctx.config);
  std::vector<CddQuestionPtr> qs;
  for (const auto& f : rows)
    qs.push_back(t == CTool::cdd_lp ? cdd_gmp::nonzero(f, ctx.solver)
                                    : cdd_float::nonzero(f, ctx.solver));
  return run_cases(
      n,
      [&](std::size_t i, double* s) {
        CddAnswer a = qs[i]->answer(s);
        a.yes = !a.yes;  // closed: the displacement cone is {0}
        return a;
      },
      ctx.config);
}

double closure_ratio(const ClosureResult& r, CTool num, CTool den = CTool::pc) {
  const ToolRun& a = r.of(num);
  const ToolRun& b = r.of(den);
  if (!a.ran || !b.ran || r.wrong[static_cast<std::size_t>(num)] ||
      r.wrong[static_cast<std::size_t>(den)] || b.per_question() <= 0)
    return 0;
  return a.per_question() / b.per_question();
}

std::string closure_row(const ClosureResult& r) {
  std::ostringstream s;
  s << "| " << space_name(r.set->space) << " | " << r.set->contacts << " | " << r.closed << "/"
    << r.open;
  for (CTool t : kCTools) {
    const ToolRun& run = r.of(t);
    s << " | "
      << (!run.ran       ? std::string("skip")
          : run.failed() ? std::string("error")
                         : format_time(run.per_question()) +
                               (r.wrong[static_cast<std::size_t>(t)] ? "!" : ""));
  }
  for (CTool t : {CTool::pc_conversion, CTool::cdd_dd, CTool::cdd_lp, CTool::cdd_f_lp})
    s << " | " << format_ratio(closure_ratio(r, t));
  s << " | " << format_ratio(closure_ratio(r, CTool::pc_rows, CTool::pc)) << " | "
    << format_ratio(closure_ratio(r, CTool::cdd_f_lp, CTool::pc_rows)) << " |\n";
  return s.str();
}

// ---- contact wrench cones -----------------------------------------------------------------

struct CwcResult {
  const SceneCase* c = nullptr;
  std::size_t generators = 0;
  Counts pc_counts;
  bool pc_ok = false, wrenches_ok = false;
  std::string pc_note;
  Timing pc, wrenches;
  double pc_first = 0;
  ToolResult gmp, flt;
  bool rows_compared = false, rows_differ = false;
};

std::string cdd_count_cell(const ToolResult& r, const Counts& ref, bool rows_differ = false) {
  if (r.status == Status::skipped) return "skip";
  if (r.status == Status::error) return "error";
  return counts_text(r.counts) + (r.counts != ref || rows_differ ? "!" : "");
}

std::string cdd_time_cell(const ToolResult& r) {
  if (r.status == Status::skipped) return "skip";
  if (r.status == Status::error) return "error";
  return format_time(r.timing.median_seconds);
}

double cwc_ratio(const CwcResult& r, const ToolResult& t) {
  if (!r.pc_ok || t.status != Status::ok || t.counts != r.pc_counts || r.pc.median_seconds <= 0)
    return 0;
  return t.timing.median_seconds / r.pc.median_seconds;
}

std::string cwc_row(const CwcResult& r) {
  std::ostringstream s;
  s << "| " << r.c->name << " | " << r.c->size << " | " << r.c->scene.friction_edges << " | "
    << r.generators << " | " << (r.pc_ok ? counts_text(r.pc_counts) : "error") << " | "
    << cdd_count_cell(r.gmp, r.pc_counts, r.rows_differ) << " | "
    << cdd_count_cell(r.flt, r.pc_counts) << " | "
    << (r.pc_ok ? format_time(r.pc.median_seconds) : "error") << " | "
    << (r.wrenches_ok ? format_time(r.wrenches.median_seconds) : "error") << " | "
    << cdd_time_cell(r.gmp) << " | " << cdd_time_cell(r.flt) << " | "
    << format_ratio(cwc_ratio(r, r.gmp)) << " | " << format_ratio(cwc_ratio(r, r.flt)) << " |\n";
  return s.str();
}

Matrix sorted_primitive(Matrix m) {
  for (auto& v : m) make_primitive(v);
  std::sort(m.begin(), m.end());
  return m;
}

}  // namespace

SectionOutput run_closure_section(const SectionContext& ctx) {
  SectionOutput out;
  out.title = "Form closure";
  const std::string header =
      "| space | k | closed/open | pc | pc_conv | pc_test | pc_rows | cdd_gmp_dd | cdd_gmp_lp | "
      "cdd_f_lp | conv/pc | dd/pc | lp/pc | f/pc | pc/rows | f/rows |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::cout << "\n" << header << std::flush;
  out.table = header;
  std::map<std::string, GeoMean> means[6];  // by space and "all"
  std::set<std::pair<CTool, Space>> over_limit;
  for (const ClosureSet& set : closure_sets(ctx.quick)) {
    if (!std::regex_search(closure_label(set), ctx.filter)) continue;
    std::cerr << "closure " << closure_label(set) << std::endl;
    std::vector<FaceForm> rows;
    for (const auto& c : set.cases) rows.push_back(contact_rows(c.scene));
    ClosureResult r;
    r.set = &set;
    for (CTool t : kCTools) {
      if (over_limit.count({t, set.space})) continue;
      r.runs[static_cast<std::size_t>(t)] = run_closure_tool(t, set, rows, ctx);
      if (r.of(t).first_seconds > ctx.max_seconds) over_limit.insert({t, set.space});
    }
    const ToolRun& ref = r.of(CTool::pc);
    for (const auto& a : ref.answers)
      if (a.ok) (a.yes ? r.closed : r.open)++;
    for (CTool t : kCTools) {
      const ToolRun& run = r.of(t);
      for (std::size_t i = 0; run.ran && i < run.answers.size(); ++i) {
        const CddAnswer& a = run.answers[i];
        const CddAnswer& b = ref.answers[i];
        if (a.ok && (!b.ok || a.yes == b.yes)) continue;
        r.wrong[static_cast<std::size_t>(t)] = true;
        out.problems.push_back(
            std::string(t == CTool::cdd_f_lp ? "" : "**EXACT DISAGREEMENT** ") + "closure " +
            set.cases[i].name + " (case " + std::to_string(i) + "): " + ctool_name(t) + " " +
            (a.ok ? std::string(a.yes ? "closed" : "open") + ", pc " + (b.yes ? "closed" : "open")
                  : "error: " + a.note));
      }
    }
    const std::string row = closure_row(r);
    std::cout << row << std::flush;
    out.table += row;
    int k = 0;
    for (CTool t : {CTool::pc_conversion, CTool::cdd_dd, CTool::cdd_lp, CTool::cdd_f_lp}) {
      means[k][space_name(set.space)].add(closure_ratio(r, t));
      means[k++]["all"].add(closure_ratio(r, t));
    }
    for (double v :
         {closure_ratio(r, CTool::pc_rows), closure_ratio(r, CTool::cdd_f_lp, CTool::pc_rows)}) {
      means[k][space_name(set.space)].add(v);
      means[k++]["all"].add(v);
    }
  }
  std::ostringstream g;
  g << "| space | conv/pc (n) | dd/pc (n) | lp/pc (n) | f/pc (n) | pc/rows (n) | f/rows (n) "
       "|\n|---|---|---|---|---|---|---|\n";
  for (const char* s : {"planar", "spatial", "all"})
    g << "| " << s << " | " << means[0][s].cell() << " | " << means[1][s].cell() << " | "
      << means[2][s].cell() << " | " << means[3][s].cell() << " | " << means[4][s].cell() << " | "
      << means[5][s].cell() << " |\n";
  out.geomeans = g.str();
  out.notes =
      "Per (space, k): the cases' form-closure tests, time per test. `pc`: form_closure(scene) "
      "(default options, Method::automatic: conversion in R^3 and R^6), `pc_conv`: the same "
      "with Method::conversion, `pc_test`: is_form_closed(scene) (the certificate-free yes/no, "
      "building the contact rows from the scene), `pc_rows`: is_form_closed(rows, dof) on the "
      "prebuilt contact rows (what cddlib's columns get), "
      "`cdd_gmp_dd`: dd_DDMatrix2Poly of the contact rows (closed iff no generator but the "
      "apex), `cdd_gmp_lp` / `cdd_f_lp`: NONZERO's LP with dd_LPSolve / ddf_LPSolve. Ratios "
      "are tool / pc (> 1: polycone is faster), `pc/rows` = pc / pc_rows, `f/rows` = cdd_f_lp / "
      "pc_rows; `!` marks a wrong answer.\n";
  return out;
}

SectionOutput run_cwc_section(const SectionContext& ctx) {
  SectionOutput out;
  out.title = "Contact wrench cones";
  const std::string header =
      "| scene | k | edges | gens | n pc | n cdd_gmp | n cdd_f | pc | pc_wrenches | cdd_gmp | "
      "cdd_f | gmp/pc | f/pc |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::cout << "\n" << header << std::flush;
  out.table = header;
  std::map<std::string, GeoMean> gmp_means, flt_means;
  std::set<std::string> gmp_over, flt_over, pc_over;
  for (const SceneCase& c : cwc_scenes(ctx.quick)) {
    if (!std::regex_search(c.name, ctx.filter)) continue;
    std::cerr << "cwc " << c.name << std::endl;
    CwcResult r;
    r.c = &c;
    const Matrix w = contact_wrenches(c.scene);
    r.generators = w.size();
    FaceForm face;
    if (!pc_over.count(c.family)) {
      try {
        auto once = [&] {  // the scene's CWC built and converted, fresh each call
          const double t0 = now_seconds();
          const Cone cwc = contact_wrench_cone(c.scene);
          const FaceForm& f = cwc.face();
          const double t1 = now_seconds();
          if (face.dim == 0) face = f;
          return t1 - t0;
        };
        r.pc_first = once();
        r.pc = measure(once, r.pc_first, ctx.config);
        r.pc_counts = Counts{face.inequalities.size(), face.equalities.size()};
        r.pc_ok = true;
        auto wrenches = [&] {
          const double t0 = now_seconds();
          const Matrix m = contact_wrenches(c.scene);  // freed after the clock stops
          return now_seconds() - t0;
        };
        r.wrenches = measure(wrenches, wrenches(), ctx.config);
        r.wrenches_ok = true;
      } catch (const std::exception& e) {
        r.pc_note = e.what();
      }
      if (r.pc_first > ctx.max_seconds) pc_over.insert(c.family);
    }
    Instance in;
    in.direction = Direction::v_to_h;
    in.span = SpanForm{6, w, {}};
    if (!gmp_over.count(c.family)) {
      r.gmp = run_cdd_gmp(in, ctx.config);
      if (r.gmp.first_seconds > ctx.max_seconds) gmp_over.insert(c.family);
    }
    if (!flt_over.count(c.family)) {
      r.flt = run_cdd_float(in, ctx.config);
      if (r.flt.first_seconds > ctx.max_seconds) flt_over.insert(c.family);
    }
    if (r.pc_ok && r.gmp.rows && r.gmp.counts == r.pc_counts && face.equalities.empty()) {
      r.rows_compared = true;
      r.rows_differ = sorted_primitive(face.inequalities) != *r.gmp.rows;
    }
    if (!r.pc_ok)
      out.problems.push_back("**EXACT** cwc " + c.name + ": polycone error: " + r.pc_note);
    for (const auto* t : {&r.gmp, &r.flt}) {
      const bool exact = t == &r.gmp;
      const std::string tool = exact ? "cdd_gmp" : "cdd_f";
      if (t->status == Status::error)
        out.problems.push_back((exact ? "**EXACT** " : "") + std::string("cwc ") + c.name + ": " +
                               tool + " error: " + t->note);
      else if (t->status == Status::ok && r.pc_ok && t->counts != r.pc_counts)
        out.problems.push_back((exact ? "**EXACT DISAGREEMENT** " : "") + std::string("cwc ") +
                               c.name + ": " + tool + " " + counts_text(t->counts) + ", pc " +
                               counts_text(r.pc_counts));
    }
    if (r.rows_differ)
      out.problems.push_back("**EXACT DISAGREEMENT** cwc " + c.name +
                             ": same counts, different facets (pc vs cdd_gmp)");
    const std::string row = cwc_row(r);
    std::cout << row << std::flush;
    out.table += row;
    const std::string e = "e" + std::to_string(c.scene.friction_edges);
    for (const std::string& key : {e, std::string("all")}) {
      gmp_means[key].add(cwc_ratio(r, r.gmp));
      flt_means[key].add(cwc_ratio(r, r.flt));
    }
  }
  std::ostringstream g;
  g << "| pyramid | gmp/pc (n) | f/pc (n) |\n|---|---|---|\n";
  for (const char* k : {"e4", "e8", "all"})
    g << "| " << k << " | " << gmp_means[k].cell() << " | " << flt_means[k].cell() << " |\n";
  out.geomeans = g.str();
  out.notes =
      "`gens` = wrench generators (contacts x edges), `n` = facets (+ equations) of the CWC. "
      "`pc`: contact_wrench_cone(scene).face(), fresh each call (it includes building the "
      "wrenches, timed alone in `pc_wrenches`); `cdd_gmp` / `cdd_f`: dd_DDMatrix2Poly + "
      "dd_CopyInequalities on the same generators (bench_convert's runners; cdd_f rows scaled "
      "to max-abs 1). Ratios are cddlib / pc (> 1: polycone is faster), over rows with "
      "polycone's counts; `!` marks a count that differs from polycone's (for cdd_gmp, also "
      "facets that differ row by row).\n";
  return out;
}

}  // namespace polycone::bench
