#pragma once
// The convex pieces of a shape: what the assembly planner sweeps (assembly/blocking.cpp) and
// what the overlap test of two parts compares.
#include <cstddef>
#include <vector>

#include "polycone/geometry/shape.hpp"

namespace polycone::geometry {

/// One convex piece of a shape: a convex polygon (planar) or polyhedron (spatial).
struct ConvexPiece {
  std::vector<Point> vertices;    ///< its corners (extreme points), each once
  std::vector<Point> normals;     ///< its facets {x | normals[k] . x <= offsets[k]}: outward,
  std::vector<Rational> offsets;  ///< primitive integer normals, each facet once
};

/// Options of convex_pieces().
struct DecompositionOptions {
  /// At most this many pieces per shape (key "max_convex_pieces"); more throw LimitError.
  std::size_t max_pieces = 1000000;
};

/// The convex pieces of a shape: union the shape, interiors pairwise disjoint; exact for any
/// closed oriented manifold polyhedron (no hull fallback). Polygons: itself when convex,
/// else triangles (or larger convex pieces).
/// @throws LimitError (key max_convex_pieces) past options.max_pieces pieces; LimitError
///   (time_limit) or Interrupted from the budget's checks (budget.hpp).
std::vector<ConvexPiece> convex_pieces(const Shape& s, const DecompositionOptions& o = {});

}  // namespace polycone::geometry
