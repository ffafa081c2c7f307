#pragma once
// The tree over the "any" contacts' choices, shared by the kinematics and the statics: the
// displacement set's pieces (rows: contact vectors) and the contact wrench cone and force
// closure (rows: contact wrenches) are both a walk over it (src/analysis/choice_walk.hpp).
#include <cstddef>
#include <vector>

#include "polycone/numeric/integer.hpp"

namespace polycone {

/// A scene's contacts as a tree over the "any" contacts with several normals: `common`
/// holds the rows every choice shares (those of the single-normal and "all" contacts), and
/// levels[k][j] the rows of normal j of the k-th "any" contact with several normals (in
/// contact order). A choice takes one alternative per level.
struct ChoiceTree {
  std::size_t dof = 0;
  Matrix common;
  std::vector<std::vector<Matrix>> levels;
  /// The choices (one normal per "any" contact) as a number: the product of the levels' sizes.
  Integer choices_total = 1;
};

}  // namespace polycone
