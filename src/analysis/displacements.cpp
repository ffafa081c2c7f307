#include "polycone/analysis/displacements.hpp"

#include <string>
#include <utility>

#include "choice_walk.hpp"
#include "displacement_walk.hpp"

namespace polycone {
namespace {

// The scene's tree of contact vectors: one row d = [n; x cross n] per normal.
ChoiceTree contact_vector_tree(const Scene& scene) {
  return detail::build_choice_tree(scene, [&](std::size_t, const Contact& c, const auto& n) {
    return Matrix{contact_vector(scene.space, c.point, n)};
  });
}

constexpr const char* kWhat = "the admissible displacement set";

}  // namespace

ConeUnion DisplacementSet::as_union() const {
  ConeUnion u(dof);
  for (const auto& p : pieces) u.add(p.cone);
  return u;
}

namespace detail {

DisplacementAnswers walk_displacements(const Scene& scene, const AnalysisOptions& options,
                                       DisplacementQuestions questions) {
  const bool want_closure = questions != DisplacementQuestions::displacement_set;
  const bool want_set = questions != DisplacementQuestions::form_closure;
  const ChoiceTree t = contact_vector_tree(scene);
  DisplacementAnswers out;
  FormClosure& closure = out.form_closure;
  closure.closed = true;
  bool certify = want_closure;  // until form closure has its escape
  std::size_t examined = 0;
  std::vector<Piece> leaves;
  walk_choices(
      t, options, certify, examined, kWhat,
      [&](const std::vector<std::size_t>& choice, const Cone& piece, const Matrix&,
          const NonzeroResult& nz) {
        if (certify) {  // the first nonzero leaf: form closure's escape
          closure.closed = false;
          closure.escape = nz.element;
          closure.escape_choice = choice;
          closure.pieces_examined = examined;
          certify = false;
        }
        if (!want_set) return false;
        leaves.push_back(Piece{choice, piece});
        return true;
      },
      [&](const std::vector<std::size_t>& choice, NonzeroResult&& nz) {
        if (certify) closure.certificates.push_back(ClosureCertificate{choice, std::move(nz)});
      },
      /*dominance=*/want_set && !want_closure && options.simplify && options.prune_dominated);
  if (want_closure) {
    if (closure.closed)
      closure.pieces_examined = examined;
    else
      closure.certificates.clear();
  }
  if (!want_set) return out;
  DisplacementSet& set = out.displacement_set;
  set.dof = t.dof;
  for (const auto& level : t.levels) set.pieces_total *= static_cast<unsigned long>(level.size());
  set.pieces_examined = examined;
  if (!options.simplify) {
    set.pieces = std::move(leaves);
    return out;
  }
  // drop pieces contained in others (of equal pieces, the first is kept)
  ConeUnion u(t.dof);
  for (const auto& p : leaves) u.add(p.cone);
  for (auto i : u.essential_pieces(options.method)) set.pieces.push_back(std::move(leaves[i]));
  return out;
}

}  // namespace detail

DisplacementSet admissible_displacements(const Scene& scene, const AnalysisOptions& options) {
  validate(scene);
  return detail::walk_displacements(scene, options, detail::DisplacementQuestions::displacement_set)
      .displacement_set;
}

FormClosure form_closure(const Scene& scene, const AnalysisOptions& options) {
  validate(scene);
  return detail::walk_displacements(scene, options, detail::DisplacementQuestions::form_closure)
      .form_closure;
}

}  // namespace polycone
