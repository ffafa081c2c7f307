// Mesh files: OBJ, binary and ASCII STL and OFF of one part give the same contacts; floats
// are read as their shortest decimals and snapped to the tolerance's grid.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "polycone/core/errors.hpp"
#include "polycone/geometry/contacts.hpp"
#include "polycone/geometry/polygon.hpp"
#include "polycone/geometry/polyhedron.hpp"
#include "polycone/io/mesh_file.hpp"
#include "polycone/io/scene_json.hpp"

namespace polycone {
namespace {

using geometry::Point;

const std::string kDir = std::string(POLYCONE_EXAMPLES_DIR) + "/geometry/";

geometry::Shape mesh(const std::string& name) {
  io::MeshData m = io::read_mesh_file(kDir + name, name);
  io::snap_to_grid(m, io::snap_step(io::default_mesh_tolerance(m)));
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
  EXPECT_EQ(obj[0].kind, ContactKind::face);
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
  const io::MeshData m = io::read_mesh_file(path, "tri.stl");
  ASSERT_EQ(m.vertices.size(), 3u);
  EXPECT_EQ(m.vertices[0][0], Rational(1, 10));  // 0.1f is 0.100000001490116..., shown as 0.1
  EXPECT_EQ(m.vertices[0][2], Rational(3, 10));
  EXPECT_EQ(m.vertices[2][1], Rational(1, 1000));
  std::filesystem::remove(path);
}

TEST(MeshFile, SnappingRoundsToThePowerOfTenBelowTheTolerance) {
  EXPECT_EQ(io::snap_step(Rational(3, 1000000000)), Rational(1, 1000000000));
  EXPECT_EQ(io::snap_step(Rational(1, 100)), Rational(1, 100));
  io::MeshData m;
  m.vertices = {{Rational(300000001, 1000000000), Rational(-2), Rational(0)},
                {Rational(3, 10), Rational(-2), Rational(0)},
                {Rational(-15) / 10000000, Rational(0), Rational(1)}};
  m.faces = {{0, 1, 2}};
  io::snap_to_grid(m, Rational(1, 1000000));
  ASSERT_EQ(m.vertices.size(), 2u);  // the first two are welded
  EXPECT_EQ(m.vertices[0][0], Rational(3, 10));
  EXPECT_EQ(m.vertices[1][0], Rational(-2) / 1000000);  // -1.5e-6: half away from zero
  EXPECT_EQ(m.faces[0], (std::vector<std::size_t>{0, 0, 1}));
}

TEST(MeshFile, MissingAndUnknownFilesAreNamed) {
  try {
    io::read_mesh_file(kDir + "nothere.obj", "nothere.obj");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()), "nothere.obj: cannot open: No such file or directory");
  }
  EXPECT_THROW(io::read_mesh_file(kDir + "peg_in_hole_obj.json", "x.json"), ParseError);
}

TEST(MeshFile, SceneWithMeshesReadsBackFromItsContacts) {
  const Scene s = io::load_scene_file(kDir + "peg_in_hole_stl.json");
  std::ostringstream out;
  io::write_scene_json(out, s);
  const Scene back = io::load_scene(out.str(), "back.json");
  ASSERT_EQ(back.contacts.size(), s.contacts.size());
  for (std::size_t i = 0; i < s.contacts.size(); ++i) {
    EXPECT_EQ(back.contacts[i].point, s.contacts[i].point);
    EXPECT_EQ(back.contacts[i].normals, s.contacts[i].normals);
    EXPECT_EQ(back.contacts[i].kind, s.contacts[i].kind);
    EXPECT_EQ(back.contacts[i].with, "block");
  }
}

// A per-process file in the temporary folder (another build may run the same test at once).
std::string temp_file(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("polycone_" + std::to_string(::getpid()) + "_" + name))
                               .string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// The ParseError of reading `text` as a file named `name` (its extension picks the reader).
ParseError refusal(const std::string& name, const std::string& text) {
  const std::string path = temp_file(name, text);
  try {
    io::read_mesh_file(path, name);
  } catch (const ParseError& e) {
    std::filesystem::remove(path);
    return e;
  }
  std::filesystem::remove(path);
  ADD_FAILURE() << name << " was read:\n" << text;
  return ParseError(name, 0, "read");
}

const char* const kTetrahedronObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n";
const char* const kTetrahedronFaces = "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

TEST(MeshFile, ObjNumbersThatAreNotNumbersAreRefusedWithTheirLineAndToken) {
  struct Case {
    const char* vertex;  // the third vertex line
    const char* says;
  };
  const Case cases[] = {
      {"v 2 nan 1", "vertex 3: 'nan' is not a finite number"},
      {"v 2 -inf 1", "vertex 3: '-inf' is not a finite number"},
      {"v 2 abc 1", "vertex 3: 'abc' is not a number"},
      {"v 2 1", "vertex 3: expected 3 numbers (x y z), got 2"},
      {"v", "vertex 3: expected 3 numbers (x y z), got 0"},
      {"v 1 2 3 zz", "vertex 3: 'zz' is not a number"},
      {"v 0x10 0 0", "vertex 3: '0x10' is not a number"},
  };
  for (const Case& c : cases) {
    const std::string text =
        std::string("v 0 0 0\nv 1 0 0\n") + c.vertex + "\nv 0 0 1\n" + kTetrahedronFaces;
    const ParseError e = refusal("bad.obj", text);
    EXPECT_EQ(e.file(), "bad.obj");
    EXPECT_EQ(e.line(), 3u) << c.vertex;
    EXPECT_EQ(e.fault(), c.says) << c.vertex;
  }
}

