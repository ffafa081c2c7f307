#pragma once
// Simple polygons (planar shapes): validation and canonical form.
#include <string>
#include <vector>

#include "polycone/geometry/shape.hpp"

namespace polycone::geometry {

/// Builds the canonical polygon from vertices in either orientation: counter-clockwise,
/// straight vertices (collinear with both neighbours, the edge going on) dropped.
/// @throws InputError "where: ..." for fewer than 3 vertices, a point of the wrong size, two
///   equal vertices ("vertices 0 and 3 are the same point"), or a polygon that is not
///   simple ("edges 0 and 2 cross at (1, 1)"; edges folding back on each other).
Polygon make_polygon(std::vector<Point> vertices, const std::string& where);

/// The rectangle [lo, hi], counter-clockwise from lo.
/// @throws InputError "where: ..." unless lo < hi in both coordinates.
Polygon box_polygon(const Point& lo, const Point& hi, const std::string& where);

/// Twice the signed area (positive when counter-clockwise).
Rational twice_signed_area(const std::vector<Point>& vertices);

}  // namespace polycone::geometry
