// bench_analysis: the analysis of scenes with k "any" contacts, polycone's pruned tree of
// pieces against cddlib's plain expansion of all of them.
#include <algorithm>
#include <array>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include "analysis_sections.hpp"
#include "bench_util.hpp"
#include "polycone/analysis/analyze.hpp"
#include "report.hpp"
#include "scene_instances.hpp"

namespace polycone::bench {
namespace {

// Far above the default (100000): the spatial scenes have up to 3^8 * 2^4 = 104976 pieces.
constexpr std::size_t kMaxPieces = 10'000'000;

// The rows of the tree as polycone builds it (displacements.cpp): "all" contacts and
// single normals in common, one level per "any" contact with several normals.
void tree_rows(const Scene& scene, Matrix& common, std::vector<Matrix>& levels) {
  for (const auto& c : scene.contacts) {
    Matrix rows;
    for (const auto& n : c.normals) rows.push_back(contact_vector(scene.space, c.point, n));
    if (c.combine == Combine::all || rows.size() == 1)
      common.insert(common.end(), rows.begin(), rows.end());
    else
      levels.push_back(std::move(rows));
  }
}

struct Run {
  bool ran = false;
  bool ok = false;
  std::string note;
  Timing timing;
  double first = 0;
};

// Warm-up (once(true) records what it computed), then the protocol of timing.hpp.
template <class Once>
Run timed(Once once, const TimingConfig& config) {
  Run r;
  r.ran = true;
  try {
    r.first = once(true);
    r.timing = measure([&] { return once(false); }, r.first, config);
    r.ok = true;
  } catch (const std::exception& e) {
    r.note = e.what();
  }
  return r;
}

struct AnyResult {
  const SceneCase* c = nullptr;
  std::size_t total = 0, examined = 0, kept = 0;  // polycone's tree (admissible_displacements)
  bool fc_closed = false, analyze_closed = false;
  std::size_t fc_examined = 0;  // form_closure's tree nodes
  Counts force, analyze_force;  // F: extreme rays + lineality dimension
  Matrix force_rows;            // when F is pointed
  CddPieces cdd, cdd_fc;
  Run fc, core, core_plain, analyze, gmp, gmp_fc;
  bool closed_differs = false, force_differs = false;
};

std::string time_cell(const Run& r) {
  if (!r.ran) return "skip";
  if (!r.ok) return "error";
  return format_time(r.timing.median_seconds);
}

double ratio(const Run& num, const Run& den, bool valid) {
  if (!valid || !num.ok || !den.ok || den.timing.median_seconds <= 0) return 0;
  return num.timing.median_seconds / den.timing.median_seconds;
}

std::string any_row(const AnyResult& r) {
  const bool cdd_ok = r.gmp.ok && r.cdd.ok;
  const bool valid = !r.closed_differs && !r.force_differs;
  std::ostringstream s;
  s << "| " << r.c->name << " | " << r.c->size << " | " << r.total << " | ";
  if (r.core.ok)
    s << r.examined << " | " << r.kept;
  else
    s << "- | -";
  s << " | " << (cdd_ok ? std::to_string(r.cdd.nonzero_pieces) : "-") << " | "
    << (r.fc.ok ? (r.fc_closed ? "yes" : "no") : "-") << (r.closed_differs ? "!" : "") << " | "
    << (r.core.ok ? counts_text(r.force) : "-") << (r.force_differs ? "!" : "") << " | "
    << (r.fc.ok ? std::to_string(r.fc_examined) : "-") << "/"
    << (r.gmp_fc.ok ? std::to_string(r.cdd_fc.pieces) : "-") << " | " << time_cell(r.fc) << " | "
    << time_cell(r.gmp_fc) << " | " << time_cell(r.core) << " | " << time_cell(r.core_plain)
    << " | " << time_cell(r.analyze) << " | " << time_cell(r.gmp) << " | ";
  if (cdd_ok && r.cdd.seconds > 0)
    s << static_cast<int>(100 * (r.cdd.seconds - r.cdd.seconds_pieces) / r.cdd.seconds + 0.5)
      << "%";
  else
    s << "-";
  s << " | " << format_ratio(ratio(r.gmp_fc, r.fc, valid)) << " | "
    << format_ratio(ratio(r.gmp, r.core, valid)) << " | "
    << format_ratio(ratio(r.gmp, r.core_plain, valid)) << " | "
    << format_ratio(ratio(r.gmp, r.analyze, valid)) << " |\n";
  return s.str();
}

void check(AnyResult& r, std::vector<std::string>& problems) {
  const std::string where = "any " + r.c->name + ": ";
  for (const auto* run : {&r.fc, &r.core, &r.core_plain, &r.analyze})
    if (run->ran && !run->ok)
      problems.push_back("**EXACT** " + where + "polycone error: " + run->note);
  for (const auto* run : {&r.gmp, &r.gmp_fc})
    if (run->ran && !run->ok) problems.push_back("**EXACT** " + where + "cdd_gmp: " + run->note);
  for (const auto* p : {&r.cdd, &r.cdd_fc})
    if (!p->ok) problems.push_back("**EXACT** " + where + "cdd_gmp error: " + p->note);
  std::vector<std::pair<std::string, bool>> closed;
  if (r.fc.ok) closed.emplace_back("pc form_closure", r.fc_closed);
  if (r.analyze.ok) closed.emplace_back("pc analyze", r.analyze_closed);
  if (r.gmp.ok && r.cdd.ok) closed.emplace_back("cdd_gmp", r.cdd.closed);
  if (r.gmp_fc.ok && r.cdd_fc.ok) closed.emplace_back("cdd_gmp form closure", r.cdd_fc.closed);
  for (const auto& [tool, value] : closed)
    if (value != closed.front().second) {
      r.closed_differs = true;
      problems.push_back("**EXACT DISAGREEMENT** " + where + tool +
                         " closed=" + (value ? "yes" : "no") + ", " + closed.front().first +
                         " closed=" + (closed.front().second ? "yes" : "no"));
    }
  if (r.core.ok && r.analyze.ok && r.analyze_force != r.force) {
    r.force_differs = true;
    problems.push_back("**EXACT DISAGREEMENT** " + where + "F from analyze " +
                       counts_text(r.analyze_force) + ", from admissible_forces " +
                       counts_text(r.force));
  }
  if (r.core.ok && r.gmp.ok && r.cdd.ok) {
    const Counts cdd{r.cdd.force_rays, r.cdd.force_lines};
    if (cdd != r.force || (r.force.lin == 0 && r.cdd.force_ray_rows != r.force_rows)) {
      r.force_differs = true;
      problems.push_back("**EXACT DISAGREEMENT** " + where + "F: cdd_gmp " + counts_text(cdd) +
                         ", pc " + counts_text(r.force) +
                         (cdd == r.force ? " (same counts, different rays)" : ""));
    }
  }
}

}  // namespace

SectionOutput run_any_section(const SectionContext& ctx) {
  SectionOutput out;
  out.title = "Analysis of scenes with \"any\" contacts";
  const std::string header =
      "| scene | any | pieces | examined | kept | cdd nonzero | closed | F | fc examined | pc_fc | "
      "cdd_fc | pc_core | pc_plain | pc_analyze | cdd_gmp | cdd F share | fc gmp/pc | gmp/core | "
      "gmp/plain | gmp/analyze |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::cout << "\n" << header << std::flush;
  out.table = header;
  std::map<std::string, std::array<GeoMean, 4>> means;
  std::set<std::pair<int, std::string>> over_limit;  // (tool, family)
  AnalysisOptions options;
  options.max_pieces = kMaxPieces;
  AnalysisOptions plain = options;
  plain.simplify = false;
  for (const SceneCase& c : any_scenes(ctx.quick)) {
    if (!std::regex_search(c.name, ctx.filter)) continue;
    std::cerr << "any " << c.name << std::endl;
    AnyResult r;
    r.c = &c;
    Matrix common;
    std::vector<Matrix> levels;
    tree_rows(c.scene, common, levels);
    r.total = 1;
    for (const auto& level : levels) r.total *= level.size();
    const std::size_t n = dof(c.scene.space);
    auto run_tool = [&](int tool, Run& run, auto once) {
      if (over_limit.count({tool, c.family})) return;
      run = timed(once, ctx.config);
      if (run.first > ctx.max_seconds) over_limit.insert({tool, c.family});
    };
    run_tool(0, r.fc, [&](bool record) {
      const double t0 = now_seconds();
      const FormClosure fc = form_closure(c.scene, options);
      const double t1 = now_seconds();
      if (record) r.fc_closed = fc.closed, r.fc_examined = fc.pieces_examined;
      return t1 - t0;
    });
    run_tool(4, r.gmp_fc, [&](bool record) {
      CddPieces p = cdd_gmp_pieces(n, common, levels, CddExpansion::form_closure);
      const double seconds = p.seconds;
      if (record) r.cdd_fc = std::move(p);
      return seconds;
    });
    // admissible_displacements + the pieces' and F's span forms; F is the same either way
    auto core = [&](const AnalysisOptions& o, bool record) {
      const double t0 = now_seconds();
      DisplacementSet ds = admissible_displacements(c.scene, o);
      for (const auto& p : ds.pieces) static_cast<void>(p.cone.span());
      const Cone force = admissible_forces(ds);
      const SpanForm& fs = force.span();
      const double t1 = now_seconds();
      if (record) {
        r.examined = ds.pieces_examined;
        r.kept = ds.pieces.size();
        r.force = Counts{fs.rays.size(), fs.lines.size()};
        r.force_rows = fs.rays;
        for (auto& v : r.force_rows) make_primitive(v);
        std::sort(r.force_rows.begin(), r.force_rows.end());
      }
      return t1 - t0;
    };
    run_tool(1, r.core, [&](bool record) { return core(options, record); });
    run_tool(5, r.core_plain, [&](bool) { return core(plain, false); });
    run_tool(2, r.analyze, [&](bool record) {
      const double t0 = now_seconds();
      const Analysis a = analyze(c.scene, options);
      const double t1 = now_seconds();
      if (record) {
        r.analyze_closed = a.form_closure.closed;
        r.analyze_force = Counts{a.force_set.span().rays.size(), a.force_set.span().lines.size()};
      }
      return t1 - t0;
    });
    run_tool(3, r.gmp, [&](bool record) {
      CddPieces p = cdd_gmp_pieces(n, common, levels, CddExpansion::force_set);
      const double seconds = p.seconds;
      if (record) r.cdd = std::move(p);
      return seconds;
    });
    check(r, out.problems);
    const std::string row = any_row(r);
    std::cout << row << std::flush;
    out.table += row;
    const bool valid = !r.closed_differs && !r.force_differs;
    for (const std::string& key : {std::string(space_name(c.scene.space)), std::string("all")}) {
      means[key][0].add(ratio(r.gmp_fc, r.fc, valid));
      means[key][1].add(ratio(r.gmp, r.core, valid));
      means[key][2].add(ratio(r.gmp, r.core_plain, valid));
      means[key][3].add(ratio(r.gmp, r.analyze, valid));
    }
  }
  std::ostringstream g;
  g << "| space | fc gmp/pc (n) | gmp/core (n) | gmp/plain (n) | gmp/analyze (n) |\n"
       "|---|---|---|---|---|\n";
  for (const char* s : {"planar", "spatial", "all"})
    g << "| " << s << " | " << means[s][0].cell() << " | " << means[s][1].cell() << " | "
      << means[s][2].cell() << " | " << means[s][3].cell() << " |\n";
  out.geomeans = g.str();
  out.notes =
      "`any` = \"any\" contacts; `pieces` = pieces_total (the product of their normal counts); "
      "`examined` = pieces_examined, the nodes of polycone's pruned tree; `kept` = nonzero "
      "pieces after dropping those contained in others; `cdd nonzero` = nonzero pieces of "
      "cddlib's full expansion; `closed` = form closed; `F` = extreme rays (+ lineality) of "
      "the force set F = (A_1 + ... + A_N)*; `fc examined` = the pieces form closure looked at "
      "before its answer, polycone's tree nodes / cddlib's conversions. `pc_fc`: "
      "form_closure(scene), which stops at the first escape; `cdd_fc`: the pieces converted "
      "with dd_DDMatrix2Poly in turn until the first nonzero one; `pc_core`: "
      "admissible_displacements (with the simplification) + every kept piece's span() + "
      "admissible_forces(..).span(), the same questions as cddlib's; `pc_plain`: the same with "
      "AnalysisOptions::simplify = false (every nonzero leaf kept; F is the same); `pc_analyze`: "
      "analyze(scene) in full (also the translational directions, hybrid control and force "
      "closure); `cdd_gmp`: every piece converted with dd_DDMatrix2Poly, then F as the polar "
      "of the stacked generators, converted again (`cdd F share` = that last step's share of "
      "the time). `fc gmp/pc` = cdd_fc / pc_fc, the others cdd_gmp / pc_core, / pc_plain and / "
      "pc_analyze. "
      "Ratios cddlib / polycone (> 1: polycone is faster); `!` marks a "
      "disagreement, whose ratios are left out.\n";
  return out;
}

}  // namespace polycone::bench
