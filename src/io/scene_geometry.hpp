#pragma once
// Internal: the geometry keys of a scene file (CONVENTIONS.md 5): "object", "fingers",
// "environment", "tolerance".
#include <string>

#include "polycone/geometry/shape.hpp"
#include "scene_reader.hpp"

namespace polycone::detail {

/// Reads the geometry keys of the root object; mesh paths are relative to `base_dir`.
geometry::Geometry read_geometry(const Reader& r, const JsonValue& root, Space space,
                                 const std::string& base_dir);

}  // namespace polycone::detail
