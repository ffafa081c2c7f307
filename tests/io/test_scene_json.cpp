// Scene files (polycone/io/scene_json.hpp): exact numbers past a double's range, the friction
// keys, and the messages for bad files (each names the source and the JSON path or the line
// and column).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <variant>

#include "polycone/core/errors.hpp"
#include "polycone/io/scene_json.hpp"

namespace polycone {
namespace {

namespace fs = std::filesystem;

Integer power_of_ten(unsigned long k) {
  Integer p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, k);
  return p;
}

// A planar scene with the given contacts and extra top-level members.
std::string planar(const std::string& contacts, const std::string& extra = "") {
  return "{\"polycone\": 1, \"space\": \"planar\"" + extra + ", \"contacts\": [" + contacts + "]}";
}

std::string spatial(const std::string& contacts, const std::string& extra = "") {
  return "{\"polycone\": 1, \"space\": \"spatial\"" + extra + ", \"contacts\": [" + contacts + "]}";
}

// The message of the InputError that parsing `text` as "s.json" throws ("" if none).
std::string error_of(const std::string& text) {
  try {
    io::load_scene(text, "s.json");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << text.substr(0, 200);
  return "";
}

TEST(SceneNumbers, ExactBeyondADouble) {
  const Scene s = io::load_scene(
      planar("{\"point\": [1e400, \"1e-400\"], \"normal\": [\"-2.5E+400\", 1e-400]}"), "s.json");
  ASSERT_EQ(s.contacts.size(), 1u);
  EXPECT_EQ(s.contacts[0].point[0], Rational(power_of_ten(400)));
  EXPECT_EQ(s.contacts[0].point[1], Rational(Integer(1), power_of_ten(400)));
  EXPECT_EQ(s.contacts[0].normals[0][0], Rational(-25 * power_of_ten(399)));
  EXPECT_EQ(s.contacts[0].normals[0][1], Rational(Integer(1), power_of_ten(400)));
}

TEST(SceneNumbers, LongDecimalIsRead) {
  // 5,001 digits: finite, and read exactly
  const std::string digits = "1." + std::string(4999, '0') + "1";
  const Scene s =
      io::load_scene(planar("{\"point\": [" + digits + ", 0], \"normal\": [0, 1]}"), "s.json");
  EXPECT_EQ(s.contacts[0].point[0], 1 + Rational(Integer(1), power_of_ten(5000)));
}

TEST(SceneNumbers, LimitsAreNamed) {
  EXPECT_EQ(error_of(planar("{\"point\": [1e100001, 0], \"normal\": [0, 1]}")),
            "s.json: contacts[0].point[0]: '1e100001' has an exponent out of range, beyond "
            "polycone's limit of 100000 in magnitude");
  EXPECT_EQ(error_of(planar("{\"point\": [0, 0], \"normal\": [0, \"1e-100001\"]}")),
            "s.json: contacts[0].normal[1]: '1e-100001' has an exponent out of range, beyond "
            "polycone's limit of 100000 in magnitude");
  const std::string many(kMaxNumberDigits + 1, '3');
  EXPECT_EQ(error_of(planar("{\"point\": [" + many + ", 0], \"normal\": [0, 1]}")),
            "s.json: contacts[0].point[0]: '" + std::string(40, '3') +
                "...' has more digits than polycone's limit of 1000000 for one number");
  EXPECT_EQ(error_of(planar("{\"point\": [\"abc\", 0], \"normal\": [0, 1]}")),
            "s.json: contacts[0].point[0]: 'abc' is not a finite number (use an integer, a "
            "decimal or \"p/q\")");
}

TEST(SceneVersion, MustBeTheNumberOne) {
  EXPECT_EQ(error_of("{\"polycone\": \"1\", \"space\": \"planar\", \"contacts\": []}"),
            "s.json: polycone: the format version must be the number 1, not the string \"1\"");
  EXPECT_EQ(error_of("{\"polycone\": true, \"space\": \"planar\", \"contacts\": []}"),
            "s.json: polycone: the format version must be the number 1, got a boolean");
  EXPECT_EQ(error_of("{\"polycone\": 2, \"space\": \"planar\", \"contacts\": []}"),
            "s.json: polycone: unsupported format version 2 (this polycone reads 1)");
  EXPECT_EQ(io::load_scene("{\"polycone\": 1.0, \"space\": \"planar\", \"contacts\": []}", "s.json")
                .contacts.size(),
            0u);  // the number 1, however spelled
}

TEST(SceneFriction, SceneDefaultAndContactOverrides) {
  const Scene s = io::load_scene(
      spatial("{\"point\": [0, 0, 0], \"normal\": [0, 0, 1]},"
              "{\"point\": [1, 0, 0], \"normal\": [0, 0, 1], \"friction\": 0.25},"
              "{\"point\": [0, 1, 0], \"normal\": [0, 0, 1], \"friction\": 0},"
              "{\"point\": [0, 0, 1], \"normal\": [1, 0, 0], \"friction_edges\": 12}",
              ", \"friction\": \"1/2\", \"friction_edges\": 6"),
      "s.json");
  ASSERT_EQ(s.contacts.size(), 4u);
  EXPECT_EQ(s.contacts[0].friction, Rational(1, 2));  // the scene's
  EXPECT_EQ(s.contacts[1].friction, Rational(1, 4));  // its own
  EXPECT_EQ(s.contacts[2].friction, Rational(0));     // its own: frictionless
  EXPECT_EQ(s.contacts[3].friction, Rational(1, 2));
  EXPECT_EQ(s.friction_edges, 6u);
  EXPECT_EQ(s.edges_of(s.contacts[0]), 6u);
  EXPECT_FALSE(s.contacts[0].friction_edges.has_value());
  EXPECT_EQ(s.contacts[3].friction_edges, std::optional<std::size_t>(12));
  EXPECT_EQ(s.edges_of(s.contacts[3]), 12u);
  EXPECT_NO_THROW(validate(s));
}

TEST(SceneFriction, NoFrictionAnywhere) {
  const Scene s = io::load_scene(planar("{\"point\": [0, 0], \"normal\": [0, 1]}"), "s.json");
  EXPECT_FALSE(s.contacts[0].friction.has_value());
}

TEST(SceneFriction, ErrorsNameThePath) {
  EXPECT_EQ(error_of(planar("{\"point\": [0, 0], \"normal\": [0, 1]}", ", \"friction\": -1")),
            "s.json: friction: must be >= 0, got -1");
  EXPECT_EQ(error_of(planar("{\"point\": [0, 0], \"normal\": [0, 1]}", ", \"friction\": [1]")),
            "s.json: friction: expected a number, got an array");
  EXPECT_EQ(
      error_of(spatial("{\"point\": [0, 0, 0], \"normal\": [0, 0, 1]},"
                       "{\"point\": [0, 0, 0], \"normal\": [0, 0, 1], \"friction_edges\": 2}")),
      "s.json: contacts[1].friction_edges: expected an integer from 3 to 1000, got 2");
  EXPECT_EQ(error_of(spatial("{\"point\": [0, 0, 0], \"normal\": [0, 0, 1], "
                             "\"friction_edges\": 4.5}")),
            "s.json: contacts[0].friction_edges: expected an integer from 3 to 1000, got 4.5");
  EXPECT_EQ(error_of(spatial("{\"point\": [0, 0, 0], \"normal\": [0, 0, 1], "
                             "\"friction_edges\": \"8\"}",
                             ", \"friction_edges\": 1001")),
            "s.json: friction_edges: expected an integer from 3 to 1000, got 1001");
  EXPECT_EQ(error_of(spatial("{\"point\": [0, 0, 0], \"normal\": [0, 0, 1], \"fricton\": 1}")),
            "s.json: contacts[0].fricton: unknown key 'fricton'; did you mean 'friction'?");
}

TEST(SceneJson, SyntaxFaultsHaveLineAndColumn) {
  EXPECT_EQ(error_of("{\"polycone\": 1,\n \"space\": \"planar\",\n \"space\": \"planar\"}"),
            "s.json: line 3, column 2: duplicate key \"space\" (first at line 2, column 2)");
  EXPECT_EQ(error_of("{\"polycone\": 1, \"space\": \"planar\", \"contacts\": [1e400,]}"),
            "s.json: invalid JSON: line 1, column 55: expected a value after ',', found ']' "
            "(JSON allows no trailing comma)");
  EXPECT_EQ(error_of(planar("", ", \"name\": \"a\\qb\"")),
            "s.json: invalid JSON: line 1, column 46: invalid escape '\\q' in a string (valid: "
            "\\\" \\\\ \\/ \\b \\f \\n \\r \\t \\uXXXX)");
}

TEST(SceneJson, NamesKeepEscapedCharacters) {
  const Scene s = io::load_scene(planar("", ", \"name\": \"caf\\u00e9 \\ud83e\\udd16\""), "s.json");
  EXPECT_EQ(s.name, "caf\xC3\xA9 \xF0\x9F\xA4\x96");
}

TEST(SceneJson, DeepNestingIsRefusedNotACrash) {
  const std::size_t n = 1000000;
  const std::string point = std::string(n, '[') + std::string(n, ']');
  const std::string deep_point = error_of(planar("{\"point\": " + point + ", \"normal\": [0, 1]}"));
  // the scene's object, "contacts" and the contact are 3 levels: the 998th '[' is the 1001st
  EXPECT_EQ(deep_point,
            "s.json: line 1, column 1056: arrays and objects nested more than 1000 deep, beyond "
            "the limit of polycone's JSON reader");
  std::string name;
  for (std::size_t i = 0; i < n; ++i) name += "{\"a\": ";
  name += "1" + std::string(n, '}');
  const std::string deep_name = error_of(planar("", ", \"name\": " + name));
  EXPECT_NE(deep_name.find("nested more than 1000 deep"), std::string::npos) << deep_name;
}

class SceneFile : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("polycone_test_scene_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(SceneFile, DirectoryAndMissingFile) {
  const fs::path folder = dir_ / "scene.json";
  fs::create_directory(folder);
  try {
    io::load_scene_file(folder.string());
    FAIL() << "read a directory";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.fault(), "cannot read: is a directory");
  }
  try {
    io::load_scene_file((dir_ / "none.json").string());
    FAIL() << "read a missing file";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.fault(), "cannot open: No such file or directory");
  }
}

