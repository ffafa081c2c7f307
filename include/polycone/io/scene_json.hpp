#pragma once
// Scene files (CONVENTIONS.md 3): JSON with "polycone": 1.
//
//   {"polycone": 1, "name": "...", "space": "planar" | "spatial",
//    "contacts": [{"name": "P1", "point": [1, 1], "normal": [0, 1]},
//                 {"point": [..], "normals": [[..], [..]], "combine": "all" | "any",
//                  "friction": 0.5}],
//    "friction_edges": 8,            optional, spatial friction pyramids
//    "outline": [[x, y], ...]}       optional, the body's polygon for pictures
//
// Numbers are exact: JSON integers, JSON decimals read as the exact decimal they spell
// (0.1 is 1/10), or strings such as "3/2". Unknown keys are errors (a typo must not be
// silently ignored), and every error names the JSON path.
#include <iosfwd>
#include <string>

#include "polycone/contact/scene.hpp"

namespace polycone {

/// @throws ParseError "source:line:col: invalid JSON ..." for malformed JSON, and
/// InputError "source: contacts[3].normal: expected 2 numbers for a planar scene" for a
/// well-formed file that is not a valid scene.
Scene read_scene(std::istream& in, const std::string& source);
Scene read_scene_file(const std::string& path);
Scene parse_scene(const std::string& text, const std::string& source);

}  // namespace polycone
