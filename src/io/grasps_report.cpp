// The report of `polycone synth grasp` (grasps_report.hpp).
#include "polycone/io/grasps_report.hpp"

#include <cstdint>
#include <cstdio>
#include <ostream>
#include <string>

#include "report_documents.hpp"

namespace polycone::io {

namespace {

using json = detail::Json;

json exact(const Rational& q) { return detail::json_rational(q); }

json point(const geometry::Point& p) {
  json a = json::array();
  for (const Rational& x : p) a.push_back(exact(x));
  return a;
}

json count(std::uint64_t x) { return json(x); }

// A coordinate as `analyze` shows numbers: exact, or "~0.524084" when its numerator or
// denominator has more than 12 digits (unless `exact`).
std::string coordinate(const Rational& x, bool exact) {
  const auto digits = [](const Integer& z) { return mpz_sizeinbase(z.get_mpz_t(), 10); };
  if (exact || (digits(x.get_num()) <= 12 && digits(x.get_den()) <= 12)) return x.get_str();
  char buf[32];
  std::snprintf(buf, sizeof buf, "~%.6g", x.get_d());
  return buf;
}

}  // namespace

detail::Json grasps_document(const SynthesisScene& s, const synthesis::GraspSynthesis& g) {
  json j;
  j["polycone"] = 1;
  j["name"] = s.base.name;
  j["space"] = to_string(s.base.space);
  j["fingers"] = g.fingers;
  j["friction"] = g.friction;
  json cands = json::array();
  for (const auto& p : s.candidates.points) cands.push_back(point(p));
  j["candidates"] = cands;
  j["subsets"] = json{{"total", detail::json_integer(g.subsets)},
                      {"decided", count(g.decided)},
                      {"pruned_by_count", count(g.pruned_by_count)},
                      {"pruned_by_forces", count(g.pruned_by_forces)},
                      {"pruned_by_bound", count(g.pruned_by_bound)},
                      {"closed", count(g.closed)},
                      {"visited", count(g.visited)},
                      {"pruned_branches", count(g.pruned_branches)},
                      {"pruned_in_branches", count(g.pruned_in_branches)},
                      {"pruned_by_wrenches", count(g.pruned_by_wrenches)}};
  j["filter"] = json{{"float", count(g.float_decisions)}, {"exact", count(g.exact_decisions)}};
  j["exhaustive"] = g.exhaustive;
  if (!g.exhaustive)
    j["sample"] = json{{"drawn", count(g.sampled)}, {"distinct", count(g.visited)}};
  j["complete"] = g.complete;
  if (!g.complete) j["stopped"] = g.stopped;
  json grasps = json::array();
  for (const synthesis::Grasp& gr : g.grasps) {
    json e;
    e["candidates"] = gr.candidates;
    json pts = json::array();
    for (std::size_t i : gr.candidates) pts.push_back(point(s.candidates.points[i]));
    e["points"] = pts;
    e["quality"] = gr.quality.epsilon;
    e["quality_squared"] = exact(gr.quality.epsilon_squared);
    e["quality_exact"] = gr.quality.exact;
    grasps.push_back(e);
  }
  j["grasps"] = grasps;
  return j;
}

void write_grasps_json(std::ostream& out, const SynthesisScene& s,
                       const synthesis::GraspSynthesis& g) {
  detail::write_json(out, grasps_document(s, g));
  out << '\n';
}

void write_grasps_text(std::ostream& out, const SynthesisScene& s,
                       const synthesis::GraspSynthesis& g, bool exact) {
  out << "grasp synthesis" << (s.base.name.empty() ? "" : " \"" + s.base.name + "\"") << ": "
      << g.fingers << " fingers, " << g.candidates << " candidates, "
      << (g.friction ? "force closure (friction)" : "form closure (frictionless)") << "\n";
  out << "subsets: " << g.subsets.get_str() << "; decided " << g.decided << ", pruned "
      << g.pruned_by_count << " (too few rows) + " << g.pruned_by_forces
      << " (forces miss a half-space) + " << g.pruned_by_wrenches
      << " (wrenches miss a half-space) + " << g.pruned_by_bound << " (quality bound); closed "
      << g.closed << "\n";
  out << "visited " << g.visited << " one by one, " << g.pruned_in_branches << " in "
      << g.pruned_branches << " branches cut; decisions: " << g.float_decisions
      << " by the float filter, " << g.exact_decisions << " exact\n";
  if (!g.exhaustive)
    out << "not exhaustive: " << g.visited << " distinct subsets of " << g.sampled
        << " drawn (--sample), each decided and measured exactly\n";
  if (!g.complete) out << "incomplete: " << g.stopped << "; the best grasps so far:\n";
  if (g.grasps.empty()) out << (g.complete ? "no grasp closes\n" : "none measured yet\n");
  for (std::size_t k = 0; k < g.grasps.size(); ++k) {
    const auto& gr = g.grasps[k];
    out << "  " << k + 1 << ". epsilon " << gr.quality.epsilon << (gr.quality.exact ? "" : " (~)")
        << ":";
    for (std::size_t i : gr.candidates) {
      out << " " << i << " (";
      for (std::size_t c = 0; c < s.candidates.points[i].size(); ++c)
        out << (c ? ", " : "") << coordinate(s.candidates.points[i][c], exact);
      out << ")";
    }
    out << "\n";
  }
}

}  // namespace polycone::io
