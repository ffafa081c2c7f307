// cgal_decomposition FILE.off: reads a closed triangle mesh, builds CGAL's exact
// Nef_polyhedron_3 of it and runs convex_decomposition_3; prints the number of convex
// volumes (the inner volumes, marked) and the seconds of the decomposition (Nef built first,
// not counted). The benchmark's peer only (CGAL is GPL): never linked with polycone.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Nef_polyhedron_3.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/convex_decomposition_3.h>

#include <chrono>
#include <fstream>
#include <iostream>

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Polyhedron = CGAL::Polyhedron_3<Kernel>;
using Nef = CGAL::Nef_polyhedron_3<Kernel>;

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  std::ifstream in(argv[1]);
  Polyhedron p;
  in >> p;
  if (!in && !in.eof()) return 2;
  Nef nef(p);
  const auto t0 = std::chrono::steady_clock::now();
  CGAL::convex_decomposition_3(nef);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::size_t pieces = 0;
  for (auto c = ++nef.volumes_begin(); c != nef.volumes_end(); ++c)
    if (c->mark()) ++pieces;
  std::cout << pieces << ' ' << s << '\n';
  return 0;
}
