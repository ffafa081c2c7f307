// STL files, binary (80-byte header, a count, 50 bytes per triangle) and ASCII.
#include <cstdint>
#include <cstring>
#include <iterator>
#include <sstream>
#include <string>

#include "mesh_readers.hpp"
#include "polycone/core/errors.hpp"

namespace polycone::detail {

namespace {

float little_endian_float(const unsigned char* p) {
  const std::uint32_t bits = std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 |
                             std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

MeshData read_binary(const std::string& data, const std::string& shown) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
  const std::uint32_t n = std::uint32_t(bytes[80]) | std::uint32_t(bytes[81]) << 8 |
                          std::uint32_t(bytes[82]) << 16 | std::uint32_t(bytes[83]) << 24;
  MeshData mesh;
  for (std::uint32_t t = 0; t < n; ++t) {
    const unsigned char* tri = bytes + 84 + 50 * std::size_t(t) + 12;  // after the normal
    std::vector<std::size_t> face;
    for (std::size_t v = 0; v < 3; ++v) {
      geometry::Point p;
      for (std::size_t k = 0; k < 3; ++k)
        p.push_back(shortest_decimal(little_endian_float(tri + 12 * v + 4 * k), shown,
                                     "triangle " + std::to_string(t)));
      face.push_back(mesh.vertices.size());
      mesh.vertices.push_back(p);
    }
    mesh.faces.push_back(face);
  }
  return mesh;
}

MeshData read_ascii(const std::string& data, const std::string& shown) {
  std::istringstream in(data);
  MeshData mesh;
  std::vector<std::size_t> loop;
  bool in_loop = false;
  std::size_t line = 0;
  for (std::string text; std::getline(in, text);) {
    ++line;
    std::istringstream words(text);
    std::string word;
    if (!(words >> word)) continue;
    if (word == "outer") {
      loop.clear();
      in_loop = true;
    } else if (word == "vertex") {
      if (!in_loop) throw ParseError(shown, line, "'vertex' outside an 'outer loop'");
      geometry::Point p;
      for (std::size_t k = 0; k < 3; ++k) {
        std::string number;
        Rational q;
        if (!(words >> number)) throw ParseError(shown, line, "a vertex needs 3 numbers");
        const NumberStatus s = parse_rational_status(number, q);
        if (s != NumberStatus::ok) throw ParseError(shown, line, number_fault(s, number));
        p.push_back(q);
      }
      loop.push_back(mesh.vertices.size());
      mesh.vertices.push_back(p);
    } else if (word == "endloop") {
      if (loop.size() < 3)
        throw ParseError(shown, line,
                         "a facet needs 3 vertices, got " + std::to_string(loop.size()));
      mesh.faces.push_back(loop);
      in_loop = false;
    } else if (word != "solid" && word != "facet" && word != "endfacet" && word != "endsolid") {
      throw ParseError(shown, line, "unexpected '" + word + "' in an ASCII STL file");
    }
  }
  if (in_loop) throw ParseError(shown, line, "the file ends inside a facet");
  return mesh;
}

}  // namespace

MeshData read_stl(std::istream& in, const std::string& shown) {
  const std::string data{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (data.size() >= 84) {
    const auto* b = reinterpret_cast<const unsigned char*>(data.data());
    const std::uint64_t n = std::uint64_t(b[80]) | std::uint64_t(b[81]) << 8 |
                            std::uint64_t(b[82]) << 16 | std::uint64_t(b[83]) << 24;
    if (data.size() == 84 + 50 * n) return read_binary(data, shown);
  }
  if (data.compare(0, 5, "solid") == 0) return read_ascii(data, shown);
  throw ParseError(shown, 0,
                   "not an STL file: neither ASCII ('solid ...') nor binary (" +
                       std::to_string(data.size()) + " bytes, not 84 + 50 per triangle)");
}

}  // namespace polycone::detail
