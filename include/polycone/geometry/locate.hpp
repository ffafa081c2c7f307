#pragma once
// Where a point is relative to a shape, and the shape's local form there: the tangent cone
// of the body at a boundary point, split into convex pieces, each given by the outward
// normals of its faces (the generators of the piece's normal cone).
//
// A convex edge or vertex is one piece with all its faces' normals (the body is locally
// their intersection); a concave one is one piece per face (locally the union of the
// faces' half-spaces). A saddle vertex (some incident edges convex, some concave) is
// neither: a saddle of three faces (a hole's rim corner) is split exactly into its convex
// pieces (`mixed`); another saddle is reported as such, with no pieces.
#include <cstddef>
#include <vector>

#include "polycone/geometry/shape.hpp"

namespace polycone::geometry {

struct Local {
  enum class Where { outside, inside, face, edge, vertex };
  Where where = Where::outside;
  bool concave = false;  ///< edge or vertex: concave (reflex); false: convex
  bool saddle = false;   ///< vertex: neither convex nor concave, and not split into pieces
  bool mixed = false;    ///< vertex: a saddle of three faces, split into its convex pieces
  /// Convex pieces of the tangent cone, each a list of outward face normals (primitive).
  std::vector<std::vector<Point>> pieces;

  bool on_boundary() const { return where != Where::outside && where != Where::inside; }
};

/// The point's place on a polygon (2-D point). O(n).
Local locate(const Polygon& polygon, const Point& x);
/// The point's place on a polyhedron (3-D point). O(T) for T triangles.
Local locate(const Polyhedron& polyhedron, const Point& x);
Local locate(const Shape& shape, const Point& x);

/// The exact squared distance from x to the shape's boundary (polyhedra: to the nearest
/// triangle, with the squared distance to its plane rational as well).
Rational squared_boundary_distance(const Shape& shape, const Point& x);

/// The boundary point nearest to x: exact (a projection onto an edge or a face).
Point nearest_boundary_point(const Shape& shape, const Point& x);

/// The kind of a finger contact at this place: "face", "convex-edge", "concave-vertex", ...
const char* finger_kind(const Local& local);

}  // namespace polycone::geometry
