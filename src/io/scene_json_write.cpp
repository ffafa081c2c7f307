#include <nlohmann/json.hpp>
#include <ostream>

#include "json_writer.hpp"
#include "polycone/io/scene_json.hpp"

namespace polycone::io {

namespace {

using json = nlohmann::ordered_json;

json number(const Rational& x) {
  if (x.get_den() == 1 && x.get_num().fits_slong_p()) return json(x.get_num().get_si());
  return json(x.get_str());
}

json point(const std::vector<Rational>& p) {
  json a = json::array();
  for (const Rational& x : p) a.push_back(number(x));
  return a;
}

}  // namespace

void write_scene_json(std::ostream& out, const Scene& scene, const QualityFrame& frame,
                      const std::vector<std::vector<Rational>>& outline) {
  json j;
  j["polycone"] = 1;
  if (!scene.name.empty()) j["name"] = scene.name;
  j["space"] = to_string(scene.space);
  if (scene.friction_edges != Scene{}.friction_edges) j["friction_edges"] = scene.friction_edges;
  json contacts = json::array();
  for (const Contact& c : scene.contacts) {
    json o;
    if (!c.name.empty()) o["name"] = c.name;
    o["point"] = point(c.point);
    if (c.normals.size() == 1 && c.combine == Combine::all) {
      o["normal"] = point(c.normals[0]);
    } else {
      json ns = json::array();
      for (const auto& n : c.normals) ns.push_back(point(n));
      o["normals"] = ns;
      o["combine"] = c.combine == Combine::all ? "all" : "any";
    }
    if (c.friction) o["friction"] = number(*c.friction);
    if (c.friction_edges) o["friction_edges"] = *c.friction_edges;
    if (c.soft) {
      o["soft"] = true;
      if (c.torsion) o["torsion"] = number(*c.torsion);
    }
    if (c.kind) o["kind"] = to_string(*c.kind);
    if (!c.with.empty()) o["with"] = c.with;
    contacts.push_back(o);
  }
  if (frame.centroid) j["centroid"] = point(*frame.centroid);
  if (frame.torque_scale) j["torque_scale"] = number(*frame.torque_scale);
  j["contacts"] = contacts;
  if (!outline.empty()) {
    json o = json::array();
    for (const auto& p : outline) o.push_back(point(p));
    j["outline"] = o;
  }
  detail::write_json(out, j);
  out << '\n';
}

}  // namespace polycone::io
