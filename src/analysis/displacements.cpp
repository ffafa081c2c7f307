#include "polycone/analysis/displacements.hpp"

#include <string>

#include "polycone/errors.hpp"
#include "polycone/time_limit.hpp"

namespace polycone {
namespace {

// The scene as a tree: the rows every piece has, then one level per "any" contact.
struct Tree {
  std::size_t dof = 0;
  Matrix common;
  std::vector<Matrix> levels;  // alternatives of each "any" contact (single normals: common)
};

Tree build_tree(const Scene& scene) {
  validate(scene);
  Tree t;
  t.dof = dof(scene.space);
  for (const auto& c : scene.contacts) {
    Matrix rows;
    for (const auto& n : c.normals) rows.push_back(contact_vector(scene.space, c.point, n));
    if (c.combine == Combine::all || rows.size() == 1)
      t.common.insert(t.common.end(), rows.begin(), rows.end());
    else
      t.levels.push_back(std::move(rows));
  }
  return t;
}

// Depth-first walk; visit(choice, piece, nonzero) is called on every nonzero leaf, with the
// piece's cone (its span form already computed when the walk converted), and
// prune(choice, certificate) on every cut branch. visit returns false to stop the walk.
// Without `certify` a cut branch gets no Gordan certificate, which saves its LP.
template <class Visit, class Prune>
std::size_t walk(const Tree& t, const AnalysisOptions& options, bool certify, Visit visit,
                 Prune prune) {
  std::size_t examined = 0;
  std::vector<std::size_t> choice;
  Matrix rows = t.common;
  bool stop = false;
  auto rec = [&](auto&& self, std::size_t level) -> void {
    if (stop) return;
    check_time_limit("the admissible displacement set");
    if (++examined > options.max_pieces)
      throw LimitError("the admissible displacement set needs more than " +
                       std::to_string(options.max_pieces) +
                       " pieces examined; raise the limit (--max-pieces) to go on");
    const Cone partial = Cone::from_face(FaceForm{t.dof, rows, {}});
    NonzeroResult nz;
    if (certify || options.method == Method::lp) {
      nz = is_nonzero(partial, options.method);
    } else {  // the span form alone decides (section 4 [1])
      const SpanForm& s = partial.span();
      nz.nonzero = !s.rays.empty() || !s.lines.empty();
    }
    if (!nz.nonzero) {
      prune(choice, std::move(nz));
      return;
    }
    if (level == t.levels.size()) {
      if (!visit(choice, partial, nz)) stop = true;
      return;
    }
    for (std::size_t k = 0; k < t.levels[level].size() && !stop; ++k) {
      choice.push_back(k);
      rows.push_back(t.levels[level][k]);
      self(self, level + 1);
      rows.pop_back();
      choice.pop_back();
    }
  };
  rec(rec, 0);
  return examined;
}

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
  out.pieces_examined = walk(
      t, options, /*certify=*/false,
      [&](const std::vector<std::size_t>& choice, const Cone& piece, const NonzeroResult&) {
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
  out.pieces_examined = walk(
      t, options, /*certify=*/true,
      [&](const std::vector<std::size_t>& choice, const Cone&, const NonzeroResult& nz) {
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
