#pragma once
// Closed polyhedral surfaces (spatial shapes): validation, orientation and face merging.
#include <cstddef>
#include <string>
#include <vector>

#include "polycone/geometry/shape.hpp"

namespace polycone::geometry {

/// How the faces of make_polyhedron()'s input must turn: all the same way, either way (inline
/// polyhedra: the surface is turned outward), or counter-clockwise seen from outside (mesh
/// files: an inside-out surface is an error).
enum class Facing { either, outward };

/// Builds a polyhedron from vertices and faces (0-based vertex indices, each face a planar
/// simple polygon of 3 or more vertices, all turning the same way as `facing` says). Convex faces
/// are fanned into triangles, others triangulated exactly (ear clipping in their plane); the
/// surface is checked closed (every edge in exactly two faces), manifold, consistently
/// oriented and outward (positive volume); coplanar triangles that share an edge are merged
/// into one face, so a point on the diagonal of a triangulated square is inside a face.
/// Vertices that no face uses are ignored. Time: O(F log F) for F triangles (and the square
/// of a non-convex face's size).
/// @throws InputError "where: face 4: ..." for a bad index, a repeated vertex, a degenerate,
///   non-planar or non-simple face ("its edges 2-3 and 5-6 meet"); "where: edge 2-5 belongs
///   to face 3 only: the surface is not closed"; "where: edge 2-5 is shared by 3 faces (1,
///   4, 7): the surface is not manifold"; "where: faces 1 and 4 run edge 2-5 the same way:
///   the surface is not consistently oriented"; "where: vertex 0 joins separate sheets of
///   the surface: the surface is not manifold"; "where: the surface encloses no volume";
///   with Facing::outward, "where: face 0 turns clockwise seen from outside, as every face
///   does: the surface is inverted ...".
Polyhedron make_polyhedron(const std::vector<Point>& vertices,
                           const std::vector<std::vector<std::size_t>>& faces,
                           const std::string& where, Facing facing = Facing::either);

/// The axis-aligned box [lo, hi]. @throws InputError unless lo < hi in every coordinate.
Polyhedron box_polyhedron(const Point& lo, const Point& hi, const std::string& where);

/// The indices of the vertices that some triangle uses, ascending.
std::vector<std::size_t> used_vertices(const Polyhedron& p);

/// The volume centroid of the solid the surface bounds, exact: the tetrahedra (0, a, b, c)
/// over its triangles, weighted by their signed volumes det(a, b, c) / 6, with centroids
/// (a + b + c) / 4. A surface enclosing no volume gives the mean of its used vertices.
Point volume_centroid(const Polyhedron& p);

}  // namespace polycone::geometry
