#pragma once
// Grasp synthesis (CONVENTIONS.md 6): the K-subsets of candidate contacts that hold the object,
// decided exactly, each with its Ferrari-Canny quality.
//
// Every K-subset of the candidates is decided, none guessed:
// - frictionless, form closure (is_form_closed: the contact rows positively span R^dof, for
//   every choice of the "any" contacts at corners); with friction, force closure (planar:
//   the exact friction cones; spatial: the inscribed pyramids, FrictionModel::pyramid);
// - before the test, two exact necessary conditions prune: frictionless, fewer than dof + 1
//   rows per choice cannot close (no form closure with 3 contacts in the plane or 6 in space);
//   and the forces the subset can apply (its normals, or its friction cones' edges, all of an
//   "any" contact's normals together) must positively span the plane or space, else no
//   wrench pushing the other way is resisted. A subset they reject is not closed, exactly.
// - best N (`best` > 0): the N best by exact quality (see issue 29 below for how most
//   subsets are cut without their exact hull).
// Results are sorted by quality (exact: epsilon squared, a rational), best first, then by
// indices.
//
// Issue 29: each candidate's rows are built once; decisions go through the float filter
// (grasp_filter.hpp), exact where it cannot decide; the walk orders the candidates by their
// normals and cuts a branch whose forces (the chosen and every candidate still to come)
// miss an open half-space; with best N, a closed subset whose rigorous float upper bound of
// epsilon is below the N-th best exact one is dropped without its exact hull (the bound on
// supersets is no longer tried: pruned_by_bound stays 0). Every count is a function of a
// subset or a branch alone, so the results and the counts are the same for any number of
// threads and shares. At the time limit the walk stops with the best grasps so far
// (complete = false).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "polycone/analysis/quality.hpp"
#include "polycone/contact/scene.hpp"
#include "polycone/synthesis/candidates.hpp"

