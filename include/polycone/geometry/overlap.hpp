#pragma once
// The exact interior-overlap test of two shapes through their convex pieces: two closed
// polygons or polyhedra overlap (their interiors meet) iff some piece of one and some piece
// of the other have intersecting interiors, and two convex pieces do iff the linear program
// max s subject to n . x + s <= c over the facets of both has its optimum s > 0 (the
// optimal x is then inside both). Exact (rational simplex, lp/simplex.hpp).
#include <optional>
#include <vector>

#include "polycone/geometry/convex_pieces.hpp"
#include "polycone/geometry/shape.hpp"

namespace polycone::geometry {

/// A point inside both convex pieces (of one dimension, 2 or 3), or none when their
/// interiors are disjoint (touching counts as disjoint).
std::optional<Point> interior_meeting_point(const ConvexPiece& a, const ConvexPiece& b);

/// A point inside both unions of pieces, or none when their interiors are disjoint. The
/// pairs are pruned by boxes (a tree over b's pieces: only pairs whose boxes overlap with a
/// volume are tested); each pair is decided exactly, first by the pieces' own facets (one
/// of them with the other's vertices on or beyond it: disjoint), then by the LP above.
/// Time: O((P + Q) log Q) plus the tested pairs. Checks the budget (budget.hpp).
std::optional<Point> interior_overlap(const std::vector<ConvexPiece>& a,
                                      const std::vector<ConvexPiece>& b);

}  // namespace polycone::geometry
