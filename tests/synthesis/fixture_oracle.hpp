#pragma once
// A brute force for planar modular fixtures, written apart from synthesis/fixture.cpp: every
// lattice point of a window (no distance pruning), every edge triple, the rotations found by
// scanning the raw 3x3 consistency determinant over the circle (no closed form), in
// doubles; each clamp segment confirmed by the cone engine's form-closure test (the
// conversion) at its midpoint. Decisions within a margin of their boundary are not
// guessed: they are counted as ambiguous.
//
// Where a locator touches the part more than once (its disk at distance R, to within 1e-9
// of the part, of another edge or a vertex; a point locator at a vertex), its contact is
// the scene's contact with every normal there ("all", or "any" for a point at a convex
// vertex, CONVENTIONS.md 2), and the clamp positions that close are found by the
// conversion's form-closure test on a grid along the edge. A pose met from several edge
// triples is one design.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "polycone/analysis/form_closure_test.hpp"
#include "polycone/contact/scene.hpp"

namespace polycone::testing {

// The little linear algebra the oracle needs, in doubles.
struct V {
  double a = 0, b = 0;
  V() = default;
  V(double x, double y) : a(x), b(y) {}
  double x() const { return a; }
  double y() const { return b; }
  V operator+(const V& o) const { return {a + o.a, b + o.b}; }
  V operator-(const V& o) const { return {a - o.a, b - o.b}; }
  double dot(const V& o) const { return a * o.a + b * o.b; }
  double squaredNorm() const { return dot(*this); }
  double norm() const { return std::sqrt(squaredNorm()); }
  V normalized() const { return {a / norm(), b / norm()}; }
};
inline V operator*(double s, const V& v) { return {s * v.a, s * v.b}; }
using M3 = std::array<std::array<double, 3>, 3>;
inline double det3(const M3& m) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}
// Solves m x = r by Cramer's rule.
inline std::array<double, 3> solve3(const M3& m, const std::array<double, 3>& r) {
  const double d = det3(m);
  std::array<double, 3> x{};
  for (int c = 0; c < 3; ++c) {
    M3 mc = m;
    for (int i = 0; i < 3; ++i) mc[i][c] = r[i];
    x[c] = det3(mc) / d;
  }
  return x;
}

// A double as the simplest rational within 1e-12 of it (denominators up to 10^6, by its
// continued fraction), else exactly: the oracle's scenes keep a rational pose's degenerate
// contacts (two forces on one line) degenerate, as rounding would not.
inline Rational snap(double x) {
  double r = x;
  long p0 = 0, q0 = 1, p1 = 1, q1 = 0;  // convergents p/q
  for (int it = 0; it < 40; ++it) {
    const double a = std::floor(r);
    if (std::abs(a) > 1e12) break;
    const long ai = static_cast<long>(a);
    const long p2 = ai * p1 + p0, q2 = ai * q1 + q0;
    if (q2 > 1000000) break;
    p0 = p1, q0 = q1, p1 = p2, q1 = q2;
    if (std::abs(x - double(p1) / double(q1)) < 1e-12 * (1 + std::abs(x))) {
      Rational out(p1, q1);
      out.canonicalize();
      return out;
    }
    if (r == a) break;
    r = 1 / (r - a);
  }
  return Rational(x);
}

struct OracleDesign {
  std::array<std::array<long, 2>, 3> locators;
  std::array<std::size_t, 4> edges;
  double angle;  // radians, (-pi, pi]
  V translation;
  /// Every edge each locator touches (sorted), and the vertices its disk touches.
  std::array<std::vector<std::size_t>, 3> touched_edges, touched_vertices;
  std::array<bool, 3> any{};  // a point locator at a convex vertex
};

struct OracleResult {
  std::vector<OracleDesign> sure;
  std::size_t ambiguous = 0;
};

