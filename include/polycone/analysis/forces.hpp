#pragma once
// Statics: the admissible force set F = (A_1 + ... + A_N)* (Table 2, eq. 29-31), the
// spaces of hybrid position/force control, and, beyond the paper, force closure with
// Coulomb friction and the contact wrench cone.
#include <string>
#include <vector>

#include "polycone/analysis/choice_tree.hpp"
#include "polycone/analysis/displacements.hpp"
#include "polycone/cone/cone.hpp"
#include "polycone/cone/cone_union.hpp"
#include "polycone/contact/scene.hpp"

namespace polycone {

/// F = (A_1 + ... + A_N)*: the forces and moments p = [f; m] (applied to the body) that the
/// contacts balance, i.e. p . dq <= 0 for every admissible dq (eq. 13).
Cone admissible_forces(const DisplacementSet& a);

/// The position- and force-controlled spaces of hybrid control (section 2.3, 5.3).
///
/// For a union A = A_1 u ... u A_N the directions admissible in both senses are
/// B = {dq | dq in A and -dq in A} = the union over pairs (i, j) of A_i n (-A_j): a direction
/// may move one way under one piece and back under another. B is a union of cones, not a
/// subspace; for one piece (no "any" contact) it is the piece's lineality space.
/// On the force side, lin(F) = F n -F = {p | p . dq = 0 for every dq in A}: the orthogonal
/// complement of the linear hull of A. So every direction of B is orthogonal to lin(F), and
/// lin(F) = B's orthogonal complement exactly when B and A span the same subspace (as for
/// bidirectional contacts, section 5.3, where A = B is a subspace).
struct HybridControl {
  /// B = A n (-A), simplified ({0} and contained pieces dropped); empty when B = {0}.
  ConeUnion position_both_senses{0};
  /// The intersection of the pieces' lineality spaces: directions free both ways whatever
  /// piece applies (contained in B; for one piece, its lineality space). A basis.
  Matrix position_bidirectional;
  /// Per piece, its lineality space (the largest linear subspace of A_i). A basis.
  std::vector<Matrix> piece_lineality;
  /// Per piece, its extreme rays r (modulo its lineality) with -r not in A: motion in one
  /// sense only. The rays whose negatives are in A lie in B and are not listed.
  std::vector<Matrix> position_unidirectional;
  /// Forces balanced in both senses: the lineality space of F. A basis.
  Matrix force_bidirectional;
  /// The extreme rays of F modulo its lineality: forces balanced in one sense only.
  Matrix force_unidirectional;
};

/// The hybrid control spaces. B is found by walking, for each piece A_i, the tree of -A's
/// pieces restricted to A_i (a branch is cut once its partial intersection is {0}).
/// @throws LimitError past options.max_pieces nodes of that walk.
HybridControl hybrid_control(const DisplacementSet& a, const Cone& force_set,
                             const AnalysisOptions& options = {});

/// The wrenches a scene's contacts can apply, as a tree over the "any" contacts (as the
/// displacement set's pieces are, ChoiceTree): the rows of a normal are the wrenches
/// [f; x cross f] for the edges f of its friction cone (frictionless: the normal itself), as
/// primitive integer vectors; a soft contact's are the two soft_wrench() of each edge, with
/// torsion +gamma and -gamma.
/// Which polyhedral cone stands for a spatial Coulomb cone.
enum class FrictionPyramid {
  inscribed,      ///< friction_edges(): every edge exactly inside the cone
  circumscribed,  ///< circumscribed_friction_edges(): every face tangent to or outside it
};

/// The tree of contact wrenches. `edges` gives each contact's pyramid edges (or faces), in
/// contact order; empty: scene.edges_of(contact). @throws InputError on an invalid scene.
ChoiceTree contact_wrench_tree(const Scene& scene,
                               FrictionPyramid pyramid = FrictionPyramid::inscribed,
                               const std::vector<std::size_t>& edges = {});

/// The wrench of a soft contact (spatial) pressing with force f at x along normal n with
/// the torsion tau = `torsion` * (f . n / |n|) about n / |n|: [f; x cross f + tau n / |n|],
/// exact (tau n / |n| = torsion (f . n) n / |n|^2). A soft contact of coefficient gamma
/// gives, for each edge f of its friction cone (its normal without friction), the two
/// wrenches with torsion +gamma and -gamma: the linearized soft-finger model (Murray, Li
/// and Sastry 1994, section 5.2), exact for the cone {(f, tau) | f in the pyramid,
/// |tau| <= gamma f_n}, a product of the pyramid's section and an interval.
std::vector<Rational> soft_wrench(const std::vector<Rational>& point,
                                  const std::vector<Rational>& force,
                                  const std::vector<Rational>& normal, const Rational& torsion);

/// Every wrench that some contact can apply, with every normal of every contact (common and
/// all levels together): the CWC of a scene without "any" contacts, and a superset of the
/// generators otherwise.
Matrix contact_wrenches(const Scene& scene);

/// The contact wrench cone: the wrenches that the contacts balance whichever normal each
/// "any" contact presses along (the part may choose): the intersection, over the choices,
/// of span(common + the chosen normals' wrenches). With mu = 0 it equals the admissible
/// force set F = A* (eq. 30-31). Without "any" contacts it is span{contact_wrenches} (held
/// in span form); otherwise it is held in face form. A subtree whose partial span is already
/// the whole space is cut (it adds nothing to the intersection).
/// @throws LimitError past options.max_pieces nodes of the choice tree.
Cone contact_wrench_cone(const Scene& scene, const AnalysisOptions& options = {},
                         FrictionPyramid pyramid = FrictionPyramid::inscribed);

struct ForceClosure {
  bool closed = false;
  /// closed: one certificate per cut branch of the choice tree (with no "any" contacts, one
  /// for the root): that branch's wrenches, as rows, positively span R^dof, with Gordan's
  /// multipliers (every one > 0, sum of multiplier * wrench = 0, rank dof). Together the
  /// branches cover every choice.
  std::vector<ClosureCertificate> certificates;
  /// not closed: a wrench that no combination of contact wrenches balances under the choice
  /// `unbalanced_choice` (a face vector u of that choice's CWC with u . u > 0, so u is
  /// outside it).
  Vector unbalanced_wrench;
  std::vector<std::size_t> unbalanced_choice;
  /// Nodes of the choice tree examined (in the last round of refinement).
  std::size_t choices_examined = 0;

