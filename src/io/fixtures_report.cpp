// The report of `polycone synth fixture` (fixtures_report.hpp).
#include "polycone/io/fixtures_report.hpp"

#include <cmath>
#include <ostream>
#include <sstream>
#include <variant>

#include "report_documents.hpp"

namespace polycone::io {

namespace {

using json = detail::Json;

json exact(const Rational& q) { return detail::json_rational(q); }

json number(const synthesis::FixtureNumber& n, bool negate = false) {
  if (n.exact) return exact(negate ? Rational(-*n.exact) : *n.exact);
  return json(negate ? -n.value : n.value);
}

json point(const synthesis::FixturePoint& p) { return json::array({number(p[0]), number(p[1])}); }

std::string shown(const synthesis::FixtureNumber& n) {
  if (n.exact) return n.exact->get_str();
  std::ostringstream s;
  s.precision(6);
  s << n.value;
  return s.str();
}

std::string shown(const synthesis::FixturePoint& p) {
  return "(" + shown(p[0]) + ", " + shown(p[1]) + ")";
}

}  // namespace

detail::Json fixtures_document(const FixtureScene& s, const synthesis::FixtureSynthesis& f) {
  json j;
  j["polycone"] = 1;
  j["name"] = s.name;
  j["space"] = "planar";
  j["lattice"] = exact(f.pitch);
  j["locator_radius"] = exact(f.radius);
  j["edges"] = f.edges;
  j["searched"] = json{{"edge_triples", f.edge_triples},
                       {"locator_triples", f.locator_triples},
                       {"poses", f.poses},
                       {"located", f.located},
                       {"fixtures", f.fixtures.size()}};
  json list = json::array();
  for (const synthesis::Fixture& x : f.fixtures) {
    json e;
    e["pose"] = json{{"translation", point(x.translation)},
                     {"rotation", json::array({json::array({number(x.cos), number(x.sin, true)}),
                                               json::array({number(x.sin), number(x.cos)})})}};
    json locators = json::array();
    for (const auto& l : x.locators)
      locators.push_back(json::array({detail::json_integer(l[0]), detail::json_integer(l[1])}));
    e["locators"] = locators;
    e["edges"] = x.edges;
    e["locator_edges"] = x.locator_edges;
    if (!x.locator_vertices[0].empty() || !x.locator_vertices[1].empty() ||
        !x.locator_vertices[2].empty())
      e["locator_vertices"] = x.locator_vertices;
    json contacts = json::array();
    for (std::size_t k = 0; k < 4; ++k) {
      const synthesis::FixtureContact& c = x.contacts[k];
      json contact = {{"name", k < 3 ? "locator " + std::to_string(k + 1) : "clamp"},
                      {"point", point(c.point)}};
      if (c.normals.size() <= 1) {
        contact["normal"] = point(c.normal);
      } else {
        // A locator touching several edges: a contact of section 2 with all its normals.
        json normals = json::array();
        for (const auto& n : c.normals) normals.push_back(point(n));
        contact["normals"] = normals;
        contact["combine"] = c.any ? "any" : "all";
      }
      contacts.push_back(contact);
    }
    e["contacts"] = contacts;
    e["clamp_segment"] = json::array({point(x.clamp_segment[0]), point(x.clamp_segment[1])});
    e["clamp_parameter"] = exact(x.clamp_parameter);
    e["quality"] = x.quality.epsilon;
    e["quality_squared"] = exact(x.quality.epsilon_squared);
    e["exact"] = x.rational;
    list.push_back(e);
  }
  j["fixtures"] = list;
  return j;
}

void write_fixtures_json(std::ostream& out, const FixtureScene& s,
                         const synthesis::FixtureSynthesis& f) {
  detail::write_json(out, fixtures_document(s, f));
  out << '\n';
}

void write_fixtures_text(std::ostream& out, const FixtureScene& s,
                         const synthesis::FixtureSynthesis& f) {
  out << "fixture synthesis" << (s.name.empty() ? "" : " \"" + s.name + "\"") << ": " << f.edges
      << " edges, lattice pitch " << f.pitch.get_str() << ", locator radius " << f.radius.get_str()
      << "\n";
  out << "searched: " << f.edge_triples << " edge triples, " << f.locator_triples
      << " locator triples, " << f.poses << " poses solved exactly, " << f.located << " located; "
      << f.fixtures.size() << " fixtures hold the part in form closure\n";
  if (f.fixtures.empty()) out << "no fixture holds the part\n";
  for (std::size_t k = 0; k < f.fixtures.size(); ++k) {
    const synthesis::Fixture& x = f.fixtures[k];
    out << "  " << k + 1 << ". epsilon " << x.quality.epsilon << ": locators";
    for (std::size_t i = 0; i < 3; ++i) {
      out << " [" << x.locators[i][0].get_str() << ", " << x.locators[i][1].get_str() << "]";
      // A locator touching several edges (or vertices): all of them ("or": either one).
      const auto& edges = x.locator_edges[i];
      const auto& vertices = x.locator_vertices[i];
      if (edges.size() <= 1 && vertices.empty()) {
        out << " on edge " << x.edges[i];
      } else {
        out << " on edge" << (edges.size() > 1 ? "s " : " ");
        for (std::size_t j = 0; j < edges.size(); ++j)
          out << (j == 0 ? "" : x.contacts[i].any ? " or " : " and ") << edges[j];
        for (std::size_t j = 0; j < vertices.size(); ++j)
          out << (j == 0 ? " and vertex" + std::string(vertices.size() > 1 ? "s " : " ")
                         : std::string(" and "))
              << vertices[j];
      }
      out << (i < 2 ? "," : ";");
    }
    out << " clamp on edge " << x.edges[3] << " at " << shown(x.contacts[3].point)
        << "; part turned " << std::atan2(x.sin.value, x.cos.value) * 180 / 3.14159265358979323846
        << " degrees, moved by " << shown(x.translation) << (x.rational ? "" : " (~)") << "\n";
  }
}

}  // namespace polycone::io
