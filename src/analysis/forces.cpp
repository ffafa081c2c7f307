#include "polycone/analysis/forces.hpp"

#include "polycone/cone/decisions.hpp"
#include "polycone/cone/operations.hpp"
#include "polycone/linalg/elimination.hpp"

namespace polycone {

Cone admissible_forces(const DisplacementSet& a) {
  return a.as_union().polar();  // eq. (31): F = (A_1 + ... + A_N)*
}

HybridControl hybrid_control(const DisplacementSet& a, const Cone& force_set) {
  HybridControl h;
  // the intersection of the lineality spaces L_i is the kernel of all their complements
  Matrix complements;
  for (const auto& p : a.pieces) {
    const Matrix perp = nullspace(p.cone.span().lines, a.dof);
    complements.insert(complements.end(), perp.begin(), perp.end());
    h.position_unidirectional.push_back(p.cone.span().rays);
  }
  if (!a.pieces.empty()) h.position_bidirectional = nullspace(complements, a.dof);
  h.force_bidirectional = force_set.span().lines;
  h.force_unidirectional = force_set.span().rays;
  return h;
}

Matrix contact_wrenches(const Scene& scene) {
  validate(scene);
  Matrix w;
  for (const auto& c : scene.contacts)
    for (const auto& n : c.normals) {
      const Rational mu = c.friction ? *c.friction : Rational(0);
      for (const auto& f : friction_edges(scene.space, n, mu, scene.friction_edges))
        w.push_back(wrench(scene.space, c.point, f));
    }
  return w;
}

Cone contact_wrench_cone(const Scene& scene) {
  return Cone::from_span(SpanForm{dof(scene.space), contact_wrenches(scene), {}});
}

ForceClosure force_closure(const Scene& scene) {
  ForceClosure out;
  // span{W} = R^n iff its polar face{W} = {0}: NONZERO, with Gordan's certificate
  const Cone polar = Cone::from_face(FaceForm{dof(scene.space), contact_wrenches(scene), {}});
  NonzeroResult nz = is_nonzero(polar);
  out.closed = !nz.nonzero;
  if (nz.nonzero) out.unbalanced_wrench = nz.element;
  out.certificate = std::move(nz);
  return out;
}

}  // namespace polycone
