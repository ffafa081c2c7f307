#pragma once
// Internal: a polyhedron's vertices and face normals as typed 3-D points, made once for the
// many queries of one computation (locating points, distances).
#include <array>
#include <vector>

#include "bvh.hpp"
#include "polycone/geometry/kernel.hpp"
#include "polycone/geometry/locate.hpp"
#include "polycone/geometry/shape.hpp"

namespace polycone::geometry::detail {

struct Solid {
  explicit Solid(const Polyhedron& p)
      : mesh(p),
        vertices(kernel::typed<3>(p.vertices)),
        normals(kernel::typed<3>(p.face_normals)) {}
  const Polyhedron& mesh;
  std::vector<kernel::Point3> vertices;
  std::vector<kernel::Point3> normals;  ///< by face
  /// The tree over the triangles' boxes (with_tree()): point and ray queries visit only the
  /// triangles whose boxes they meet; none: every triangle is visited.
  const Bvh* tree = nullptr;
  /// The vertices in doubles, for the float prefilters of locate() and
  /// nearest_boundary_point() (made on first use; a Solid serves one thread).
  mutable std::vector<std::array<double, 3>> approx;
  /// The outward normal of triangle t: its face's.
  const kernel::Point3& normal(std::size_t t) const { return normals[mesh.face_of[t]]; }
  const kernel::Point3& corner(std::size_t t, std::size_t i) const {
    return vertices[mesh.triangles[t][i]];
  }
};

/// The boxes of the solid's vertices, by vertex index.
std::vector<Box> vertex_boxes(const Solid& s);
/// The boxes of the solid's triangles (for its Bvh), from its vertices' boxes.
std::vector<Box> triangle_boxes(const Solid& s, const std::vector<Box>& vertex_boxes);

/// locate(const Polyhedron&, const Point&) on the typed solid.
Local locate(const Solid& s, const kernel::Point3& x);
/// The boundary point of the solid nearest to x (exact).
kernel::Point3 nearest_boundary_point(const Solid& s, const kernel::Point3& x);

}  // namespace polycone::geometry::detail
