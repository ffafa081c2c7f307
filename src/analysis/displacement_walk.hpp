#pragma once
// Internal to the analysis: the walk over a scene's tree of contact rows (choice_walk.hpp)
// that answers form closure and the admissible displacement set together. analyze() asks
// for both in one pass; form_closure() and admissible_displacements() for one each, with
// the same answers.
#include "polycone/analysis/displacements.hpp"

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
/// @throws InputError on an invalid scene. @throws LimitError past options.max_pieces nodes
/// (of the displacement set's walk, when it is asked).
DisplacementAnswers walk_displacements(const Scene& scene, const AnalysisOptions& options,
                                       DisplacementQuestions questions);

}  // namespace polycone::detail
