#pragma once
// Planar readings of the analysis (CONVENTIONS.md 2: a planar twist is dq = (dx, dy, dtheta),
// a planar wrench p = (f_x, f_y, m) with m = x cross f = x f_y - y f_x): the instantaneous
// centre of a twist, the forces through a point that the force set balances, and the pure
// couples it holds. Exact; the SVG pictures (polycone/picture/svg.hpp) draw them.
#include <array>
#include <optional>

#include "polycone/cone/cone.hpp"
#include "polycone/numeric/integer.hpp"

namespace polycone {

/// A point of the plane, exact.
using PlanarPoint = std::array<Rational, 2>;

/// The instantaneous centre of the planar twist dq = (dx, dy, dtheta): the point the motion
/// keeps fixed. A point p moves with velocity (dx - dtheta p_y, dy + dtheta p_x), which is
/// zero at p = (-dy / dtheta, dx / dtheta). No value when dtheta = 0: a translation, whose
/// centre is at infinity (in the direction perpendicular to (dx, dy)).
/// @throws InputError unless dq has 3 coordinates.
std::optional<PlanarPoint> instantaneous_centre(const Vector& dq);

/// The forces through `point` that a cone F of planar wrenches holds:
/// { f in R^2 | (f_x, f_y, point cross f) in F }, a cone of R^2 (in face form). A face row
/// (a_x, a_y, a_m) of F becomes (a_x - a_m point_y, a_y + a_m point_x); rows that vanish
/// are dropped. With F the admissible force set of a scene (analysis/forces.hpp), these are
/// the forces applied at `point` that the contacts balance.
/// @throws InputError unless F lives in R^3.
Cone forces_through(const Cone& force_set, const PlanarPoint& point);

/// Does the cone F of planar wrenches hold the pure couple (0, 0, sense)? sense = +1 is a
/// counter-clockwise moment, -1 a clockwise one. It does when every face row of F allows
/// it: no inequality with a_m * sense > 0 and no equality with a_m != 0.
/// @throws InputError unless F lives in R^3 and sense is +1 or -1.
bool holds_couple(const Cone& force_set, int sense);

}  // namespace polycone
