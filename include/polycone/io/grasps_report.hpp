#pragma once
// The report of `polycone synth grasp` (docs/FORMATS.md section 11): the grasps found, best
// first, with their quality, as JSON for programs and text for people.
#include <iosfwd>

#include "polycone/io/synthesis_scene_file.hpp"
#include "polycone/synthesis/grasp.hpp"

namespace polycone::io {

/// The JSON report: "polycone", "name", "space", "fingers", "friction", "candidates"
/// (points), "subsets" {"total", "decided", "pruned_by_count", "pruned_by_forces",
/// "pruned_by_bound", "closed"}, "grasps" [{"candidates", "points", "quality",
/// "quality_squared", "quality_exact"}] (docs/FORMATS.md section 11).
void write_grasps_json(std::ostream& out, const SynthesisScene& s,
                       const synthesis::GraspSynthesis& g);
/// The same for people.
void write_grasps_text(std::ostream& out, const SynthesisScene& s,
                       const synthesis::GraspSynthesis& g);

}  // namespace polycone::io
