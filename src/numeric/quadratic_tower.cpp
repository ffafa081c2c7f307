// Exact arithmetic in a tower of quadratic fields (quadratic_tower.hpp).
#include "quadratic_tower.hpp"

#include <cmath>
#include <stdexcept>

namespace polycone::detail {
namespace {

int sgn(const Rational& q) { return sgn(q.get_num()); }

constexpr double kEps = 1.1102230246251565e-16;  // 2^-53
constexpr double kInf = 1e300;

// A double whose relative error bounds hold: finite and far from underflow.
bool normal(double x) {
  return x == 0 || (std::isfinite(x) && std::abs(x) > 1e-280 && std::abs(x) < 1e280);
}

}  // namespace

Surd QuadraticTower::constant(const Rational& q) const {
  Surd x(size());
  x[0] = q;
  return x;
}

Surd QuadraticTower::lift(Surd x) const {
  x.resize(size());
  return x;
}

Surd QuadraticTower::adjoin_sqrt(const Rational& r) {
  if (sgn(r) < 0) throw std::logic_error("QuadraticTower: the root of a negative number");
  if (sgn(r) == 0) return constant(0);
  if (rational_radicands_) {
    // sqrt(r) = u / prod(r_i) * prod(sqrt r_i) when r prod(r_i) = u^2, for a set S of roots.
    for (std::size_t mask = 0; mask < size(); ++mask) {
      Rational p = r, u;
      for (std::size_t i = 0; i < levels(); ++i)
        if (mask >> i & 1U) p *= radicands_[i][0];
      if (!rational_sqrt(p, u)) continue;
      Surd x(size());
      x[mask] = u * r / p;  // u / prod(r_i), as p = r prod(r_i)
      return x;
    }
  }
  radicands_.push_back(constant(r));
  roots_.push_back(std::sqrt(r.get_d()));
  root_errors_.push_back(normal(r.get_d()) ? 4 * kEps : kInf);
  Surd x(size());
  x[size() / 2] = 1;
  return x;
}

Surd QuadraticTower::adjoin_sqrt(const Surd& r) {
  if (sign(r) <= 0) throw std::logic_error("QuadraticTower: the root of a number <= 0");
  bool rational = true;
  for (std::size_t i = 1; i < r.size(); ++i) rational = rational && sgn(r[i]) == 0;
  if (rational && rational_radicands_) return adjoin_sqrt(r[0]);
  const double v = value(r);
  // sqrt(v (1 + e)) = sqrt(v) (1 + e / 2 + ...): half the radicand's relative error.
  double bound = 0;
  const double rel = value_bound(r, bound) && std::abs(v) > 0 ? bound / std::abs(v) : kInf;
  radicands_.push_back(lift(r));
  roots_.push_back(std::sqrt(v));
  root_errors_.push_back(rel < 1e-3 ? rel / 2 + 4 * kEps : kInf);
  rational_radicands_ = false;
  Surd x(size());
  x[size() / 2] = 1;
  return x;
}

Surd QuadraticTower::add(const Surd& x, const Surd& y) const {
  Surd z(size());
  for (std::size_t i = 0; i < z.size(); ++i) z[i] = x[i] + y[i];
  return z;
}

Surd QuadraticTower::sub(const Surd& x, const Surd& y) const {
  Surd z(size());
  for (std::size_t i = 0; i < z.size(); ++i) z[i] = x[i] - y[i];
  return z;
}

Surd QuadraticTower::scale(const Surd& x, const Rational& q) const {
  Surd z(size());
  for (std::size_t i = 0; i < z.size(); ++i) z[i] = x[i] * q;
  return z;
}

// (a + b sqrt r)(c + d sqrt r) = (ac + bd r) + (ad + bc) sqrt r, one level down.
void QuadraticTower::mul_into(const Rational* x, const Rational* y, std::size_t level,
                              Rational* out) const {
  if (level == 0) {
    out[0] = x[0] * y[0];
    return;
  }
  const std::size_t h = std::size_t(1) << (level - 1);
  // Karatsuba: ad + bc = (a + b)(c + d) - ac - bd.
  std::vector<Rational> ac(h), bd(h), sx(h), sy(h), cross(h);
  mul_into(x, y, level - 1, ac.data());
  mul_into(x + h, y + h, level - 1, bd.data());
  for (std::size_t i = 0; i < h; ++i) {
    sx[i] = x[i] + x[h + i];
    sy[i] = y[i] + y[h + i];
  }
  mul_into(sx.data(), sy.data(), level - 1, cross.data());
  const Surd& r = radicands_[level - 1];
  bool rational = true;
  for (std::size_t i = 1; i < h; ++i) rational = rational && sgn(r[i]) == 0;
  if (rational) {
    for (std::size_t i = 0; i < h; ++i) out[i] = ac[i] + bd[i] * r[0];
  } else {
    std::vector<Rational> bdr(h);
    mul_into(bd.data(), r.data(), level - 1, bdr.data());
    for (std::size_t i = 0; i < h; ++i) out[i] = ac[i] + bdr[i];
  }
  for (std::size_t i = 0; i < h; ++i) out[h + i] = cross[i] - ac[i] - bd[i];
}

Surd QuadraticTower::mul(const Surd& x, const Surd& y) const {
  Surd z(size());
  mul_into(x.data(), y.data(), levels(), z.data());
  return z;
}

int QuadraticTower::sign_at(const Rational* x, std::size_t level) const {
  if (level == 0) return sgn(x[0]);
  const std::size_t h = std::size_t(1) << (level - 1);
  const int sa = sign_at(x, level - 1);
  const int sb = sign_at(x + h, level - 1);  // sqrt r > 0
  if (sb == 0) return sa;
  if (sa == 0 || sa == sb) return sa == 0 ? sb : sa;
  // Opposite signs: compare a^2 with b^2 r.
  std::vector<Rational> aa(h), bb(h), bbr(h);
  mul_into(x, x, level - 1, aa.data());
  mul_into(x + h, x + h, level - 1, bb.data());
  mul_into(bb.data(), radicands_[level - 1].data(), level - 1, bbr.data());
  for (std::size_t i = 0; i < h; ++i) aa[i] -= bbr[i];
  const int norm = sign_at(aa.data(), level - 1);
  if (norm == 0) return 0;
  return norm > 0 ? sa : sb;
}

bool QuadraticTower::value_bound(const Surd& x, double& bound) const {
  // Each term c_k prod sqrt(r_i): c_k to within kEps, each root to within its error, the
  // product's roundings: relative error at most kEps + sum e_i + levels kEps (to first
  // order; doubled below for the rest). The sum of the terms adds size() kEps of their
  // absolute sum.
  double sum = 0, rel = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (sgn(x[k]) == 0) continue;
    const double c = x[k].get_d();
    if (!normal(c)) return false;
    double term = std::abs(c), e = kEps * double(levels() + 2);
    for (std::size_t i = 0; i < levels(); ++i)
      if (k >> i & 1U) {
        term *= roots_[i];
        e += root_errors_[i];
      }
    if (!normal(term) || e > 1e-3) return false;
    sum += term;
    rel = std::max(rel, e);
  }
  bound = 2 * sum * (rel + kEps * double(x.size() + 1));
  return std::isfinite(bound);
}

