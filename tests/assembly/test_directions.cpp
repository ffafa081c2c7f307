// The arrangement of directions: closed-form cell counts, and every direction lies in a cell
// with its sign vector (a brute force over random rational directions).
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

#include "polycone/assembly/directions.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/linalg/elimination.hpp"

namespace polycone::assembly {
namespace {

std::vector<int> signs(const Matrix& planes, const Vector& v) {
  std::vector<int> s;
  for (const Vector& h : planes) s.push_back(sign_of_dot(h, v));
  return s;
}

Matrix random_planes(std::mt19937& rng, std::size_t dim, std::size_t m, int range) {
  std::uniform_int_distribution<int> d(-range, range);
  Matrix out;
  while (out.size() < m) {
    Vector h(dim);
    for (auto& x : h) x = d(rng);
    if (std::all_of(h.begin(), h.end(), [](const Integer& x) { return x == 0; })) continue;
    out.push_back(h);
  }
  return out;
}

// No two planes equal and no three normals dependent (spatial): the general position of
// the closed forms.
bool general_position(const Matrix& planes) {
  const std::size_t dim = planes[0].size();
  for (std::size_t i = 0; i < planes.size(); ++i)
    for (std::size_t j = i + 1; j < planes.size(); ++j) {
      if (rank(Matrix{planes[i], planes[j]}, dim) < 2) return false;
      if (dim == 3)
        for (std::size_t k = j + 1; k < planes.size(); ++k)
          if (rank(Matrix{planes[i], planes[j], planes[k]}, 3) < 3) return false;
    }
  return true;
}

std::map<std::size_t, std::size_t> count_by_dimension(const std::vector<DirectionCell>& cells) {
  std::map<std::size_t, std::size_t> out;
  for (const auto& c : cells) ++out[c.dimension];
  return out;
}

// Each cell's dimension agrees with its direction's zero signs, and the sign vectors are
// distinct, except the two directions of a line cell.
void check_cells(const Matrix& planes, const std::vector<DirectionCell>& cells) {
  const std::size_t dim = planes.empty() ? cells[0].direction.size() : planes[0].size();
  std::set<std::pair<std::vector<int>, Vector>> seen;
  std::map<std::vector<int>, std::size_t> by_signs;
  for (const DirectionCell& c : cells) {
    const std::vector<int> s = signs(planes, c.direction);
    Matrix zero;
    for (std::size_t k = 0; k < planes.size(); ++k)
      if (s[k] == 0) zero.push_back(planes[k]);
    EXPECT_EQ(c.dimension, dim - rank(zero, dim));
    ++by_signs[s];
    EXPECT_LE(by_signs[s], c.dimension == 1 ? 2U : 1U) << "sign vector repeated";
  }
}

TEST(DirectionCells, PlanarClosedForm) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 40; ++trial) {
    const std::size_t m = 1 + trial % 7;
    const Matrix planes = random_planes(rng, 2, m, 5);
    // k distinct lines through the origin cut the circle into 2k points and 2k arcs.
    std::set<Vector> distinct;
    for (Vector h : planes) {
      make_primitive(h);
      if (h[0] < 0 || (h[0] == 0 && h[1] < 0))
        for (auto& x : h) x = -x;
      distinct.insert(h);
    }
    const auto cells = direction_cells(2, planes);
    const auto counts = count_by_dimension(cells);
    EXPECT_EQ(counts.at(1), 2 * distinct.size());
    EXPECT_EQ(counts.at(2), 2 * distinct.size());
    check_cells(planes, cells);
    // Counter-clockwise: consecutive directions turn left (or by pi, for one line).
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const Vector& a = cells[i].direction;
      const Vector& b = cells[(i + 1) % cells.size()].direction;
      EXPECT_GE(a[0] * b[1] - a[1] * b[0], 0);
    }
  }
}

TEST(DirectionCells, SpatialClosedFormInGeneralPosition) {
  std::mt19937 rng(12);
  int checked = 0;
  for (int trial = 0; trial < 60 && checked < 25; ++trial) {
    const std::size_t m = 1 + trial % 6;
    const Matrix planes = random_planes(rng, 3, m, 6);
    if (!general_position(planes)) continue;
    ++checked;
    const auto counts = count_by_dimension(direction_cells(3, planes));
    // m great circles in general position: m(m-1) vertices, 2m(m-1) arcs, m(m-1)+2 regions
    // (one circle: no vertex, the circle one arc-cell, two hemispheres).
    const std::size_t mm = m * (m - 1);
    EXPECT_EQ(counts.count(1) ? counts.at(1) : 0, mm);
    EXPECT_EQ(counts.at(2), m == 1 ? 1 : 2 * mm);
    EXPECT_EQ(counts.at(3), mm + 2);
  }
  EXPECT_GE(checked, 15);
}

TEST(DirectionCells, EveryDirectionIsInACellBruteForce) {
  std::mt19937 rng(13);
  std::uniform_int_distribution<int> d(-7, 7);
  for (std::size_t dim : {2U, 3U})
    for (int trial = 0; trial < 20; ++trial) {
      // Small entries, so many planes are parallel and many directions lie on them.
      const Matrix planes = random_planes(rng, dim, 1 + trial % 5, 2);
      const auto cells = direction_cells(dim, planes);
      check_cells(planes, cells);
      std::map<std::vector<int>, std::vector<Vector>> by_signs;
      for (const auto& c : cells) by_signs[signs(planes, c.direction)].push_back(c.direction);
      for (int k = 0; k < 300; ++k) {
        Vector v(dim);
        for (auto& x : v) x = d(rng);
        if (std::all_of(v.begin(), v.end(), [](const Integer& x) { return x == 0; })) continue;
        const auto it = by_signs.find(signs(planes, v));
        ASSERT_NE(it, by_signs.end()) << "no cell has the signs of " << to_string(v);
        // A line cell: v is one of its two directions (up to scale).
        if (it->second.size() == 2) {
          Vector w = v;
          make_primitive(w);
          EXPECT_TRUE(w == it->second[0] || w == it->second[1]);
        }
      }
    }
}

TEST(DirectionCells, DegenerateArrangements) {
  // No plane: one cell, the whole circle or sphere.
  EXPECT_EQ(direction_cells(2, {}).size(), 1U);
  EXPECT_EQ(direction_cells(3, {}).size(), 1U);
  // Two planes through one line in space: the line's two directions, 4 half-planes' arcs...
  // (four open wedges around the line, four half-plane arcs, two directions).
  const auto cells = direction_cells(3, {{1, 0, 0}, {0, 1, 0}, {2, 0, 0}});
  const auto counts = count_by_dimension(cells);
  EXPECT_EQ(counts.at(1), 2U);
  EXPECT_EQ(counts.at(2), 4U);
  EXPECT_EQ(counts.at(3), 4U);
  EXPECT_THROW(direction_cells(4, {}), InputError);
  EXPECT_THROW(direction_cells(2, {{1, 2, 3}}), InputError);
  CellOptions tight;
  tight.max_cells = 5;
  EXPECT_THROW(direction_cells(3, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, tight), LimitError);
}

}  // namespace
}  // namespace polycone::assembly