TEST_F(SceneFile, ReadsAFile) {
  const fs::path file = dir_ / "ok.json";
  std::ofstream(file) << planar("{\"point\": [0, 0], \"normal\": [0, 1]}");
  EXPECT_EQ(io::load_scene_file(file.string()).contacts.size(), 1u);
}

// Geometry keys (CONVENTIONS.md 5): hand-written contacts are kept, derived ones follow.
TEST(SceneGeometry, HandWrittenContactsAreKeptAndDerivedOnesFollow) {
  const io::SceneFile file =
      io::parse_scene(planar(R"({"name": "mine", "point": [4, 1], "normal": [1, 0]})",
                             R"(, "object": {"name": "part", "box": [[0, 0], [4, 2]]},
                "fingers": [{"name": "F", "point": [0, 0]}],
                "environment": [{"name": "table", "box": [[-9, -1], [9, 0]]}])"),
                      "s.json");
  const Scene s = io::scene_with_contacts(file);
  ASSERT_EQ(s.contacts.size(), 4u);  // mine, the finger, the table's two patch corners
  EXPECT_EQ(s.contacts[0].name, "mine");
  EXPECT_FALSE(s.contacts[0].kind.has_value());
  EXPECT_EQ(s.contacts[1].kind, ContactKind::convex_vertex);
  EXPECT_EQ(s.contacts[1].combine, Combine::any);
  EXPECT_EQ(s.contacts[2].kind, ContactKind::patch_corner);
  EXPECT_EQ(s.contacts[2].with, "table");
  EXPECT_EQ(io::scene_outline(file).size(), 4u);  // the object's polygon
}

