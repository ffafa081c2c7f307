#pragma once
// Internal to the analysis: the walk over a scene's tree of contact rows (choice_walk.hpp)
// that answers form closure and the admissible displacement set together. analyze() asks
// for both in one pass; form_closure() and admissible_displacements() for one each, with
// the same answers. These take a scene already validated (validate(), contact/scene.hpp):
// the public entry points validate it once, where it enters the library.
#include "polycone/analysis/displacements.hpp"
#include "polycone/analysis/forces.hpp"

namespace polycone::detail {

/// What a walk should answer.
enum class DisplacementQuestions { form_closure, displacement_set, both };

struct DisplacementAnswers {
  FormClosure form_closure;          ///< when asked
  DisplacementSet displacement_set;  ///< when asked
};

/// Builds the tree of contact rows once and walks it once. Form closure's branches are
/// certified (Gordan's LP on each cut) until its first escape, and it counts the nodes up
/// to there; the displacement set's walk goes on over the whole tree without certifying,
/// so each answer is the one its own walk gives.
/// @throws LimitError past options.max_pieces nodes (of the displacement set's walk, when it
/// is asked).
DisplacementAnswers walk_displacements(const Scene& scene, const AnalysisOptions& options,
                                       DisplacementQuestions questions);

/// force_closure() on a validated scene.
ForceClosure force_closure_of(const Scene& scene, const AnalysisOptions& options);

}  // namespace polycone::detail