TEST(MeshFile, ObjFacesWithBadReferencesAreRefused) {
  struct Case {
    const char* face;  // the fifth line, after 4 vertices
    std::size_t line;
    const char* says;
  };
  const Case cases[] = {
      {"f 1 2 x", 5, "face 0: 'x' is not a vertex reference (an index, i/t, i//n or i/t/n)"},
      {"f 1 2 0", 5, "face 0: vertex index 0 is not valid (OBJ counts from 1)"},
      {"f 1 2 -5", 5, "face 0: vertex index -5 is before the first vertex (4 defined so far)"},
      {"f 1 2", 5, "face 0: a face needs at least 3 vertices, got 2"},
      {"f 1 2 9", 5, "face 0: vertex index 9 is out of range (there are 4 vertices)"},
      {"f 1 2 99999999999999999999", 5,
       "face 0: '99999999999999999999' is not a vertex reference (an index, i/t, i//n or i/t/n)"},
      {"curv 0 1 1 2", 5,
       "'curv': free-form curves and surfaces are not supported (only polygons: 'v' and 'f')"},
      {"frob 1", 5, "unknown OBJ statement 'frob'"},
  };
  for (const Case& c : cases) {
    const ParseError e = refusal("bad.obj", std::string(kTetrahedronObj) + c.face + "\n");
    EXPECT_EQ(e.line(), c.line) << c.face;
    EXPECT_EQ(e.fault(), c.says) << c.face;
  }
}

TEST(MeshFile, ObjReadsReferencesOfEveryFormAndNumbersExactly) {
  // relative indices, i/t, i//n and i/t/n, texture and normal lines, groups, comments,
  // CRLF line ends and a continued line; numbers past a double's 17 digits, read exactly
  const std::string text =
      "# a tetrahedron\r\nmtllib x.mtl\r\no tet\r\n"
      "v 0 0 0\r\nv 0.1 0 0 1\r\nv 0 0.12345678901234567890123 0\r\n"
      "v 0 0 1e-300 0.5 0.5 0.5\r\nvt 0 0\r\nvn 0 0 1\r\ng side\r\ns off\r\nusemtl m\r\n"
      "f -4 -2 -3\r\nf 1/1 2/1 4/1\r\nf 1//1 4//1 \\\r\n 3//1\r\nf 2/1/1 3/1/1 4/1/1\r\n";
  const std::string path = temp_file("tet.obj", text);
  const io::MeshData m = io::read_mesh_file(path, "tet.obj");
  std::filesystem::remove(path);
  ASSERT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.vertices[1][0], Rational(1, 10));
  EXPECT_EQ(m.vertices[2][1],
            Rational("12345678901234567890123") / Rational("1" + std::string(23, '0')));
  Rational tiny;
  ASSERT_TRUE(parse_rational("1e-300", tiny));
  EXPECT_EQ(m.vertices[3][2], tiny);
  const std::vector<std::vector<std::size_t>> faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  EXPECT_EQ(m.faces, faces);
}

// A prism over the n-gon of the rational points of the unit circle
// ((1 - t^2) / (1 + t^2), 2t / (1 + t^2)) for n values of t, as OBJ or OFF: 2n vertices, two
// n-gon caps and n quadrilateral sides.
std::string prism(std::size_t n, bool obj, std::vector<Point>& base) {
  base.clear();
  // t from -(n/2)/(n/2+1)... : slopes spread over (-1, 1], a convex polygon counter-clockwise
  // (the angle 2 atan t increases with t); t = -1 excluded, so no two points coincide
  for (std::size_t i = 0; i < n; ++i) {
    const Rational t =
        Rational(2 * static_cast<long>(i) - static_cast<long>(n) + 2, static_cast<long>(n));
    Rational d = 1 + t * t;
    base.push_back({Rational((1 - t * t) / d), Rational(2 * t / d)});
  }
  std::ostringstream out;
  if (!obj) out << "OFF\n" << 2 * n << " " << n + 2 << " 0\n";
  for (std::size_t z = 0; z < 2; ++z)
    for (const Point& p : base) out << (obj ? "v " : "") << p[0] << " " << p[1] << " " << z << "\n";
  const std::size_t one = obj ? 1 : 0;
  auto face = [&](const std::vector<std::size_t>& f) {
    out << (obj ? "f" : std::to_string(f.size()));
    for (std::size_t v : f) out << " " << v + one;
    out << "\n";
  };
  std::vector<std::size_t> bottom, top;
  for (std::size_t i = 0; i < n; ++i) bottom.push_back(n - 1 - i), top.push_back(n + i);
  face(bottom);  // clockwise seen from above: outward is down
  face(top);
  for (std::size_t i = 0; i < n; ++i) face({i, (i + 1) % n, n + (i + 1) % n, n + i});
  return out.str();
}

