// Disassembly sequences and the NDBG: the examples' known answers, Guibas and Yao's theorem
// on random convex tilings, every step checked by the separating-axis oracle, the cells
// against a brute force over directions, and the separating motions against `analyze`.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

#include "polycone/analysis/analyze.hpp"
#include "polycone/assembly/plan.hpp"
#include "polycone/cone/decisions.hpp"
#include "polycone/geometry/contacts.hpp"
#include "polycone/io/assembly_file.hpp"
#include "polycone/io/assembly_report.hpp"
#include "sweep_oracle.hpp"

namespace polycone::assembly {
namespace {

using testing_assembly::part_sweep_hits;
using testing_assembly::random_tiling;

const std::string kDir = std::string(POLYCONE_EXAMPLES_DIR) + "/assembly/";

std::size_t index_of(const Assembly& a, const std::string& name) {
  for (std::size_t i = 0; i < a.parts.size(); ++i)
    if (a.parts[i].name == name) return i;
  ADD_FAILURE() << "no part " << name;
  return 0;
}

// Every step is checked apart from the planner: its sets split a group still together, its
// removed set holds no fixed part, and no removed part swept along the direction meets a
// part it leaves (separating axes, exact). At the end every group is one part or fixed.
void check_sequence(const Assembly& a, const Sequence& s) {
  std::vector<PartSet> groups;
  PartSet all(a.parts.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  groups.push_back(all);
  for (const Step& st : s.steps) {
    PartSet g = st.remove;
    g.insert(g.end(), st.from.begin(), st.from.end());
    std::sort(g.begin(), g.end());
    const auto it = std::find(groups.begin(), groups.end(), g);
    ASSERT_NE(it, groups.end()) << "a step splits no group that is still together";
    ASSERT_FALSE(st.remove.empty());
    ASSERT_FALSE(st.from.empty());
    for (std::size_t i : st.remove) {
      EXPECT_FALSE(a.parts[i].fixed) << a.parts[i].name << " is fixed and moves";
      for (std::size_t j : st.from)
        EXPECT_FALSE(part_sweep_hits(a, i, j, st.direction))
            << a.parts[i].name << " along " << to_string(st.direction) << " meets "
            << a.parts[j].name;
    }
    groups.erase(it);
    groups.push_back(st.remove);
    groups.push_back(st.from);
  }
  if (s.disassemblable)
    for (const PartSet& g : groups) {
      const bool all_fixed =
          std::all_of(g.begin(), g.end(), [&](std::size_t i) { return a.parts[i].fixed; });
      EXPECT_TRUE(g.size() == 1 || all_fixed) << "a group is left together";
    }
}

std::vector<std::string> names(const Assembly& a, const PartSet& s) { return names_of(a, s); }

TEST(Examples, StackComesOutTopFirstStraightUp) {
  const Assembly a = io::read_assembly_file(kDir + "stack.json");
  const AssemblyPlan p = plan_assembly(a);
  check_sequence(a, p.sequence);
  ASSERT_TRUE(p.sequence.disassemblable);
  ASSERT_EQ(p.sequence.steps.size(), 3U);
  const std::vector<std::string> order{"top", "middle", "bottom"};
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(names(a, p.sequence.steps[k].remove), std::vector<std::string>{order[k]});
    EXPECT_EQ(p.sequence.steps[k].direction, (Vector{0, 1}));
  }
  EXPECT_EQ(p.sequence.direction_changes, 0U);
  // Held in the bin by the others, the bottom and middle blocks are in form closure.
  for (const SeparatingMotion& m : p.motions)
    if (m.moving.size() == 1 && m.rest.size() == 3) {
      const std::string& n = a.parts[m.moving[0]].name;
      EXPECT_EQ(m.accessible, n == "top") << n;
    }
}

TEST(Examples, PegLeavesItsHoleAlongTheAxisOnly) {
  const Assembly a = io::read_assembly_file(kDir + "peg_in_hole.json");
  const AssemblyPlan p = plan_assembly(a);
  check_sequence(a, p.sequence);
  ASSERT_TRUE(p.sequence.disassemblable);
  ASSERT_EQ(p.sequence.steps.size(), 1U);
  EXPECT_EQ(p.sequence.steps[0].direction, (Vector{0, 1}));
  // Its translations: the one ray (0, 1).
  const SeparatingMotion& m = p.motions[0];
  ASSERT_EQ(m.translations.pieces().size(), 1U);
  EXPECT_EQ(m.translations.pieces()[0].span().rays, (Matrix{{0, 1}}));
  EXPECT_TRUE(m.translations.pieces()[0].span().lines.empty());
  // Along any other direction of the extended NDBG the peg stays.
  for (const NdbgCell& c : p.extended.cells) {
    const bool free = !c.graph.blocks(index_of(a, "base"), index_of(a, "peg"));
    EXPECT_EQ(free, c.cell.direction == (Vector{0, 1})) << to_string(c.cell.direction);
  }
}

TEST(Examples, InterlockingPuzzleNeedsAPair) {
  const Assembly a = io::read_assembly_file(kDir + "puzzle.json");
  const AssemblyPlan p = plan_assembly(a);
  check_sequence(a, p.sequence);
  const std::size_t frame = index_of(a, "frame"), left = index_of(a, "left"),
                    right = index_of(a, "right");
  // No single part can leave along any direction: each cell's graph blocks each movable part.
  for (const NdbgCell& c : p.extended.cells)
    for (std::size_t i : {left, right}) {
      bool blocked = false;
      for (std::size_t j = 0; j < 3; ++j) blocked = blocked || (j != i && c.graph.blocks(j, i));
      EXPECT_TRUE(blocked) << a.parts[i].name << " leaves along " << to_string(c.cell.direction);
    }
  // The pair can: the first step removes both, straight up; then they come apart sideways.
  ASSERT_TRUE(p.sequence.disassemblable);
  ASSERT_EQ(p.sequence.steps.size(), 2U);
  EXPECT_EQ(p.sequence.steps[0].remove, (PartSet{left, right}));
  EXPECT_EQ(p.sequence.steps[0].from, (PartSet{frame}));
  EXPECT_EQ(p.sequence.steps[0].direction, (Vector{0, 1}));
  // Infinitesimally too, each piece is held by the others and the frame.
  for (const SeparatingMotion& m : p.motions)
    if (m.moving.size() == 1 && m.rest.size() == 2) {
      EXPECT_FALSE(m.accessible);
    }
}

TEST(Examples, SlidingLidThenTheGift) {
  const Assembly a = io::read_assembly_file(kDir + "sliding_lid.json");
  const AssemblyPlan p = plan_assembly(a);
  check_sequence(a, p.sequence);
  EXPECT_TRUE(p.extended.complete);
  EXPECT_TRUE(p.extended.exact);
  ASSERT_TRUE(p.sequence.disassemblable);
  ASSERT_EQ(p.sequence.steps.size(), 2U);
  EXPECT_EQ(names(a, p.sequence.steps[0].remove), std::vector<std::string>{"lid"});
  EXPECT_EQ(p.sequence.steps[0].direction, (Vector{0, -1, 0}));
  EXPECT_EQ(names(a, p.sequence.steps[1].remove), std::vector<std::string>{"gift"});
  // The lid slides out one way only: the only cell that frees it is (0, -1, 0).
  const std::size_t lid = index_of(a, "lid");
  for (const NdbgCell& c : p.extended.cells) {
    bool blocked = false;
    for (std::size_t j = 0; j < a.parts.size(); ++j)
      blocked = blocked || (j != lid && c.graph.blocks(j, lid));
    EXPECT_EQ(!blocked, c.cell.direction == (Vector{0, -1, 0})) << to_string(c.cell.direction);
  }
}

TEST(Examples, TowerComesApartInItsOneOrder) {
  const Assembly a = io::read_assembly_file(kDir + "tower.json");
  const AssemblyPlan p = plan_assembly(a);
  check_sequence(a, p.sequence);
  ASSERT_TRUE(p.sequence.disassemblable);
  const std::vector<std::string> order{"cap", "bar y", "bar x"};
  ASSERT_EQ(p.sequence.steps.size(), 3U);
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_EQ(names(a, p.sequence.steps[k].remove), std::vector<std::string>{order[k]});
  // In the whole assembly, only the cap can leave, in any cell.
  for (const NdbgCell& c : p.extended.cells)
    for (std::size_t i = 0; i < a.parts.size(); ++i) {
      if (a.parts[i].fixed || a.parts[i].name == "cap") continue;
      bool blocked = false;
      for (std::size_t j = 0; j < a.parts.size(); ++j)
        blocked = blocked || (j != i && c.graph.blocks(j, i));
      EXPECT_TRUE(blocked) << a.parts[i].name;
    }
}

// Guibas and Yao (1980): convex polygons in the plane can be taken apart one at a time by
// translations (indeed all along one direction).
TEST(GuibasYao, RandomConvexTilingsComeApartOnePartAtATime) {
  std::mt19937 rng(31);
  std::size_t parts = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Assembly a = random_tiling(rng, 1 + trial % 5);
    const AssemblyPlan p = plan_assembly(a);
    check_sequence(a, p.sequence);
    ASSERT_TRUE(p.sequence.disassemblable) << "trial " << trial;
    EXPECT_EQ(p.sequence.steps.size(), a.parts.size() - 1);
    for (const Step& st : p.sequence.steps) EXPECT_EQ(st.remove.size(), 1U) << "trial " << trial;
    parts += a.parts.size();
  }
  EXPECT_GT(parts, 800U);
}

// The graph of any direction is the graph of the cell it lies in (planar: found by its signs
// on the arrangement's planes; spatial, where cells of one graph and dimension are listed
// once: some listed cell's graph), a brute force over random rational directions.
void check_cells_brute_force(const Relations& r, const Ndbg& n, Motion motion, std::mt19937& rng) {
  const std::size_t dim = point_dim(r.space);
  if (dim == 3) {
    std::set<std::vector<std::pair<std::size_t, std::size_t>>> listed;
    for (const NdbgCell& c : n.cells) listed.insert(c.graph.arcs());
    std::uniform_int_distribution<int> d(-6, 6);
    for (int k = 0; k < 200; ++k) {
      const Vector v{d(rng), d(rng), d(rng)};
      if (v == Vector{0, 0, 0}) continue;
      EXPECT_EQ(listed.count(blocking_graph(r, motion, v).arcs()), 1U) << to_string(v);
    }
    return;
  }
  const Matrix planes =
      distinct_planes(motion == Motion::infinitesimal ? r.contact_normals() : r.sweep_planes());
  std::map<std::vector<int>, std::vector<const NdbgCell*>> by_signs;
  const auto signs = [&](const Vector& v) {
    std::vector<int> s;
    for (const Vector& h : planes) s.push_back(sign_of_dot(h, v));
    return s;
  };
  for (const NdbgCell& c : n.cells) by_signs[signs(c.cell.direction)].push_back(&c);
  std::uniform_int_distribution<int> d(-6, 6);
  for (int k = 0; k < 200; ++k) {
    Vector v(dim);
    for (auto& x : v) x = d(rng);
    if (std::all_of(v.begin(), v.end(), [](const Integer& x) { return x == 0; })) continue;
    const auto it = by_signs.find(signs(v));
    ASSERT_NE(it, by_signs.end()) << to_string(v) << " lies in no cell";
    const BlockingGraph g = blocking_graph(r, motion, v);
    const NdbgCell* cell = it->second[0];
    if (it->second.size() == 2) {  // a line's two directions
      Vector w = v;
      make_primitive(w);
      if (w != cell->cell.direction) cell = it->second[1];
    }
    EXPECT_EQ(g.arcs(), cell->graph.arcs()) << to_string(v);
  }
}

TEST(Ndbg, CellsAgainstBruteForceDirections) {
  std::mt19937 rng(32);
  for (const char* f :
       {"stack.json", "peg_in_hole.json", "puzzle.json", "sliding_lid.json", "tower.json"}) {
    SCOPED_TRACE(f);
    const Assembly a = io::read_assembly_file(kDir + f);
    const AssemblyPlan p = plan_assembly(a);
    check_cells_brute_force(p.relations, p.infinitesimal, Motion::infinitesimal, rng);
    check_cells_brute_force(p.relations, p.extended, Motion::extended, rng);
  }
  for (int trial = 0; trial < 10; ++trial) {
    const Assembly a = random_tiling(rng, 2 + trial % 3);
    const AssemblyPlan p = plan_assembly(a);
    check_cells_brute_force(p.relations, p.infinitesimal, Motion::infinitesimal, rng);
    check_cells_brute_force(p.relations, p.extended, Motion::extended, rng);
  }
}

// The same question asked through a scene: the part as the object, the other parts as the
// fixed environment, its contacts derived all at once by the geometry module.
void check_motion_against_analyze(const Assembly& a, const SeparatingMotion& m) {
  ASSERT_EQ(m.moving.size(), 1U);
  geometry::Geometry g;
  g.space = a.space;
  g.object = a.parts[m.moving[0]].shapes[0];
  for (std::size_t j : m.rest)
    for (const auto& s : a.parts[j].shapes) g.environment.push_back(s);
  Scene scene;
  scene.space = a.space;
  scene = geometry::with_derived_contacts(scene, g);
  const Analysis an = analyze(scene);
  EXPECT_EQ(m.accessible, an.accessible);
  EXPECT_EQ(m.accessible, !an.form_closure.closed);
  // The unions are equal: each piece of one lies in the union of the other... pieces of a
  // simplified union are its maximal cones, so here: the same cones.
  const auto same = [](const ConeUnion& x, const ConeUnion& y) {
    if (x.pieces().size() != y.pieces().size()) return false;
    for (const Cone& c : x.pieces()) {
      bool found = false;
      for (const Cone& d : y.pieces()) found = found || equals(c, d).equal;
      if (!found) return false;
    }
    return true;
  };
  EXPECT_TRUE(same(m.translations, an.translational)) << a.parts[m.moving[0]].name;
  EXPECT_TRUE(same(m.displacements.as_union().simplified(), an.displacement_set.as_union()))
      << a.parts[m.moving[0]].name;
}

TEST(Motions, AgreeWithAnalyzeOfThePartInItsEnvironment) {
  std::mt19937 rng(33);
  for (const char* f :
       {"stack.json", "peg_in_hole.json", "puzzle.json", "sliding_lid.json", "tower.json"}) {
    SCOPED_TRACE(f);
    const Assembly a = io::read_assembly_file(kDir + f);
    const AssemblyPlan p = plan_assembly(a);
    for (const SeparatingMotion& m : p.motions)
      if (m.moving.size() == 1 && a.parts[m.moving[0]].shapes.size() == 1)
        check_motion_against_analyze(a, m);
  }
  for (int trial = 0; trial < 20; ++trial) {
    const Assembly a = random_tiling(rng, 2 + trial % 4);
    const AssemblyPlan p = plan_assembly(a);
    for (const SeparatingMotion& m : p.motions)
      if (m.moving.size() == 1) check_motion_against_analyze(a, m);
  }
}

// A nonconvex mesh is cut into the cells of its face planes' arrangement that lie inside it:
// the peg in the OBJ block with a hole leaves along +z only, as the same block built from
// five boxes says, for every direction tried.
TEST(Meshes, NonconvexMeshSweepsAsItsBoxes) {
  const Assembly mesh = io::read_assembly_file(kDir + "peg_in_hole_mesh.json");
  const AssemblyPlan p = plan_assembly(mesh);
  EXPECT_TRUE(p.extended.exact);
  ASSERT_TRUE(p.sequence.disassemblable);
  ASSERT_EQ(p.sequence.steps.size(), 1U);
  EXPECT_EQ(p.sequence.steps[0].direction, (Vector{0, 0, 1}));
  Assembly boxes = mesh;
  boxes.parts[0].shapes.clear();
  const auto q = [](int x, int y, int z) {
    return geometry::Point{Rational(x), Rational(y), Rational(z)};
  };
  const std::vector<std::pair<geometry::Point, geometry::Point>> pieces{{q(-3, -3, -1), q(3, 3, 0)},
                                                                        {q(-3, -3, 0), q(-1, 3, 2)},
                                                                        {q(1, -3, 0), q(3, 3, 2)},
                                                                        {q(-1, -3, 0), q(1, -1, 2)},
                                                                        {q(-1, 1, 0), q(1, 3, 2)}};
  for (const auto& [lo, hi] : pieces)
    boxes.parts[0].shapes.push_back({"", geometry::box_polyhedron(lo, hi, "box")});
  // The oracle sweeps polyhedra whole: check the steps on the block's convex boxes.
  check_sequence(boxes, p.sequence);
  const Relations rm = pair_relations(mesh), rb = pair_relations(boxes);
  std::mt19937 rng(34);
  std::uniform_int_distribution<int> d(-3, 3);
  std::size_t free = 0;
  for (int k = 0; k < 400; ++k) {
    Vector v{d(rng), d(rng), d(rng)};
    if (k == 0) v = {0, 0, 2};
    if (v == Vector{0, 0, 0}) continue;
    const bool up = v[0] == 0 && v[1] == 0 && v[2] > 0;
    EXPECT_EQ(blocks_extended(rm, 0, 1, v), !up) << to_string(v);
    EXPECT_EQ(blocks_extended(rb, 0, 1, v), !up) << to_string(v);
    EXPECT_EQ(blocks_infinitesimally(rm, 0, 1, v), blocks_infinitesimally(rb, 0, 1, v))
        << to_string(v);
    free += up;
  }
  EXPECT_GT(free, 0U);
}

TEST(Sequence, BlockedAssemblyListsItsGroup) {
  // The puzzle's two pieces without the frame's opening: a closed frame around them cannot
  // be a simple polygon, so lock them by a fixed lid over the opening instead.
  Assembly a = io::read_assembly_file(kDir + "puzzle.json");
  Part lid;
  lid.name = "lid";
  lid.fixed = true;
  lid.shapes.push_back({"lid", geometry::box_polygon({Rational(-4), Rational(5)},
                                                     {Rational(4), Rational(6)}, "lid")});
  a.parts.push_back(lid);
  const AssemblyPlan p = plan_assembly(a);
  check_sequence(a, p.sequence);
  EXPECT_FALSE(p.sequence.disassemblable);
  EXPECT_TRUE(p.sequence.decided);  // planar sweeps are exact: no sequence exists
  EXPECT_TRUE(p.sequence.steps.empty());
  ASSERT_EQ(p.sequence.blocked.size(), 1U);
  EXPECT_EQ(p.sequence.blocked[0].size(), 4U);
}

}  // namespace
}  // namespace polycone::assembly
