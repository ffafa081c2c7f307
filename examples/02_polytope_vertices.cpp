// A polytope through cddlib's homogenization: the cube [-1,1]^3 from its 6 facets.
#include <iostream>

#include "polycone/io/cdd_cone.hpp"
#include "polycone/io/cdd_file.hpp"

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : "examples/data/cube3.ine";
  const polycone::io::CddMatrix h = polycone::io::read_cdd_file(path);
  const polycone::io::CddMatrix v = polycone::io::convert(h);
  polycone::io::write_cdd(std::cout, v);
  return v.rows.size() == 8 ? 0 : 1;
}
