#pragma once
// The report of `polycone synth grasp` (docs/FORMATS.md section 11): the grasps found, best
// first, with their quality, as JSON for programs and text for people.
#include <iosfwd>

#include "polycone/io/synthesis_scene_file.hpp"
#include "polycone/synthesis/grasp.hpp"
#include "polycone/synthesis/grasp_regions.hpp"

namespace polycone::io {

/// The JSON report: "polycone", "name", "space", "fingers", "friction", "candidates"
/// (points), "subsets" {"total", "decided", "pruned_by_count", "pruned_by_forces",
/// "pruned_by_bound", "closed", "visited", "pruned_branches", "pruned_in_branches"}, "filter"
/// {"float", "exact"}, "exhaustive", "complete" (and "stopped" when not), "grasps" [{"candidates",
/// "points", "quality", "quality_squared", "quality_exact"}] (docs/FORMATS.md section 11);
/// with `regions` (one per grasp, synthesis_regions()), "region_steps" and each grasp's
/// "regions" [{"candidate", "vertices", "steps"}] and "regions_exact".
void write_grasps_json(std::ostream& out, const SynthesisScene& s,
                       const synthesis::GraspSynthesis& g,
                       const std::vector<synthesis::GraspRegions>& regions = {});
/// The same for people: coordinates with a numerator or denominator of more than 12 digits
/// as 6-digit decimals marked "~", unless `exact`.
void write_grasps_text(std::ostream& out, const SynthesisScene& s,
                       const synthesis::GraspSynthesis& g, bool exact = false,
                       const std::vector<synthesis::GraspRegions>& regions = {});

}  // namespace polycone::io
