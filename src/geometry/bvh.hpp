#pragma once
// Internal: a bounding-volume hierarchy of axis-aligned boxes (an AABB tree), for the
// candidate pairs of the contact derivation, the overlap test and the self-intersection
// check: which triangles (edges, vertices, pieces) of two shapes, or of one, may meet.
//
// A box is closed and held in doubles rounded outward, so it contains the exact (rational)
// object it bounds: boxes that do not touch prove that their objects do not meet, and
// every pair whose exact boxes touch is visited (touching counts). The tree only prunes;
// every decision is made exactly afterwards. Traversals check the budget (budget.hpp).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "polycone/core/budget.hpp"
#include "polycone/geometry/kernel.hpp"

namespace polycone::geometry::detail {

/// A closed box [lo, hi] of R^3 in doubles. Empty when lo > hi somewhere.
struct Box {
  double lo[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                  std::numeric_limits<double>::infinity()};
  double hi[3] = {-std::numeric_limits<double>::infinity(),
                  -std::numeric_limits<double>::infinity(),
                  -std::numeric_limits<double>::infinity()};

  /// Grows the box to hold b.
  void add(const Box& b) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], b.lo[k]);
      hi[k] = std::max(hi[k], b.hi[k]);
    }
  }
  bool empty() const { return lo[0] > hi[0] || lo[1] > hi[1] || lo[2] > hi[2]; }
};

/// The closed boxes share a point.
inline bool touch(const Box& a, const Box& b) {
  return a.lo[0] <= b.hi[0] && b.lo[0] <= a.hi[0] && a.lo[1] <= b.hi[1] && b.lo[1] <= a.hi[1] &&
         a.lo[2] <= b.hi[2] && b.lo[2] <= a.hi[2];
}
/// The boxes' intersection has a volume (their interiors meet).
inline bool overlap_open(const Box& a, const Box& b) {
  return a.lo[0] < b.hi[0] && b.lo[0] < a.hi[0] && a.lo[1] < b.hi[1] && b.lo[1] < a.hi[1] &&
         a.lo[2] < b.hi[2] && b.lo[2] < a.hi[2];
}

/// A box holding the exact point (each coordinate between two doubles around it).
Box point_box(const kernel::Point3& p);
/// A box holding the exact points.
Box points_box(const std::vector<kernel::Point3>& ps);

/// The tree over items 0, ..., n - 1 given by their boxes.
class Bvh {
 public:
  Bvh() = default;
  /// Builds the tree (median splits along the widest axis of the boxes' centres, leaves of a
  /// few items): O(n log n).
  explicit Bvh(std::vector<Box> boxes);

  std::size_t size() const { return boxes_.size(); }
  /// The box of every item together (empty when there are none).
  Box bounds() const { return nodes_.empty() ? Box{} : nodes_[0].box; }
  const Box& box(std::size_t item) const { return boxes_[item]; }

  /// Calls f(item) for each item whose box touches b.
  template <class F>
  void query(const Box& b, F&& f) const {
    visit([&](const Box& node) { return touch(node, b); }, f);
  }

  /// Calls f(item) for each item whose box passes `test` (and all of whose enclosing nodes'
  /// boxes pass it too: test must hold for a box whenever it holds for a box inside it).
  template <class Test, class F>
  void visit(Test&& test, F&& f) const {
    if (nodes_.empty()) return;
    std::vector<std::uint32_t> stack{0};
    std::size_t step = 0;
    while (!stack.empty()) {
      if ((++step & 0x3ff) == 0) check_time_limit("searching a bounding-volume hierarchy");
      const Node& n = nodes_[stack.back()];
      stack.pop_back();
      if (!test(n.box)) continue;
      if (n.count > 0) {
        for (std::uint32_t i = n.first; i < n.first + n.count; ++i)
          if (test(boxes_[items_[i]])) f(items_[i]);
      } else {
        stack.push_back(n.first);
        stack.push_back(n.first + 1);
      }
    }
  }

  /// Calls f(i, j) for each item i of this tree and j of `other` whose boxes touch.
  template <class F>
  void pairs(const Bvh& other, F&& f) const {
    if (nodes_.empty() || other.nodes_.empty()) return;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> stack{{0, 0}};
    std::size_t step = 0;
    while (!stack.empty()) {
      if ((++step & 0x3ff) == 0) check_time_limit("searching a bounding-volume hierarchy");
      const auto [ia, ib] = stack.back();
      stack.pop_back();
      const Node& a = nodes_[ia];
      const Node& b = other.nodes_[ib];
      if (!touch(a.box, b.box)) continue;
      if (a.count > 0 && b.count > 0) {
        for (std::uint32_t i = a.first; i < a.first + a.count; ++i)
          for (std::uint32_t j = b.first; j < b.first + b.count; ++j)
            if (touch(boxes_[items_[i]], other.boxes_[other.items_[j]]))
              f(items_[i], other.items_[j]);
      } else if (b.count > 0 || (a.count == 0 && a.extent >= b.extent)) {
        stack.emplace_back(a.first, ib);
        stack.emplace_back(a.first + 1, ib);
      } else {
        stack.emplace_back(ia, b.first);
        stack.emplace_back(ia, b.first + 1);
      }
    }
  }

  /// Calls f(i, j), i != j, once for each unordered pair of items whose boxes touch.
  template <class F>
  void self_pairs(F&& f) const {
    if (nodes_.empty()) return;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> stack{{0, 0}};
    std::size_t step = 0;
    while (!stack.empty()) {
      if ((++step & 0x3ff) == 0) check_time_limit("searching a bounding-volume hierarchy");
      const auto [ia, ib] = stack.back();
      stack.pop_back();
      const Node& a = nodes_[ia];
      const Node& b = nodes_[ib];
      if (ia == ib) {
        if (a.count > 0) {
          for (std::uint32_t i = a.first; i < a.first + a.count; ++i)
            for (std::uint32_t j = i + 1; j < a.first + a.count; ++j)
              if (touch(boxes_[items_[i]], boxes_[items_[j]])) f(items_[i], items_[j]);
        } else {
          stack.emplace_back(a.first, a.first);
          stack.emplace_back(a.first + 1, a.first + 1);
          stack.emplace_back(a.first, a.first + 1);
        }
        continue;
      }
      if (!touch(a.box, b.box)) continue;
      if (a.count > 0 && b.count > 0) {
        for (std::uint32_t i = a.first; i < a.first + a.count; ++i)
          for (std::uint32_t j = b.first; j < b.first + b.count; ++j)
            if (touch(boxes_[items_[i]], boxes_[items_[j]])) f(items_[i], items_[j]);
      } else if (b.count > 0 || (a.count == 0 && a.extent >= b.extent)) {
        stack.emplace_back(a.first, ib);
        stack.emplace_back(a.first + 1, ib);
      } else {
        stack.emplace_back(ia, b.first);
        stack.emplace_back(ia, b.first + 1);
      }
    }
  }

 private:
  struct Node {
    Box box;
    double extent = 0;        ///< the box's widest side (which node of a pair to open)
    std::uint32_t first = 0;  ///< a leaf: its first slot in items_; else its left child
    std::uint32_t count = 0;  ///< items of a leaf; 0 for an inner node (children first, first+1)
  };
  std::vector<Box> boxes_;
  std::vector<std::uint32_t> items_;
  std::vector<Node> nodes_;
};

/// The ray {x + t r | t > 0} meets the closed box (decided exactly: the box's doubles are
/// rationals).
bool ray_meets_box(const kernel::Point3& x, const kernel::Point3& r, const Box& b);

}  // namespace polycone::geometry::detail
