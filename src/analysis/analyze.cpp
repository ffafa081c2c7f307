#include "polycone/analysis/analyze.hpp"

#include <numeric>
#include <utility>

#include "displacement_walk.hpp"
#include "polycone/cone/operations.hpp"

namespace polycone {

ConeUnion translational_directions(const DisplacementSet& a) {
  std::vector<std::size_t> source;
  return translational_directions(a, source);
}

ConeUnion translational_directions(const DisplacementSet& a, std::vector<std::size_t>& source) {
  const std::size_t t = a.dof == 3 ? 2 : 3;  // translations come first (CONVENTIONS.md 2)
  FaceForm no_rotation{a.dof, {}, {}};
  for (std::size_t k = t; k < a.dof; ++k) {
    Vector e(a.dof, Integer(0));
    e[k] = 1;
    no_rotation.equalities.push_back(e);
  }
  const Cone fixed_orientation = Cone::from_face(no_rotation);
  std::vector<std::size_t> coords(t);
  std::iota(coords.begin(), coords.end(), 0);
  ConeUnion u(t);
  for (const auto& p : a.pieces) u.add(projection(intersection(p.cone, fixed_orientation), coords));
  source = u.essential_pieces();
  ConeUnion kept(t);
  for (auto i : source) kept.add(u.pieces()[i]);
  return kept;
}

Analysis analyze(const Scene& scene, const AnalysisOptions& options) {
  validate(scene);  // once: the steps below take the scene as valid
  Analysis r;
  r.dof = dof(scene.space);
  // One walk over the tree of contact rows answers form closure and the displacement set.
  detail::DisplacementAnswers walk =
      detail::walk_displacements(scene, options, detail::DisplacementQuestions::both);
  r.form_closure = std::move(walk.form_closure);
  r.accessible = !r.form_closure.closed;
  r.displacement_set = std::move(walk.displacement_set);
  r.translational = translational_directions(r.displacement_set, r.translational_source);
  r.force_set = admissible_forces(r.displacement_set);
  r.hybrid = hybrid_control(r.displacement_set, r.force_set, options);
  bool soft = false;
  for (const auto& c : scene.contacts) {
    r.has_friction = r.has_friction || (c.friction && *c.friction > 0);
    soft = soft || c.torsion_of() > 0;
  }
  if (r.has_friction || soft) {  // a soft contact's torsion is friction too: not form closure
    r.force_closure = detail::force_closure_of(scene, options);
  } else {
    // Frictionless, the wrenches are the contact vectors d_i and the walk over the choices
    // is form closure's (the same rows, the same cuts): its answer, read as statics. An
    // escape dq (d . dq <= 0 for every d of its choice) is a wrench that no contact force
    // balances.
    ForceClosure& f = r.force_closure;
    f.closed = r.form_closure.closed;
    f.certificates = r.form_closure.certificates;
    f.unbalanced_wrench = r.form_closure.escape;
    f.unbalanced_choice = r.form_closure.escape_choice;
    f.choices_examined = r.form_closure.pieces_examined;
    f.model = options.friction_model;
    f.decided_by = "frictionless";
    f.rounds = 1;
  }
  return r;
}

}  // namespace polycone
