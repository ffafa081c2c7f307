// Soft-finger contacts ("soft": true, "torsion": gamma): the classical pair of antipodal
// fingers on a box, force-closed when soft and not when hard; the torsion in the CWC and in
// the quality; the scene keys' errors, each naming its JSON path.
#include <gtest/gtest.h>

#include <sstream>

#include "polycone/analysis/analyze.hpp"
#include "polycone/analysis/forces.hpp"
#include "polycone/analysis/quality.hpp"
#include "polycone/analysis/resists.hpp"
#include "polycone/cone/decisions.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/io/scene_json.hpp"

namespace polycone {
namespace {

// Two fingers at the centres of opposite faces of the box [-1, 1]^3, mu = 1/2, from
// geometry; soft fingers of torsion 1/10 when `soft`.
io::SceneFile antipodal_box_file(bool soft) {
  return io::parse_scene(std::string(R"({"polycone": 1, "space": "spatial", "friction": "1/2", )") +
                             (soft ? R"("soft": true, "torsion": "1/10", )" : "") +
                             R"("object": {"box": [[-1, -1, -1], [1, 1, 1]]},
                            "fingers": [{"name": "L", "point": [-1, 0, 0]},
                                        {"name": "R", "point": [1, 0, 0]}]})",
                         "box.json");
}

Scene antipodal_box(bool soft) { return io::scene_with_contacts(antipodal_box_file(soft)); }

TEST(SoftFingers, AntipodalPairOnABoxIsForceClosedOnlyWhenSoft) {
  const Scene soft = antipodal_box(true), hard = antipodal_box(false);
  ASSERT_EQ(soft.contacts.size(), 2u);
  EXPECT_TRUE(soft.contacts[0].soft);
  EXPECT_EQ(soft.contacts[1].torsion_of(), Rational(1, 10));
  EXPECT_FALSE(hard.contacts[0].soft);

  const ForceClosure fs = force_closure(soft), fh = force_closure(hard);
  EXPECT_TRUE(fs.closed);
  EXPECT_TRUE(fs.determined);
  EXPECT_FALSE(fh.closed);
  EXPECT_TRUE(fh.determined);
  // the hard pair's certificate: a wrench no contact force balances, the torque about x
  ASSERT_EQ(fh.unbalanced_wrench.size(), 6u);
  EXPECT_EQ(fh.unbalanced_wrench[0], 0);
  EXPECT_NE(fh.unbalanced_wrench[3], 0);
  // analyze says the same (its frictionless shortcut must not apply to soft contacts)
  EXPECT_TRUE(analyze(soft).force_closure.closed);
  EXPECT_FALSE(analyze(hard).force_closure.closed);
  // form closure is kinematics: neither pair holds the box without friction
  EXPECT_FALSE(analyze(soft).form_closure.closed);

  EXPECT_GT(epsilon_quality(soft).epsilon, 0);
  EXPECT_EQ(epsilon_quality(hard).epsilon, 0);

  // the torque about the fingers' line: in the soft pair's CWC only
  const Vector torque{0, 0, 0, 1, 0, 0};
  EXPECT_TRUE(contains(contact_wrench_cone(soft), torque).contains);
  EXPECT_FALSE(contains(contact_wrench_cone(hard), torque).contains);
  const std::vector<Rational> w{0, 0, 0, 1, 0, 0};
  EXPECT_TRUE(resists(soft, w).resists);
  EXPECT_FALSE(resists(hard, w).resists);
}

// Frictionless soft fingers press and twist but cannot pull sideways: two are not closed,
// while their torsion still resists the torque about their line.
TEST(SoftFingers, FrictionlessSoftPairIsNotClosed) {
  const Scene s = io::load_scene(R"({"polycone": 1, "space": "spatial", "soft": true,
      "torsion": 1, "contacts": [{"point": [-1, 0, 0], "normal": [-1, 0, 0]},
                                 {"point": [1, 0, 0], "normal": [1, 0, 0]}]})",
                                 "pair.json");
  const ForceClosure f = force_closure(s);
  EXPECT_FALSE(f.closed);
  EXPECT_EQ(f.decided_by, "frictionless (soft contacts' torsion exact)");
  EXPECT_TRUE(resists(s, {0, 0, 0, 1, 0, 0}).resists);
  EXPECT_TRUE(resists(s, {0, 0, 0, -1, 0, 0}).resists);
  EXPECT_FALSE(resists(s, {0, 1, 0, 0, 0, 0}).resists);
}

