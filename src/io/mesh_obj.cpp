// Wavefront OBJ through tinyobjloader (Debian libtinyobjloader-dev, double precision).
#include <tiny_obj_loader.h>

#include <string>

#include "mesh_readers.hpp"
#include "polycone/errors.hpp"

namespace polycone::detail {

MeshData read_obj(const std::string& path, const std::string& shown) {
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  // No triangulation: polygons stay faces (fanned, and checked planar and convex, later).
  if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, path.c_str(), nullptr, false)) {
    std::string why = err.empty() ? warn : err;
    while (!why.empty() && (why.back() == '\n' || why.back() == '\r')) why.pop_back();
    throw ParseError(shown, 0, "cannot read OBJ: " + why);
  }
  MeshData mesh;
  const std::size_t n = attrib.vertices.size() / 3;
  for (std::size_t i = 0; i < n; ++i) {
    geometry::Point p;
    for (std::size_t k = 0; k < 3; ++k)
      p.push_back(shortest_decimal(static_cast<double>(attrib.vertices[3 * i + k]), shown,
                                   "vertex " + std::to_string(i)));
    mesh.vertices.push_back(p);
  }
  for (const auto& shape : shapes) {
    std::size_t at = 0;
    for (const auto count : shape.mesh.num_face_vertices) {
      std::vector<std::size_t> face;
      for (std::size_t j = 0; j < static_cast<std::size_t>(count); ++j) {
        const int v = shape.mesh.indices[at + j].vertex_index;
        if (v < 0 || static_cast<std::size_t>(v) >= n)
          throw ParseError(
              shown, 0,
              "face " + std::to_string(mesh.faces.size()) + ": vertex index out of range");
        face.push_back(static_cast<std::size_t>(v));
      }
      at += static_cast<std::size_t>(count);
      mesh.faces.push_back(face);
    }
  }
  return mesh;
}

}  // namespace polycone::detail
