#pragma once
// Everything the paper asks of a scene, in one call: what `polycone analyze` reports.
#include "polycone/analysis/displacements.hpp"
#include "polycone/analysis/forces.hpp"
#include "polycone/cone/cone_union.hpp"

namespace polycone {

struct Analysis {
  std::size_t dof = 0;
  FormClosure form_closure;
  /// A has an element other than 0: the body is accessible and detachable (eq. 9).
  bool accessible = false;
  DisplacementSet displacement_set;
  /// The purely translational admissible motions (dtheta = 0), as cones in R^2 or R^3 of
  /// (dx, dy[, dz]): what an assembly planner asks first. Simplified union.
  ConeUnion translational{0};
  /// For each translational cone, the index of the piece of displacement_set it comes from.
  std::vector<std::size_t> translational_source;
  Cone force_set = Cone::zero(0);
  HybridControl hybrid;
  /// Some contact has "friction" > 0. The force set F is the paper's, frictionless (eq. 31);
  /// force closure uses the friction cones (frictionless contacts contribute their normals).
  bool has_friction = false;
  ForceClosure force_closure;
};

/// @throws InputError on an invalid scene. @throws LimitError past options.max_pieces.
Analysis analyze(const Scene& scene, const AnalysisOptions& options = {});

/// The translational part of a union of twists: each piece intersected with {rotation = 0}
/// and projected on the translation coordinates, {0} and contained pieces dropped.
ConeUnion translational_directions(const DisplacementSet& a);
/// The same, with the index of the piece each kept cone comes from in `source`.
ConeUnion translational_directions(const DisplacementSet& a, std::vector<std::size_t>& source);

}  // namespace polycone
