#include "polycone/geometry/overlap.hpp"

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

#include "bvh.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/lp/simplex.hpp"
#include "vec.hpp"

namespace polycone::geometry {

using namespace detail;

namespace {

// The piece's box (3-D; a planar piece's third side is [0, 0]).
Box piece_box(const ConvexPiece& p) {
  Box b;
  for (const Point& v : p.vertices) {
    Point3 q;
    for (std::size_t k = 0; k < v.size() && k < 3; ++k) q[k] = v[k];
    b.add(point_box(q));
  }
  return b;
}

// Some facet of `f` has every vertex of `g` on or beyond it: their interiors are disjoint.
bool facet_separates(const ConvexPiece& f, const ConvexPiece& g) {
  for (std::size_t k = 0; k < f.normals.size(); ++k) {
    bool beyond = true;
    for (const Point& v : g.vertices)
      if (dot(f.normals[k], v) < f.offsets[k]) {
        beyond = false;
        break;
      }
    if (beyond) return true;
  }
  return false;
}

}  // namespace

std::optional<Point> interior_meeting_point(const ConvexPiece& a, const ConvexPiece& b) {
  if (a.vertices.empty() || b.vertices.empty()) return std::nullopt;
  if (facet_separates(a, b) || facet_separates(b, a)) return std::nullopt;
  // max s subject to n . x + s <= c (each facet of both), s <= 1.
  const std::size_t dim = a.vertices[0].size();
  lp::Problem p;
  p.num_vars = dim + 1;
  for (const ConvexPiece* q : {&a, &b})
    for (std::size_t k = 0; k < q->normals.size(); ++k) {
      lp::RVector row(q->normals[k].begin(), q->normals[k].end());
      row.emplace_back(1);
      p.A.push_back(std::move(row));
      p.b.push_back(q->offsets[k]);
    }
  lp::RVector cap(dim + 1, Rational(0));
  cap[dim] = 1;
  p.A.push_back(cap);
  p.b.emplace_back(1);
  p.c = cap;
  const lp::Solution s = lp::solve(p);
  if (s.status != lp::Status::optimal || s.value <= 0) return std::nullopt;
  return Point(s.x.begin(), s.x.begin() + static_cast<long>(dim));
}

std::optional<Point> interior_overlap(const std::vector<ConvexPiece>& a,
                                      const std::vector<ConvexPiece>& b) {
  std::vector<Box> boxes_b;
  boxes_b.reserve(b.size());
  for (const ConvexPiece& q : b) {
    if ((boxes_b.size() & 0xff) == 0xff) check_time_limit("the overlap test of two shapes");
    boxes_b.push_back(piece_box(q));
  }
  const Bvh tree(std::move(boxes_b));
  for (std::size_t i = 0; i < a.size(); ++i) {
    check_time_limit("the overlap test of two shapes");
    const Box box = piece_box(a[i]);
    std::vector<std::size_t> near;
    tree.query(box, [&](std::size_t j) {
      if (overlap_open(box, tree.box(j))) near.push_back(j);
    });
    std::sort(near.begin(), near.end());
    for (std::size_t j : near) {
      check_time_limit("the overlap test of two shapes");
      if (auto x = interior_meeting_point(a[i], b[j])) return x;
    }
  }
  return std::nullopt;
}

}  // namespace polycone::geometry
