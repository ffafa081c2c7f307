#pragma once
// Before a conversion: answers that an LP gives at once, and rows that an LP proves
// redundant (internal: used by conversion.cpp). Everything here only ever *proves*: a row
// is dropped only when it is certified to be a nonnegative combination of the rows kept
// (plus the equalities), and {0} is answered only with Gordan's certificate checked
// exactly. Whatever cannot be proved is left to the double description, so no answer
// changes.
#include <cstddef>
#include <optional>
#include <vector>

#include "exact_rows.hpp"
#include "polycone/lp/cone_membership.hpp"

namespace polycone::detail {

/// The LP steps on the rows of f, where cheap signals say they pay (bench/RESULTS.md
/// sections 12 and 14). One float copy of the rows serves every LP.
class Preprocessor {
 public:
  explicit Preprocessor(const RowsRef& f);
  /// With more than 2 dim + 2 inequality rows: whether the cone is {0}, proved: the rows
  /// have rank dim and -(sum of the inequality rows) is a nonnegative combination of them
  /// plus a combination of the equalities, so a strictly positive combination of the
  /// inequalities lies in the equalities' span (Gordan). False when not proved.
  bool zero();
  /// With more than 4 dim rows (dim >= 5): whether at least 4 of 16 evenly spaced rows
  /// look redundant to the float LP (an estimate: what is dropped is proved).
  bool removal_pays();
  /// The indices of the inequality rows kept: each row dropped was certified, one by one,
  /// to be a nonnegative combination of the rows still kept plus the equalities (so it is
  /// implied by them and the cone is the same).
  std::vector<std::size_t> irredundant();

 private:
  const RowsRef& f_;
  std::optional<lp::ConeMembership> cone_;  // built on first use
  lp::ConeMembership& cone();
};

}  // namespace polycone::detail
