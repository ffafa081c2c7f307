#pragma once
// Mesh files for spatial shapes: Wavefront OBJ (its polygons: `v` and `f`), STL (ASCII and
// binary) and OFF, each by our own small reader.
//
// Numbers become exact rationals. OBJ, OFF and ASCII STL are read from their text exactly
// ("0.1" is 1/10). Binary STL holds floats: each is taken as the shortest decimal that
// rounds back to the same float, the decimal a CAD program meant. The coordinates are then
// snapped to a grid (snap_to_grid) and equal points welded into one vertex (STL repeats them
// per triangle). A face may have any number of vertices.
#include <cstddef>
#include <string>
#include <vector>

#include "polycone/geometry/shape.hpp"

namespace polycone::io {

struct MeshData {
  std::vector<geometry::Point> vertices;
  std::vector<std::vector<std::size_t>> faces;  ///< 0-based vertex indices, file order
};

/// Reads an .obj, .stl or .off file (by its extension, any case). `shown` is the name used in
/// messages. @throws ParseError "shown: cannot open: No such file or directory",
///   "shown:LINE: ..." for a malformed file, "shown: unknown mesh format ..." for another
///   extension.
MeshData read_mesh_file(const std::string& path, const std::string& shown);

/// The largest power of ten not above `tolerance` (> 0): the grid coordinates snap to.
Rational snap_step(const Rational& tolerance);

/// The default tolerance of a mesh: 1e-9 times its bounding box's diagonal.
Rational default_mesh_tolerance(const MeshData& mesh);

/// Rounds every coordinate to the nearest multiple of `step` (halves away from zero), then
/// welds equal vertices (faces renumbered; vertex numbers follow first use). A step of 0
/// only welds.
void snap_to_grid(MeshData& mesh, const Rational& step);

}  // namespace polycone::io
