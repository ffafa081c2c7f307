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
//
// In pieces (ReverseSearchTree, below; the public hook is polycone/cone/subtree_search.hpp):
// the subtree under any node of the tree, named by its cobasis, can be explored alone, from
// a copy of the root's dictionary pivoted to that basis (at most one pivot per cobasic
// variable: the dictionary of a basis is unique, delta = |det B|, so the walk from there is
// the one a single run makes), within a budget of nodes or depth; the children not entered
// are returned as the frontier. Every node is then visited by exactly one piece, every ray
// output by exactly one (at its lexmin basis), and the pieces' rays, concatenated in any
// order and sorted (merge_pieces), are byte for byte one run's.
#include <cstddef>
#include <memory>
#include <vector>

#include "exact_rows.hpp"
#include "polycone/cone/subtree_search.hpp"

namespace polycone::detail {

struct ReverseSearchStats {
  std::size_t bases = 0;   ///< lexicographically positive bases visited
  std::size_t pivots = 0;  ///< all pivots, the set-up's included
  std::size_t probes = 0;  ///< random probes of the tree (the estimate below)
};

/// The answer's limit, and the early stop by an estimate of the answer's size.
///
/// The estimate (Knuth 1975; Avis & Devroye 2000, lrs's `estimate`): a probe walks one
/// random path down the reverse-search tree from the root, choosing each time one of the
/// node's children uniformly at random; X = the sum over the path's nodes that output a ray
/// of the product of their ancestors' numbers of children. X >= 0 and E[X] = N, the number
/// of rays. So by Markov's inequality P(X >= M L) <= N / (M L), at most 1/M when N <= L,
/// and for k independent probes P(at least h of them >= M L) <= C(k, h) M^-h. With k = 20,
/// h = 10, M = 100 that is below 2e-15: the search stops early (LimitError) only when 10 of
/// 20 probes put the answer at 100 times max_rays or more, which an answer within the limit
/// does with probability below 2e-15, whatever the tree. (The probes come from a fixed
/// seed: the same input gives the same outcome on every run.) The probes run once the
/// search has visited kProbeStart bases, each only while all the probes' nodes stay below a
/// sixteenth of the bases visited, so they cost at most about 6% of the search, and nothing
/// on a search that ends before (or at once: probe_at_once).
///
/// The estimate is weak: its distribution is heavy-tailed, and on the trees that reverse
/// search walks (deep and narrow) the probes' median is far below the answer (20 probes of
/// the polar of C(200, 12), 7.1e10 facets: median 27; the cube in R^40, 1.1e12: 1.9e5). It
/// stops a search only where that median is 100 times the limit: the cube-like trees in high
/// dimension (a binomial tree: the median in R^199 is about 3e8 against 8e59), where the
/// product bound (conversion.cpp) has not already answered. The count, as the search goes,
/// is the certain stop.
struct ReverseSearchLimits {
  std::size_t max_rays = 0;  ///< LimitError past this many rays
  bool estimate = false;     ///< whether to probe (only where the answer may not fit)
  /// probe at the root, before the search (automatic's fallback, after the double
  /// description's intermediate cones outgrew max_rays: the probes cost little against that)
  bool probe_at_once = false;
  const char* what = "extreme rays";  ///< the answer's rays, in messages ("facets")
  /// explore the tree in pieces by this driver (subtree_search.hpp; null: in one run)
  SubtreeDriver* driver = nullptr;
  /// threads over subtrees (0: one per core), where the estimate does not run: pieces of at
  /// most kThreadPiece bases in rounds, each round's frontier the next round's work in the
  /// order found, so the pieces, the counts and the answer do not depend on the count
  unsigned threads = 1;
};

/// The extreme rays of the pointed cone of `rows` (see above), primitive, in R^rows.dd_dim
/// (no lines). Throws Overflow when a number does not fit in T, LimitError past max_rays
/// extreme rays or when the estimate says the answer is far larger (above).
template <class T>
DDResult<T> reverse_search(const Rows<T>& rows, const ReverseSearchLimits& limits,
                           ReverseSearchStats* stats = nullptr);

/// One piece of the tree (ReverseSearchTree::explore): the rays found (primitive, flat,
/// in the order found), the roots of the subtrees left (frontier, in the order found) and
/// the counts (bases: nodes visited, the start included; pivots: those of the piece, the
/// ones from the root to its start included).
template <class T>
struct SubtreeRays {
  std::vector<T> rays;
  std::vector<SearchBasis> frontier;
  ReverseSearchStats stats;
};

/// A part a walk gave away (SubtreeSplit): the job, and the depth below the walk's start of
/// the node whose children it holds.
struct WalkCut {
  std::size_t depth = 0;
  SearchJob job;
};

/// The reverse-search tree of the pointed cone of `rows` (above), to be explored in pieces.
/// The root's dictionary is built once (the set-up's pivots) and kept; each explore copies
/// it into a working dictionary (its buffers reused) and pivots it to the piece's start.
/// Thread-compatible: one explore at a time per object (copy it for another thread).
template <class T>
class ReverseSearchTree {
 public:
  /// The set-up (above); throws Overflow when a number does not fit in T.
  ReverseSearchTree(const Rows<T>& rows, const ReverseSearchLimits& limits);
  ReverseSearchTree(const ReverseSearchTree& other);
  ReverseSearchTree& operator=(const ReverseSearchTree&) = delete;
  ~ReverseSearchTree();

