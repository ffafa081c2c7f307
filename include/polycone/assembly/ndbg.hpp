#pragma once
// The non-directional blocking graph (Wilson and Latombe 1994): the directions of
// translation cut into cells, each with the directed blocking graph that holds on all of it.
//
// In the graph of a direction v, the arc i -> j says "i blocks j": j moving along v (the
// rest held still) collides with i. A set S of parts can leave the others along v exactly
// when no arc enters S from outside, so the minimal such sets are the strongly connected
// components with no incoming arc.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "polycone/assembly/assembly.hpp"
#include "polycone/assembly/blocking.hpp"
#include "polycone/assembly/directions.hpp"

namespace polycone::assembly {

/// Which motion the graph is of: infinitesimal translations (the contacts) or translations
/// to infinity (the sweeps).
enum class Motion { infinitesimal, extended };

/// The blocking graph of one direction, as bit sets.
class BlockingGraph {
 public:
  explicit BlockingGraph(std::size_t parts = 0);
  std::size_t parts() const noexcept { return parts_; }
  void set_blocks(std::size_t blocker, std::size_t blocked);
  bool blocks(std::size_t blocker, std::size_t blocked) const;
  /// The arcs (blocker, blocked), by blocked part, then blocker.
  std::vector<std::pair<std::size_t, std::size_t>> arcs() const;
  /// The strongly connected components of the graph restricted to `group` that no arc from
  /// within `group` enters, each ascending, in the order of their least part.
  std::vector<PartSet> source_components(const PartSet& group) const;
  /// Parts of `group` that no other part of `group` blocks.
  PartSet free_parts(const PartSet& group) const;

 private:
  std::size_t parts_ = 0;
  std::size_t words_ = 0;
  std::vector<std::uint64_t> blockers_;  ///< row j: the parts that block j
};

/// The minimal sets of `group` that can leave the rest of it along the graph's direction: its
/// source components with no fixed part, other than the whole group.
std::vector<PartSet> removable_sets(const Assembly& a, const BlockingGraph& g,
                                    const PartSet& group);

/// The blocking graph of direction v.
BlockingGraph blocking_graph(const Relations& r, Motion motion, const Vector& v);

struct NdbgCell {
  DirectionCell cell;
  BlockingGraph graph;
};

struct Ndbg {
  Motion motion = Motion::infinitesimal;
  /// Planar: every cell of the arrangement on the circle, in order. Spatial: one cell per
  /// blocking graph and dimension that some cell of the arrangement has (see build_ndbg),
  /// with the plainest direction of those found for it.
  std::vector<NdbgCell> cells;
  /// Every direction's graph is the graph of a listed cell: always true (kept for the
  /// reports' "complete" key).
  bool complete = true;
  /// The sweeps are exact: always true, every part is swept through its convex pieces (kept
  /// for the reports' "exact" key).
  bool exact = true;
  /// How the cells were made, for reports.
  std::string model;
};

struct NdbgOptions {
  CellOptions cells;
};

/// The NDBG of the motion. Planar: the arrangement on the circle of the lines perpendicular
/// to the contact normals (infinitesimal) or to the sweep cones' facets (extended), every
/// cell listed. Spatial: the graph at v depends only on whether v (and -v) lies in each
/// pair's blocking union (the open cones {n . v > 0} of its "all" contacts' normals and
/// {n_k . v > 0 for all k} of its "any" contacts; or the pair's sweep cones), so the cells
/// are those of the arrangement of the unions' boundaries (boundary_cells): every vertex, a
/// point inside each edge, points just off each edge, and the plain directions (entries in
/// {-1, 0, 1}, the contact normals); each candidate's graph is computed exactly, and the
/// candidates of the same graph and dimension are listed once, with the plainest direction
/// (least sum of absolute entries, then the least). Every direction's graph is then the
/// graph of a listed cell of the dimension of the direction's own cell.
/// @throws LimitError past options.cells.max_cells cells (spatial: representatives).
Ndbg build_ndbg(const Relations& r, Motion motion, const NdbgOptions& options = {});

}  // namespace polycone::assembly