// The reader only reads: the geometry keys come back as geometry, and the scene has the
// hand-written contacts alone until the caller derives the rest.
TEST(SceneGeometry, TheReaderReturnsTheGeometryItReadAndDerivesNothing) {
  const io::SceneFile file = io::parse_scene(
      planar(R"({"name": "mine", "point": [4, 1], "normal": [1, 0]})",
             R"(, "friction": "1/3", "object": {"name": "part", "box": [[0, 0], [4, 2]]},
                "fingers": [{"name": "F", "point": [0, 0]}, {"point": [2, 2]}],
                "environment": [{"name": "table", "box": [[-9, -1], [9, 0]]}])"),
      "s.json");
  EXPECT_EQ(file.source, "s.json");
  ASSERT_EQ(file.scene.contacts.size(), 1u);
  EXPECT_EQ(file.scene.contacts[0].name, "mine");
  EXPECT_EQ(file.scene.contacts[0].friction, Rational(1, 3));
  EXPECT_TRUE(file.outline.empty());  // not derived from the object
  EXPECT_FALSE(file.centroid.has_value());
  EXPECT_EQ(file.defaults.friction, Rational(1, 3));
  ASSERT_TRUE(file.has_geometry);
  const geometry::Geometry& g = file.geometry;
  EXPECT_EQ(g.space, Space::planar);
  ASSERT_TRUE(g.object.has_value());
  EXPECT_EQ(g.object->name, "part");
  EXPECT_EQ(std::get<geometry::Polygon>(g.object->body).vertices.size(), 4u);
  ASSERT_EQ(g.fingers.size(), 2u);
  EXPECT_EQ(g.fingers[0].name, "F");
  EXPECT_EQ(g.fingers[1].point, (std::vector<Rational>{2, 2}));
  ASSERT_EQ(g.environment.size(), 1u);
  EXPECT_EQ(g.environment[0].name, "table");

  // derived by the caller: the fingers', then the table's, each with the scene's friction
  const Scene s = io::scene_with_contacts(file);
  ASSERT_EQ(s.contacts.size(), 5u);  // mine, F, the finger at (2, 2), the table's two corners
  EXPECT_EQ(s.contacts[0], file.scene.contacts[0]);
  EXPECT_EQ(s.contacts[1].with, "F");
  EXPECT_EQ(s.contacts[2].kind, ContactKind::face);
  EXPECT_EQ(s.contacts[3].with, "table");
  for (const Contact& c : s.contacts) EXPECT_EQ(c.friction, Rational(1, 3));
  EXPECT_EQ(io::scene_outline(file), std::get<geometry::Polygon>(g.object->body).vertices);
  // the quality's frame: the object's centroid and vertices
  const QualityFrame frame = io::quality_frame(file);
  EXPECT_EQ(frame.centroid, (std::vector<Rational>{2, 1}));
  EXPECT_FALSE(frame.torque_scale.has_value());
  EXPECT_EQ(frame.vertices, std::get<geometry::Polygon>(g.object->body).vertices);

  // a file without geometry keys: its scene as read
  const io::SceneFile plain =
      io::parse_scene(planar(R"({"point": [0, 0], "normal": [0, 1]})"), "p.json");
  EXPECT_FALSE(plain.has_geometry);
  EXPECT_EQ(io::scene_with_contacts(plain), plain.scene);
}

