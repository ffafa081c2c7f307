#pragma once
// The arrangement of central planes on the sphere of directions (planar: of lines through
// the origin on the circle of directions): the cells of the non-directional blocking graph
// (Wilson and Latombe, "Geometric reasoning about mechanical assembly", 1994).
//
// Hyperplanes h_1..h_m through the origin of R^d (d = 2 or 3) cut the directions v != 0
// into relatively open cells, on each of which every sign of h_k . v is constant. A cell of
// dimension k is a k-dimensional relatively open cone minus the origin: k = d, open regions;
// k = 1, single directions (the circle's critical points, the sphere's vertices); k = 2 in
// space, open arcs of the great circles. Each cell comes with an exact direction in its
// relative interior, a primitive integer vector.
#include <cstddef>
#include <vector>

#include "polycone/numeric/integer.hpp"

namespace polycone::assembly {

struct DirectionCell {
  /// A direction in the cell's relative interior, a primitive integer vector.
  Vector direction;
  /// The dimension of the cell as a cone: 1 (a single direction) to d (an open region).
  std::size_t dimension = 0;
};

struct CellOptions {
  /// Largest number of cells before a LimitError (an arrangement of m planes in space has
  /// up to about 2 m^2 cells of each dimension).
  std::size_t max_cells = 200000;
};

/// The cells of the arrangement of the hyperplanes {v | h . v = 0} for the rows h (zero rows
/// and repeated planes are ignored), all dimensions together. Planar (d = 2): in counter-
/// clockwise order, alternating critical direction and open arc, from the first critical
/// direction at an angle in [0, 2 pi) (the last arc wraps around); spatial (d = 3): by
/// dimension, largest first, then by direction.
/// Exact: the planar critical directions are sorted by exact angle comparisons; in space the
/// cells are refined one plane at a time, each cell held as the closed cone of its closure
/// (face and span form), and split only where the plane takes both signs on it.
/// @throws InputError unless d is 2 or 3 and every row has d entries.
/// @throws LimitError past options.max_cells cells.
std::vector<DirectionCell> direction_cells(std::size_t dim, const Matrix& hyperplanes,
                                           const CellOptions& options = {});

/// Directions on the sphere (d = 3) that represent every cell of the arrangement made by the
/// boundaries of the unions and of their opposites (-U): each union a list of open convex
/// cones, each cone its rows f ({v | f . v < 0 for every row}; no rows: every v). The
/// boundary of a union U of open cones is the union of the cones' facets less U itself:
/// closed arcs of great circles and isolated points. Its cells are the vertices (dimension 1:
/// the arcs' ends, their crossings, the isolated points), the open edges between them
/// (dimension 2) and the regions they bound (dimension 3). Returned: every vertex; one point
/// inside each edge; for each edge, a point just off it on either side (nearer than any other
/// circle carrying a boundary); and the `plain` directions (zero rows ignored), each with the
/// dimension of the cell it lies in (with no arcs at all, the 26 directions of entries in
/// {-1, 0, 1} too, for the one region). A cell may be represented several times; every
/// cell is represented. So membership in each union, and in each opposite, is the same at
/// every direction of a cell as at its representative.
/// Exact: arcs are compared by exact angles in integer coordinates of their circle.
/// @throws InputError unless every row has 3 entries.
/// @throws LimitError past options.max_cells representatives.
std::vector<DirectionCell> boundary_cells(const std::vector<std::vector<Matrix>>& unions,
                                          const Matrix& plain, const CellOptions& options = {});

/// The distinct planes of the rows: each row made primitive with its first nonzero entry
/// positive, zero rows dropped, sorted, repeats dropped.
Matrix distinct_planes(const Matrix& rows);

/// The sign (-1, 0, 1) of a . b.
int sign_of_dot(const Vector& a, const Vector& b);

}  // namespace polycone::assembly
