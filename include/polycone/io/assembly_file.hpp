#pragma once
// Assembly files (CONVENTIONS.md 7), read exactly.
//
//   {"polycone": 1, "name": "...", "space": "planar" | "spatial",
//    "parts": [{"name": "base", "polygon": [...], "fixed": true},
//              {"name": "lid", "box": [[..], [..]], "pose": {...}}, ...],
//    "tolerance": t}                 optional, as in a scene (CONVENTIONS.md 5)
//
// A part is a shape of CONVENTIONS.md 5 (polygon, box, polyhedron or mesh, with an optional
// pose) with a "name" (default "part K", K from 1) and "fixed" (default false); or, for a
// part made of several bodies rigidly joined (a nonconvex part as convex pieces),
// {"name", "shapes": [shape, ...], "fixed"}, each shape with its own pose. Meshes are
// snapped to the grid of the first part's size unless "tolerance" is given, so that parts
// from one CAD export keep touching. Numbers are exact, errors name the file and the JSON
// path, unknown keys are refused, as in scene files.
#include <iosfwd>
#include <string>

#include "polycone/assembly/assembly.hpp"

namespace polycone::io {

/// @throws InputError / ParseError "source: parts[2].box: ..." for anything wrong.
assembly::Assembly parse_assembly(const std::string& text, const std::string& source);
/// parse_assembly on a stream's whole content.
assembly::Assembly read_assembly(std::istream& in, const std::string& source);
/// parse_assembly on a file. @throws ParseError "path: cannot open: <reason>" too.
assembly::Assembly read_assembly_file(const std::string& path);

}  // namespace polycone::io