TEST(SceneGeometry, DerivationErrorsNameTheFile) {
  const io::SceneFile file = io::parse_scene(
      R"({"polycone": 1, "space": "planar", "object": {"box": [[0, 0], [1, 1]]},
          "fingers": [{"name": "F", "point": [3, 3]}]})",
      "far.json");  // reading succeeds: nothing is derived yet
  try {
    (void)io::scene_with_contacts(file);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("far.json: fingers[0] ('F')", 0), 0u) << e.what();
  }
  const io::SceneFile soft = io::parse_scene(
      R"({"polycone": 1, "space": "spatial", "soft": true, "object": {"box": [[0, 0, 0], [1, 1, 1]]},
          "fingers": [{"point": [0, "1/2", "1/2"]}]})",
      "soft.json");
  try {
    (void)io::scene_with_contacts(soft);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "soft.json: soft: soft contacts need \"torsion\": gamma >= 0 at the scene's top "
              "level");
  }
}

// The kinds' strings (CONVENTIONS.md 5, in its order) round-trip through the enum, and
// through a file: read, written, read again.
TEST(ContactKinds, StringsRoundTrip) {
  const std::vector<std::string> names = {"face",         "convex-vertex", "concave-vertex",
                                          "convex-edge",  "concave-edge",  "vertex-face",
                                          "patch-corner", "edge-edge",     "vertex-vertex"};
  ASSERT_EQ(std::size(kContactKinds), names.size());
  std::string contacts;
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(to_string(kContactKinds[i]), names[i]);
    EXPECT_EQ(parse_contact_kind(names[i]), kContactKinds[i]);
    contacts += std::string(i ? ", " : "") + R"({"point": [0, 0], "normal": [0, 1], "kind": ")" +
                names[i] + "\"}";
  }
  EXPECT_FALSE(parse_contact_kind("corner").has_value());
  EXPECT_FALSE(parse_contact_kind("Face").has_value());
  EXPECT_FALSE(parse_contact_kind("").has_value());
  const Scene s = io::load_scene(planar(contacts), "k.json");
  std::ostringstream out;
  io::write_scene_json(out, s);
  const Scene back = io::load_scene(out.str(), "back.json");
  ASSERT_EQ(back.contacts.size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(s.contacts[i].kind, kContactKinds[i]);
    EXPECT_EQ(back.contacts[i].kind, kContactKinds[i]);
  }
  EXPECT_NE(out.str().find(R"("kind": "patch-corner")"), std::string::npos) << out.str();
}

