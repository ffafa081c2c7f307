#pragma once
// The report of `polycone quality` (CONVENTIONS.md 6; docs/FORMATS.md, "Grasp quality"): the
// Ferrari-Canny epsilon beside the exact force-closure verdict it must agree with.
//
// JSON keys: polycone (1), name, space, dof, force_closure (true, false or null when
// undetermined), force_closure_decided_by, quality {epsilon, closed, epsilon_squared (exact),
// exact, error_bound, weakest_direction, weakest_facet (exact), weakest_choice, centroid
// (exact), torque_scale, torque_scale_squared (exact), facets, wrenches, choices,
// friction_edges}. Exact numbers are integers, decimal strings past 64 bits, or "p/q".
#include <iosfwd>

#include "polycone/analysis/forces.hpp"
#include "polycone/analysis/quality.hpp"
#include "polycone/contact/scene.hpp"

namespace polycone::io {

/// Force closure first (the Coulomb model may refine the pyramids), then the quality of the
/// pyramids that decided it, whose own exact verdict must be the same.
struct QualityReport {
  ForceClosure force_closure;
  GraspQuality quality;
};

/// Computes both, as `polycone quality` does, the quality in `frame` (quality_frame() of
/// the scene's file).
/// @throws InputError, LimitError as force_closure and epsilon_quality;
///   std::logic_error if the hull and force closure disagree on closure.
QualityReport measure_quality(const Scene& scene, const QualityFrame& frame,
                              const AnalysisOptions& options = {});

void write_quality_json(std::ostream& out, const Scene& scene, const QualityReport& r);
void write_quality_text(std::ostream& out, const QualityReport& r);

}  // namespace polycone::io
