#pragma once
// Poses: a rigid motion x -> R x + t, with R exactly orthogonal and det R = 1.
#include <string>
#include <vector>

#include "polycone/geometry/shape.hpp"

namespace polycone::geometry {

struct Pose {
  Point translation;            ///< t: 2 or 3 numbers
  std::vector<Point> rotation;  ///< R, rows; empty: the identity
};

/// Checks sizes (dim = 2 or 3) and that R^T R = I and det R = 1, exactly.
/// @throws InputError "where.rotation: not orthogonal (row 0 . row 1 = 1/5, not 0)",
///   "where.rotation: determinant -1, not 1 (a reflection)" and size faults.
void check_pose(const Pose& pose, std::size_t dim, const std::string& where);

/// R x + t.
Point apply_pose(const Pose& pose, const Point& x);
/// R v (a direction).
Point rotate(const Pose& pose, const Point& v);

/// The shape moved by the pose (names kept; normals rotated; orientation kept, det R = 1).
Shape posed(const Shape& shape, const Pose& pose);

}  // namespace polycone::geometry
