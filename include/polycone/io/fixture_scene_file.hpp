#pragma once
// Fixture scenes (CONVENTIONS.md 6), the input of `polycone synth fixture`.
//
// A fixture scene is a planar scene file with an "object" (a polygon or a box, with its
// pose) and nothing that touches it: the search places the locators and the clamp itself.
#include <iosfwd>
#include <string>

#include "polycone/synthesis/fixture.hpp"

namespace polycone::io {

struct FixtureScene {
  std::string name;
  geometry::Polygon part;  ///< the object, posed, counter-clockwise
};

/// @throws InputError "source: space: fixture synthesis is planar ...", "source: missing key
///   'object' ...", "source: fingers: ..." and the scene reader's errors.
FixtureScene parse_fixture_scene(const std::string& text, const std::string& source);
FixtureScene read_fixture_scene(std::istream& in, const std::string& source);
FixtureScene read_fixture_scene_file(const std::string& path);

}  // namespace polycone::io
