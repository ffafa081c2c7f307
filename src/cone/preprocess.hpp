#pragma once
// Before a conversion: answers that an LP gives at once, and rows that an LP proves
// redundant (internal: used by conversion.cpp). Everything here only ever *proves*: a row
// is dropped only when it is certified to be a nonnegative combination of the rows kept
// (plus the equalities), and {0} is answered only with Gordan's certificate checked
// exactly. Whatever cannot be proved is left to the double description, so no answer
// changes.
#include <cstddef>
#include <vector>

#include "exact_rows.hpp"

namespace polycone::detail {

/// Is {x | a.x <= 0 (a in inequalities), e.x = 0 (e in equalities)} = {0}? True only with a
/// proof: the rows have rank dim and -(sum of the inequality rows) is a nonnegative
/// combination of them plus a combination of the equalities, so a strictly positive
/// combination of the inequalities lies in the equalities' span (Gordan).
bool certified_zero_cone(const RowsRef& f);

/// The indices of the inequality rows kept after dropping, one by one, each row certified
/// to be a nonnegative combination of the other rows still kept plus the equalities
/// (such a row is implied by them, so the cone is the same).
std::vector<std::size_t> irredundant_inequalities(const RowsRef& f);

/// The cheap signals that choose the steps above (bench/RESULTS.md section 12 says why):
/// many rows against the dimension.
bool zero_test_pays(const RowsRef& f);
bool redundancy_removal_pays(const RowsRef& f);

}  // namespace polycone::detail
