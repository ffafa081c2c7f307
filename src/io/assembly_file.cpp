// Reading assembly files (CONVENTIONS.md 7).
#include "polycone/io/assembly_file.hpp"

#include <istream>
#include <optional>

#include "documents.hpp"
#include "polycone/core/errors.hpp"
#include "scene_geometry.hpp"
#include "scene_reader.hpp"

namespace polycone::io {

using detail::JsonValue;
using detail::Reader;
using Kind = JsonValue::Kind;

assembly::Assembly parse_assembly(const std::string& text, const std::string& source) {
  return assembly_from_json(detail::parse_document(text, source, "a JSON assembly"), source);
}

assembly::Assembly assembly_from_json(const JsonValue& root, const std::string& source) {
  const Reader r(source);
  r.expect(root, Kind::object, "", "a JSON object");
  r.check_keys(root, {"polycone", "name", "space", "parts", "tolerance"}, "");
  r.check_format_version(root);
  assembly::Assembly a;
  if (const JsonValue* n = Reader::find(root, "name"))
    a.name = r.expect(*n, Kind::string, "name", "a string").text;
  a.space = r.space_of(root);
  std::optional<Rational> tolerance;
  if (const JsonValue* t = Reader::find(root, "tolerance")) {
    tolerance = r.number(*t, "tolerance");
    if (*tolerance < 0) r.fail("tolerance", "must be >= 0, got " + Reader::shown(*t));
  }
  const JsonValue* parts = Reader::find(root, "parts");
  if (!parts) r.fail("", "missing key 'parts' (an array of shapes)");
  r.expect(*parts, Kind::array, "parts", "an array of parts");
  if (parts->items.empty()) r.fail("parts", "an assembly needs at least one part");
  const std::string base = detail::base_folder(source);
  Rational mesh_tolerance = 0;
  std::optional<Rational> grid;  // the first part's default, for the meshes after it
  for (std::size_t i = 0; i < parts->items.size(); ++i) {
    const std::string path = "parts[" + std::to_string(i) + "]";
    const JsonValue& v = parts->items[i];
    assembly::Part part;
    r.expect(v, Kind::object, path, "a part (a shape, or \"shapes\": [...], with \"fixed\")");
    if (const JsonValue* list = Reader::find(v, "shapes")) {
      r.check_keys(v, {"name", "shapes", "fixed"}, path);
      r.expect(*list, Kind::array, path + ".shapes", "an array of shapes");
      if (list->items.empty()) r.fail(path + ".shapes", "a part needs at least one shape");
      for (std::size_t k = 0; k < list->items.size(); ++k)
        part.shapes.push_back(detail::read_shape(r, list->items[k],
                                                 path + ".shapes[" + std::to_string(k) + "]",
                                                 a.space, base, mesh_tolerance, tolerance, grid));
      if (const JsonValue* n = Reader::find(v, "name"))
        part.name = r.expect(*n, Kind::string, path + ".name", "a string").text;
    } else {
      part.shapes.push_back(detail::read_shape(r, v, path, a.space, base, mesh_tolerance, tolerance,
                                               grid, {"fixed", "shapes"}));
      part.name = part.shapes[0].name;
    }
    if (!grid) grid = detail::default_tolerance_of(part.shapes[0]);
    if (const JsonValue* f = Reader::find(v, "fixed"))
      part.fixed = r.expect(*f, Kind::boolean, path + ".fixed", "true or false").boolean;
    if (part.name.empty()) part.name = "part " + std::to_string(i + 1);
    for (std::size_t j = 0; j < a.parts.size(); ++j)
      if (a.parts[j].name == part.name)
        r.fail(path + ".name", "parts[" + std::to_string(j) + "] has the name '" + part.name +
                                   "' too; names must be unique");
    a.parts.push_back(std::move(part));
  }
  return a;
}

assembly::Assembly read_assembly(std::istream& in, const std::string& source) {
  return parse_assembly(detail::read_stream_text(in, source), source);
}

assembly::Assembly read_assembly_file(const std::string& path) {
  return parse_assembly(detail::read_text_file(path), path);
}

}  // namespace polycone::io
