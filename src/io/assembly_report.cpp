// The report of `polycone assembly` (assembly_report.hpp): JSON for programs, text for people.
#include "polycone/io/assembly_report.hpp"

#include <ostream>

#include "report_documents.hpp"

namespace polycone::io {

using assembly::Assembly;
using assembly::AssemblyPlan;
using assembly::Ndbg;
using assembly::PartSet;

namespace {

using json = detail::Json;

json names(const Assembly& a, const PartSet& s) {
  json out = json::array();
  for (const std::string& n : assembly::names_of(a, s)) out.push_back(n);
  return out;
}

json ndbg_json(const Assembly& a, const Ndbg& n, const AssemblyReportOptions& options) {
  const PartSet all = assembly::all_parts(a);
  json cells = json::array();
  for (const auto& c : n.cells) {
    json e;
    e["direction"] = detail::json_integers(c.cell.direction);
    e["dimension"] = c.cell.dimension;
    json rem = json::array();
    for (const PartSet& s : assembly::removable_sets(a, c.graph, all)) rem.push_back(names(a, s));
    e["removable"] = rem;
    if (options.arcs) {
      json arcs = json::array();
      for (const auto& [i, j] : c.graph.arcs()) arcs.push_back(json::array({i, j}));
      e["arcs"] = arcs;
    }
    cells.push_back(e);
  }
  json out;
  out["model"] = n.model;
  out["complete"] = n.complete;
  if (n.motion == assembly::Motion::extended) out["exact"] = n.exact;
  out["cells"] = cells;
  return out;
}

}  // namespace

detail::Json assembly_document(const Assembly& a, const AssemblyPlan& plan,
                               const AssemblyReportOptions& options) {
  json j;
  j["polycone"] = 1;
  j["name"] = a.name;
  j["space"] = to_string(a.space);
  json parts = json::array();
  for (const auto& p : a.parts) parts.push_back(json{{"name", p.name}, {"fixed", p.fixed}});
  j["parts"] = parts;
  json touching = json::array();
  for (const auto& p : plan.relations.pairs)
    if (!p.contacts.empty())
      touching.push_back(json{{"parts", names(a, {p.a, p.b})}, {"contacts", p.contacts.size()}});
  j["touching"] = touching;
  json motions = json::array();
  for (const auto& m : plan.motions) {
    json e;
    e["moving"] = names(a, m.moving);
    e["rest"] = names(a, m.rest);
    e["contacts"] = m.contacts;
    if (!m.limit.empty()) {
      e["accessible"] = nullptr;
      e["limit"] = m.limit;
      motions.push_back(e);
      continue;
    }
    e["accessible"] = m.accessible;
    json pieces = json::array();
    for (const auto& p : m.displacements.pieces) pieces.push_back(detail::json_cone(p.cone));
    e["displacement_set"] = pieces;
    json t = json::array();
    for (const auto& c : m.translations.pieces()) t.push_back(detail::json_cone(c));
    e["translations"] = t;
    motions.push_back(e);
  }
  j["motions"] = motions;
  j["ndbg"] = json{{"infinitesimal", ndbg_json(a, plan.infinitesimal, options)},
                   {"extended", ndbg_json(a, plan.extended, options)}};
  const assembly::Sequence& s = plan.sequence;
  // The NDBG is complete and exact, so the answer is always decided (null is kept for
  // readers of the format: it meant undetermined).
  j["disassemblable"] = s.decided ? json(s.disassemblable) : json(nullptr);
  json steps = json::array();
  for (const auto& st : s.steps)
    steps.push_back(json{{"remove", names(a, st.remove)},
                         {"from", names(a, st.from)},
                         {"direction", detail::json_integers(st.direction)},
                         {"cell", st.cell}});  // in ndbg.extended.cells: its blocking graph
  j["sequence"] = steps;
  json blocked = json::array();
  for (const PartSet& g : s.blocked) blocked.push_back(names(a, g));
  j["blocked"] = blocked;
  j["direction_changes"] = s.direction_changes;
  json assembly_steps = json::array();
  for (auto it = s.steps.rbegin(); it != s.steps.rend(); ++it) {
    Vector back = it->direction;
    for (Integer& x : back) x = -x;
    assembly_steps.push_back(json{{"insert", names(a, it->remove)},
                                  {"into", names(a, it->from)},
                                  {"direction", detail::json_integers(back)}});
  }
  j["assembly_sequence"] = assembly_steps;
  return j;
}

void write_assembly_json(std::ostream& out, const Assembly& a, const AssemblyPlan& plan,
                         const AssemblyReportOptions& options) {
  detail::write_json(out, assembly_document(a, plan, options));
  out << '\n';
}

namespace {

std::string vec(const Vector& v) {
  std::string out = "(";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + v[i].get_str();
  return out + ")";
}

std::string translations(const ConeUnion& u) {
  if (u.pieces().empty()) return "none";
  std::string out;
  for (const Cone& c : u.pieces()) {
    std::string piece;
    for (const Vector& r : c.span().rays) piece += (piece.empty() ? "" : " ") + vec(r);
    for (const Vector& l : c.span().lines)
      piece += std::string(piece.empty() ? "" : " ") + "+-" + vec(l);
    out += (out.empty() ? "" : "; ") + ("cone " + piece);
  }
  return out;
}

void ndbg_text(std::ostream& out, const Assembly& a, const char* what, const Ndbg& n) {
  std::size_t with_removal = 0;
  const PartSet all = assembly::all_parts(a);
  for (const auto& c : n.cells)
    with_removal += assembly::removable_sets(a, c.graph, all).empty() ? 0 : 1;
  out << "  " << what << ": " << n.cells.size() << " cells (" << n.model << ")"
      << (n.complete ? "" : ", not complete") << "; " << with_removal
      << " let some part or subassembly leave\n";
}

}  // namespace

void write_assembly_text(std::ostream& out, const Assembly& a, const AssemblyPlan& plan) {
  out << "assembly" << (a.name.empty() ? "" : " \"" + a.name + "\"") << ": " << to_string(a.space)
      << ", " << a.parts.size() << " parts\n";
  for (const auto& p : a.parts) out << "  " << p.name << (p.fixed ? " (fixed)" : "") << "\n";
  out << "\ntouching:\n";
  bool any = false;
  for (const auto& p : plan.relations.pairs)
    if (!p.contacts.empty()) {
      any = true;
      out << "  " << a.parts[p.a].name << " - " << a.parts[p.b].name << ": " << p.contacts.size()
          << " contact" << (p.contacts.size() == 1 ? "" : "s") << "\n";
    }
  if (!any) out << "  no two parts touch\n";
  out << "\ninfinitesimal motions that separate (the rest held fixed; section 2.2):\n";
  for (const auto& m : plan.motions) {
    out << "  " << assembly::set_text(a, m.moving) << " from " << assembly::set_text(a, m.rest)
        << ": ";
    if (!m.limit.empty()) {
      out << "not computed: " << m.limit << "\n";
      continue;
    }
    out << (m.accessible ? "accessible and detachable" : "held (form closure)")
        << "; translations: " << translations(m.translations) << "\n";
  }
  out << "\nnon-directional blocking graph:\n";
  ndbg_text(out, a, "infinitesimal", plan.infinitesimal);
  ndbg_text(out, a, "extended", plan.extended);
  const assembly::Sequence& s = plan.sequence;
  out << "\ndisassembly: " << (s.disassemblable ? "yes" : "no") << ", " << s.steps.size() << " step"
      << (s.steps.size() == 1 ? "" : "s") << ", " << s.direction_changes << " direction change"
      << (s.direction_changes == 1 ? "" : "s") << "\n";
  for (std::size_t k = 0; k < s.steps.size(); ++k)
    out << "  " << k + 1 << ". remove " << assembly::set_text(a, s.steps[k].remove) << " from "
        << assembly::set_text(a, s.steps[k].from) << " along " << vec(s.steps[k].direction) << "\n";
  for (const PartSet& g : s.blocked)
    out << "  blocked: " << assembly::set_text(a, g) << " cannot be split by a translation\n";
  if (!s.steps.empty()) {
    out << "\nassembly (the reverse):\n";
    for (std::size_t k = 0; k < s.steps.size(); ++k) {
      const auto& st = s.steps[s.steps.size() - 1 - k];
      Vector back = st.direction;
      for (Integer& x : back) x = -x;
      out << "  " << k + 1 << ". insert " << assembly::set_text(a, st.remove) << " into "
          << assembly::set_text(a, st.from) << " along " << vec(back) << "\n";
    }
  }
}

}  // namespace polycone::io
