#include "polycone/assembly/motions.hpp"

#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"

namespace polycone::assembly {

SeparatingMotion separating_motion(const Relations& r, const PartSet& moving, const PartSet& rest,
                                   const AnalysisOptions& options) {
  SeparatingMotion m;
  m.moving = moving;
  m.rest = rest;
  Scene scene;
  scene.space = r.space;
  scene.contacts = contacts_of(r, moving, rest);
  m.contacts = scene.contacts.size();
  try {
    m.displacements = admissible_displacements(scene, options);
  } catch (const LimitError& e) {
    check_time_limit("the separating motions");  // the time limit and Ctrl-C stop everything
    m.limit = e.what();
    return m;
  }
  m.accessible = !m.displacements.pieces.empty();
  m.translations = translational_directions(m.displacements);
  return m;
}

}  // namespace polycone::assembly
