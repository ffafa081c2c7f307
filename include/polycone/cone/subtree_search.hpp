#pragma once
// Reverse search in pieces (for `mpirun polycone convert --method rs`, as mplrs splits lrs):
// a caller-provided SubtreeDriver, set in ConversionOptions::subtree_driver, receives the
// conversion's reverse-search tree and explores it in budgeted subtrees, anywhere (other
// threads, other processes), and hands back every piece's outcome; the conversion merges
// them into the same answer, to the byte, as one run (src/cone/reverse_search.hpp).
//
// The tree's nodes are the lexicographically positive bases of the conversion's
// dictionary, each named by its cobasis (SearchBasis). A piece explores the subtree under a
// node, depth first, within a budget (SubtreeBudget); the children it found but did not
// enter are its frontier, each the root of a subtree no piece has explored yet. So starting
// from root() and exploring every frontier basis once, each node of the tree is visited by
// exactly one piece, each extreme ray is found by exactly one piece (at its lexmin basis),
// and the merge (sorted, as one run's answer) does not depend on how the tree was cut, on
// which process explored what, or on the order the pieces come back in.
//
// A piece may also give part of its walk away while it runs (work stealing, SubtreeSplit):
// the unexplored children of the shallowest node of its path that has any, as a job
// (SearchJob with `from`) that another piece explores; the first piece then skips them.
// Each node is still visited by exactly one piece.
//
// On every process the conversion must be given the same input and options (the tree, the
// variables' numbering and so the bases are then the same). A search's explore() is
// deterministic and does not depend on the pieces explored before it on that process.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "polycone/cone/conversion.hpp"

namespace polycone {

/// A node of the reverse-search tree: its cobasic variables (the dictionary's inequality
/// slacks, numbered 0.. in the conversion's row order), increasing.
using SearchBasis = std::vector<std::uint32_t>;

/// A piece's budget (0: no limit). max_depth: the children of the nodes at this depth below
/// the piece's start go to the frontier (mplrs's maxdepth). max_bases: once the piece has
/// visited this many nodes, every child found after goes to the frontier (mplrs's
/// maxcobases: the piece then only finishes the children tests on its current path).
struct SubtreeBudget {
  std::size_t max_bases = 0;
  std::size_t max_depth = 0;
};

/// A job: the subtree under `basis` (no `from`), or, with `from`, only the subtrees of the
/// basis's children whose entering variable (the cobasic variable pivoted into the basis)
/// has an index >= *from: the rest of a node whose walk gave them away (SubtreeSplit); the
/// node itself and its other children are another piece's.
struct SearchJob {
  SearchBasis basis;
  std::optional<std::uint32_t> from;
};

/// Work stealing: a piece's walk calls wanted() every few nodes (kSplitPoll) and, when it
/// returns true, give() once with the part it gives away (then asks wanted() again). Either
/// may throw to abandon the piece (the exception passes out of explore()).
class SubtreeSplit {
 public:
  static constexpr std::size_t kSplitPoll = 4;  ///< nodes between calls of wanted()
  virtual ~SubtreeSplit() = default;
  virtual bool wanted() = 0;
  /// The unexplored children of the shallowest node on the walk's path that has any (which
  /// the walk will now skip), or nullopt when no node on the path has unexplored children.
  virtual void give(std::optional<SearchJob> job) = 0;
};

/// What a piece found: its rays (opaque bytes, merged by the conversion; a process may send
/// them elsewhere as they are), the roots of the subtrees it left (in the order found), and
/// its counts.
struct SubtreePiece {
  std::string rays;
  std::vector<SearchBasis> frontier;
  std::size_t bases = 0;   ///< nodes visited (the start included)
  std::size_t pivots = 0;  ///< pivots, those that reach the start from the root included
  /// the arithmetic the piece finished in (a piece that overflows machine integers is
  /// explored again in wider ones; its outcome is the same)
  ArithmeticUsed arithmetic = ArithmeticUsed::int64;
};

/// The conversion's tree, given to SubtreeDriver::run. Thread-compatible: one explore at a
/// time per object (a driver with threads makes one search per thread by clone()).
class SubtreeSearch {
 public:
  virtual ~SubtreeSearch() = default;
  /// The tree's root (the search's first basis).
  virtual SearchBasis root() const = 0;
  /// The subtree under `start` (a root or a frontier basis of this conversion's tree),
  /// within `budget`. Throws std::invalid_argument when `start` is not a basis of the
  /// dictionary, LimitError past ConversionOptions::max_rays rays in the piece, and what
  /// check_time_limit throws (budget.hpp).
  /// With `split`, the walk may give parts away (SubtreeSplit) and `budget` should be {}.
  virtual SubtreePiece explore(const SearchJob& job, const SubtreeBudget& budget,
                               SubtreeSplit* split) = 0;
  SubtreePiece explore(const SearchBasis& start, const SubtreeBudget& budget) {
    return explore(SearchJob{start, std::nullopt}, budget, nullptr);
  }
  /// An independent copy (another thread's).
  virtual std::unique_ptr<SubtreeSearch> clone() const = 0;
};

/// Set in ConversionOptions::subtree_driver: called once per reverse search that has a tree
/// (not when the cone is {0}, which every process finds alone), on every process.
class SubtreeDriver {
 public:
  virtual ~SubtreeDriver() = default;
  /// Explore the whole tree: root() first, then every frontier basis of every piece, once
  /// each, with any budgets, anywhere. Return every piece's outcome, in any order, on the
  /// process that writes the answer; elsewhere return none (that process's conversion then
  /// returns an answer of no rays, to be ignored). The pieces' rays are checked against
  /// max_rays as a whole when merged.
  virtual std::vector<SubtreePiece> run(SubtreeSearch& search) = 0;
};

}  // namespace polycone
