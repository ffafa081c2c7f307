#include "polycone/geometry/pose.hpp"

#include "polycone/core/errors.hpp"
#include "vec.hpp"

namespace polycone::geometry {

using namespace detail;

void check_pose(const Pose& pose, std::size_t dim, const std::string& where) {
  if (pose.translation.size() != dim)
    throw InputError(where + ".translation: expected " + std::to_string(dim) + " numbers, got " +
                     std::to_string(pose.translation.size()));
  if (pose.rotation.empty()) return;
  if (pose.rotation.size() != dim)
    throw InputError(where + ".rotation: expected " + std::to_string(dim) + " rows, got " +
                     std::to_string(pose.rotation.size()));
  for (std::size_t i = 0; i < dim; ++i)
    if (pose.rotation[i].size() != dim)
      throw InputError(where + ".rotation[" + std::to_string(i) + "]: expected " +
                       std::to_string(dim) + " numbers, got " +
                       std::to_string(pose.rotation[i].size()));
  // Orthogonal: the rows are orthonormal, exactly.
  for (std::size_t i = 0; i < dim; ++i)
    for (std::size_t j = i; j < dim; ++j) {
      const Rational d = dot(pose.rotation[i], pose.rotation[j]);
      if (d != (i == j ? 1 : 0))
        throw InputError(where + ".rotation: not a rotation: row " + std::to_string(i) + " . row " +
                         std::to_string(j) + " = " + d.get_str() + ", not " + (i == j ? "1" : "0") +
                         " (the matrix must be exactly orthogonal)");
    }
  const auto& r = pose.rotation;
  const Rational det = dim == 2 ? cross2(r[0], r[1]) : dot(r[0], cross(r[1], r[2]));
  if (det != 1)
    throw InputError(where + ".rotation: determinant " + det.get_str() +
                     ", not 1: a reflection is not a rigid motion");
}

Point rotate(const Pose& pose, const Point& v) {
  if (pose.rotation.empty()) return v;
  Point out(v.size(), Rational(0));
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = dot(pose.rotation[i], v);
  return out;
}

Point apply_pose(const Pose& pose, const Point& x) {
  return add(rotate(pose, x), pose.translation);
}

Shape posed(const Shape& shape, const Pose& pose) {
  Shape out = shape;
  if (auto* poly = std::get_if<Polygon>(&out.body)) {
    for (Point& v : poly->vertices) v = apply_pose(pose, v);
  } else {
    auto& p = std::get<Polyhedron>(out.body);
    for (Point& v : p.vertices) v = apply_pose(pose, v);
    for (Point& n : p.face_normals) n = primitive(rotate(pose, n));
  }
  return out;
}

}  // namespace polycone::geometry
