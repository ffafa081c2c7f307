#include "bvh.hpp"

#include <algorithm>
#include <cmath>

#include "polycone/core/budget.hpp"

namespace polycone::geometry::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Doubles below and above the rational: GMP's conversion truncates (an error under one unit
// in the last place), so one step outward either way holds the exact value.
void bracket(const Rational& x, double& lo, double& hi) {
  const double d = x.get_d();
  if (!std::isfinite(d)) {
    lo = -kInf;
    hi = kInf;
    return;
  }
  lo = std::nextafter(d, -kInf);
  hi = std::nextafter(d, kInf);
}

}  // namespace

Box point_box(const kernel::Point3& p) {
  Box b;
  for (int k = 0; k < 3; ++k) bracket(p[static_cast<std::size_t>(k)], b.lo[k], b.hi[k]);
  return b;
}

Box points_box(const std::vector<kernel::Point3>& ps) {
  Box b;
  for (const kernel::Point3& p : ps) b.add(point_box(p));
  return b;
}

Bvh::Bvh(std::vector<Box> boxes) : boxes_(std::move(boxes)) {
  const std::size_t n = boxes_.size();
  if (n == 0) return;
  items_.resize(n);
  for (std::size_t i = 0; i < n; ++i) items_[i] = static_cast<std::uint32_t>(i);
  std::vector<double> centre(3 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k)
      centre[3 * i + static_cast<std::size_t>(k)] = 0.5 * boxes_[i].lo[k] + 0.5 * boxes_[i].hi[k];
  constexpr std::uint32_t kLeaf = 4;
  nodes_.reserve(2 * n / kLeaf + 2);
  nodes_.emplace_back();
  // (node, first slot, count) still to split
  struct Task {
    std::uint32_t node, first, count;
  };
  std::vector<Task> tasks{{0, 0, static_cast<std::uint32_t>(n)}};
  std::size_t step = 0;
  while (!tasks.empty()) {
    if ((++step & 0xff) == 0) check_time_limit("building a bounding-volume hierarchy");
    const Task t = tasks.back();
    tasks.pop_back();
    Box box, centres;
    for (std::uint32_t i = t.first; i < t.first + t.count; ++i) {
      const Box& b = boxes_[items_[i]];
      box.add(b);
      for (int k = 0; k < 3; ++k) {
        const double c = centre[(std::size_t{3} * items_[i]) + static_cast<std::size_t>(k)];
        centres.lo[k] = std::min(centres.lo[k], c);
        centres.hi[k] = std::max(centres.hi[k], c);
      }
    }
    Node& node = nodes_[t.node];
    node.box = box;
    node.extent = std::max({box.hi[0] - box.lo[0], box.hi[1] - box.lo[1], box.hi[2] - box.lo[2]});
    int axis = 0;
    for (int k = 1; k < 3; ++k)
      if (centres.hi[k] - centres.lo[k] > centres.hi[axis] - centres.lo[axis]) axis = k;
    if (t.count <= kLeaf || !(centres.hi[axis] > centres.lo[axis])) {
      node.first = t.first;
      node.count = t.count;
      continue;
    }
    const std::uint32_t half = t.count / 2;
    auto* begin = items_.data() + t.first;
    std::nth_element(begin, begin + half, begin + t.count, [&](std::uint32_t x, std::uint32_t y) {
      const double cx = centre[(std::size_t{3} * x) + static_cast<std::size_t>(axis)];
      const double cy = centre[(std::size_t{3} * y) + static_cast<std::size_t>(axis)];
      return cx < cy || (cx == cy && x < y);
    });
    const auto left = static_cast<std::uint32_t>(nodes_.size());
    node.first = left;
    node.count = 0;
    nodes_.emplace_back();
    nodes_.emplace_back();  // `node` is not used after this
    tasks.push_back({left, t.first, half});
    tasks.push_back({left + 1, t.first + half, t.count - half});
  }
}

bool ray_meets_box(const kernel::Point3& x, const kernel::Point3& r, const Box& b) {
  // The parameters t > 0 inside each slab, intersected: (lo_t, hi_t], exact.
  bool have_lo = false, have_hi = false;
  Rational lo_t, hi_t;  // lo_t: the ray is at t > lo_t (t > 0 at first); hi_t: t <= hi_t
  for (std::size_t k = 0; k < 3; ++k) {
    const int kk = static_cast<int>(k);
    if (std::isinf(b.lo[kk]) && std::isinf(b.hi[kk])) continue;
    const Rational lo = std::isinf(b.lo[kk]) ? Rational(0) : Rational(b.lo[kk]);
    const Rational hi = std::isinf(b.hi[kk]) ? Rational(0) : Rational(b.hi[kk]);
    const int s = sgn(r[k]);
    if (s == 0) {
      if ((!std::isinf(b.lo[kk]) && x[k] < lo) || (!std::isinf(b.hi[kk]) && x[k] > hi))
        return false;
      continue;
    }
    // enter and leave parameters of the slab
    Rational enter, leave;
    const bool has_enter = !std::isinf(s > 0 ? b.lo[kk] : b.hi[kk]);
    const bool has_leave = !std::isinf(s > 0 ? b.hi[kk] : b.lo[kk]);
    if (has_enter) enter = ((s > 0 ? lo : hi) - x[k]) / r[k];
    if (has_leave) leave = ((s > 0 ? hi : lo) - x[k]) / r[k];
    if (has_enter && (!have_lo || enter > lo_t)) {
      lo_t = enter;
      have_lo = true;
    }
    if (has_leave && (!have_hi || leave < hi_t)) {
      hi_t = leave;
      have_hi = true;
    }
  }
  if (have_hi && hi_t <= 0) return false;
  if (have_hi && have_lo && lo_t > hi_t) return false;
  return true;
}

}  // namespace polycone::geometry::detail