// read -> write -> read: every example scene. The writer writes the scene the analyses
// take (its derived contacts, centroid and outline; no geometry keys), so what it writes
// reads back as that scene, with no geometry; a file without geometry keys reads back as the
// same SceneFile. Only the object's vertices are not written (FORMATS.md: the quality's
// default torque scale then comes from the outline or the contact points).
TEST(SceneWriter, EveryExampleSceneRoundTrips) {
  std::size_t scenes = 0, with_geometry = 0;
  for (const char* folder : {"scenes", "modes", "quality", "geometry", "synthesis"}) {
    for (const auto& entry :
         fs::directory_iterator(fs::path(POLYCONE_SOURCE_DIR) / "examples" / folder)) {
      if (entry.path().extension() != ".json") continue;
      SCOPED_TRACE(entry.path().string());
      io::SceneFile file;
      try {
        file = io::read_scene_file(entry.path().string());
      } catch (const InputError&) {
        continue;  // an assembly, a grasp or a fixture problem: not a scene file
      }
      ++scenes;
      with_geometry += file.has_geometry ? 1 : 0;
      const Scene s = io::scene_with_contacts(file);
      const QualityFrame frame = io::quality_frame(file);
      std::ostringstream out;
      io::write_scene_json(out, s, frame, io::scene_outline(file));
      const io::SceneFile back = io::parse_scene(out.str(), "back.json");
      EXPECT_FALSE(back.has_geometry);
      EXPECT_EQ(back.scene, s) << out.str();
      EXPECT_EQ(back.centroid, frame.centroid);
      EXPECT_EQ(back.torque_scale, frame.torque_scale);
      EXPECT_EQ(back.outline, io::scene_outline(file));
      EXPECT_EQ(io::scene_with_contacts(back), back.scene);
      if (!file.has_geometry) {
        EXPECT_EQ(back.scene, file.scene);
        EXPECT_EQ(back.outline, file.outline);
        // written again, the same text
        std::ostringstream again;
        io::write_scene_json(again, back.scene, io::quality_frame(back), back.outline);
        EXPECT_EQ(again.str(), out.str());
      }
    }
  }
  EXPECT_GE(scenes, 20u);
  EXPECT_GE(with_geometry, 5u);
}

