// bench_mesh: reading a large mesh file the way a scene's "mesh" is read (issue 28): the
// reader, the default tolerance, the snapping and welding, and make_polyhedron() (the faces'
// checks and triangles, the edge and vertex checks, the volume, the merged faces and the
// self-intersection check, timed alone as well); one run of each, seconds of processor time.
//
// usage: bench_mesh FILE...   (.obj, .off or .stl; for example the meshes that
//   `python3 scripts/make-corpus.py DIR --only boxes` or `--only sphere` writes)
#include <cstdio>
#include <ctime>
#include <exception>
#include <functional>
#include <string>

#include "geometry/self_intersection.hpp"
#include "polycone/geometry/polyhedron.hpp"
#include "polycone/io/mesh_file.hpp"

using namespace polycone;

namespace {

// Processor time of this process (the machine is shared: wall-clock time says little).
double seconds(const std::function<void()>& f) {
  const std::clock_t t0 = std::clock();
  f();
  return static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_mesh FILE...\n");
    return 2;
  }
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string path = argv[i];
      io::MeshData mesh;
      const double read = seconds([&] { mesh = io::read_mesh_file(path, path); });
      Rational step;
      const double snap = seconds([&] {
        step = io::snap_step(io::default_mesh_tolerance(mesh));
        io::snap_to_grid(mesh, step);
      });
      geometry::Polyhedron p;
      const double make = seconds([&] {
        p = geometry::make_polyhedron(mesh.vertices, mesh.faces, path, geometry::Facing::outward);
      });
      const double self = seconds([&] { geometry::detail::check_self_intersections(p, path); });
      std::printf(
          "%s: %zu vertices, %zu triangles, %zu faces; read %.3f s, snap %.3f s (step %s), "
          "make_polyhedron %.3f s (of which the self-intersection check %.3f s)\n",
          path.c_str(), p.vertices.size(), p.triangles.size(), p.face_normals.size(), read, snap,
          step.get_str().c_str(), make, self);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_mesh: %s\n", e.what());
    return 2;
  }
  return 0;
}
