#pragma once
// The report of `polycone synth fixture` (docs/FORMATS.md section 12): every modular fixture
// found, as JSON for programs and text for people.
#include <iosfwd>

#include "polycone/io/fixture_scene_file.hpp"
#include "polycone/synthesis/fixture.hpp"

namespace polycone::io {

/// The JSON report: "polycone", "name", "space", "lattice", "locator_radius", "edges",
/// "searched" {"edge_triples", "locator_triples", "poses", "located", "fixtures"} and
/// "fixtures" [{"pose", "locators", "edges", "contacts", "clamp_segment", "clamp_parameter",
/// "quality", "quality_squared", "exact"}] (docs/FORMATS.md section 12).
void write_fixtures_json(std::ostream& out, const FixtureScene& s,
                         const synthesis::FixtureSynthesis& f);
/// The same for people.
void write_fixtures_text(std::ostream& out, const FixtureScene& s,
                         const synthesis::FixtureSynthesis& f);

}  // namespace polycone::io
