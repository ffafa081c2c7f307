#pragma once
// What modes.cpp and sliding.cpp share: a mode's region of displacement space and the exact
// LP that finds a point strictly inside it, with given signs on further rows.
#include <cstddef>
#include <optional>
#include <vector>

#include "polycone/numeric/integer.hpp"

namespace polycone::detail {

/// { dq | zero rows = 0, negative rows < 0, nonnegative rows >= 0 }: the relative interior
/// of a face of a piece, cut to where an "any" contact's chosen normal is one of least rate.
struct ModeRegion {
  std::size_t dof = 0;
  Matrix zero;
  Matrix negative;
  Matrix nonnegative;
};

/// A point of the region with sign(rows[j] . dq) = signs[j] for every j, or none. One exact
/// LP: maximize s subject to the region's equalities, negative rows <= -s, the signed rows
/// (= 0, >= s or <= -s) and s <= 1; the point exists exactly when the optimum is > 0.
/// A primitive integer vector (0 when the region's only point is 0).
std::optional<Vector> strict_point(const ModeRegion& region, const Matrix& rows,
                                   const std::vector<int>& signs);

/// A cell of the arrangement of `rows` inside a region: the signs and a witness.
struct SignCell {
  std::vector<int> signs;
  Vector witness;
};

/// Every nonempty cell of the arrangement of the hyperplanes rows[j] . dq = 0 inside the
/// region, built row by row: each cell is split into its parts = 0, > 0 and < 0, a part kept
/// when it holds a point (its parent's witness decides one part without an LP).
/// `witness` is a point of the region. @throws LimitError past `max_cells` cells at any step.
std::vector<SignCell> sign_cells(const ModeRegion& region, const Vector& witness,
                                 const Matrix& rows, std::size_t max_cells);

}  // namespace polycone::detail