TEST(MeshFile, FacesOfAnySizeAreReadWhole) {
  // tinyobjloader's face sizes were 8 bits: 256 read as 0, 259 as 3, 300 as 44
  for (const std::size_t n : {255u, 256u, 257u, 1000u}) {
    for (const bool obj : {true, false}) {
      SCOPED_TRACE(std::to_string(n) + (obj ? " OBJ" : " OFF"));
      std::vector<Point> base;
      const std::string name = "prism" + std::to_string(n) + (obj ? ".obj" : ".off");
      const std::string path = temp_file(name, prism(n, obj, base));
      io::MeshData m = io::read_mesh_file(path, name);
      std::filesystem::remove(path);
      ASSERT_EQ(m.vertices.size(), 2 * n);
      ASSERT_EQ(m.faces.size(), n + 2);
      EXPECT_EQ(m.faces[0].size(), n);
      EXPECT_EQ(m.faces[1].size(), n);
      const geometry::Polyhedron p = geometry::make_polyhedron(m.vertices, m.faces, name);
      EXPECT_EQ(p.face_normals.size(), n + 2);
      // the centroid against the polygon's own (an independent formula), at half height
      const Point c = geometry::volume_centroid(p);
      const Point a = geometry::area_centroid(base);
      EXPECT_EQ(c, (Point{a[0], a[1], Rational(1, 2)}));
    }
  }
}

TEST(MeshFile, OffCountsAndNumbersAreChecked) {
  struct Case {
    std::string text;
    std::size_t line;
    std::string says;
  };
  const Case cases[] = {
      // 10^12 vertices declared: refused when the file ends, never allocated
      {"OFF\n1000000000000 4 0\n0 0 0\n1 0 0\n", 4,
       "the file ends after 2 of 1000000000000 vertices"},
      {"OFF\n4 99999999999999999999 0\n", 2,
       "expected the number of faces, got '99999999999999999999'"},
      {"OFF\n4 1 0\n0 0 0\n1 0 nan\n", 4, "vertex 1: 'nan' is not a finite number"},
      {"OFF\n4 1 0\n0 0 0\n1 0\n", 4, "vertex 1: expected 3 numbers"},
      {"OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n18446744073709551615 0 1 2\n", 7,
       "face 0: expected 18446744073709551615 vertex indices"},
      {"OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 -2\n", 7,
       "expected a vertex index, got '-2'"},
  };
  for (const Case& c : cases) {
    const ParseError e = refusal("bad.off", c.text);
    EXPECT_EQ(e.line(), c.line) << c.text;
    EXPECT_EQ(e.fault(), c.says) << c.text;
  }
}

TEST(MeshFile, StlNumbersThatAreNotNumbersAreRefused) {
  const std::string facet = "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n";
  EXPECT_EQ(refusal("bad.stl", facet + "vertex 0 inf 0\nendloop\nendfacet\nendsolid\n").fault(),
            "'inf' is not a finite number");
  EXPECT_EQ(refusal("bad.stl", facet + "vertex 0 1\nendloop\nendfacet\nendsolid\n").fault(),
            "a vertex needs 3 numbers");
  // binary: a NaN float
  std::string binary(80, ' ');
  const std::uint32_t n = 1;
  binary.append(reinterpret_cast<const char*>(&n), 4);
  const float v[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, std::nanf(""), 0};
  binary.append(reinterpret_cast<const char*>(v), sizeof v);
  binary.append(2, '\0');
  EXPECT_EQ(refusal("bad.stl", binary).fault(), "triangle 0: not a finite number");
}

TEST(MeshFile, TheDefaultToleranceFollowsTheMeshsScale) {
  // exactly 10^k times for a mesh scaled by 10^k, however large or small (a double of the
  // squared diagonal overflows at 1e154 and is 0 at 1e-154)
  io::MeshData m;
  m.vertices = {{Rational(0), Rational(0), Rational(0)},
                {Rational(3), Rational(1), Rational(2)},
                {Rational(1), Rational(5), Rational(1, 3)}};
  const Rational t = io::default_mesh_tolerance(m);
  EXPECT_GT(t, Rational(5, 1000000000));  // 1e-9 of sqrt(9 + 25 + 4) = 6.16...
  EXPECT_LT(t, Rational(7, 1000000000));
  for (const char* scale : {"1e200", "1e-200", "1e400", "1e-400"}) {
    Rational k;
    ASSERT_TRUE(parse_rational(scale, k));
    io::MeshData big = m;
    for (auto& p : big.vertices)
      for (Rational& x : p) x *= k;
    EXPECT_EQ(io::default_mesh_tolerance(big), t * k) << scale;
    EXPECT_EQ(io::snap_step(io::default_mesh_tolerance(big)), io::snap_step(t) * k) << scale;
  }
}

}  // namespace
}  // namespace polycone
