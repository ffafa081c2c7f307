// Mesh files: OBJ, binary and ASCII STL and OFF of one part give the same contacts; floats
// are read as their shortest decimals and snapped to the tolerance's grid.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "polycone/errors.hpp"
#include "polycone/geometry/contacts.hpp"
#include "polycone/geometry/polyhedron.hpp"
#include "polycone/io/mesh_file.hpp"
#include "polycone/io/scene_json.hpp"

namespace polycone {
namespace {

const std::string kDir = std::string(POLYCONE_EXAMPLES_DIR) + "/geometry/";

geometry::Shape mesh(const std::string& name) {
  MeshData m = read_mesh_file(kDir + name, name);
  snap_to_grid(m, snap_step(default_mesh_tolerance(m)));
  return geometry::Shape{name, geometry::make_polyhedron(m.vertices, m.faces, name)};
}

std::vector<Contact> peg_contacts(const std::string& peg_file) {
  geometry::Geometry g;
  g.space = Space::spatial;
  g.object = mesh(peg_file);
  g.environment = {mesh("hole.stl")};
  // and a finger on the diagonal of the peg's triangulated top face
  g.fingers = {{"top", {Rational(0), Rational(0), Rational(2)}}};
  return geometry::derive_contacts(g);
}

bool same(const std::vector<Contact>& a, const std::vector<Contact>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].point != b[i].point || a[i].normals != b[i].normals || a[i].kind != b[i].kind)
      return false;
  return true;
}

TEST(MeshFile, EveryFormatGivesTheSameContacts) {
  const std::vector<Contact> obj = peg_contacts("peg.obj");
  ASSERT_EQ(obj.size(), 21u);  // the finger, and 4 corners on the floor and each of 4 walls
  EXPECT_EQ(obj[0].kind, "face");
  EXPECT_EQ(obj[0].normals.size(), 1u);
  EXPECT_TRUE(same(obj, peg_contacts("peg.stl")));        // binary STL
  EXPECT_TRUE(same(obj, peg_contacts("peg_ascii.stl")));  // ASCII STL
  EXPECT_TRUE(same(obj, peg_contacts("peg.off")));        // OFF, quadrilateral faces
}

TEST(MeshFile, BinaryStlFloatsAreTheirShortestDecimals) {
  // unique per process: another build may run the same test at the same time
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("polycone_tri_" + std::to_string(::getpid()) + ".stl"))
                               .string();
  {
    std::ofstream out(path, std::ios::binary);
    out << std::string(80, ' ');
    const std::uint32_t n = 1;
    out.write(reinterpret_cast<const char*>(&n), 4);
    const float v[12] = {0, 0, 1, 0.1f, 0.2f, 0.3f, 1.5f, 0, 0, 0, 1e-3f, 0};
    out.write(reinterpret_cast<const char*>(v), sizeof v);
    out.write("\0\0", 2);
  }
  const MeshData m = read_mesh_file(path, "tri.stl");
  ASSERT_EQ(m.vertices.size(), 3u);
  EXPECT_EQ(m.vertices[0][0], Rational(1, 10));  // 0.1f is 0.100000001490116..., shown as 0.1
  EXPECT_EQ(m.vertices[0][2], Rational(3, 10));
  EXPECT_EQ(m.vertices[2][1], Rational(1, 1000));
  std::filesystem::remove(path);
}

TEST(MeshFile, SnappingRoundsToThePowerOfTenBelowTheTolerance) {
  EXPECT_EQ(snap_step(Rational(3, 1000000000)), Rational(1, 1000000000));
  EXPECT_EQ(snap_step(Rational(1, 100)), Rational(1, 100));
  MeshData m;
  m.vertices = {{Rational(300000001, 1000000000), Rational(-2), Rational(0)},
                {Rational(3, 10), Rational(-2), Rational(0)},
                {Rational(-15) / 10000000, Rational(0), Rational(1)}};
  m.faces = {{0, 1, 2}};
  snap_to_grid(m, Rational(1, 1000000));
  ASSERT_EQ(m.vertices.size(), 2u);  // the first two are welded
  EXPECT_EQ(m.vertices[0][0], Rational(3, 10));
  EXPECT_EQ(m.vertices[1][0], Rational(-2) / 1000000);  // -1.5e-6: half away from zero
  EXPECT_EQ(m.faces[0], (std::vector<std::size_t>{0, 0, 1}));
}

TEST(MeshFile, MissingAndUnknownFilesAreNamed) {
  try {
    read_mesh_file(kDir + "nothere.obj", "nothere.obj");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()), "nothere.obj: cannot open: No such file or directory");
  }
  EXPECT_THROW(read_mesh_file(kDir + "peg_in_hole_obj.json", "x.json"), ParseError);
}

TEST(MeshFile, SceneWithMeshesReadsBackFromItsContacts) {
  const Scene s = read_scene_file(kDir + "peg_in_hole_stl.json");
  std::ostringstream out;
  write_scene_json(out, s);
  const Scene back = parse_scene(out.str(), "back.json");
  ASSERT_EQ(back.contacts.size(), s.contacts.size());
  for (std::size_t i = 0; i < s.contacts.size(); ++i) {
    EXPECT_EQ(back.contacts[i].point, s.contacts[i].point);
    EXPECT_EQ(back.contacts[i].normals, s.contacts[i].normals);
    EXPECT_EQ(back.contacts[i].kind, s.contacts[i].kind);
    EXPECT_EQ(back.contacts[i].with, "block");
  }
}

}  // namespace
}  // namespace polycone