  /// No tree: the cone is {0} (its polytope P is empty).
  bool empty() const;
  /// The root's cobasis (empty() must be false).
  const SearchBasis& root() const;
  /// The subtree under `start`, within `budget` (subtree_search.hpp): depth first, children
  /// in the order of their entering variable's index, as one run. Throws Overflow when a
  /// number does not fit in T (the piece may then be explored again in a wider T, with the
  /// same outcome), std::invalid_argument when `start` is not a basis of the dictionary,
  /// LimitError past limits.max_rays rays in this piece.
  SubtreeRays<T> explore(const SearchBasis& start, const SubtreeBudget& budget = {});
  /// The same for a job (SearchJob: a whole subtree, or a node's children from `from` on),
  /// giving parts of the walk away to `split` (subtree_search.hpp; null: none). Each part
  /// given away is appended to `cuts` (null: not kept); a walk given `cuts` skips the parts
  /// they name, so that a piece explored again (in wider integers, after an Overflow) skips
  /// what its first walk gave away.
  SubtreeRays<T> explore(const SearchJob& job, const SubtreeBudget& budget, SubtreeSplit* split,
                         std::vector<WalkCut>* cuts = nullptr);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The pieces' rays (each flat, rows of `dim`), concatenated and sorted lexicographically,
/// repeats dropped: one run's answer, whatever the pieces and their order.
template <class T>
DDResult<T> merge_pieces(std::size_t dim, const std::vector<const std::vector<T>*>& pieces);

/// The conversion in pieces by limits.driver (subtree_search.hpp): the tree in T (each
/// piece that overflows T explored again in the next wider integers), the pieces' rays
/// merged in GMP, the answer in canonical form in R^dim (exact_rows.hpp: canonical), the
/// same bytes as one run. st: reverse_search, bases (the pieces' sum), arithmetic (the
/// widest piece's), double_description_dim, max_intermediate_rays.
template <class T>
SpanForm reverse_search_in_pieces(std::size_t dim, const Rows<T>& rows,
                                  const ReverseSearchLimits& limits, ConversionStats& st);

/// `count` probes of the estimate alone (above), from the same fixed seed: each an unbiased
/// estimate of the number of extreme rays (for tests of the estimate).
template <class T>
std::vector<double> probe_estimates(const Rows<T>& rows, std::size_t count);

}  // namespace polycone::detail
