// Fuzz target: the mesh readers (io/mesh_stl, io/mesh_text, io/mesh_obj) and the polyhedron
// built from a mesh (geometry/polyhedron). The first byte picks the format (STL, OFF or OBJ); the
// rest is the file. Any bytes either give a mesh or throw InputError naming the file, never crash.
// A mesh read is snapped to its default grid, as a scene does; its faces must then index its
// vertices, and a closed one becomes a polyhedron or is refused with a message.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "fuzz_common.hpp"
#include "mesh_readers.hpp"  // src/io: the readers behind read_mesh_file
#include "polycone/core/errors.hpp"
#include "polycone/geometry/polyhedron.hpp"
#include "polycone/io/mesh_file.hpp"

using namespace polycone;

namespace {

io::MeshData read(int format, const std::string& body, const std::string& shown) {
  switch (format) {
    case 0: {
      std::istringstream in(body);
      return detail::read_stl(in, shown);
    }
    case 1: {
      std::istringstream in(body);
      return detail::read_off(in, shown);
    }
    default: {
      std::istringstream in(body);
      return detail::read_obj(in, shown);
    }
  }
}

}  // namespace

namespace {

void one_format(int format, const std::string& body) {
  const std::string shown = "fuzz.mesh";
  io::MeshData mesh;
  try {
    mesh = read(format, body, shown);
  } catch (const InputError& e) {
    fuzz::check(std::string(e.what()).rfind(shown, 0) == 0, "message names the file", e.what());
    return;
  }
  for (const auto& face : mesh.faces) {
    for (std::size_t v : face) fuzz::check(v < mesh.vertices.size(), "a face indexes a vertex");
  }
  if (mesh.vertices.size() > 200 || mesh.faces.size() > 400) return;
  const Rational t = io::default_mesh_tolerance(mesh);
  io::snap_to_grid(mesh, t > 0 ? io::snap_step(t) : Rational(0));
  for (const auto& face : mesh.faces) {
    for (std::size_t v : face) fuzz::check(v < mesh.vertices.size(), "snapping keeps indices");
  }
  try {
    geometry::make_polyhedron(mesh.vertices, mesh.faces, shown);
  } catch (const InputError& e) {
    fuzz::check(std::string(e.what()).rfind(shown, 0) == 0, "message names the mesh", e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string body(reinterpret_cast<const char*>(data), size);
  for (int format = 0; format < 3; ++format) one_format(format, body);
  return 0;
}
