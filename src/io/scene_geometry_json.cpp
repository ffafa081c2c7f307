#include <exception>
#include <filesystem>
#include <optional>
#include <variant>

#include "polycone/geometry/polygon.hpp"
#include "polycone/geometry/polyhedron.hpp"
#include "polycone/geometry/pose.hpp"
#include "polycone/io/mesh_file.hpp"
#include "scene_geometry.hpp"

namespace polycone::detail {

namespace {

using geometry::Point;

const char* const kShapeKeys[] = {"polygon", "box", "polyhedron", "mesh"};

std::vector<Point> points(const Reader& r, const JsonValue& v, const std::string& path,
                          std::size_t k, const char* space) {
  r.expect(v, Kind::array, path, "an array of points");
  std::vector<Point> out;
  for (std::size_t i = 0; i < v.items.size(); ++i)
    out.push_back(r.numbers(v.items[i], path + "[" + std::to_string(i) + "]", k, space));
  return out;
}

std::size_t index(const Reader& r, const JsonValue& v, const std::string& path) {
  const Rational q = r.number(v, path);
  if (q.get_den() != 1 || q < 0 || !q.get_num().fits_ulong_p())
    r.fail(path, "expected a vertex index (an integer >= 0), got " + Reader::shown(v));
  return q.get_num().get_ui();
}

geometry::Pose read_pose(const Reader& r, const JsonValue& v, const std::string& path,
                         std::size_t k, const char* space) {
  r.expect(v, Kind::object, path, "an object");
  r.check_keys(v, {"translation", "rotation"}, path);
  geometry::Pose pose;
  pose.translation.assign(k, Rational(0));
  if (const JsonValue* t = Reader::find(v, "translation"))
    pose.translation = r.numbers(*t, path + ".translation", k, space);
  if (const JsonValue* m = Reader::find(v, "rotation")) {
    r.expect(*m, Kind::array, path + ".rotation", "an array of rows");
    if (m->items.size() != k)
      r.fail(path + ".rotation",
             "expected " + std::to_string(k) + " rows, got " + std::to_string(m->items.size()));
    pose.rotation = points(r, *m, path + ".rotation", k, space);
  }
  try {
    geometry::check_pose(pose, k, path);
  } catch (const InputError& e) {
    r.fail("", e.what());
  }
  return pose;
}

}  // namespace

Rational default_tolerance_of(const geometry::Shape& shape) {
  io::MeshData box;
  if (const auto* poly = std::get_if<geometry::Polygon>(&shape.body)) {
    for (const auto& v : poly->vertices) box.vertices.push_back({v[0], v[1], Rational(0)});
  } else {
    box.vertices = std::get<geometry::Polyhedron>(shape.body).vertices;
  }
  return io::default_mesh_tolerance(box);
}

namespace {}  // namespace

geometry::Shape read_shape(const Reader& r, const JsonValue& v, const std::string& path,
                           Space space, const std::string& base_dir, Rational& mesh_tolerance,
                           const std::optional<Rational>& tolerance,
                           const std::optional<Rational>& object_default,
                           const std::vector<std::string>& extra_keys) {
  r.expect(v, Kind::object, path,
           "a shape (an object with \"polygon\", \"box\", \"polyhedron\" or \"mesh\")");
  std::vector<std::string> keys{"name", "polygon", "box", "polyhedron", "mesh", "pose"};
  keys.insert(keys.end(), extra_keys.begin(), extra_keys.end());
  r.check_keys(v, keys, path);
  std::vector<std::string> given;
  for (const char* key : kShapeKeys)
    if (Reader::find(v, key)) given.push_back(key);
  if (given.empty()) r.fail(path, "a shape needs one of 'polygon', 'box', 'polyhedron' or 'mesh'");
  if (given.size() > 1)
    r.fail(path,
           "a shape has exactly one of 'polygon', 'box', 'polyhedron' or 'mesh'; this one has '" +
               given[0] + "' and '" + given[1] + "'");
  const std::string key = given[0];
  const std::string at = path + "." + key;
  const JsonValue& body = *Reader::find(v, key);
  const bool planar = space == Space::planar;
  const std::size_t k = planar ? 2 : 3;
  const char* sname = to_string(space);
  geometry::Shape shape;
  if (const JsonValue* n = Reader::find(v, "name"))
    shape.name = r.expect(*n, Kind::string, path + ".name", "a string").text;
  const std::string where = r.source() + ": " + at;
  if (planar && (key == "polyhedron" || key == "mesh"))
    r.fail(at, "'" + key + "' is a spatial shape; a planar scene takes 'polygon' or 'box'");
  if (!planar && key == "polygon")
    r.fail(at, "'polygon' is a planar shape; a spatial scene takes 'box', 'polyhedron' or 'mesh'");
  if (key == "polygon") {
    shape.body = geometry::make_polygon(points(r, body, at, k, sname), where);
  } else if (key == "box") {
    r.expect(body, Kind::array, at, "[[min...], [max...]]");
    if (body.items.size() != 2)
      r.fail(at,
             "expected [[min...], [max...]], 2 points, got " + std::to_string(body.items.size()));
    const std::vector<Point> corners = points(r, body, at, k, sname);
    if (planar)
      shape.body = geometry::box_polygon(corners[0], corners[1], where);
    else
      shape.body = geometry::box_polyhedron(corners[0], corners[1], where);
  } else if (key == "polyhedron") {
    r.expect(body, Kind::object, at, "an object with \"vertices\" and \"faces\"");
    r.check_keys(body, {"vertices", "faces"}, at);
    const JsonValue* vs = Reader::find(body, "vertices");
    const JsonValue* fs = Reader::find(body, "faces");
    if (!vs) r.fail(at, "missing key 'vertices'");
    if (!fs) r.fail(at, "missing key 'faces'");
    const std::vector<Point> vertices = points(r, *vs, at + ".vertices", 3, sname);
    r.expect(*fs, Kind::array, at + ".faces", "an array of faces");
    std::vector<std::vector<std::size_t>> faces;
    for (std::size_t i = 0; i < fs->items.size(); ++i) {
      const std::string fp = at + ".faces[" + std::to_string(i) + "]";
      r.expect(fs->items[i], Kind::array, fp, "an array of vertex indices");
      std::vector<std::size_t> face;
      for (std::size_t j = 0; j < fs->items[i].items.size(); ++j)
        face.push_back(index(r, fs->items[i].items[j], fp + "[" + std::to_string(j) + "]"));
      faces.push_back(face);
    }
    shape.body = geometry::make_polyhedron(vertices, faces, where);
  } else {
    const std::string file = r.expect(body, Kind::string, at, "a file path").text;
    const std::filesystem::path full = std::filesystem::path(base_dir) / file;
    const std::string shown = full.lexically_normal().string();
    io::MeshData mesh;
    try {
      mesh = io::read_mesh_file(full.string(), shown);
    } catch (const InputError& e) {
      // r.fail's message, the reader's error nested beneath it: a missing file stays one
      // (Python raises FileNotFoundError for it, python/src/module.cpp)
      std::throw_with_nested(InputError(r.source() + ": " + at + ": " + e.what()));
    }
    // The default: 1e-9 of the object's bounding-box diagonal (of this mesh's, for the
    // object itself, or when the object is not read yet).
    const Rational t = tolerance        ? *tolerance
                       : object_default ? *object_default
                                        : io::default_mesh_tolerance(mesh);
    io::snap_to_grid(mesh, t > 0 ? io::snap_step(t) : Rational(0));
    if (t > mesh_tolerance) mesh_tolerance = t;
    shape.body = geometry::make_polyhedron(mesh.vertices, mesh.faces, where + ": " + shown,
                                           geometry::Facing::outward);
  }
  if (const JsonValue* p = Reader::find(v, "pose"))
    shape = geometry::posed(shape, read_pose(r, *p, path + ".pose", k, sname));
  return shape;
}

geometry::Geometry read_geometry(const Reader& r, const JsonValue& root, Space space,
                                 const std::string& base_dir) {
  geometry::Geometry g;
  g.space = space;
  std::optional<Rational> tolerance;
  if (const JsonValue* t = Reader::find(root, "tolerance")) {
    tolerance = r.number(*t, "tolerance");
    if (*tolerance < 0) r.fail("tolerance", "must be >= 0, got " + Reader::shown(*t));
  }
  Rational mesh_tolerance = 0;
  if (const JsonValue* o = Reader::find(root, "object"))
    g.object = read_shape(r, *o, "object", space, base_dir, mesh_tolerance, tolerance, {});
  // The environment's meshes snap to the grid the object's size sets.
  std::optional<Rational> object_default;
  if (g.object) object_default = default_tolerance_of(*g.object);
  if (const JsonValue* env = Reader::find(root, "environment")) {
    r.expect(*env, Kind::array, "environment", "an array of shapes");
    for (std::size_t i = 0; i < env->items.size(); ++i)
      g.environment.push_back(read_shape(r, env->items[i], "environment[" + std::to_string(i) + "]",
                                         space, base_dir, mesh_tolerance, tolerance,
                                         object_default));
  }
  if (const JsonValue* fs = Reader::find(root, "fingers")) {
    r.expect(*fs, Kind::array, "fingers", "an array of fingers");
    const std::size_t k = space == Space::planar ? 2 : 3;
    const char* sname = to_string(space);
    for (std::size_t i = 0; i < fs->items.size(); ++i) {
      const std::string path = "fingers[" + std::to_string(i) + "]";
      const JsonValue& f = fs->items[i];
      r.expect(f, Kind::object, path, "an object with \"point\"");
      r.check_keys(f, {"name", "point"}, path);
      geometry::Finger finger;
      if (const JsonValue* n = Reader::find(f, "name"))
        finger.name = r.expect(*n, Kind::string, path + ".name", "a string").text;
      const JsonValue* p = Reader::find(f, "point");
      if (!p) r.fail(path, "missing key 'point'");
      finger.point = r.numbers(*p, path + ".point", k, sname);
      g.fingers.push_back(finger);
    }
  }
  g.tolerance = tolerance ? *tolerance : mesh_tolerance;
  return g;
}

}  // namespace polycone::detail