TEST(SceneGeometry, KindAndWithAreReadAndCheckedAndAPoseMovesTheShape) {
  const Scene s = io::load_scene(
      planar(R"({"point": [0, 0], "normal": [0, -1], "kind": "vertex-face", "with": "table"})"),
      "s.json");
  EXPECT_EQ(s.contacts[0].kind, ContactKind::vertex_face);
  EXPECT_EQ(s.contacts[0].with, "table");
  EXPECT_EQ(
      error_of(planar(R"({"point": [0, 0], "normal": [0, -1], "kind": "corner"})")).substr(0, 55),
      "s.json: contacts[0].kind: unknown kind \"corner\" (expect");
  // the box [0, 1]^2 turned a quarter about the origin, then moved by (5, 0): (5, 0) is a vertex
  const Scene turned = io::load_scene(
      R"({"polycone": 1, "space": "planar",
          "object": {"box": [[0, 0], [1, 1]], "pose": {"translation": [5, 0], "rotation": [[0, -1], [1, 0]]}},
          "fingers": [{"point": [5, 0]}, {"point": [4, "1/2"]}]})",
      "s.json");
  ASSERT_EQ(turned.contacts.size(), 2u);
  EXPECT_EQ(turned.contacts[0].kind, ContactKind::convex_vertex);
  EXPECT_EQ(turned.contacts[1].kind, ContactKind::face);
  EXPECT_EQ(turned.contacts[1].normals[0], (std::vector<Rational>{Rational(-1), Rational(0)}));
}

TEST(SceneGeometry, ContactsMayBeLeftOutOnlyWithGeometry) {
  EXPECT_EQ(
      error_of(R"({"polycone": 1, "space": "planar"})"),
      "s.json: missing key 'contacts' (or geometry: 'object' with 'fingers' or 'environment')");
  EXPECT_EQ(error_of(R"({"polycone": 1, "space": "planar", "fingers": [{"point": [0, 0]}]})"),
            "s.json: fingers and environment need an \"object\" to touch");
  EXPECT_EQ(
      error_of(
          R"({"polycone": 1, "space": "spatial", "object": {"polygon": [[0, 0], [1, 0], [0, 1]]}})"),
      "s.json: object.polygon: 'polygon' is a planar shape; a spatial scene takes 'box', "
      "'polyhedron' or 'mesh'");
  EXPECT_EQ(
      error_of(
          R"({"polycone": 1, "space": "planar", "object": {"box": [[0, 0], [1, 1]], "colour": 1}})"),
      "s.json: object.colour: unknown key 'colour'");
}

TEST(SceneGeometry, InlinePolyhedronFaultsNameTheFace) {
  EXPECT_EQ(error_of(R"({"polycone": 1, "space": "spatial", "object": {"polyhedron": {
                "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]],
                "faces": [[0, 2, 1], [0, 1, 3], [0, 3, 2]]}}})"),
            "s.json: object.polyhedron: a closed surface needs at least 4 faces, got 3");
  EXPECT_EQ(error_of(R"({"polycone": 1, "space": "spatial", "object": {"polyhedron": {
                "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]],
                "faces": [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3], [0, 1, 4]]}}})"),
            "s.json: object.polyhedron: edge 0-1 is shared by 3 faces (0, 1, 4): the surface is "
            "not manifold");
}

}  // namespace
}  // namespace polycone
