// Reading fixture scenes (fixture_scene_file.hpp).
#include "polycone/io/fixture_scene_file.hpp"

#include <cmath>
#include <istream>
#include <ostream>
#include <sstream>
#include <variant>

#include "documents.hpp"
#include "polycone/core/errors.hpp"
#include "scene_geometry.hpp"
#include "scene_reader.hpp"

namespace polycone::io {

using detail::JsonValue;
using detail::Reader;
using Kind = JsonValue::Kind;

FixtureScene parse_fixture_scene(const std::string& text, const std::string& source) {
  return fixture_scene_from_json(detail::parse_document(text, source, "a JSON scene"), source);
}

FixtureScene fixture_scene_from_json(const JsonValue& root, const std::string& source) {
  const Reader r(source);
  r.expect(root, Kind::object, "", "a JSON object");
  for (const char* key : {"fingers", "environment", "contacts", "candidates"})
    if (Reader::find(root, key))
      r.fail(key, "fixture synthesis places the locators and the clamp itself; remove \"" +
                      std::string(key) + "\" (the scene needs only the \"object\")");
  r.check_keys(root, {"polycone", "name", "space", "object", "tolerance"}, "");
  r.check_format_version(root);
  FixtureScene out;
  if (const JsonValue* n = Reader::find(root, "name"))
    out.name = r.expect(*n, Kind::string, "name", "a string").text;
  if (r.space_of(root) != Space::planar)
    r.fail("space",
           "fixture synthesis is planar (a polygon on a lattice of holes), got \"spatial\"");
  if (!Reader::find(root, "object"))
    r.fail("", "missing key 'object' (the part to hold: a polygon or a box)");
  const geometry::Geometry g =
      detail::read_geometry(r, root, Space::planar, detail::base_folder(source));
  const auto* poly = std::get_if<geometry::Polygon>(&g.object->body);
  if (!poly) r.fail("object", "fixture synthesis needs a polygon");
  out.part = *poly;
  return out;
}

FixtureScene read_fixture_scene(std::istream& in, const std::string& source) {
  return parse_fixture_scene(detail::read_stream_text(in, source), source);
}

FixtureScene read_fixture_scene_file(const std::string& path) {
  return parse_fixture_scene(detail::read_text_file(path), path);
}

}  // namespace polycone::io
