// `polycone test resists SCENE --wrench "f m"`: do the scene's contacts resist the external
// wrench? Exit code 0 for yes, 1 for no (CONVENTIONS.md 4), with the certificate of
// analysis/resists.hpp: the contacts' multipliers, or a separating twist.
#include "polycone/analysis/resists.hpp"

#include <sstream>
#include <string>
#include <vector>

#include "command.hpp"
#include "cone_io.hpp"
#include "exit_codes.hpp"
#include "polycone/core/errors.hpp"

namespace polycone::cli {
namespace {

Rational dot_q(const std::vector<Rational>& a, const std::vector<Rational>& b) {
  Rational s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

std::size_t count_numbers(const std::string& text) {
  std::size_t count = 0;
  bool in_item = false;
  for (const char c : text) {
    const bool blank = c == ' ' || c == '\t' || c == '\n' || c == ',';
    if (!blank && !in_item) ++count;
    in_item = !blank;
  }
  return count;
}

std::string choice_text(const std::vector<std::size_t>& choice) {
  std::string s;
  for (std::size_t k : choice) s += (s.empty() ? "" : " ") + std::to_string(k);
  return "(" + s + ")";
}

std::string contact_label(const Scene& scene, std::size_t i) {
  const std::string& name = scene.contacts[i].name;
  return "contact " + std::to_string(i) + (name.empty() ? "" : " (" + name + ")");
}

}  // namespace

Json resistance_json(const Resistance& r, const std::vector<Rational>& w, const std::string& file) {
  Json out{{"test", "resists"}, {"files", {file}}, {"wrench", json_vector(w)}};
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
                          {"force", json_vector(f.force)},
                          {"wrench", json_vector(f.wrench)},
                          {"multiplier", json_number(f.multiplier)}});
      balances.push_back({{"choice", b.choice}, {"forces", forces}});
    }
    certificate["balances"] = balances;
  } else {
    certificate = {{"twist", json_vector(r.twist)},
                   {"work", json_number(dot_q(w, r.twist))},
                   {"choice", r.failing_choice},
                   {"coulomb", r.coulomb}};
  }
  out["certificate"] = certificate;
  out["friction_edges"] = r.contact_edges;
  return out;
}

int run_resists_test(const ResistsArgs& args) {
  const Scene scene = read_scene_input(args.scene);
  const std::string file = input_name(args.scene);
  const std::size_t n = dof(scene.space);
  const std::vector<Rational> w =
      parse_vector(args.wrench, count_numbers(args.wrench), "--wrench", file);
  if (w.size() != n)
    throw InputError("--wrench has " + std::to_string(w.size()) + " number" +
                     (w.size() == 1 ? "" : "s") + " but " + file + " is a " +
                     (scene.space == Space::planar
                          ? "planar scene: expected 3 (fx fy m)"
                          : "spatial scene: expected 6 (fx fy fz mx my mz)"));
  const Resistance r = resists(scene, w, args.options);

  if (args.json) {
    const Json out = resistance_json(r, w, file);
    print_json(out);
    return r.resists ? kExitOk : kExitNo;
  }

  std::ostringstream text;
  const std::string w_text = "w = (" + to_text(w) + ")";
  if (r.resists) {
    text << "yes\n"
         << w_text << " is resisted: w = sum lambda_k d_k with every lambda_k >= 0 over the "
         << "contact wrenches d_k = [f; x cross f] (the contacts push back with -lambda_k d_k, "
         << "which sum to -w)";
    text << (r.balances.size() > 1 ? ", under each choice of the \"any\" contacts' normals:\n"
                                   : ":\n");
    for (const auto& b : r.balances) {
      if (r.balances.size() > 1) text << "  choice " << choice_text(b.choice) << ":\n";
      for (const auto& f : b.forces)
        text << "  " << contact_label(scene, f.contact) << ", normal " << f.normal << ", edge "
             << f.edge << ": lambda = " << f.multiplier.get_str() << "  d = (" << to_text(f.wrench)
             << ")\n";
    }
  } else {
    text << "no\n"
         << w_text << " is not resisted: the twist dq = (" << to_text(r.twist)
         << ") has w . dq = " << dot_q(w, r.twist).get_str()
         << " > 0 and d . dq <= 0 for every contact wrench d";
    if (!r.failing_choice.empty())
      text << " of the choice " << choice_text(r.failing_choice) << " of the \"any\" contacts";
    text << " (" << r.decided_by << ")\n";
    if (!r.coulomb)
      text << "(for the inscribed friction pyramids only: the twist does not separate the true "
              "Coulomb cones, which may resist w)\n";
  }
  print_text(text.str());
  return r.resists ? kExitOk : kExitNo;
}

}  // namespace polycone::cli