// The linearized model exactly: a soft contact's generators are [f; x cross f +- gamma
// (f . n) n / |n|^2], here with a normal of length 2.
TEST(SoftFingers, SoftWrenchIsTheLinearizedModel) {
  const std::vector<Rational> x{1, 2, 3}, n{0, 0, 2}, f{1, 0, 4};
  const std::vector<Rational> w = soft_wrench(x, f, n, Rational(1, 2));
  // x cross f = (8, -1, -2); f . n^ = 4 (the normal force), the torsion 1/2 * 4 along z
  EXPECT_EQ(w, (std::vector<Rational>{1, 0, 4, 8, -1, 0}));
}

void expect_error(const std::string& json, const std::string& message) {
  try {
    io::load_scene(json, "bad.json");
    ADD_FAILURE() << "no error for " << json;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("bad.json: ", 0), 0u) << e.what();
  }
}

TEST(SoftFingers, BadInputNamesTheJsonPath) {
  const std::string spatial = R"({"polycone": 1, "space": "spatial", "contacts": [)";
  const std::string point = R"({"point": [0, 0, 0], "normal": [1, 0, 0], )";
  expect_error(spatial + point + R"("soft": "yes", "torsion": 1}]})",
               "contacts[0].soft: expected true or false, got the string \"yes\"");
  expect_error(spatial + point + R"("soft": true, "torsion": -1}]})",
               "contacts[0].torsion: must be >= 0, got -1");
  expect_error(spatial + point + R"("soft": true, "torsion": "abc"}]})", "contacts[0].torsion");
  expect_error(spatial + point + R"("soft": true}]})", "contacts[0]: a soft contact needs");
  expect_error(spatial + point + R"("torsion": 1}]})",
               "contacts[0].torsion: a torsion coefficient needs \"soft\": true");
  expect_error(R"({"polycone": 1, "space": "planar", "contacts": [{"point": [0, 0],
      "normal": [1, 0], "soft": true, "torsion": 1}]})",
               "contacts[0].soft: soft-finger contacts are spatial only");
  expect_error(R"({"polycone": 1, "space": "planar", "soft": true, "contacts": []})",
               "soft: soft-finger contacts are spatial only");
  expect_error(spatial + R"(], "torsion": -2})", "torsion: must be >= 0");
  expect_error(spatial + R"(], "torque_scale": 0})", "torque_scale: must be > 0");
  expect_error(spatial + R"(], "torque_scale": "-1/2"})", "torque_scale: must be > 0");
  expect_error(spatial + R"(], "torque_scale": "x"})", "torque_scale: ");
  expect_error(spatial + R"(], "torque_scale": [1]})", "torque_scale: expected a number");
  expect_error(spatial + R"(], "centroid": [1, 2]})", "centroid: expected 3 numbers");
  expect_error(spatial + R"(], "centriod": [1, 2, 3]})", "did you mean 'centroid'?");
  // the library's own check, for scenes built in C++
  Scene s;
  s.space = Space::planar;
  Contact c;
  c.point = {0, 0};
  c.normals = {{1, 0}};
  c.soft = true;
  c.torsion = Rational(1);
  s.contacts = {c};
  EXPECT_THROW(validate(s), InputError);
}

// `polycone contacts` writes soft contacts and the centroid, so the plain scene it writes
// reads back to the same statics.
TEST(SoftFingers, WrittenSceneKeepsSoftContactsAndTheCentroid) {
  const io::SceneFile file = antipodal_box_file(true);
  const Scene soft = io::scene_with_contacts(file);
  const QualityFrame frame = io::quality_frame(file);
  std::ostringstream out;
  io::write_scene_json(out, soft, frame);
  const io::SceneFile back_file = io::parse_scene(out.str(), "written.json");
  const Scene back = io::scene_with_contacts(back_file);
  ASSERT_EQ(back.contacts.size(), 2u);
  EXPECT_TRUE(back.contacts[0].soft);
  EXPECT_EQ(back.contacts[0].torsion_of(), Rational(1, 10));
  ASSERT_TRUE(frame.centroid.has_value());
  ASSERT_TRUE(back_file.centroid.has_value());
  EXPECT_EQ(*back_file.centroid, *frame.centroid);
  EXPECT_TRUE(force_closure(back).closed);
}

}  // namespace
}  // namespace polycone
