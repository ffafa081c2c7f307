#pragma once
// Statics: the admissible force set F = (A_1 + ... + A_N)* (Table 2, eq. 29-31), the
// spaces of hybrid position/force control, and, beyond the paper, force closure with
// Coulomb friction and the contact wrench cone.
#include <vector>

#include "polycone/analysis/displacements.hpp"
#include "polycone/cone/cone.hpp"
#include "polycone/contact/scene.hpp"

namespace polycone {

/// F = (A_1 + ... + A_N)*: the forces and moments p = [f; m] (applied to the body) that the
/// contacts balance, i.e. p . dq <= 0 for every admissible dq (eq. 13).
Cone admissible_forces(const DisplacementSet& a);

/// The position- and force-controlled spaces of hybrid control (section 2.3, 5.3).
struct HybridControl {
  /// Free motion in both senses whatever piece of A applies: the intersection of the
  /// pieces' lineality spaces (for one piece, its lineality space). A basis.
  Matrix position_bidirectional;
  /// Per piece, its extreme rays modulo its lineality: motion in one sense only.
  std::vector<Matrix> position_unidirectional;
  /// Forces balanced in both senses: the lineality space of F. A basis.
  Matrix force_bidirectional;
  /// The extreme rays of F modulo its lineality: forces balanced in one sense only.
  Matrix force_unidirectional;
};

HybridControl hybrid_control(const DisplacementSet& a, const Cone& force_set);

/// The wrenches [f; x cross f] of every contact's friction-cone edges (frictionless: of its
/// normals), for every normal of the contact: the forces the contacts can apply.
Matrix contact_wrenches(const Scene& scene);

/// The contact wrench cone, span{contact_wrenches(scene)}: its face() is the span -> face
/// conversion of the CWC used for multi-contact balance.
Cone contact_wrench_cone(const Scene& scene);

struct ForceClosure {
  bool closed = false;
  /// closed: the contact wrenches positively span R^dof; Gordan's certificate on the
  /// wrenches as rows (every multiplier > 0, sum of multiplier * wrench = 0, rank dof).
  NonzeroResult certificate;
  /// not closed: a wrench that no combination of contact wrenches balances (a face
  /// vector u of the CWC with u . u > 0, so u is outside it).
  Vector unbalanced_wrench;
};

/// Force closure: the contact wrenches positively span the wrench space.
ForceClosure force_closure(const Scene& scene);

}  // namespace polycone