  /// The friction model of the verdict (AnalysisOptions::friction_model). Planar friction
  /// cones are exact, so both models agree there.
  AnalysisOptions::FrictionModel model = AnalysisOptions::FrictionModel::coulomb;
  /// false: the Coulomb verdict is undetermined (closed is then false): the inscribed
  /// pyramids do not close and the circumscribed ones do, at max_friction_edges edges.
  bool determined = true;
  /// What decided: "frictionless", "planar friction cones (exact)", "inscribed pyramids",
  /// "circumscribed pyramids", "the Coulomb cones (exact separating wrench)", "collinear
  /// contacts (exact)", or "undetermined".
  std::string decided_by;
  /// The largest number of pyramid edges of a frictional contact in the last round (0
  /// without spatial friction).
  std::size_t friction_edges = 0;
  /// undetermined: the verdict changes within this relative change of the friction
  /// coefficients, 1 - cos(pi / edges) (the grasp lies that close to the boundary).
  double margin = 0;
  /// Rounds of refinement (1: the first pyramids decided).
  std::size_t rounds = 0;
  /// The pyramid edges of each contact in the last round, in contact order (what decided;
  /// epsilon_quality() takes them, QualityOptions::edges, to agree with this verdict).
  std::vector<std::size_t> contact_edges;
};

/// Force closure: for every choice of the "any" contacts' normals, the contact wrenches
/// positively span the wrench space (the CWC is R^dof). Without friction this is the same
/// verdict as form_closure (a piece is {0} iff its rows positively span R^dof).
///
/// Spatial friction, Coulomb model: "yes" when the inscribed pyramids close (their cones lie
/// in the true ones); "no" when the inscribed pyramids' unbalanced wrench u also separates
/// the true cones (checked exactly: for every contact, g = u_f + u_m x point satisfies
/// g . f <= 0 on the whole Coulomb cone), or when the circumscribed pyramids (which hold the
/// true cones) do not close, whose unbalanced wrench then separates the true cones too;
/// contacts all on one line are never force-closed (no torque about that line is resisted).
/// Otherwise the edges of the contacts where u fails are doubled and the test repeats, up to
/// max_friction_edges; then the verdict is undetermined. So a "no" always comes with a
/// wrench u that the true friction cones cannot balance.
/// @throws LimitError past options.max_pieces nodes of the choice tree.
ForceClosure force_closure(const Scene& scene, const AnalysisOptions& options = {});

}  // namespace polycone
