#include "polycone/analysis/planar.hpp"

#include <string>
#include <utility>

#include "polycone/core/errors.hpp"

namespace polycone {
namespace {

void check_planar_wrenches(const Cone& f, const char* what) {
  if (f.ambient_dim() != 3)
    throw InputError(std::string(what) + ": expected a cone of planar wrenches (R^3), got R^" +
                     std::to_string(f.ambient_dim()));
}

}  // namespace

std::optional<PlanarPoint> instantaneous_centre(const Vector& dq) {
  if (dq.size() != 3)
    throw InputError("instantaneous_centre: expected a planar twist (dx, dy, dtheta), got " +
                     std::to_string(dq.size()) + " coordinates");
  if (dq[2] == 0) return std::nullopt;
  PlanarPoint c = {Rational(-dq[1], dq[2]), Rational(dq[0], dq[2])};
  c[0].canonicalize();  // mpq_class(num, den) leaves a negative denominator as it is
  c[1].canonicalize();
  return c;
}

Cone forces_through(const Cone& force_set, const PlanarPoint& point) {
  check_planar_wrenches(force_set, "forces_through");
  // a . (f, p x f) = a_x f_x + a_y f_y + a_m (p_x f_y - p_y f_x)
  auto restrict = [&](const Matrix& rows) {
    Matrix out;
    for (const Vector& a : rows) {
      const Rational gx = Rational(a[0]) - Rational(a[2]) * point[1];
      const Rational gy = Rational(a[1]) + Rational(a[2]) * point[0];
      Vector g = primitive_integer_vector({gx, gy});
      if (g[0] != 0 || g[1] != 0) out.push_back(std::move(g));
    }
    return out;
  };
  const FaceForm& face = force_set.face();
  return Cone::from_face(FaceForm{2, restrict(face.inequalities), restrict(face.equalities)});
}

bool holds_couple(const Cone& force_set, int sense) {
  check_planar_wrenches(force_set, "holds_couple");
  if (sense != 1 && sense != -1)
    throw InputError("holds_couple: sense must be +1 or -1, got " + std::to_string(sense));
  for (const Vector& a : force_set.face().inequalities)
    if (sgn(a[2]) * sense > 0) return false;
  for (const Vector& e : force_set.face().equalities)
    if (sgn(e[2]) != 0) return false;
  return true;
}

}  // namespace polycone
