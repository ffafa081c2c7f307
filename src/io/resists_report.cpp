// The report of `polycone test resists` (resists_report.hpp).
#include "polycone/io/resists_report.hpp"

#include <ostream>

#include "report_documents.hpp"
#include "report_text.hpp"

namespace polycone::io {
namespace {

using detail::Json;

using detail::rationals_text;

std::string choice_text(const std::vector<std::size_t>& choice) {
  std::string s;
  for (std::size_t k : choice) {
    if (!s.empty()) s += ' ';
    s += std::to_string(k);
  }
  return "(" + s + ")";
}

std::string contact_label(const Scene& scene, std::size_t i) {
  const std::string& name = scene.contacts[i].name;
  return "contact " + std::to_string(i) + (name.empty() ? "" : " (" + name + ")");
}

}  // namespace

detail::Json resists_document(const Resistance& r, const std::vector<Rational>& w,
                              const std::string& file) {
  Json out{{"test", "resists"}, {"files", {file}}, {"wrench", detail::json_rationals(w)}};
  out["answer"] = r.resists ? "yes" : "no";
  out["resists"] = r.resists;
  out["decided_by"] = r.decided_by;
  Json certificate = Json::object();
  if (r.resists) {
    Json balances = Json::array();
    for (const auto& b : r.balances) {
      Json forces = Json::array();
      for (const auto& f : b.forces)
        forces.push_back({{"contact", f.contact},
                          {"normal", f.normal},
                          {"edge", f.edge},
                          {"force", detail::json_rationals(f.force)},
                          {"wrench", detail::json_rationals(f.wrench)},
                          {"multiplier", detail::json_rational(f.multiplier)}});
      balances.push_back({{"choice", b.choice}, {"forces", forces}});
    }
    certificate["balances"] = balances;
  } else {
    certificate = {{"twist", detail::json_rationals(r.twist)},
                   {"work", detail::json_rational(dot(w, r.twist))},
                   {"choice", r.failing_choice},
                   {"coulomb", r.coulomb}};
  }
  out["certificate"] = certificate;
  out["friction_edges"] = r.contact_edges;
  return out;
}

void write_resists_json(std::ostream& out, const Resistance& r, const std::vector<Rational>& w,
                        const std::string& file) {
  detail::write_json(out, resists_document(r, w, file));
  out << '\n';
}

void write_resists_text(std::ostream& out, const Scene& scene, const Resistance& r,
                        const std::vector<Rational>& w) {
  const std::string w_text = "w = (" + rationals_text(w) + ")";
  if (r.resists) {
    out << "yes\n"
        << w_text << " is resisted: w = sum lambda_k d_k with every lambda_k >= 0 over the "
        << "contact wrenches d_k = [f; x cross f] (the contacts push back with -lambda_k d_k, "
        << "which sum to -w)";
    out << (r.balances.size() > 1 ? ", under each choice of the \"any\" contacts' normals:\n"
                                  : ":\n");
    for (const auto& b : r.balances) {
      if (r.balances.size() > 1) out << "  choice " << choice_text(b.choice) << ":\n";
      for (const auto& f : b.forces)
        out << "  " << contact_label(scene, f.contact) << ", normal " << f.normal << ", edge "
            << f.edge << ": lambda = " << f.multiplier.get_str() << "  d = ("
            << rationals_text(f.wrench) << ")\n";
    }
  } else {
    out << "no\n"
        << w_text << " is not resisted: the twist dq = (" << rationals_text(r.twist)
        << ") has w . dq = " << dot(w, r.twist).get_str()
        << " > 0 and d . dq <= 0 for every contact wrench d";
    if (!r.failing_choice.empty())
      out << " of the choice " << choice_text(r.failing_choice) << " of the \"any\" contacts";
    out << " (" << r.decided_by << ")\n";
    if (!r.coulomb)
      out << "(for the inscribed friction pyramids only: the twist does not separate the true "
             "Coulomb cones, which may resist w)\n";
  }
}

}  // namespace polycone::io
