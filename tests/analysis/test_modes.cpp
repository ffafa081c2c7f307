// Contact modes (analysis/modes.hpp): known counts derived by hand, every witness checked
// exactly against the mode it claims, a brute force over every subset of contacts by exact
// LPs (modes_oracle.hpp), and invariance under rigid motions.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <string>

#include "modes_oracle.hpp"
#include "polycone/analysis/modes.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/io/scene_json.hpp"
#include "support/random_contact_scenes.hpp"

namespace polycone {
namespace {

using testing::RVec;

Scene example(const std::string& file) {
  return io::load_scene_file(std::string(POLYCONE_SOURCE_DIR) + "/examples/" + file);
}

ContactModes modes_of(const Scene& s, bool friction = false) {
  ModesOptions o;
  o.friction = friction;
  return contact_modes(s, o);
}

std::set<std::vector<std::size_t>> contacting_sets(const ContactModes& m) {
  std::set<std::vector<std::size_t>> out;
  for (const auto& mode : m.modes) out.insert(mode.contacting);
  return out;
}

int sign_of(const Rational& x) { return sgn(x); }

// The witness realizes its mode: g_i = 0 exactly on the contacting contacts, < 0 elsewhere;
// an "all" contact's tight normals are those at 0; the tangential signs are as stated.
void expect_witness(const Scene& s, const ContactMode& m) {
  const RVec dq = testing::to_r(m.twist);
  std::size_t a = 0;
  for (std::size_t i = 0; i < s.contacts.size(); ++i) {
    const Contact& c = s.contacts[i];
    const Rational g = testing::gap_rate(s.space, c, dq);
    const bool contacting = a < m.contacting.size() && m.contacting[a] == i;
    if (!contacting) {
      EXPECT_LT(g, 0) << "contact " << i << " should separate";
      continue;
    }
    EXPECT_EQ(g, 0) << "contact " << i << " should stay in contact";
    const auto rates = testing::normal_rates(s.space, c, dq);
    if (c.combine == Combine::all && c.normals.size() > 1) {
      std::vector<std::size_t> tight;
      for (std::size_t k = 0; k < rates.size(); ++k)
        if (rates[k] == 0) tight.push_back(k);
      EXPECT_EQ(tight, m.tight_normals[a]);
    }
    if (!m.sliding.empty()) {
      const ContactSliding& sl = m.sliding[a];
      EXPECT_EQ(sl.contact, i);
      const RVec v = testing::point_velocity(s.space, c.point, dq);
      if (sl.sticking()) {
        for (const auto& x : v) EXPECT_EQ(x, 0) << "contact " << i << " should stick";
      } else {
        EXPECT_EQ(rates[sl.normal], 0);
        const auto t = testing::tangents(s.space, c.normals[sl.normal]);
        ASSERT_EQ(t.size(), sl.signs.size());
        for (std::size_t k = 0; k < t.size(); ++k)
          EXPECT_EQ(sign_of(testing::dot_r(t[k], v)), sl.signs[k]) << "contact " << i;
      }
    }
    ++a;
  }
}

void expect_witnesses(const Scene& s, const ContactModes& m) {
  for (const auto& mode : m.modes) expect_witness(s, mode);
}

std::string sliding_text(const ContactMode& m) {
  std::string out;
  for (const auto& s : m.sliding) {
    out += std::to_string(s.contact) + ":";
    for (int x : s.signs) out += x == 0 ? "0" : x > 0 ? "+" : "-";
    out += " ";
  }
  return out;
}

// A scene whose admissible set is one ray: two modes, every contact in contact (dq = 0, all
// sticking), and the ray's, with its contacting set and (when given) its slidings.
ContactModes expect_two_modes(const Scene& s, const std::vector<std::size_t>& moving,
                              const std::string& sliding) {
  const ContactModes m = modes_of(s, true);
  EXPECT_EQ(m.contacting_modes, 2u);
  if (m.modes.size() != 2u) {
    ADD_FAILURE() << m.modes.size() << " modes";
    return m;
  }
  EXPECT_EQ(m.modes[0].contacting.size(), s.contacts.size());
  EXPECT_EQ(m.modes[1].contacting, moving);
  if (!sliding.empty()) {
    EXPECT_EQ(sliding_text(m.modes[1]), sliding);
  }
  expect_witnesses(s, m);
  return m;
}

// ---- known answers ------------------------------------------------------------------------

// A planar block on a line at (-1, 0) and (1, 0), normals (0, -1): d = (0, -1, +-1), so
// A = {dq | dy >= |dtheta|}: the line dx (both stay in contact: sliding along the table),
// two facets (tipping about one corner, the other lifting) and the interior (lifting off):
// 4 modes. With friction both contacts move at dx: the line splits by its sign (3 cells), and
// a corner tipped about has point velocity (dx, 0), sign of dx again (3 cells each), plus
// the lift-off: 3 + 3 + 3 + 1 = 10.
TEST(Modes, PlanarBlockOnALine) {
  const Scene s = example("modes/box_on_table.json");
  const ContactModes m = modes_of(s);
  EXPECT_EQ(m.contacting_modes, 4u);
  const std::set<std::vector<std::size_t>> expected = {{0, 1}, {0}, {1}, {}};
  EXPECT_EQ(contacting_sets(m), expected);
  expect_witnesses(s, m);
  const ContactModes f = modes_of(s, true);
  EXPECT_EQ(f.contacting_modes, 4u);
  EXPECT_EQ(f.modes.size(), 10u);
  expect_witnesses(s, f);
  // both contacts always slide the same way: never one left and one right
  for (const auto& mode : f.modes)
    if (mode.sliding.size() == 2) {
      EXPECT_EQ(mode.sliding[0].signs, mode.sliding[1].signs);
    }
}

// A cube [-1,1]^2 x [0,2] on a plane at its four bottom corners, normal (0,0,-1): each corner
// gives dz >= x_i dthy - y_i dthx. The lineality space is (dx, dy, dthz) (3 dims); modulo it,
// A is the cone over a square in (dz, dthx, dthy): its faces are the apex (all four
// corners stay: sliding in the plane), 4 rays (rolling about a bottom edge: its two corners
// stay), 4 facets (pivoting on one corner) and the interior (lifting): 1 + 4 + 4 + 1 = 10.
// With friction, the all-contacting mode is the space (dx, dy, dthz), where corner (x, y)
// moves at (dx - dthz y, dy + dthz x): its sign cells are those of the 4 planes
// dx = +-dthz, dy = +-dthz, in general position through 0 in R^3: 1 point, 12 rays
// (2 per pair of planes), 24 sectors (each plane cut by 3 lines into 6) and
// 4 * 3 + 2 = 14 regions, so 51 cells (Euler: 12 - 24 + 14 = 2 on the sphere).
TEST(Modes, CubeOnAPlane) {
  const Scene s = example("modes/cube_on_plane.json");
  const ContactModes m = modes_of(s);
  EXPECT_EQ(m.contacting_modes, 10u);
  std::map<std::size_t, std::size_t> by_size;
  for (const auto& mode : m.modes) ++by_size[mode.contacting.size()];
  EXPECT_EQ(by_size, (std::map<std::size_t, std::size_t>{{4, 1}, {2, 4}, {1, 4}, {0, 1}}));
  // the pairs are the four edges of the bottom square, never a diagonal
  for (const auto& mode : m.modes)
    if (mode.contacting.size() == 2) {
      EXPECT_EQ((mode.contacting[1] - mode.contacting[0]) % 2, 1u);
    }
  expect_witnesses(s, m);
  const ContactModes f = modes_of(s, true);
  std::size_t all_four = 0;
  for (const auto& mode : f.modes) all_four += mode.contacting.size() == 4;
  EXPECT_EQ(all_four, 51u);
  expect_witnesses(s, f);
  // the same box from its geometry (a face-face patch: its four corners)
  const ContactModes g = modes_of(example("geometry/box_on_table.json"));
  EXPECT_EQ(g.contacting_modes, 10u);
}

// A planar box [0,2] x [0,1] in a corner: floor (0,0) a: dy >= 0, floor (2,0) b:
// dy + 2 dtheta >= 0, wall (0,0) c: dx >= 0, wall (0,1) d: dx - dtheta >= 0. Pointed, with
// rays (1,0,0) [a b], (1,0,1) [a d], (0,2,-1) [b c], (0,1,0) [c d] (the other pairs give
// only 0), so the facets a, b, c, d each hold two rays: 1 + 4 + 4 + 1 = 10 modes. With
// friction every mode has one sliding pattern (each ray is one direction, and on each facet
// the tight contact's tangential velocity has one sign): still 10.
TEST(Modes, PlanarBoxInACorner) {
  const Scene s = example("modes/box_in_corner.json");
  const ContactModes m = modes_of(s);
  EXPECT_EQ(m.contacting_modes, 10u);
  const std::set<std::vector<std::size_t>> expected = {{0, 1, 2, 3}, {0, 1}, {0, 3}, {1, 2}, {2, 3},
                                                       {0},          {1},    {2},    {3},    {}};
  EXPECT_EQ(contacting_sets(m), expected);
  expect_witnesses(s, m);
  const ContactModes f = modes_of(s, true);
  EXPECT_EQ(f.modes.size(), 10u);
  expect_witnesses(s, f);
}

// A planar peg in a tight hole: the walls at two heights fix dx and dtheta, the bottom
// allows dy >= 0: A is the ray (0, 1, 0). Modes: all in contact (dq = 0) and the walls alone
// (lifting out). With friction the lift slides the left wall's contacts right (tangent
// (0, -1)) and the right wall's left (tangent (0, 1)): still 2.
TEST(Modes, PegInHole) {
  expect_two_modes(example("modes/peg_in_hole.json"), {2, 3, 4, 5}, "2:- 3:- 4:+ 5:+ ");
  // the spatial peg of examples/scenes: the same two modes, 16 wall contacts sliding up
  // (every wall's t2 is +z: (1,0,0) x (0,1,0), (-1,0,0) x (0,-1,0), ...)
  const ContactModes q =
      expect_two_modes(example("scenes/peg_in_hole.json"),
                       {4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19}, "");
  for (const auto& sl : q.modes[1].sliding) EXPECT_EQ(sl.signs, (std::vector<int>{0, 1}));
}

// Fig. 5: d1 = (0,1,1), d3 = (0,-1,0), d4 = (0,-1,-2) and P2 "any" of (-1,1,-2), (-1,-1,2).
// P1, P3, P4 force dy + dtheta <= 0 <= dy and dy + 2 dtheta >= 0, so dy = dtheta = 0; then
// P2 needs -dx <= 0. A is the ray (1,0,0), where P2's rates are both -dx < 0. Modes: all in
// contact (dq = 0), and P1, P3, P4 sliding to +x while P2 separates. With friction, P1 (normal
// up, tangent (-1,0)) slides right, P3 and P4 (normal down, tangent (1,0)) left.
TEST(Modes, PaperFig5) {
  const ContactModes m = expect_two_modes(example("scenes/fig5.json"), {0, 2, 3}, "0:- 2:+ 3:+ ");
  EXPECT_EQ(m.pieces, 2u);
}

// A finger in a concave corner ("all") with the floor: the modes keep which of the corner's
// normals stay tight, one to one with the faces of A.
TEST(Modes, ConcaveCornerKeepsTightNormals) {
  const Scene s = example("scenes/block_in_corner.json");
  const ContactModes m = modes_of(s, true);
  expect_witnesses(s, m);
  const auto brute = testing::brute_contacting_sets(s);
  EXPECT_EQ(contacting_sets(m), brute);
  std::set<std::pair<std::vector<std::size_t>, std::vector<std::vector<std::size_t>>>> keys;
  for (const auto& mode : modes_of(s).modes) keys.insert({mode.contacting, mode.tight_normals});
  EXPECT_EQ(keys.size(), modes_of(s).modes.size());
}

TEST(Modes, BoxInARoomCornerAgreesWithBruteForce) {
  const Scene s = example("modes/cube_in_corner.json");
  const ContactModes m = modes_of(s);
  EXPECT_EQ(contacting_sets(m), testing::brute_contacting_sets(s));
  EXPECT_EQ(m.contacting_modes, m.modes.size());
  expect_witnesses(s, m);
}

TEST(Modes, FormClosureHasOneMode) {
  const Scene s = example("scenes/square_4_contacts.json");
  const ContactModes m = modes_of(s, true);
  ASSERT_EQ(m.modes.size(), 1u);
  EXPECT_EQ(m.modes[0].contacting.size(), s.contacts.size());
  for (const auto& x : m.modes[0].twist) EXPECT_EQ(x, 0);
}

TEST(Modes, LimitIsALimitError) {
  ModesOptions o;
  o.max_modes = 3;
  EXPECT_THROW(contact_modes(example("modes/box_in_corner.json"), o), LimitError);
  o.friction = true;
  o.max_modes = 9;
  EXPECT_THROW(contact_modes(example("modes/box_on_table.json"), o), LimitError);
}

// ---- random scenes against the brute force -------------------------------------------------

Rational q(long num, long den) {
  Rational r(num, den);
  r.canonicalize();
  return r;
}

using testing::random_contact_scene;
using testing::small_integer;

// The modes against the brute force over subsets, and their witnesses; returns the count.
std::size_t agrees_with_brute_force(const Scene& s, int trial) {
  const ContactModes m = modes_of(s);
  EXPECT_EQ(contacting_sets(m), testing::brute_contacting_sets(s)) << "trial " << trial;
  EXPECT_EQ(m.modes.size(), m.contacting_modes);
  expect_witnesses(s, m);
  return m.modes.size();
}

TEST(Modes, RandomPlanarScenesAgreeWithBruteForce) {
  std::mt19937_64 rng(17);
  std::size_t rich = 0;  // scenes with more than the two trivial modes
  for (int trial = 0; trial < 40; ++trial) {
    const Scene s =
        random_contact_scene(rng, Space::planar, 2 + static_cast<std::size_t>(trial) % 9);
    rich += agrees_with_brute_force(s, trial) > 2;
  }
  EXPECT_GE(rich, 5u);
}

TEST(Modes, RandomSpatialScenesAgreeWithBruteForce) {
  std::mt19937_64 rng(1717);
  std::size_t rich = 0;  // scenes with more than the two trivial modes
  for (int trial = 0; trial < 24; ++trial) {
    const Scene s =
        random_contact_scene(rng, Space::spatial, 3 + static_cast<std::size_t>(trial) % 8);
    rich += agrees_with_brute_force(s, trial) > 2;
  }
  EXPECT_GE(rich, 5u);
}

TEST(Modes, RandomAnyContactsAgreeWithBruteForce) {
  std::mt19937_64 rng(99);
  std::size_t rich = 0;  // scenes with more than the two trivial modes
  for (int trial = 0; trial < 20; ++trial) {
    Scene s = random_contact_scene(rng, Space::planar, 3 + static_cast<std::size_t>(trial) % 4);
    // one or two contacts become convex vertices: "any" of their normal and the normal
    // turned by 45 degrees either way (an adjacent face of the vertex)
    for (std::size_t i = 0; i < 1 + static_cast<std::size_t>(trial) % 2; ++i) {
      Contact& c = s.contacts[i];
      const Rational turn = rng() % 2 ? 1 : -1;
      const auto& n = c.normals[0];
      c.normals.push_back({n[0] - turn * n[1], n[1] + turn * n[0]});
      c.combine = Combine::any;
    }
    rich += agrees_with_brute_force(s, trial) > 2;
  }
  EXPECT_GE(rich, 5u);
}

TEST(Modes, RandomPlanarSlidingAgreesWithBruteForce) {
  std::mt19937_64 rng(4242);
  for (int trial = 0; trial < 24; ++trial) {
    const Scene s =
        random_contact_scene(rng, Space::planar, 2 + static_cast<std::size_t>(trial) % 4);
    const ContactModes f = modes_of(s, true);
    std::set<std::pair<std::vector<std::size_t>, std::vector<int>>> got;
    for (const auto& mode : f.modes) {
      std::vector<int> signs;
      for (const auto& sl : mode.sliding) signs.push_back(sl.signs[0]);
      got.insert({mode.contacting, signs});
    }
    EXPECT_EQ(got, testing::brute_planar_slidings(s)) << "trial " << trial;
    EXPECT_EQ(got.size(), f.modes.size());
    expect_witnesses(s, f);
  }
}

// An "any" contact with opposite normals n and -n (a finger on a knife edge): its gap rate is
// -|d . dq|, so it is in contact exactly where d . dq = 0, and there it sticks or slides
// left or right of n. Its two pieces (n chosen, -n chosen) meet on that whole hyperplane, so
// every cell of it is found twice, once with each normal's tangent, which points the other
// way: each must be reported once. The brute force (modes_oracle.hpp) reads every sliding
// with normal 0's tangent.
// Each mode's slidings read with normal 0's tangent, at its witness.
std::pair<std::vector<std::size_t>, std::vector<int>> knife_signature(const Scene& s,
                                                                      const ContactMode& mode) {
  std::vector<int> signs;
  const RVec dq = testing::to_r(mode.twist);
  for (const auto i : mode.contacting) {
    const Contact& c = s.contacts[i];
    const RVec v = testing::point_velocity(s.space, c.point, dq);
    signs.push_back(sign_of(testing::dot_r(testing::tangents(s.space, c.normals[0])[0], v)));
  }
  return {mode.contacting, signs};
}

TEST(Modes, KnifeEdgeCellsAreReportedOnce) {
  // alone: in contact (sticking, left, right) or separated: 4 sticking/sliding modes
  Scene knife;
  knife.space = Space::planar;
  Contact c;
  c.point = {1, 2};
  c.normals = {{0, 1}, {0, -1}};
  c.combine = Combine::any;
  knife.contacts = {c};
  const ContactModes alone = modes_of(knife, true);
  EXPECT_EQ(alone.contacting_modes, 2u);
  EXPECT_EQ(alone.modes.size(), 4u);
  expect_witnesses(knife, alone);
  std::set<std::pair<std::vector<std::size_t>, std::vector<int>>> got;
  for (const auto& mode : alone.modes) got.insert(knife_signature(knife, mode));
  EXPECT_EQ(got.size(), alone.modes.size());
  EXPECT_EQ(got, testing::brute_planar_slidings(knife));

  // random planar scenes where one or two contacts become knife edges
  std::mt19937_64 rng(2626);
  for (int trial = 0; trial < 16; ++trial) {
    Scene s = random_contact_scene(rng, Space::planar, 2 + static_cast<std::size_t>(trial) % 3);
    for (std::size_t i = 0; i < 1 + static_cast<std::size_t>(trial) % 2; ++i) {
      Contact& k = s.contacts[i];
      const auto n = k.normals[0];
      k.normals = {n, {-n[0], -n[1]}};
      k.combine = Combine::any;
    }
    const ContactModes f = modes_of(s, true);
    std::set<std::pair<std::vector<std::size_t>, std::vector<int>>> seen;
    for (const auto& mode : f.modes) seen.insert(knife_signature(s, mode));
    EXPECT_EQ(seen.size(), f.modes.size()) << "trial " << trial << ": a cell reported twice";
    EXPECT_EQ(seen, testing::brute_planar_slidings(s)) << "trial " << trial;
    expect_witnesses(s, f);
  }
}

// ---- invariance under rigid motions ---------------------------------------------------------

Scene moved(const Scene& s, const std::vector<RVec>& rotation, const RVec& translation) {
  Scene out = s;
  auto rotate = [&](const RVec& v) {
    RVec r(v.size(), Rational(0));
    for (std::size_t i = 0; i < v.size(); ++i)
      for (std::size_t j = 0; j < v.size(); ++j) r[i] += rotation[i][j] * v[j];
    return r;
  };
  for (Contact& c : out.contacts) {
    c.point = rotate(c.point);
    for (std::size_t j = 0; j < c.point.size(); ++j) c.point[j] += translation[j];
    for (auto& n : c.normals) n = rotate(n);
  }
  return out;
}

// Contacting sets, and the planar slidings, are the same after a rigid motion; spatial
// sliding cells depend on the tangent axes (fixed in the frame), so there the sticking
// pattern is compared.
std::set<std::string> signature(const ContactModes& m, bool planar) {
  std::set<std::string> out;
  for (const auto& mode : m.modes) {
    std::string key;
    for (auto i : mode.contacting) key += std::to_string(i) + ",";
    key += "|";
    for (const auto& sl : mode.sliding)
      key += planar ? sliding_text(ContactMode{{}, {}, {sl}, {}}) : sl.sticking() ? "s" : "m";
    out.insert(key);
  }
  return out;
}

TEST(Modes, InvariantUnderRigidMotions) {
  const std::vector<RVec> planar_rotation = {{q(3, 5), q(-4, 5)}, {q(4, 5), q(3, 5)}};
  // the rotation of the quaternion (1, 1, 2, 3), |q|^2 = 15
  const std::vector<RVec> spatial_rotation = {{q(-11, 15), q(-2, 15), q(10, 15)},
                                              {q(10, 15), q(-5, 15), q(10, 15)},
                                              {q(2, 15), q(14, 15), q(5, 15)}};
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 12; ++trial) {
    const bool planar = trial % 2 == 0;
    const Scene s =
        trial < 4
            ? example(planar ? "modes/box_in_corner.json" : "modes/cube_on_plane.json")
            : random_contact_scene(rng, planar ? Space::planar : Space::spatial, planar ? 5 : 4);
    const Scene t = planar ? moved(s, planar_rotation, {q(7, 3), -5})
                           : moved(s, spatial_rotation, {1, q(-2, 7), 4});
    const ContactModes a = modes_of(s, true), b = modes_of(t, true);
    EXPECT_EQ(a.contacting_modes, b.contacting_modes) << "trial " << trial;
    EXPECT_EQ(signature(a, planar), signature(b, planar)) << "trial " << trial;
    expect_witnesses(t, b);
  }
}

}  // namespace
}  // namespace polycone
