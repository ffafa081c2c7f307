#include "polycone/io/mesh_file.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>

#include "mesh_readers.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/numeric/sqrt.hpp"

namespace polycone::io {

MeshData read_mesh_file(const std::string& path, const std::string& shown) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ParseError(shown, 0, "cannot read: is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int error = errno;
    throw ParseError(shown, 0, std::string("cannot open: ") + std::strerror(error));
  }
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  MeshData mesh;
  if (ext == ".obj")
    mesh = detail::read_obj(in, shown);
  else if (ext == ".stl")
    mesh = detail::read_stl(in, shown);
  else if (ext == ".off")
    mesh = detail::read_off(in, shown);
  else
    throw ParseError(shown, 0, "unknown mesh format '" + ext + "': expected .obj, .stl or .off");
  if (mesh.faces.empty()) throw ParseError(shown, 0, "the mesh has no faces");
  return mesh;
}

Rational snap_step(const Rational& tolerance) {
  Rational step = 1;
  while (step > tolerance) step /= 10;
  while (step * 10 <= tolerance) step *= 10;
  return step;
}

Rational default_mesh_tolerance(const MeshData& mesh) {
  if (mesh.vertices.empty()) return Rational(1, 1000000000);
  // Exact: the squared diagonal of 1e200-sized coordinates overflows a double, and that of
  // 1e-200-sized ones is 0 in doubles (a tolerance of 1e-9 then, far larger than the part).
  Rational d2 = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    Rational lo = mesh.vertices[0][i], hi = lo;
    for (const auto& v : mesh.vertices) lo = std::min(lo, v[i]), hi = std::max(hi, v[i]);
    d2 += (hi - lo) * (hi - lo);
  }
  if (d2 == 0) d2 = 1;
  return approximate_sqrt(d2) / 1000000000;
}

namespace {

// The integer nearest to q, halves away from zero.
Integer round_half_away(const Rational& q) {
  const Rational shifted = q >= 0 ? Rational(q + Rational(1, 2)) : Rational(q - Rational(1, 2));
  Integer r;
  if (q >= 0)
    mpz_fdiv_q(r.get_mpz_t(), shifted.get_num_mpz_t(), shifted.get_den_mpz_t());
  else
    mpz_cdiv_q(r.get_mpz_t(), shifted.get_num_mpz_t(), shifted.get_den_mpz_t());
  return r;
}

}  // namespace

void snap_to_grid(MeshData& mesh, const Rational& step) {
  if (step > 0)
    for (auto& v : mesh.vertices)
      for (Rational& x : v) x = Rational(round_half_away(x / step)) * step;
  std::map<geometry::Point, std::size_t> index;
  std::vector<geometry::Point> welded;
  std::vector<std::size_t> renumber(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    auto [it, fresh] = index.emplace(mesh.vertices[i], welded.size());
    if (fresh) welded.push_back(mesh.vertices[i]);
    renumber[i] = it->second;
  }
  for (auto& f : mesh.faces)
    for (auto& i : f) i = renumber.at(i);
  mesh.vertices = std::move(welded);
}

}  // namespace polycone::io
