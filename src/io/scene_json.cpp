#include "polycone/io/scene_json.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <system_error>

#include "json_value.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/geometry/contacts.hpp"
#include "scene_geometry.hpp"
#include "scene_reader.hpp"

namespace polycone::io {
namespace {

using detail::JsonValue;
using detail::Reader;
using Kind = JsonValue::Kind;

bool read_bool(const Reader& r, const JsonValue& v, const std::string& path) {
  if (v.kind != Kind::boolean)
    r.fail(path, std::string("expected true or false, got ") +
                     (v.kind == Kind::string ? "the string " + Reader::shown(v)
                                             : std::string(v.kind_name())));
  return v.boolean;
}

// A torsion coefficient gamma >= 0 (a length: moment per unit normal force).
Rational read_torsion(const Reader& r, const JsonValue& v, const std::string& path) {
  Rational gamma = r.number(v, path);
  if (gamma < 0) r.fail(path, "must be >= 0, got " + Reader::shown(v));
  return gamma;
}

// "soft" and "torsion" of a contact (or of the scene, `path` = ""), checked together.
void read_soft(const Reader& r, const JsonValue& v, const std::string& path, Space space,
               bool& soft, std::optional<Rational>& torsion) {
  const std::string at = path.empty() ? "" : path + ".";
  const JsonValue* s = Reader::find(v, "soft");
  if (s) soft = read_bool(r, *s, at + "soft");
  if (s && soft && space == Space::planar)
    r.fail(at + "soft",
           "soft-finger contacts are spatial only (a planar contact has no moment about its "
           "normal)");
  if (const JsonValue* t = Reader::find(v, "torsion")) {
    if (!soft && !path.empty())
      r.fail(at + "torsion", "a torsion coefficient needs \"soft\": true on this contact");
    torsion = read_torsion(r, *t, at + "torsion");
  }
}

Contact read_contact(const Reader& r, const JsonValue& v, const std::string& path, Space space,
                     const ContactDefaults& defaults) {
  r.expect(v, Kind::object, path, "an object");
  r.check_keys(v,
               {"name", "point", "normal", "normals", "combine", "friction", "friction_edges",
                "soft", "torsion", "kind", "with"},
               path);
  const std::size_t k = point_dim(space);
  const char* sname = to_string(space);
  Contact c;
  if (const JsonValue* n = Reader::find(v, "name"))
    c.name = r.expect(*n, Kind::string, path + ".name", "a string").text;
  const JsonValue* point = Reader::find(v, "point");
  if (!point) r.fail(path, "missing key 'point'");
  c.point = r.numbers(*point, path + ".point", k, sname);
  const JsonValue* normal = Reader::find(v, "normal");
  const JsonValue* normals = Reader::find(v, "normals");
  if (normal && normals) r.fail(path, "give either 'normal' or 'normals', not both");
  if (!normal && !normals) r.fail(path, "missing key 'normal' (or 'normals')");
  if (normal) {
    c.normals.push_back(r.numbers(*normal, path + ".normal", k, sname));
  } else {
    r.expect(*normals, Kind::array, path + ".normals", "an array of normals");
    if (normals->items.empty()) r.fail(path + ".normals", "a contact needs at least one normal");
    for (std::size_t j = 0; j < normals->items.size(); ++j)
      c.normals.push_back(
          r.numbers(normals->items[j], path + ".normals[" + std::to_string(j) + "]", k, sname));
  }
  for (std::size_t j = 0; j < c.normals.size(); ++j) {
    if (std::all_of(c.normals[j].begin(), c.normals[j].end(),
                    [](const Rational& x) { return x == 0; }))
      r.fail(path + (normal ? ".normal" : ".normals[" + std::to_string(j) + "]"),
             "the normal is zero");
  }
  if (const JsonValue* comb = Reader::find(v, "combine")) {
    const std::string s =
        r.expect(*comb, Kind::string, path + ".combine", "\"all\" or \"any\"").text;
    if (s == "all")
      c.combine = Combine::all;
    else if (s == "any")
      c.combine = Combine::any;
    else
      r.fail(path + ".combine", "expected \"all\" or \"any\", got \"" + s + "\"");
  }
  OwnContactKeys own;
  own.friction = Reader::find(v, "friction") != nullptr;
  own.soft = Reader::find(v, "soft") != nullptr;
  own.torsion = Reader::find(v, "torsion") != nullptr;
  if (own.friction) c.friction = r.friction(*Reader::find(v, "friction"), path + ".friction");
  c.soft = defaults.soft;  // what read_soft checks "torsion" against when "soft" is not given
  read_soft(r, v, path, space, c.soft, c.torsion);
  apply_defaults(c, defaults, own);
  if (c.soft && !c.torsion)
    r.fail(path, "a soft contact needs \"torsion\": gamma >= 0 (here or at the scene's top level)");
  if (const JsonValue* e = Reader::find(v, "friction_edges"))
    c.friction_edges = r.edge_count(*e, path + ".friction_edges");
  if (const JsonValue* kind = Reader::find(v, "kind")) {
    const std::string text = r.expect(*kind, Kind::string, path + ".kind", "a string").text;
    c.kind = parse_contact_kind(text);
    if (!c.kind) {
      std::string list;
      for (const ContactKind known : kContactKinds)
        list.append(list.empty() ? "" : ", ").append("\"").append(to_string(known)).append("\"");
      r.fail(path + ".kind", "unknown kind \"" + text + "\" (expected one of " + list + ")");
    }
  }
  if (const JsonValue* with = Reader::find(v, "with"))
    c.with = r.expect(*with, Kind::string, path + ".with", "a string").text;
  return c;
}

}  // namespace

}  // namespace polycone::io