namespace polycone::synthesis {

struct Grasp;

struct GraspOptions {
  std::size_t fingers = 4;
  /// 0: every closed subset (--all); else the N best by quality (--best N).
  std::size_t best = 0;
  /// Worker threads; 0: one per core.
  std::size_t threads = 0;
  /// Largest number of K-subsets, past which a LimitError (C(n, K) grows fast).
  std::uint64_t max_subsets = 200000000;
  /// For the closure tests and the quality (max_pieces bounds each subset's "any" tree).
  AnalysisOptions analysis;
  /// Only subsets whose first index i satisfies i % parts == part are walked: one share of
  /// the work of several processes (MPI ranks). parts = 1: all.
  std::size_t part = 0;
  std::size_t parts = 1;
  /// The float filter (grasp_filter.hpp): decisions and quality bounds in doubles where
  /// they are rigorous, exact otherwise. Off: every decision exact (the answers are the same).
  bool filter = true;
  /// Branch pruning and the walk's order (the candidates by the direction of their normal).
  /// Off: every subset visited in index order (the answers are the same).
  bool prune = true;
  /// > 0: not exhaustive; this many subsets drawn (sample_subsets(), as Dex-Net samples
  /// antipodal pairs and further fingers in the forces' opposing cone), each distinct one
  /// decided and measured exactly. `seed` makes the draw reproducible.
  std::uint64_t sample = 0;
  std::uint64_t seed = 1;
  /// Spatial friction: `pyramid` (the default) decides on the inscribed pyramids alone (a
  /// "no" may be wrong for the true cones); `coulomb`: a subset the inscribed pyramids do not
  /// close is tried on the circumscribed pyramids (the float filter first, rigorous), and
  /// only where those close does the exact Coulomb test (force_closure(), Coulomb model)
  /// decide. Its undetermined verdicts are counted, never closed. The necessary conditions
  /// and branch cuts then use the circumscribed pyramids (which hold the true cones), and the
  /// quality of a grasp the refinement closed is that of the pyramids that decided it.
  AnalysisOptions::FrictionModel friction_model = AnalysisOptions::FrictionModel::pyramid;
  /// Several processes (part/parts), best N: called by each after every block of the
  /// exhaustive walk with its best N so far (sorted) and whether it stopped at the time
  /// limit; it replaces them with every process's best N merged (merge_best()) and returns
  /// whether any process stopped. Every process calls it equally often. Empty: one process.
  std::function<bool(std::vector<Grasp>&, bool)> exchange;
};

struct Grasp {
  std::vector<std::size_t> candidates;  ///< ascending
  GraspQuality quality;
};

struct GraspSynthesis {
  bool friction = false;
  std::size_t fingers = 0;
  std::size_t candidates = 0;
  /// C(candidates, fingers).
  Integer subsets = 0;
  /// Subsets decided by the full test, and rejected before it by each necessary condition;
  /// with best N, the subsets below the branches the bound cut.
  std::uint64_t decided = 0;
  std::uint64_t pruned_by_count = 0;
  std::uint64_t pruned_by_forces = 0;
  std::uint64_t pruned_by_bound = 0;
  /// The closed subsets (all, or the best N), sorted.
  std::vector<Grasp> grasps;
  /// All closed subsets found (with best N: among those decided).
  std::uint64_t closed = 0;
  /// Subsets reached one by one (the rest lie below cut branches); branches cut because the
  /// forces of the chosen and every candidate still to come miss a half-space, and the
  /// subsets below them (also counted in pruned_by_forces).
  std::uint64_t visited = 0;
  std::uint64_t pruned_branches = 0;
  std::uint64_t pruned_in_branches = 0;
  /// Subsets below branches whose wrenches (every "any" normal included) miss a half-space
  /// while their forces do not (also in pruned_in_branches).
  std::uint64_t pruned_by_wrenches = 0;
  /// Best N: branches (prefixes) every completion of which the quality's bound put below the
  /// bar, and the times the bar rose between blocks. The subsets the bound cuts without
  /// reaching them (whole branches, and a leaf's last candidates screened by the bar's
  /// directions) are in pruned_by_bound and pruned_in_branches, so visited +
  /// pruned_in_branches is every subset.
  std::uint64_t bound_branches = 0;
  std::uint64_t bar_raised = 0;
  /// Best N, of those in pruned_by_bound: a leaf's last candidates cut by the directions its
  /// prefix fails (the pure moments about the line through two chosen contacts, and the
  /// directions the local bound found weak on earlier leaves of the same first index).
  std::uint64_t cut_by_lines = 0;
  std::uint64_t cut_by_learned = 0;
  /// Decisions (forces and closure) settled by the float filter, and by exact arithmetic.
  std::uint64_t float_decisions = 0;
  std::uint64_t exact_decisions = 0;
  /// false: stopped at the time limit (`stopped` says so); the grasps are the best so far.
  bool complete = true;
  std::string stopped;
  /// false: the subsets were sampled (GraspOptions::sample), `sampled` drawn, `visited` of
  /// them distinct.
  bool exhaustive = true;
  std::uint64_t sampled = 0;
  /// The Coulomb model (GraspOptions::friction_model, spatial friction): true when it was
  /// used; subsets decided by the exact Coulomb test, those it closed that the inscribed
  /// pyramids do not close, and those left undetermined (not closed, not in `closed`).
  bool coulomb = false;
  std::uint64_t coulomb_exact = 0;
  std::uint64_t coulomb_closed = 0;
  std::uint64_t coulomb_undetermined = 0;
};

/// The subsets `options.sample` draws (candidate indices, ascending, each once) from
/// `options.seed`.
std::vector<std::vector<std::size_t>> sample_subsets(const Candidates& c,
                                                     const GraspOptions& options);

/// The scene of one subset: `base` (its own contacts, which every grasp keeps, its
/// friction) with the subset's candidate contacts added.
Scene grasp_scene(const Scene& base, const Candidates& c, const std::vector<std::size_t>& subset);

/// The frame every grasp's quality is measured in: `base`'s (the scene file's,
/// io::quality_frame()), the candidates' object centroid and vertices where it has none;
/// of the vertices only one farthest from the centroid is kept (it alone sets the default
/// torque scale, so every grasp's quality is the same, without a pass over the vertices).
QualityFrame grasp_frame(const QualityFrame& base, const Candidates& c);

/// The synthesis. `base` gives friction (its "friction" for every candidate contact, in
/// the candidates' own contacts) and contacts every grasp keeps; `frame` the quality's
/// centroid and torque scale (grasp_frame()).
/// @throws InputError for fingers < 1 or more than the candidates; LimitError past
///   max_subsets subsets, the "any" trees' limits or the time limit.
GraspSynthesis synthesize_grasps(const Scene& base, const QualityFrame& frame, const Candidates& c,
                                 const GraspOptions& options);

/// The best N (0: all) of `grasps`, sorted best first (the larger exact epsilon^2, then the
/// smaller indices), each subset once.
std::vector<Grasp> merge_best(std::vector<Grasp> grasps, std::size_t best);

/// Merges the shares of several processes (GraspOptions::part) into one result, as one
/// process would have found it (counts summed, grasps sorted, the best N kept).
GraspSynthesis merge_shares(std::vector<GraspSynthesis> shares, std::size_t best);

}  // namespace polycone::synthesis
