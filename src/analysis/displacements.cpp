#include "polycone/analysis/displacements.hpp"

#include <string>

#include "choice_walk.hpp"

namespace polycone {
namespace {

// The scene as a tree: the rows every piece has, then one level per "any" contact, each
// alternative one row (a contact vector).
struct Tree {
  std::size_t dof = 0;
  Matrix common;
  std::vector<std::vector<Matrix>> levels;  // single normals and "all" contacts: common
};

Tree build_tree(const Scene& scene) {
  validate(scene);
  Tree t;
  t.dof = dof(scene.space);
  for (const auto& c : scene.contacts) {
    Matrix rows;
    for (const auto& n : c.normals) rows.push_back(contact_vector(scene.space, c.point, n));
    if (c.combine == Combine::all || rows.size() == 1) {
      t.common.insert(t.common.end(), rows.begin(), rows.end());
    } else {
      std::vector<Matrix> alternatives;
      for (auto& r : rows) alternatives.push_back(Matrix{std::move(r)});
      t.levels.push_back(std::move(alternatives));
    }
  }
  return t;
}

constexpr const char* kWhat = "the admissible displacement set";

}  // namespace

ConeUnion DisplacementSet::as_union() const {
  ConeUnion u(dof);
  for (const auto& p : pieces) u.add(p.cone);
  return u;
}

DisplacementSet admissible_displacements(const Scene& scene, const AnalysisOptions& options) {
  const Tree t = build_tree(scene);
  DisplacementSet out;
  out.dof = t.dof;
  for (const auto& level : t.levels) out.pieces_total *= static_cast<unsigned long>(level.size());
  std::vector<Piece> leaves;
  out.pieces_examined = detail::walk_choices(
      t, options, /*certify=*/false, kWhat,
      [&](const std::vector<std::size_t>& choice, const Cone& piece, const Matrix&, const NonzeroResult&) {
        leaves.push_back(Piece{choice, piece});
        return true;
      },
      [](const std::vector<std::size_t>&, NonzeroResult&&) {});
  if (!options.simplify) {
    out.pieces = std::move(leaves);
    return out;
  }
  // drop pieces contained in others (of equal pieces, the first is kept)
  ConeUnion u(t.dof);
  for (const auto& p : leaves) u.add(p.cone);
  for (auto i : u.essential_pieces(options.method)) out.pieces.push_back(std::move(leaves[i]));
  return out;
}

FormClosure form_closure(const Scene& scene, const AnalysisOptions& options) {
  const Tree t = build_tree(scene);
  FormClosure out;
  out.closed = true;
  out.pieces_examined = detail::walk_choices(
      t, options, /*certify=*/true, kWhat,
      [&](const std::vector<std::size_t>& choice, const Cone&, const Matrix&, const NonzeroResult& nz) {
        out.closed = false;
        out.escape = nz.element;
        out.escape_choice = choice;
        return false;
      },
      [&](const std::vector<std::size_t>& choice, NonzeroResult&& nz) {
        out.certificates.push_back(ClosureCertificate{choice, std::move(nz)});
      });
  if (!out.closed) out.certificates.clear();
  return out;
}

}  // namespace polycone
