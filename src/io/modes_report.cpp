#include "polycone/io/modes_report.hpp"

#include <nlohmann/json.hpp>
#include <ostream>

#include "json_writer.hpp"
#include "polycone/io/analysis_report.hpp"

namespace polycone::io {
namespace {

using json = nlohmann::ordered_json;

std::vector<std::size_t> separating_of(const ContactMode& m, std::size_t contacts) {
  std::vector<std::size_t> out;
  std::size_t a = 0;
  for (std::size_t i = 0; i < contacts; ++i) {
    if (a < m.contacting.size() && m.contacting[a] == i)
      ++a;
    else
      out.push_back(i);
  }
  return out;
}

char sign_char(int s) { return s == 0 ? '0' : s > 0 ? '+' : '-'; }

}  // namespace

std::string sliding_label(Space space, const ContactSliding& s) {
  if (s.sticking()) return "sticking";
  if (space == Space::planar) return s.signs[0] > 0 ? "left" : "right";
  std::string out = "sliding(";
  for (std::size_t k = 0; k < s.signs.size(); ++k) {
    if (k) out += ',';
    out += sign_char(s.signs[k]);
  }
  return out + ")";
}

void write_modes_json(std::ostream& out, const Scene& scene, const ContactModes& modes) {
  json j;
  j["polycone"] = 1;
  j["name"] = scene.name;
  j["space"] = to_string(scene.space);
  j["dof"] = modes.dof;
  j["axes"] = displacement_axes(scene.space);
  j["friction"] = modes.friction;
  json counts = json{{"contacting", modes.contacting_modes}};
  if (modes.friction) counts["sliding"] = modes.modes.size();
  j["counts"] = counts;
  json names = json::array();
  for (const Contact& c : scene.contacts) names.push_back(c.name);
  j["contacts"] = names;
  json list = json::array();
  for (const ContactMode& m : modes.modes) {
    json e;
    e["contacting"] = m.contacting;
    e["separating"] = separating_of(m, scene.contacts.size());
    json normals = json::object();
    for (std::size_t a = 0; a < m.contacting.size(); ++a)
      if (!m.tight_normals[a].empty())
        normals[std::to_string(m.contacting[a])] = m.tight_normals[a];
    if (!normals.empty()) e["normals"] = normals;
    json sliding = json::object();
    json tangent_normals = json::object();
    for (const ContactSliding& s : m.sliding) {
      const std::string key = std::to_string(s.contact);
      if (s.sticking() || scene.space == Space::planar)
        sliding[key] = sliding_label(scene.space, s);
      else
        sliding[key] = s.signs;
      if (!s.sticking() && scene.contacts[s.contact].normals.size() > 1)
        tangent_normals[key] = s.normal;
    }
    e["sliding"] = sliding;
    if (!tangent_normals.empty()) e["tangent_normals"] = tangent_normals;
    e["twist"] = detail::json_integers(m.twist);
    list.push_back(std::move(e));
  }
  j["modes"] = list;
  detail::write_json(out, j);
  out << '\n';
}

void write_modes_text(std::ostream& out, const Scene& scene, const ContactModes& modes) {
  const auto axes = displacement_axes(scene.space);
  out << "scene " << (scene.name.empty() ? "(unnamed)" : scene.name) << ": "
      << to_string(scene.space) << ", " << modes.dof << " dof, " << scene.contacts.size()
      << " contacts\n\n";
  out << "contacting/separating modes  " << modes.contacting_modes << '\n';
  if (modes.friction) out << "sticking/sliding modes       " << modes.modes.size() << '\n';
  out << "\ncontacts:";
  for (std::size_t i = 0; i < scene.contacts.size(); ++i)
    out << (i ? ", " : " ") << i
        << (scene.contacts[i].name.empty() ? "" : " " + scene.contacts[i].name);
  out << "\n\n";
  auto set_text = [](const std::vector<std::size_t>& v) {
    std::string s = "{";
    for (std::size_t k = 0; k < v.size(); ++k) s += (k ? " " : "") + std::to_string(v[k]);
    return s + "}";
  };
  for (std::size_t n = 0; n < modes.modes.size(); ++n) {
    const ContactMode& m = modes.modes[n];
    out << "mode " << n + 1 << ": contacting " << set_text(m.contacting) << ", separating "
        << set_text(separating_of(m, scene.contacts.size())) << '\n';
    for (std::size_t a = 0; a < m.contacting.size(); ++a)
      if (!m.tight_normals[a].empty())
        out << "  contact " << m.contacting[a] << " tight at normals "
            << set_text(m.tight_normals[a]) << '\n';
    if (!m.sliding.empty()) {
      out << "  sliding:";
      for (std::size_t a = 0; a < m.sliding.size(); ++a) {
        const ContactSliding& s = m.sliding[a];
        out << (a ? ", " : " ") << s.contact << ' ' << sliding_label(scene.space, s);
        if (!s.sticking() && scene.contacts[s.contact].normals.size() > 1)
          out << " (at normal " << s.normal << ')';
      }
      out << '\n';
    }
    out << "  twist [";
    for (std::size_t k = 0; k < m.twist.size(); ++k) out << (k ? " " : "") << m.twist[k].get_str();
    out << "] = " << linear_form(m.twist, axes) << '\n';
  }
}

}  // namespace polycone::io