inline OracleResult brute_force_fixtures(const std::vector<std::array<double, 2>>& poly,
                                         double pitch, double radius) {
  const std::size_t m = poly.size();
  std::vector<V> v(m), e(m), n(m);
  std::vector<double> d(m);
  double diam = 0;
  for (std::size_t k = 0; k < m; ++k) {
    v[k] = V(poly[k][0], poly[k][1]);
    const auto& w = poly[(k + 1) % m];
    e[k] = V(w[0], w[1]) - v[k];
    n[k] = V(e[k].y(), -e[k].x()).normalized();
    d[k] = n[k].dot(v[k]) + radius;
    for (const auto& p : poly) diam = std::max(diam, (V(p[0], p[1]) - v[k]).norm());
  }
  const double eps = 1e-8 * (1 + diam);
  const long window = static_cast<long>(std::ceil((diam + 2 * radius) / pitch)) + 1;
  std::vector<std::array<long, 2>> pts;
  for (long i = 0; i <= window; ++i)
    for (long j = -window; j <= window; ++j)
      if (i > 0 || j > 0) pts.push_back({i, j});
  const auto rot = [](double t, const V& x) {
    return V(std::cos(t) * x.x() - std::sin(t) * x.y(), std::sin(t) * x.x() + std::cos(t) * x.y());
  };
  // Winding test: is p strictly inside the polygon?
  const auto inside = [&](const V& p) {
    bool in = false;
    for (std::size_t k = 0; k < m; ++k) {
      const V a = v[k], b = v[(k + 1) % m];
      if ((a.y() > p.y()) != (b.y() > p.y())) {
        const double x = a.x() + (p.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
        if (x > p.x()) in = !in;
      }
    }
    return in;
  };
  const auto seg_dist = [&](const V& p, std::size_t k, double& lambda) {
    lambda = (p - v[k]).dot(e[k]) / e[k].squaredNorm();
    const double l = std::clamp(lambda, 0.0, 1.0);
    return (p - v[k] - l * e[k]).norm();
  };
  OracleResult out;
  std::vector<OracleDesign> poses_seen;
  const int samples = 720;
  for (std::size_t i2 = 0; i2 < pts.size(); ++i2)
    for (std::size_t i3 = i2 + 1; i3 < pts.size(); ++i3) {
      const std::array<std::array<long, 2>, 3> loc = {{{0, 0}, pts[i2], pts[i3]}};
      V q[3];
      for (int k = 0; k < 3; ++k) q[k] = V(double(loc[k][0]) * pitch, double(loc[k][1]) * pitch);
      if ((q[1] - q[0]).norm() > diam + 2 * radius + eps) continue;
      if ((q[2] - q[0]).norm() > diam + 2 * radius + eps) continue;
      if ((q[2] - q[1]).norm() > diam + 2 * radius + eps) continue;
      for (std::size_t a = 0; a < m; ++a)
        for (std::size_t b = 0; b < m; ++b)
          for (std::size_t c = 0; c < m; ++c) {
            const std::size_t ed[3] = {a, b, c};
            const auto f = [&](double t) {
              M3 M;
              for (int k = 0; k < 3; ++k) {
                const V nk = rot(t, n[ed[k]]);
                M[k] = {nk.x(), nk.y(), nk.dot(q[k]) - d[ed[k]]};
              }
              return det3(M);
            };
            double fmax = 0;
            std::vector<double> fs(samples + 1);
            for (int s = 0; s <= samples; ++s) {
              fs[s] = f(2 * M_PI * s / samples);
              fmax = std::max(fmax, std::abs(fs[s]));
            }
            if (fmax < 1e-12) continue;  // no pose, or a continuum
            std::vector<double> roots;
            for (int s = 0; s < samples; ++s) {
              double lo = 2 * M_PI * s / samples, hi = 2 * M_PI * (s + 1) / samples;
              double flo = fs[s], fhi = fs[s + 1];
              if (flo == 0) {
                roots.push_back(lo);
                continue;
              }
              if ((flo < 0) == (fhi < 0)) {
                // A tangency (a double root) would show as a small minimum without a sign
                // change: count it as ambiguous.
                if (std::abs(flo) < 1e-6 * fmax && s > 0 && std::abs(fs[s - 1]) > std::abs(flo) &&
                    std::abs(fhi) > std::abs(flo))
                  ++out.ambiguous;
                continue;
              }
              for (int it = 0; it < 80; ++it) {
                const double mid = (lo + hi) / 2, fm = f(mid);
                if ((fm < 0) == (flo < 0))
                  lo = mid, flo = fm;
                else
                  hi = mid;
              }
              roots.push_back((lo + hi) / 2);
            }
            // A root at a sample is met from both sides (and 0 again at 2 pi): once each.
            std::vector<double> distinct;
            for (double t : roots) {
              bool seen = false;
              for (double u : distinct)
                seen = seen || std::abs(std::remainder(t - u, 2 * M_PI)) < 1e-9;
              if (!seen) distinct.push_back(t);
            }
            for (double t : distinct) {
              // A root where f barely crosses (a double root, Delta = 0) is known to about
              // the square root of the precision: not guessed.
              const double h = 1e-5;
              if (std::abs(f(t + h) - f(t - h)) / (2 * h) < 1e-3 * fmax) {
                ++out.ambiguous;
                continue;
              }
              // The translation: the normal equations of the three lines, then their residuals.
              double ata[2][2] = {{0, 0}, {0, 0}}, atr[2] = {0, 0};
              V nk3[3];
              double r[3];
              for (int k = 0; k < 3; ++k) {
                nk3[k] = rot(t, n[ed[k]]);
                r[k] = nk3[k].dot(q[k]) - d[ed[k]];
                ata[0][0] += nk3[k].x() * nk3[k].x();
                ata[0][1] += nk3[k].x() * nk3[k].y();
                ata[1][1] += nk3[k].y() * nk3[k].y();
                atr[0] += nk3[k].x() * r[k];
                atr[1] += nk3[k].y() * r[k];
              }
              const double dn = ata[0][0] * ata[1][1] - ata[0][1] * ata[0][1];
              const V tr((atr[0] * ata[1][1] - atr[1] * ata[0][1]) / dn,
                         (ata[0][0] * atr[1] - ata[0][1] * atr[0]) / dn);
              double resid = 0;
              for (int k = 0; k < 3; ++k) resid = std::max(resid, std::abs(nk3[k].dot(tr) - r[k]));
              if (resid > 1e-6 * (1 + diam)) continue;
              V cen[3];
              bool ok = true, amb = false;
              std::array<int, 3> at_vertex{};  // R = 0: -1 at its edge's first vertex, 1 last
              const double tight = 1e-9 * (1 + diam);
              for (int k = 0; k < 3 && ok; ++k) {
                cen[k] = rot(-t, q[k] - tr);
                double lambda;
                seg_dist(cen[k], ed[k], lambda);
                if (lambda < -1e-9 || lambda > 1 + 1e-9) {
                  ok = false;
                } else if (radius == 0 && std::abs(lambda) < 1e-12 * (1 + diam)) {
                  at_vertex[k] = -1;
                } else if (radius == 0 && std::abs(1 - lambda) < 1e-12 * (1 + diam)) {
                  at_vertex[k] = 1;
                } else if (lambda < 1e-6 || lambda > 1 - 1e-6) {
                  amb = true;
                }
              }
              if (!ok) continue;
              std::array<std::vector<std::size_t>, 3> tedges, tverts;
              std::array<bool, 3> any{};
              for (int k = 0; k < 3 && ok; ++k) {
                tedges[k] = {ed[k]};
                if (at_vertex[k] != 0) {
                  const std::size_t b0 = at_vertex[k] > 0 ? (ed[k] + 1) % m : ed[k];
                  const std::size_t a0 = (b0 + m - 1) % m;
                  tedges[k] = {std::min(a0, b0), std::max(a0, b0)};
                  any[k] = e[a0].x() * e[b0].y() - e[a0].y() * e[b0].x() > 0;
                }
                // The centre nudged outward must be outside; no edge nearer than R.
                if (at_vertex[k] == 0 && inside(cen[k] + 1e-7 * (1 + diam) * n[ed[k]])) ok = false;
                if (at_vertex[k] != 0) {
                  // A point at a vertex: outside the part just off it, along the bisector
                  // of the two outward normals (a convex vertex) or between them (reflex).
                  const V bis = (n[tedges[k][0]] + n[tedges[k][1]]).normalized();
                  if (inside(cen[k] + 1e-7 * (1 + diam) * bis)) ok = false;
                }
                for (std::size_t j = 0; j < m && ok; ++j) {
                  if (j == ed[k] || (at_vertex[k] != 0 && (j == tedges[k][0] || j == tedges[k][1])))
                    continue;
                  double lambda;
                  const double dist = seg_dist(cen[k], j, lambda);
                  if (dist < radius - eps) {
                    ok = false;
                  } else if (radius > 0 && std::abs(dist - radius) < tight) {
                    if (lambda > 1e-9 && lambda < 1 - 1e-9) {
                      tedges[k].push_back(j);
                    } else if (lambda < -1e-9 || lambda > 1 + 1e-9) {
                      // The disk touches the vertex nearest it (feet beyond the edge).
                      const std::size_t vtx = lambda < 0 ? j : (j + 1) % m;
                      if (std::find(tverts[k].begin(), tverts[k].end(), vtx) == tverts[k].end())
                        tverts[k].push_back(vtx);
                    } else {
                      amb = true;
                    }
                  } else if (radius > 0 && dist < radius + eps) {
                    amb = true;
                  }
                }
                std::sort(tedges[k].begin(), tedges[k].end());
                std::sort(tverts[k].begin(), tverts[k].end());
              }
              if (!ok) continue;
              if (amb) {
                ++out.ambiguous;
                continue;
              }
              const bool several = tedges[0].size() + tedges[1].size() + tedges[2].size() +
                                       tverts[0].size() + tverts[1].size() + tverts[2].size() >
                                   3;
              // The scene of the four contacts, in the part's frame, clamp at lm on dc.
              const auto scene = [&](std::size_t dc, double lm) {
                Scene s;
                s.space = Space::planar;
                for (int k = 0; k < 3; ++k) {
                  Contact ct;
                  const bool multi = tedges[k].size() + tverts[k].size() > 1;
                  const V p = multi || radius == 0 ? cen[k] : cen[k] - radius * n[ed[k]];
                  ct.point = {snap(p.x()), snap(p.y())};
                  for (const std::size_t j : tedges[k])  // (e_y, -e_x): rational
                    ct.normals.push_back({snap(e[j].y()), snap(-e[j].x())});
                  for (const std::size_t vtx : tverts[k]) {
                    const V dir = cen[k] - v[vtx];
                    ct.normals.push_back({snap(dir.x()), snap(dir.y())});
                  }
                  ct.combine = any[k] ? Combine::any : Combine::all;
                  s.contacts.push_back(ct);
                }
                const V p = v[dc] + lm * e[dc];
                Contact ct;
                ct.point = {snap(p.x()), snap(p.y())};
                ct.normals = {{snap(e[dc].y()), snap(-e[dc].x())}};
                s.contacts.push_back(ct);
                return s;
              };
              // A pose met before (from another triple of the edges it touches).
              const double ang = std::remainder(t, 2 * M_PI);
              bool seen = false;
              for (const auto& d0 : poses_seen)
                seen = seen || (d0.locators == loc &&
                                std::abs(std::remainder(d0.angle - ang, 2 * M_PI)) < 1e-7 &&
                                (d0.translation - tr).norm() < 1e-7 * (1 + diam));
              if (seen) continue;
              poses_seen.push_back({loc, {a, b, c, 0}, ang, tr, tedges, tverts, any});
              if (several) {
                // The clamp positions that close, on a grid of each edge (the conversion):
                // sure where two neighbours close (the rounding of the contacts could close
                // a degenerate pose at one point).
                for (std::size_t dc = 0; dc < m; ++dc) {
                  int run = 0, best = 0;
                  for (int g = 1; g < 128 && best < 2; ++g) {
                    run = is_form_closed(scene(dc, g / 128.0)) ? run + 1 : 0;
                    best = std::max(best, run);
                  }
                  if (best >= 2)
                    out.sure.push_back({loc, {a, b, c, dc}, ang, tr, tedges, tverts, any});
                  else if (best == 1)
                    ++out.ambiguous;
                }
                continue;
              }
              // The clamp: W^-1 w4(lambda) < 0, affine in lambda.
              M3 W;
              for (int k = 0; k < 3; ++k) {
                const V& nk = n[ed[k]];
                W[0][k] = nk.x();
                W[1][k] = nk.y();
                W[2][k] = cen[k].x() * nk.y() - cen[k].y() * nk.x();
              }
              if (std::abs(det3(W)) < 1e-12) continue;
              for (std::size_t dc = 0; dc < m; ++dc) {
                const V& nd = n[dc];
                const auto w4 = [&](double l) {
                  const V x = v[dc] + l * e[dc];
                  return std::array<double, 3>{nd.x(), nd.y(), x.x() * nd.y() - x.y() * nd.x()};
                };
                const auto mu0 = solve3(W, w4(0)), mu1 = solve3(W, w4(1));
                double lo = 0, hi = 1;
                for (int k = 0; k < 3; ++k) {
                  const double a0 = mu0[k], slope = mu1[k] - mu0[k];
                  if (std::abs(slope) < 1e-14) {
                    if (a0 >= 0) hi = -1;
                  } else if (slope > 0) {
                    hi = std::min(hi, -a0 / slope);
                  } else {
                    lo = std::max(lo, -a0 / slope);
                  }
                }
                if (hi - lo < -1e-7) continue;
                if (hi - lo < 1e-7) {
                  ++out.ambiguous;
                  continue;
                }
                // Confirm with the conversion, on the contacts rounded to rationals.
                if (!is_form_closed(scene(dc, (lo + hi) / 2))) continue;
                out.sure.push_back({loc, {a, b, c, dc}, ang, tr, tedges, tverts, any});
              }
            }
          }
    }
  return out;
}

}  // namespace polycone::testing
