#pragma once
// Where a point is relative to a shape, and the shape's local form there: the tangent cone
// of the body at a boundary point, split into convex pieces, each given by the outward
// normals of its faces (the generators of the piece's normal cone).
//
// A convex edge or vertex is one piece with all its faces' normals (the body is locally
// their intersection); a concave one is one piece per face (locally the union of the
// faces' half-spaces). A saddle vertex (some incident edges convex, some concave) is
// neither: it is split exactly into convex pieces (`mixed`), whose union is its tangent
// cone: a saddle of three faces (a hole's rim corner) into the wedges of its convex edges and
// the half-spaces of its faces with two concave edges; one of up to 8 faces into the fewest
// convex unions of the cells of its face planes' arrangement (each an intersection of
// half-spaces of those planes, preferring the faces' own sides: the prime implicants of the
// cells' sign vectors, a least cover); a pointed one of more faces into the cones over the
// convex pieces of its link (ear clipping, then Hertel and Mehlhorn's merge: facets on the
// faces and on planes through two edges); any other by the arrangement's cells.
#include <cstddef>
#include <vector>

#include "polycone/geometry/shape.hpp"

namespace polycone::geometry {

struct Local {
  enum class Where { outside, inside, face, edge, vertex };
  Where where = Where::outside;
  bool concave = false;  ///< edge or vertex: concave (reflex); false: convex
  bool saddle = false;   ///< unused: every saddle is split (`mixed`); kept for callers
  bool mixed = false;    ///< vertex: a saddle, split into its convex pieces
  /// Convex pieces of the tangent cone, each a list of outward face normals (primitive).
  std::vector<std::vector<Point>> pieces;

  bool on_boundary() const { return where != Where::outside && where != Where::inside; }
};

/// The point's place on a polygon (2-D point). O(n).
Local locate(const Polygon& polygon, const Point& x);
/// The point's place on a polyhedron (3-D point). O(T) for T triangles (the contact
/// derivation locates through a tree of the triangles' boxes instead, bvh.hpp).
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
