#pragma once
// Internal: the self-intersection check of a closed polyhedral surface (make_polyhedron()).
#include <string>

#include "polycone/geometry/shape.hpp"

namespace polycone::geometry::detail {

/// Checks that no two triangles of the surface meet except in their common vertices and
/// edges: candidate pairs from a bounding-volume hierarchy (bvh.hpp), each decided exactly
/// (triangles sharing an edge meet beyond it only when folded onto each other, coplanar with
/// opposite normals; triangles sharing a vertex meet beyond it when a direction from it lies
/// in both; others by the closed triangle-triangle test). Of several faults, the pair of
/// least triangle indices is named. Time: O(T log T + K) for T triangles and K pairs of
/// touching boxes.
/// @throws InputError "where: faces 3 and 17 intersect at (1, 0, 1/2): the surface intersects
///   itself" (input face indices, as make_polyhedron() names faces), "where: faces 3 and 17
///   fold onto each other along edge 2-5: ...", "where: faces 3 and 17 overlap at their
///   common vertex 4: ...".
void check_self_intersections(const Polyhedron& p, const std::string& where);

}  // namespace polycone::geometry::detail
