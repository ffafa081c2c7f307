#pragma once
// Statics: the admissible force set F = (A_1 + ... + A_N)* (Table 2, eq. 29-31), the
// spaces of hybrid position/force control, and, beyond the paper, force closure with
// Coulomb friction and the contact wrench cone.
#include <vector>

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
/// displacement set's pieces are): `common` holds the wrenches of the single-normal and
/// "all" contacts, and levels[k][j] the wrenches of normal j of the k-th "any" contact with
/// several normals. The wrenches of a normal are [f; x cross f] for the edges f of its
/// friction cone (frictionless: the normal itself), as primitive integer vectors.
struct ContactWrenches {
  std::size_t dof = 0;
  Matrix common;
  std::vector<std::vector<Matrix>> levels;
  /// The choices (one normal per "any" contact) as a number: the product of the levels' sizes.
  Integer choices_total = 1;
};

ContactWrenches contact_wrench_tree(const Scene& scene);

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
Cone contact_wrench_cone(const Scene& scene, const AnalysisOptions& options = {});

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
  /// Nodes of the choice tree examined.
  std::size_t choices_examined = 0;
};

/// Force closure: for every choice of the "any" contacts' normals, the contact wrenches
/// positively span the wrench space (the CWC is R^dof). Without friction this is the same
/// verdict as form_closure (a piece is {0} iff its rows positively span R^dof).
/// @throws LimitError past options.max_pieces nodes of the choice tree.
ForceClosure force_closure(const Scene& scene, const AnalysisOptions& options = {});

}  // namespace polycone
