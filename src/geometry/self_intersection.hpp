#pragma once
// Internal: the self-intersection check of a closed polyhedral surface (make_polyhedron()).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "polycone/geometry/polyhedron.hpp"
#include "polycone/geometry/shape.hpp"

namespace polycone::geometry::detail {

__extension__ typedef __int128 Wide;  // GCC and Clang
__extension__ typedef unsigned __int128 UWide;

/// A vertex as integers over the mesh's common denominator (integer_grid()).
using GridPoint = std::array<std::int64_t, 3>;
/// Integer coordinates are below this in magnitude (2^36), so that the differences' cross
/// products (below 2^75) and their dot products with a coordinate (below 2^113) are exact in
/// Wide; meshes snapped to a grid (FORMATS.md section 2) of up to about 10^10 steps across.
inline constexpr std::int64_t kGridLimit = std::int64_t(1) << 36;

/// The vertices as integers X over one common denominator d > 0 (each coordinate is X / d, d
/// the least common multiple of the denominators), when d < 2^62 and every |X| < kGridLimit;
/// nothing otherwise (the callers then work in rationals). Every sign the callers take from
/// the integers (orientations, cross and dot products) is that of the rational coordinates:
/// they scale by a positive power of d.
std::optional<std::vector<GridPoint>> integer_grid(const std::vector<Point>& vertices);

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
/// make_polyhedron(), in integers where integer_grid() allows when `integers`, else in
/// rationals throughout (as before the integer path; for the tests that the two agree).
Polyhedron make_polyhedron_in(const std::vector<Point>& vertices,
                              const std::vector<std::vector<std::size_t>>& faces,
                              const std::string& where, Facing facing, bool integers);

/// The same, given integer_grid(p.vertices) (the exact fallbacks of its filters in integers),
/// or null (rationals).
void check_self_intersections(const Polyhedron& p, const std::string& where,
                              const std::vector<GridPoint>* grid);

}  // namespace polycone::geometry::detail