namespace polycone::detail {

JsonValue parse_document(const std::string& text, const std::string& source, const char* what) {
  if (text.find('\0') != std::string::npos)
    throw ParseError(source, 0, std::string("binary file: not ") + what);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw ParseError(source, 0, std::string("empty file: expected ") + what);
  JsonValue root;
  JsonError error;
  if (!parse_json(text, root, error))
    throw InputError(source + (error.syntax ? ": invalid JSON: " : ": ") + error.located());
  return root;
}

std::string read_text_file(const std::string& path) {
  std::error_code ec;
  // An ifstream opens a directory on Linux and reads nothing from it: say what it is.
  if (std::filesystem::is_directory(path, ec))
    throw ParseError(path, 0, "cannot read: is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int error = errno;
    throw ParseError(path, 0, std::string("cannot open: ") + std::strerror(error));
  }
  return read_stream_text(in, path);
}

std::string read_stream_text(std::istream& in, const std::string& source) {
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw ParseError(source, 0, "read error");
  return text;
}

std::string base_folder(const std::string& source) {
  const std::string base = source.empty() || source == "-" || source.front() == '<'
                               ? std::string(".")
                               : std::filesystem::path(source).parent_path().string();
  return base.empty() ? "." : base;
}

}  // namespace polycone::detail

