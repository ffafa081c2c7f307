#include "polycone/contact/friction.hpp"

#include <cmath>

#include "normal_doubles.hpp"
#include "polycone/cone/conversion.hpp"
#include "polycone/core/budget.hpp"

namespace polycone {
namespace {

template <class V>
bool in_cone(const V& f, const std::vector<Rational>& n, const Rational& mu) {
  const Rational fn = dot(n, f);
  if (fn < 0) return false;
  Rational ff = 0, nn = 0;
  for (std::size_t i = 0; i < n.size(); ++i) {
    ff += Rational(f[i]) * Rational(f[i]);
    nn += n[i] * n[i];
  }
  return ff * nn - fn * fn <= mu * mu * fn * fn;
}

// The nearest rational with denominator 2^30: enough for a direction, exact from then on.
Rational to_q(double x) {
  Rational r(static_cast<long>(std::llround(x * 1073741824.0)), 1073741824L);
  r.canonicalize();
  return r;
}

}  // namespace

bool in_coulomb_cone(const std::vector<Rational>& f, const std::vector<Rational>& n,
                     const Rational& mu) {
  return in_cone(f, n, mu);
}

bool in_coulomb_cone(const Vector& f, const std::vector<Rational>& n, const Rational& mu) {
  return in_cone(f, n, mu);
}

bool halfspace_holds_coulomb_cone(const std::vector<Rational>& g, const std::vector<Rational>& n,
                                  const Rational& mu) {
  const Rational gn = dot(n, g);
  if (gn > 0) return false;
  Rational gg = 0, nn = 0;
  for (std::size_t i = 0; i < n.size(); ++i) {
    gg += g[i] * g[i];
    nn += n[i] * n[i];
  }
  return gn * gn >= mu * mu * (gg * nn - gn * gn);
}

Matrix circumscribed_friction_edges(const std::vector<Rational>& n, const Rational& mu,
                                    std::size_t faces) {
  if (mu == 0) return {primitive_integer_vector(n)};
  // a unit tangent basis (u, v) of n's plane, in doubles: only the directions matter, the
  // containment of K is proved exactly below
  // (of n scaled by a power of two when its squares would overflow or vanish: bit for bit
  // the same directions, and the same exact test below)
  const std::vector<Rational> d = detail::sized_for_doubles(n, -400, 400);
  const double nx = d[0].get_d(), ny = d[1].get_d(), nz = d[2].get_d();
  const double nn = std::sqrt(nx * nx + ny * ny + nz * nz);
  const double ax = std::fabs(nx), ay = std::fabs(ny), az = std::fabs(nz);
  const int k = ax <= ay && ax <= az ? 0 : (ay <= az ? 1 : 2);
  const double ex = k == 0, ey = k == 1, ez = k == 2;
  double ux = ny * ez - nz * ey, uy = nz * ex - nx * ez, uz = nx * ey - ny * ex;
  const double un = std::sqrt(ux * ux + uy * uy + uz * uz);
  ux /= un, uy /= un, uz /= un;
  const double vx = (ny * uz - nz * uy) / nn, vy = (nz * ux - nx * uz) / nn,
               vz = (nx * uy - ny * ux) / nn;
  const double m = mu.get_d();
  FaceForm face{3, {}, {}};
  for (std::size_t j = 0; j < faces; ++j) {
    const double th = 2 * M_PI * static_cast<double>(j) / static_cast<double>(faces);
    const double c = std::cos(th), s = std::sin(th);
    // the ideal tangent plane's outward normal t - mu n / |n|, pushed out until proved
    for (double push = 1e-9;; push *= 4) {
      check_time_limit("the friction edges");
      const double lam = m * (1 + push) / nn;
      const std::vector<Rational> a{to_q(c * ux + s * vx - lam * nx),
                                    to_q(c * uy + s * vy - lam * ny),
                                    to_q(c * uz + s * vz - lam * nz)};
      if (halfspace_holds_coulomb_cone(a, n, mu)) {
        face.inequalities.push_back(primitive_integer_vector(a));
        break;
      }
    }
  }
  return to_span_form(face).rays;
}

}  // namespace polycone
