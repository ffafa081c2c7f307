#pragma once
// Internal: the readers behind read_mesh_file (mesh_obj.cpp, mesh_stl.cpp, mesh_text.cpp).
#include <istream>
#include <string>

#include "polycone/io/mesh_file.hpp"

namespace polycone::detail {

using io::MeshData;

MeshData read_obj(std::istream& in, const std::string& shown);
MeshData read_stl(std::istream& in, const std::string& shown);
MeshData read_off(std::istream& in, const std::string& shown);

/// The shortest decimal that reads back as x, as an exact rational.
/// @throws ParseError "shown: <what>: not a finite number" for NaN and infinities.
Rational shortest_decimal(double x, const std::string& shown, const std::string& what);
Rational shortest_decimal(float x, const std::string& shown, const std::string& what);

}  // namespace polycone::detail