namespace polycone::io {

SceneFile parse_scene(const std::string& text, const std::string& source) {
  return scene_from_json(detail::parse_document(text, source, "a JSON scene"), source);
}

SceneFile scene_from_json(const JsonValue& root, const std::string& source) {
  const Reader r(source);
  r.expect(root, Kind::object, "", "a JSON object");
  r.check_keys(
      root,
      {"polycone", "name", "space", "contacts", "friction", "friction_edges", "soft", "torsion",
       "centroid", "torque_scale", "outline", "object", "fingers", "environment", "tolerance"},
      "");
  r.check_format_version(root);
  SceneFile file;
  file.source = source;
  Scene& s = file.scene;
  if (const JsonValue* n = Reader::find(root, "name"))
    s.name = r.expect(*n, Kind::string, "name", "a string").text;
  s.space = r.space_of(root);
  if (const JsonValue* e = Reader::find(root, "friction_edges"))
    s.friction_edges = r.edge_count(*e, "friction_edges");
  ContactDefaults& defaults = file.defaults;
  if (const JsonValue* f = Reader::find(root, "friction"))
    defaults.friction = r.friction(*f, "friction");
  read_soft(r, root, "", s.space, defaults.soft, defaults.torsion);
  const char* space_name = to_string(s.space);
  if (const JsonValue* c = Reader::find(root, "centroid"))
    file.centroid = r.numbers(*c, "centroid", point_dim(s.space), space_name);
  if (const JsonValue* t = Reader::find(root, "torque_scale")) {
    file.torque_scale = r.number(*t, "torque_scale");
    if (*file.torque_scale <= 0)
      r.fail("torque_scale", "must be > 0 (a length), got " + Reader::shown(*t));
  }
  const JsonValue* contacts = Reader::find(root, "contacts");
  const bool shapes = Reader::find(root, "object") || Reader::find(root, "fingers") ||
                      Reader::find(root, "environment");
  if (!contacts && !shapes)
    r.fail("", "missing key 'contacts' (or geometry: 'object' with 'fingers' or 'environment')");
  if (contacts) r.expect(*contacts, Kind::array, "contacts", "an array");
  for (std::size_t i = 0; contacts && i < contacts->items.size(); ++i)
    s.contacts.push_back(read_contact(r, contacts->items[i], "contacts[" + std::to_string(i) + "]",
                                      s.space, defaults));
  if (const JsonValue* o = Reader::find(root, "outline")) {
    r.expect(*o, Kind::array, "outline", "an array of points");
    const char* sname = to_string(s.space);
    for (std::size_t i = 0; i < o->items.size(); ++i)
      file.outline.push_back(
          r.numbers(o->items[i], "outline[" + std::to_string(i) + "]", point_dim(s.space), sname));
  }
  file.has_geometry = shapes || Reader::find(root, "tolerance");
  // Mesh paths are relative to the scene file's folder (the working folder for stdin).
  if (file.has_geometry)
    file.geometry = detail::read_geometry(r, root, s.space, detail::base_folder(source));
  else
    file.geometry.space = s.space;
  return file;
}

SceneFile read_scene(std::istream& in, const std::string& source) {
  return parse_scene(detail::read_stream_text(in, source), source);
}

SceneFile read_scene_file(const std::string& path) {
  return parse_scene(detail::read_text_file(path), path);
}

Scene scene_with_contacts(const SceneFile& file) {
  if (!file.has_geometry) return file.scene;
  const std::size_t first = file.scene.contacts.size();
  Scene s;
  try {
    s = geometry::with_derived_contacts(file.scene, file.geometry);
  } catch (const ParseError&) {
    throw;
  } catch (const InputError& e) {
    throw InputError(file.source + ": " + e.what());
  }
  for (std::size_t i = first; i < s.contacts.size(); ++i) {
    apply_defaults(s.contacts[i], file.defaults);
    if (file.defaults.soft && !file.defaults.torsion)
      detail::Reader(file.source)
          .fail("soft", "soft contacts need \"torsion\": gamma >= 0 at the scene's top level");
  }
  return s;
}

QualityFrame quality_frame(const SceneFile& file) {
  QualityFrame f;
  f.centroid = file.centroid;
  f.torque_scale = file.torque_scale;
  if (file.has_geometry && file.geometry.object) {
    if (!f.centroid) f.centroid = geometry::shape_centroid(*file.geometry.object);
    f.vertices = geometry::shape_vertices(*file.geometry.object);
  } else {
    f.vertices = file.outline;
  }
  return f;
}

std::vector<std::vector<Rational>> scene_outline(const SceneFile& file) {
  if (!file.outline.empty()) return file.outline;
  if (file.has_geometry && file.geometry.space == Space::planar && file.geometry.object)
    return std::get<geometry::Polygon>(file.geometry.object->body).vertices;
  return {};
}

Scene load_scene(const std::string& text, const std::string& source) {
  return scene_with_contacts(parse_scene(text, source));
}

Scene load_scene_file(const std::string& path) {
  return scene_with_contacts(read_scene_file(path));
}

}  // namespace polycone::io
