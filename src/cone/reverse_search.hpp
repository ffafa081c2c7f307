#pragma once
// The second conversion method: Avis and Fukuda's reverse search over the lexicographically
// positive bases of a dictionary (as lrs does), in exact fraction-free integer pivoting
// (internal: used by conversion.cpp).
//
// Input: a pointed cone C = {y in R^n | e . y = 0 (equalities), a . y <= 0 (inequalities)},
// the rows of Rows<T> after project_out_lineality(always): the rows have rank n, so C is
// pointed. With s the sum of the inequality rows, s . y < 0 for every nonzero y in C (if
// s . y = 0 then every a . y = 0 and y is in the rows' kernel, {0}), so the extreme rays
// of C are the vertices of the polytope P = C n {s . y = -1}.
//
// The method (Avis & Fukuda 1992; Avis, "A revised implementation of the reverse search
// vertex enumeration algorithm", 2000):
//  - a dictionary x_B = (A_0 + A_N x_N) / delta over the inequalities' slacks, in integers
//    with one common positive denominator (Edmonds' fraction-free pivoting: every entry is
//    a minor of the first tableau, so each division is exact); the coordinates y stay basic;
//    the equalities and s . y = -1 are pivoted out first and their columns deleted;
//  - a feasible basis by the criss-cross rule with least indices (finite), made lexmin by
//    degenerate pivots (so it is lexicographically positive), taken as the root with the
//    objective max -(sum of its cobasic slacks), which it alone optimizes once the problem
//    is perturbed lexicographically;
//  - Bland's rule with the lexicographic minimum ratio test maps every lexicographically
//    positive basis to its parent, one pivot closer to the root; the search walks that
//    tree depth-first without storing it, trying each cobasic column in index order for a
//    child (a pivot the rule undoes) and backtracking by the rule itself;
//  - a vertex is output at its lexmin basis (no degenerate basic slack r with a nonzero
//    entry in a column of smaller index), which every vertex has; so each extreme ray once.
// Memory: the dictionary and the answer only. Time: per basis, O(m n) for the children
// tests and O(m n) arithmetic operations per pivot, m rows and n columns.
#include <cstddef>

#include "exact_rows.hpp"

namespace polycone::detail {

struct ReverseSearchStats {
  std::size_t bases = 0;   ///< lexicographically positive bases visited
  std::size_t pivots = 0;  ///< all pivots, the set-up's included
};

/// The extreme rays of the pointed cone of `rows` (see above), primitive, in R^rows.dd_dim
/// (no lines). Throws Overflow when a number does not fit in T, LimitError past max_rays
/// extreme rays.
template <class T>
DDResult<T> reverse_search(const Rows<T>& rows, std::size_t max_rays,
                           ReverseSearchStats* stats = nullptr);

}  // namespace polycone::detail
