#pragma once
// The tree over the choices of the "any" contacts' normals, walked depth first: one level
// per "any" contact with several normals, the rows every choice shares at the root. The
// displacement set walks it with contact vectors as rows (a piece is face{rows}); the
// statics walk it with contact wrenches (a choice's CWC is span{rows}, so face{rows} is its
// polar). Either way a branch is cut when face{rows} = {0}: adding rows keeps it {0}.
#include <cstddef>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "polycone/analysis/choice_tree.hpp"
#include "polycone/analysis/displacements.hpp"
#include "polycone/cone/decisions.hpp"
#include "polycone/contact/scene.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"

namespace polycone::detail {

/// The one builder of a scene's ChoiceTree: rows_of(i, contact, normal) gives the rows
/// (a Matrix) of one normal of contacts[i]. The scene is not validated here: a public
/// entry point validates it once, where it enters the library.
template <class RowsOf>
ChoiceTree build_choice_tree(const Scene& scene, RowsOf rows_of) {
  ChoiceTree t;
  t.dof = dof(scene.space);
  for (std::size_t i = 0; i < scene.contacts.size(); ++i) {
    const Contact& c = scene.contacts[i];
    if (c.combine == Combine::all || c.normals.size() == 1) {
      for (const auto& n : c.normals) {
        Matrix rows = rows_of(i, c, n);
        t.common.insert(t.common.end(), std::make_move_iterator(rows.begin()),
                        std::make_move_iterator(rows.end()));
      }
    } else {
      std::vector<Matrix> alternatives;
      alternatives.reserve(c.normals.size());
      for (const auto& n : c.normals) alternatives.push_back(rows_of(i, c, n));
      t.choices_total *= static_cast<unsigned long>(alternatives.size());
      t.levels.push_back(std::move(alternatives));
    }
  }
  return t;
}

/// Walks `tree` (members dof, common: Matrix, levels: vector of alternatives, each a
/// Matrix of rows). visit(choice, partial, rows, nz) is called on every leaf where
/// face{rows} is not {0}, with that cone (its span form computed when the walk converted)
/// and returns false to stop; prune(choice, nz) on every cut branch, with Gordan's
/// certificate when `certify` (without it a cut costs no LP). `certify` is read at every
/// node, so a caller may turn it off during the walk (analyze certifies until form closure
/// has its escape, then walks on for the displacement set). `examined` counts the nodes
/// examined so far (visit may read it). `what` names the work in the limit's message.
///
/// `dominance` (AnalysisOptions::prune_dominated; used only while not certifying, since the
/// branches it skips get no certificate): at a node whose cone K
/// = face{rows} already lies in face{alt} for one alternative alt of the next level, only
/// that alternative is walked. Its branch keeps K, and every other alternative's branch,
/// with the same later choices, gives a subset of what it gives; so the union of the leaves
/// loses only pieces contained in kept ones (what simplification drops anyway), and an
/// intersection over the leaves (the statics) loses only supersets. Exponential trees of
/// redundant "any" contacts (a box among boxes touching at edges and corners) collapse.
/// @throws LimitError past options.max_pieces nodes or the time limit.
template <class Tree, class Visit, class Prune>
void walk_choices(const Tree& tree, const AnalysisOptions& options, const bool& certify,
                  std::size_t& examined, const char* what, Visit visit, Prune prune,
                  bool dominance = false) {
  examined = 0;
  std::vector<std::size_t> choice;
  Matrix rows = tree.common;
  bool stop = false;
  auto rec = [&](auto&& self, std::size_t level) -> void {
    if (stop) return;
    check_time_limit(what);
    if (++examined > options.max_pieces)
      throw LimitError(std::string(what) + " needs more than " +
                       std::to_string(options.max_pieces) +
                       " nodes of the tree over the \"any\" contacts' choices; raise the limit "
                       "(" +
                       option_key("max_pieces") + ") to go on");
    const Cone partial = Cone::from_face(FaceForm{tree.dof, rows, {}});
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
    if (level == tree.levels.size()) {
      if (!visit(choice, partial, rows, nz)) stop = true;
      return;
    }
    std::size_t only = tree.levels[level].size();  // the dominating alternative, if any
    if (dominance && !certify && options.method != Method::lp) {
      const SpanForm& s = partial.span();
      for (std::size_t k = 0; k < tree.levels[level].size() && only == tree.levels[level].size();
           ++k) {
        bool inside = true;
        for (const Vector& a : tree.levels[level][k]) {
          for (const Vector& r : s.rays) inside = inside && sgn(dot(a, r)) <= 0;
          for (const Vector& l : s.lines) inside = inside && sgn(dot(a, l)) == 0;
        }
        if (inside) only = k;
      }
    }
    for (std::size_t k = 0; k < tree.levels[level].size() && !stop; ++k) {
      if (only != tree.levels[level].size() && k != only) continue;
      const Matrix& alt = tree.levels[level][k];
      choice.push_back(k);
      rows.insert(rows.end(), alt.begin(), alt.end());
      self(self, level + 1);
      rows.resize(rows.size() - alt.size());
      choice.pop_back();
    }
  };
  rec(rec, 0);
}

/// The same walk with `certify` fixed; returns the nodes examined.
template <class Tree, class Visit, class Prune>
std::size_t walk_choices(const Tree& tree, const AnalysisOptions& options, bool certify,
                         const char* what, Visit visit, Prune prune) {
  std::size_t examined = 0;
  walk_choices(tree, options, certify, examined, what, std::move(visit), std::move(prune));
  return examined;
}

/// Every choice of one alternative per level (the statics' trees of wrenches or generators,
/// which need no cone at the nodes), depth first: `items` holds the items every choice shares
/// and, along the walk, the chosen alternatives' too. leaf(choice, items) is called on each
/// complete choice, after the time check and the count against max_pieces (`what` names the
/// work in their messages), and returns false to end the walk. Returns the choices visited.
/// @throws LimitError past max_pieces choices or the time limit.
template <class Item, class Leaf>
std::size_t for_each_choice(const std::vector<std::vector<std::vector<Item>>>& levels,
                            std::vector<Item> items, std::size_t max_pieces, const char* what,
                            Leaf leaf) {
  std::vector<std::size_t> choice;
  std::size_t visited = 0;
  bool go = true;
  auto walk = [&](auto&& self, std::size_t level) -> void {
    if (level == levels.size()) {
      check_time_limit(what);
      if (++visited > max_pieces)
        throw LimitError(std::string(what) + " needs more than " + std::to_string(max_pieces) +
                         " choices of the \"any\" contacts' normals; raise the limit "
                         "(" +
                         option_key("max_pieces") + ") to go on");
      go = leaf(static_cast<const std::vector<std::size_t>&>(choice),
                static_cast<const std::vector<Item>&>(items));
      return;
    }
    for (std::size_t k = 0; k < levels[level].size() && go; ++k) {
      const auto& alt = levels[level][k];
      choice.push_back(k);
      items.insert(items.end(), alt.begin(), alt.end());
      self(self, level + 1);
      items.resize(items.size() - alt.size());
      choice.pop_back();
    }
  };
  walk(walk, 0);
  return visited;
}

}  // namespace polycone::detail
