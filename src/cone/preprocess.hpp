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

namespace polycone::detail {

struct Preprocessed {
  /// The cone is {0}: the rows have rank dim and -(sum of the inequality rows) is a
  /// nonnegative combination of them plus a combination of the equalities, so a strictly
  /// positive combination of the inequalities lies in the equalities' span (Gordan).
  bool zero = false;
  /// The indices of the inequality rows kept, when some were dropped: each dropped row was
  /// certified, one by one, to be a nonnegative combination of the rows still kept plus
  /// the equalities (so it is implied by them and the cone is the same). Nothing: none.
  std::optional<std::vector<std::size_t>> kept;
};

/// The LP steps, where cheap signals say they pay (bench/RESULTS.md section 12): the test
/// for {0} with more than 2 dim + 2 inequality rows; the redundancy removal with more than
/// 4 dim rows (dim >= 5) when at least 4 of 16 evenly spaced rows look redundant to the
/// float LP. One float copy of the rows serves every LP.
Preprocessed preprocess(const RowsRef& f);

}  // namespace polycone::detail
