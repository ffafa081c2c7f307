#pragma once
// The Coulomb friction cone K = {f | |f_t| <= mu f_n} about a contact normal n, and the
// polyhedral cones that bracket it: an inscribed pyramid (every edge exactly inside K, so
// its cone lies in K) and a circumscribed one (every face exactly tangent to or outside K,
// so its cone holds K). Every test here is exact, on squared norms: no square root is taken
// of an input number.
#include <cstddef>
#include <vector>

#include "polycone/contact/scene.hpp"

namespace polycone {

/// Is f in the Coulomb cone about n? |f|^2 |n|^2 - (f.n)^2 <= mu^2 (f.n)^2 and f.n >= 0.
bool in_coulomb_cone(const std::vector<Rational>& f, const std::vector<Rational>& n,
                     const Rational& mu);
/// The same for an integer vector.
bool in_coulomb_cone(const Vector& f, const std::vector<Rational>& n, const Rational& mu);

/// Does the half-space {f | g . f <= 0} hold the whole Coulomb cone about n? That is,
/// -g lies in the dual cone: g . n <= 0 and (g . n)^2 >= mu^2 (|g|^2 |n|^2 - (g . n)^2).
/// With mu = 0 (the ray of n alone) it is g . n <= 0.
bool halfspace_holds_coulomb_cone(const std::vector<Rational>& g, const std::vector<Rational>& n,
                                  const Rational& mu);

/// The edges of a circumscribed pyramid of the spatial Coulomb cone about n, with `faces`
/// faces (>= 3): the extreme rays of face{a_1..a_faces}, where each a_j is a rational
/// approximation of the ideal tangent plane's normal at angle 2 pi j / faces, pushed outward
/// until halfspace_holds_coulomb_cone(a_j) is proved exactly. So the pyramid's cone holds K.
/// Primitive integer vectors. mu = 0 gives n alone (as a primitive integer vector).
Matrix circumscribed_friction_edges(const std::vector<Rational>& n, const Rational& mu,
                                    std::size_t faces);

}  // namespace polycone
