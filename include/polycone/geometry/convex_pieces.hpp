#pragma once
// The convex pieces of a shape: what the assembly planner sweeps (assembly/blocking.cpp).
#include <cstddef>
#include <vector>

#include "polycone/geometry/shape.hpp"

namespace polycone::geometry {

/// Nonconvex polyhedra with more distinct face planes than this are swept as their convex
/// hull (the cells of their planes' arrangement could number planes^3).
inline constexpr std::size_t kMaxDecompositionPlanes = 32;

/// The convex pieces of a shape, each as the points whose convex hull it is, their union the
/// shape and their interiors disjoint: a convex polygon or polyhedron itself; a nonconvex
/// polygon's triangles; a nonconvex polyhedron's cells of the arrangement of its own face
/// planes that lie inside it (exact: the surface lies on those planes, so each cell is
/// wholly inside or outside). `hull` is set when a polyhedron with more than
/// kMaxDecompositionPlanes planes is given as its convex hull instead.
std::vector<std::vector<geometry::Point>> convex_pieces(const geometry::Shape& s, bool& hull);

}  // namespace polycone::geometry