int QuadraticTower::filtered_sign(const Surd& x) const {
  double bound = 0;
  if (!value_bound(x, bound)) return 2;
  const double v = value(x);
  if (v > bound) return 1;
  if (v < -bound) return -1;
  return 2;
}

int QuadraticTower::filtered_difference_sign(const Surd& a, const Surd& b, const Surd& c,
                                             const Surd& d) const {
  double ea = 0, eb = 0, ec = 0, ed = 0;
  if (!value_bound(a, ea) || !value_bound(b, eb) || !value_bound(c, ec) || !value_bound(d, ed))
    return 2;
  const double va = value(a), vb = value(b), vc = value(c), vd = value(d);
  const double ab = va * vb, cd = vc * vd;
  // |a b - va vb| <= |va| eb + |vb| ea + ea eb, the same for c d, and three roundings.
  const double bound = 2 * (std::abs(va) * eb + std::abs(vb) * ea + ea * eb + std::abs(vc) * ed +
                            std::abs(vd) * ec + ec * ed + 3 * kEps * (std::abs(ab) + std::abs(cd)));
  if (!std::isfinite(bound) || !normal(ab) || !normal(cd)) return 2;
  const double diff = ab - cd;
  if (diff > bound) return 1;
  if (diff < -bound) return -1;
  return 2;
}

int QuadraticTower::filtered_norm_sign(const Surd& x, const Surd& y, const Rational& c) const {
  double ex = 0, ey = 0;
  if (!value_bound(x, ex) || !value_bound(y, ey)) return 2;
  const double vx = value(x), vy = value(y), vc = c.get_d();
  if (!normal(vc)) return 2;
  const double q = vx * vx + vy * vy;
  // |x^2 - vx^2| <= 2 |vx| ex + ex^2; c to within 2 kEps; three roundings.
  const double bound = 2 * (2 * std::abs(vx) * ex + ex * ex + 2 * std::abs(vy) * ey + ey * ey +
                            2 * kEps * std::abs(vc) + 3 * kEps * (q + std::abs(vc)));
  if (!std::isfinite(bound) || !normal(q)) return 2;
  if (q - vc > bound) return 1;
  if (q - vc < -bound) return -1;
  return 2;
}

int QuadraticTower::sign(const Surd& x) const {
  const int s = filtered_sign(x);
  return s != 2 ? s : sign_at(x.data(), levels());
}

bool QuadraticTower::is_rational(const Surd& x) {
  for (std::size_t i = 1; i < x.size(); ++i)
    if (sgn(x[i]) != 0) return false;
  return true;
}

double QuadraticTower::value(const Surd& x) const {
  double v = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (sgn(x[k]) == 0) continue;
    double term = x[k].get_d();
    for (std::size_t i = 0; i < levels(); ++i)
      if (k >> i & 1U) term *= roots_[i];
    v += term;
  }
  return v;
}

}  // namespace polycone::detail
