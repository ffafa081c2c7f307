// bench_decomposition: convex pieces and seconds against triangles (10^2 to 10^5) for boxes
// with a round blind hole, noisy spheres and filleted L brackets, beside CGAL's
// convex_decomposition_3 of a Nef_polyhedron_3 of the same mesh (cgal_decomposition, a
// separate program run on the mesh written as OFF, with a timeout; CGAL is GPL and never
// linked with polycone).
//
// bench_decomposition [--cgal PATH] [--cgal-timeout SECONDS] [--max-triangles N] [--dir DIR]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "geometry/mesh_families.hpp"
#include "polycone/geometry/convex_pieces.hpp"
#include "polycone/geometry/polyhedron.hpp"

namespace {

using namespace polycone;
using namespace polycone::geometry;
using namespace polycone::geometry::families;

void write_off(const Polyhedron& p, const std::string& path) {
  std::ofstream out(path);
  out << "OFF\n" << p.vertices.size() << ' ' << p.triangles.size() << " 0\n";
  // CGAL's reader takes decimals: 17 significant digits (the grid's values, nearly)
  out.precision(17);
  for (const Point& v : p.vertices)
    out << v[0].get_d() << ' ' << v[1].get_d() << ' ' << v[2].get_d() << '\n';
  for (const auto& t : p.triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
}

struct Case {
  std::string family;
  std::string size;
  Mesh mesh;
};

}  // namespace

int main(int argc, char** argv) {
  std::string cgal, dir = "/tmp";
  double cgal_timeout = 120;
  std::size_t max_triangles = 200000;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--cgal") cgal = argv[i + 1];
    if (a == "--cgal-timeout") cgal_timeout = std::atof(argv[i + 1]);
    if (a == "--max-triangles") max_triangles = std::stoul(argv[i + 1]);
    if (a == "--dir") dir = argv[i + 1];
  }
  std::vector<Case> cases;
  for (std::size_t n : {8, 48, 256, 1024})
    cases.push_back({"box, blind hole", std::to_string(n) + " segments", holed_box(n, Q(1, 2))});
  cases.push_back(
      {"box, blind hole", "256 segments x 40 layers", holed_box(256, Q(1, 2), nullptr, 40)});
  cases.push_back(
      {"box, blind hole", "256 segments x 200 layers", holed_box(256, Q(1, 2), nullptr, 200)});
  for (std::size_t r : {6, 16, 40, 100, 224})
    cases.push_back({"noisy sphere", std::to_string(r) + " x " + std::to_string(2 * r),
                     star(r, 2 * r, random_radii(4 * r * r, 990, 1010, 1000, 7))});
  for (std::size_t f : {4, 32, 256})
    cases.push_back({"filleted L bracket", std::to_string(f) + " fillet segments",
                     prism(bracket_polygon(f), 0, 2)});
  cases.push_back({"filleted L bracket", "256 fillet segments x 100 layers",
                   prism(bracket_polygon(256), 0, 2, false, 100)});
  std::printf(
      "| mesh | size | triangles | polycone pieces | polycone s | CGAL pieces | CGAL s |\n");
  std::printf("|---|---|---:|---:|---:|---:|---:|\n");
  int k = 0;
  for (const Case& c : cases) {
    const Polyhedron p = make_polyhedron(c.mesh.v, c.mesh.f, c.family);
    if (p.triangles.size() > max_triangles) continue;
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<ConvexPiece> pieces = convex_pieces(Shape{c.family, p});
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::string cgal_pieces = "-", cgal_s = "-";
    if (!cgal.empty()) {
      const std::string off = dir + "/bench_decomposition_" + std::to_string(k++) + ".off";
      const std::string res = off + ".txt";
      write_off(p, off);
      const std::string cmd = "timeout " + std::to_string(cgal_timeout) + " " + cgal + " " + off +
                              " > " + res + " 2>/dev/null";
      const int rc = std::system(cmd.c_str());
      std::ifstream in(res);
      std::string a, b;
      if (rc == 0 && (in >> a >> b)) {
        cgal_pieces = a;
        cgal_s = b;
      } else {
        cgal_pieces = "timeout";
        cgal_s = "> " + std::to_string(static_cast<int>(cgal_timeout));
      }
    }
    std::printf("| %s | %s | %zu | %zu | %.3f | %s | %s |\n", c.family.c_str(), c.size.c_str(),
                p.triangles.size(), pieces.size(), s, cgal_pieces.c_str(), cgal_s.c_str());
    std::fflush(stdout);
  }
  return 0;
}
