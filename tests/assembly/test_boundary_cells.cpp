// The spatial NDBG built from the boundaries of the blocking cones (issue 28), against
// independent answers:
// - closed forms for boundary_cells (a half-space: its great circle and both sides; half-spaces
//   all around an axis: only the axis's two directions are left as isolated points);
// - the full arrangement of every sweep plane (or contact normal plane) as an oracle: it
//   refines the new cells, so the set of graphs over its cells must be exactly the set of
//   graphs listed; and random directions, each with a graph that is listed;
// - round pegs in blind and through holes of 8, 16 and 48 segments, given as convex pieces,
//   against the separating-axis sweep oracle: a blind hole frees +z only, a through hole +z
//   and -z only, and the plan says "yes, along +z", complete and exact.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "polycone/assembly/plan.hpp"
#include "polycone/io/assembly_file.hpp"
#include "sweep_oracle.hpp"

namespace polycone::assembly {
namespace {

using testing_assembly::part_sweep_hits;
using testing_assembly::random_boxes;
using testing_assembly::round_peg;

const std::string kDir = std::string(POLYCONE_EXAMPLES_DIR) + "/assembly/";

using Arcs = std::vector<std::pair<std::size_t, std::size_t>>;

Vector v3(long x, long y, long z) { return {Integer(x), Integer(y), Integer(z)}; }

TEST(BoundaryCells, AHalfSpaceGivesItsCircleAndBothSides) {
  // {v | z > 0}: its boundary is the circle z = 0, one edge with no vertex; the regions
  // z > 0 and z < 0 on either side.
  const std::vector<DirectionCell> cells = boundary_cells({{Matrix{v3(0, 0, -1)}}}, {});
  std::size_t edges = 0, above = 0, below = 0;
  for (const DirectionCell& c : cells) {
    const int z = sgn(c.direction[2]);
    EXPECT_NE(c.dimension, 1U) << to_string(c.direction);  // no vertex
    if (c.dimension == 2) {
      EXPECT_EQ(z, 0) << to_string(c.direction);
      ++edges;
    } else {
      EXPECT_NE(z, 0) << to_string(c.direction);
      (z > 0 ? above : below)++;
    }
  }
  EXPECT_GE(edges, 1U);
  EXPECT_GE(above, 1U);
  EXPECT_GE(below, 1U);
}

TEST(BoundaryCells, HalfSpacesAllAroundAnAxisLeaveItsTwoDirections) {
  // {n_k . v > 0} for eight horizontal n_k and {z < 0}: the union is every direction but +z,
  // its opposite every direction but -z. Every facet circle is covered but for those points.
  std::vector<Matrix> cones;
  for (const Vector& n : {v3(1, 0, 0), v3(1, 1, 0), v3(0, 1, 0), v3(-1, 1, 0), v3(-1, 0, 0),
                          v3(-1, -1, 0), v3(0, -1, 0), v3(1, -1, 0)})
    cones.push_back({v3(-n[0].get_si(), -n[1].get_si(), 0)});
  cones.push_back({v3(0, 0, 1)});
  const std::vector<DirectionCell> cells = boundary_cells({cones}, {v3(1, 0, 0)});
  std::set<Vector> vertices;
  for (const DirectionCell& c : cells) {
    EXPECT_NE(c.dimension, 2U) << to_string(c.direction);  // no arcs
    if (c.dimension == 1) vertices.insert(c.direction);
  }
  EXPECT_EQ(vertices, (std::set<Vector>{v3(0, 0, 1), v3(0, 0, -1)}));
  // (1, 0, 0) lies in the one region.
  EXPECT_TRUE(std::any_of(cells.begin(), cells.end(), [](const DirectionCell& c) {
    return c.direction == v3(1, 0, 0) && c.dimension == 3;
  }));
}

TEST(BoundaryCells, TwoCrossingHalfSpacesMakeVerticesEdgesAndFaces) {
  // {x > 0} u {y > 0}: its boundary is the quarter {x <= 0, y <= 0} of both circles, i.e. the
  // half circles x = 0, y <= 0 and y = 0, x <= 0 meeting at +-z; the opposite union's
  // boundary is the other halves. Vertices: +-z only.
  const std::vector<DirectionCell> cells =
      boundary_cells({{Matrix{v3(-1, 0, 0)}, Matrix{v3(0, -1, 0)}}}, {});
  std::set<Vector> vertices;
  std::size_t edges = 0;
  for (const DirectionCell& c : cells) {
    if (c.dimension == 1) vertices.insert(c.direction);
    if (c.dimension == 2) {
      ++edges;
      EXPECT_TRUE(c.direction[0] == 0 || c.direction[1] == 0) << to_string(c.direction);
    }
    if (c.dimension == 3) {
      EXPECT_TRUE(c.direction[0] != 0 && c.direction[1] != 0) << to_string(c.direction);
    }
  }
  EXPECT_EQ(vertices, (std::set<Vector>{v3(0, 0, 1), v3(0, 0, -1)}));
  EXPECT_GE(edges, 4U);  // the four half circles, each split at +-z
}

std::set<Arcs> oracle_graphs(const Relations& r, Motion motion) {
  const Matrix planes = motion == Motion::infinitesimal ? r.contact_normals() : r.sweep_planes();
  CellOptions o;
  o.max_cells = 100000000;
  std::set<Arcs> out;
  for (const DirectionCell& c : direction_cells(point_dim(r.space), planes, o))
    out.insert(blocking_graph(r, motion, c.direction).arcs());
  return out;
}

// The NDBG's cells against the full arrangement (when `full`) and random directions; each
// listed cell's graph is its direction's, each graph and dimension listed once.
void check_ndbg(const Assembly& a, std::mt19937& rng, bool full) {
  const AssemblyPlan p = plan_assembly(a);
  for (const Motion motion : {Motion::infinitesimal, Motion::extended}) {
    SCOPED_TRACE(motion == Motion::infinitesimal ? "infinitesimal" : "extended");
    const Ndbg& n = motion == Motion::infinitesimal ? p.infinitesimal : p.extended;
    EXPECT_TRUE(n.complete);
    EXPECT_TRUE(n.exact);
    std::set<Arcs> listed;
    std::set<std::pair<std::size_t, Arcs>> keys;
    for (const NdbgCell& c : n.cells) {
      const Arcs arcs = c.graph.arcs();
      EXPECT_EQ(blocking_graph(p.relations, motion, c.cell.direction).arcs(), arcs);
      EXPECT_TRUE(keys.insert({c.cell.dimension, arcs}).second) << "listed twice";
      listed.insert(arcs);
    }
    if (full) {
      EXPECT_EQ(listed, oracle_graphs(p.relations, motion));
    }
    std::uniform_int_distribution<int> d(-7, 7);
    for (int k = 0; k < 200; ++k) {
      const Vector v = v3(d(rng), d(rng), d(rng));
      if (v == v3(0, 0, 0)) continue;
      EXPECT_EQ(listed.count(blocking_graph(p.relations, motion, v).arcs()), 1U) << to_string(v);
    }
  }
}

TEST(Ndbg, SpatialCellsListEveryGraphOfTheFullArrangement) {
  std::mt19937 rng(41);
  for (const char* f : {"sliding_lid.json", "tower.json", "peg_in_hole_mesh.json"}) {
    SCOPED_TRACE(f);
    check_ndbg(io::read_assembly_file(kDir + f), rng, true);
  }
  for (int trial = 0; trial < 8; ++trial) {
    SCOPED_TRACE(trial);
    const Assembly a = random_boxes(rng);
    if (a.parts.size() < 2) continue;
    check_ndbg(a, rng, true);
  }
  for (const bool blind : {true, false}) {
    SCOPED_TRACE(blind ? "blind" : "through");
    check_ndbg(round_peg(8, blind), rng, true);
  }
}

// Along v the peg, swept to infinity, meets the block exactly when the oracle (separating
// axes over the convex pieces) says so, and the NDBG lists a cell of each free direction.
void check_peg(int n, bool blind, std::mt19937& rng) {
  SCOPED_TRACE(std::to_string(n) + (blind ? " blind" : " through"));
  const Assembly a = round_peg(n, blind);
  const AssemblyPlan p = plan_assembly(a);
  EXPECT_TRUE(p.extended.complete);
  EXPECT_TRUE(p.extended.exact);
  ASSERT_TRUE(p.sequence.disassemblable);
  EXPECT_TRUE(p.sequence.decided);
  ASSERT_EQ(p.sequence.steps.size(), 1U);
  EXPECT_EQ(p.sequence.steps[0].remove, (PartSet{1}));
  const Vector& dir = p.sequence.steps[0].direction;  // through: -z is as plain as +z
  EXPECT_TRUE(dir == v3(0, 0, 1) || (!blind && dir == v3(0, 0, -1))) << to_string(dir);
  // the free directions: +z (and -z through the hole), each in a listed cell
  for (const Vector& v : {v3(0, 0, 1), v3(0, 0, -1)}) {
    const bool free = v[2] > 0 || !blind;
    EXPECT_EQ(part_sweep_hits(a, 1, 0, v), !free);
    EXPECT_EQ(blocks_extended(p.relations, 0, 1, v), !free);
    // through the hole, +z and -z have the same graph (nothing blocks): one cell lists both
    const Vector listed = blind ? v : v3(0, 0, -1);
    if (free) {
      EXPECT_TRUE(std::any_of(
          p.extended.cells.begin(), p.extended.cells.end(),
          [&](const NdbgCell& c) { return c.cell.direction == listed && !c.graph.blocks(0, 1); }))
          << to_string(v);
    }
  }
  // every other direction is blocked, and no listed cell frees the peg elsewhere
  std::uniform_int_distribution<int> d(-5, 5);
  for (int k = 0; k < 60; ++k) {
    const Vector v = v3(d(rng), d(rng), d(rng));
    if (v[0] == 0 && v[1] == 0) continue;
    if (n <= 16 && k < 12) {  // the oracle tries thousands of axes per pair of pieces
      EXPECT_TRUE(part_sweep_hits(a, 1, 0, v)) << to_string(v);
    }
    EXPECT_TRUE(blocks_extended(p.relations, 0, 1, v)) << to_string(v);
  }
  for (const NdbgCell& c : p.extended.cells)
    if (!c.graph.blocks(0, 1)) {
      EXPECT_EQ(c.cell.direction[0], 0);
      EXPECT_EQ(c.cell.direction[1], 0);
      EXPECT_TRUE(c.cell.direction[2] > 0 || !blind);
      EXPECT_EQ(c.cell.dimension, 1U);
    }
}

TEST(RoundPeg, BlindHoleFreesPlusZThroughHoleBothWays) {
  std::mt19937 rng(42);
  for (const int n : {8, 16, 48})
    for (const bool blind : {true, false}) check_peg(n, blind, rng);
}

TEST(RoundPeg, SixteenSegmentsAgainstTheFullArrangement) {
  std::mt19937 rng(43);
  check_ndbg(round_peg(16, true), rng, true);
}

}  // namespace
}  // namespace polycone::assembly
