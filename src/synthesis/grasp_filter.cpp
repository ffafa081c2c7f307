#include "polycone/synthesis/grasp_filter.hpp"

#include <algorithm>
#include <cmath>

#include "polycone/cone/conversion.hpp"
#include "polycone/linalg/elimination.hpp"

namespace polycone::synthesis {

namespace {

constexpr double kUnit = 1.1102230246251565e-16;  // 2^-53
// |r~ - w / s| entrywise for a row scaled to max-abs 1 (truncation of get_d and the division)
constexpr double kRowError = 5e-16;
// Absolute slack for subnormal roundings (each bound below adds it).
constexpr double kTiny = 1e-290;

double gamma(std::size_t n) {
  const double nu = static_cast<double>(n) * kUnit;
  return 2 * nu / (1 - nu);  // twice Higham's gamma_n: room for the bound's own roundings
}

// A dense tableau: `rows` constraints over `cols` columns and the right-hand side (last).
struct Tableau {
  std::size_t rows = 0, cols = 0;
  std::vector<double> a;  // rows x (cols + 1)
  std::vector<std::size_t> basis;
  double& at(std::size_t i, std::size_t j) { return a[i * (cols + 1) + j]; }
  double at(std::size_t i, std::size_t j) const { return a[i * (cols + 1) + j]; }
  double rhs(std::size_t i) const { return at(i, cols); }

  void pivot(std::size_t r, std::size_t c) {
    const double p = at(r, c);
    for (std::size_t j = 0; j <= cols; ++j) at(r, j) /= p;
    for (std::size_t i = 0; i < rows; ++i) {
      if (i == r) continue;
      const double f = at(i, c);
      if (f == 0) continue;
      for (std::size_t j = 0; j <= cols; ++j) at(i, j) -= f * at(r, j);
      at(i, c) = 0;
    }
    basis[r] = c;
  }

  // Maximizes cost . x over columns < `allowed` entering (Bland's rule). false: unbounded or
  // the iteration cap.
  bool run(const std::vector<double>& cost, std::size_t allowed) {
    const std::size_t cap = 50 * (rows + cols);
    for (std::size_t it = 0; it < cap; ++it) {
      std::size_t enter = cols;
      for (std::size_t j = 0; j < allowed && enter == cols; ++j) {
        double rc = cost[j];
        for (std::size_t i = 0; i < rows; ++i) rc -= cost[basis[i]] * at(i, j);
        if (rc > 1e-11) enter = j;
      }
      if (enter == cols) return true;
      std::size_t leave = rows;
      double best = 0;
      for (std::size_t i = 0; i < rows; ++i) {
        const double v = at(i, enter);
        if (v <= 1e-11) continue;
        const double ratio = rhs(i) / v;
        if (leave == rows || ratio < best || (ratio == best && basis[i] < basis[leave]))
          leave = i, best = ratio;
      }
      if (leave == rows) return false;
      pivot(leave, enter);
    }
    return false;
  }
};

// Solves G z = rhs in place (n x n, row-major, Gaussian elimination with partial pivoting);
// false when a pivot's magnitude is not above `min_pivot` (NaN included).
bool solve_in_place(std::vector<double>& g, std::vector<double>& z, std::size_t n,
                    double min_pivot) {
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t p = k;
    for (std::size_t i = k + 1; i < n; ++i)
      if (std::abs(g[i * n + k]) > std::abs(g[p * n + k])) p = i;
    if (!(std::abs(g[p * n + k]) > min_pivot)) return false;
    if (p != k) {
      for (std::size_t j = 0; j < n; ++j) std::swap(g[p * n + j], g[k * n + j]);
      std::swap(z[p], z[k]);
    }
    for (std::size_t i = k + 1; i < n; ++i) {
      const double f = g[i * n + k] / g[k * n + k];
      for (std::size_t j = k; j < n; ++j) g[i * n + j] -= f * g[k * n + j];
      z[i] -= f * z[k];
    }
  }
  for (std::size_t k = n; k-- > 0;) {
    double v = z[k];
    for (std::size_t j = k + 1; j < n; ++j) v -= g[k * n + j] * z[j];
    z[k] = v / g[k * n + k];
  }
  return true;
}

// Solves M x = b for a d x d row-major M, leaving M as it is; false when a pivot is zero.
bool solve(std::vector<double> m, std::vector<double>& b, std::size_t d) {
  return solve_in_place(m, b, d, 0);
}

// The rows r_k . u < 0 for every exact row: a separation.
bool separates(const FloatRows& w, const std::vector<double>& u) {
  const std::size_t d = w.dim, m = w.rows();
  double unorm = 0;
  for (double x : u) unorm += std::abs(x);
  if (!(unorm > 0) || !std::isfinite(unorm)) return false;
  const double g = gamma(d);
  for (std::size_t k = 0; k < m; ++k) {
    const double* r = &w.values[k * d];
    double s = 0, mag = 0;
    for (std::size_t j = 0; j < d; ++j) s += r[j] * u[j], mag += std::abs(r[j] * u[j]);
    // the exact row is within kRowError of r entrywise; the sum's rounding within g * mag
    const double bound = g * mag + kRowError * unorm * (1 + g) + kTiny;
    if (!(s + bound < 0)) return false;
  }
  return true;
}

// A basis of d rows by greedy Gram-Schmidt on the rows (the largest residual first); false
// when fewer than d rows stand out.
bool pick_basis(const FloatRows& w, std::vector<std::size_t>& basis) {
  const std::size_t d = w.dim, m = w.rows();
  std::vector<std::vector<double>> q;
  std::vector<bool> used(m, false);
  for (std::size_t k = 0; k < d; ++k) {
    double best = 0;
    std::size_t at = m;
    std::vector<double> best_v;
    for (std::size_t i = 0; i < m; ++i) {
      if (used[i]) continue;
      std::vector<double> v(w.values.begin() + static_cast<std::ptrdiff_t>(i * d),
                            w.values.begin() + static_cast<std::ptrdiff_t>((i + 1) * d));
      for (const auto& e : q) {
        double p = 0;
        for (std::size_t j = 0; j < d; ++j) p += v[j] * e[j];
        for (std::size_t j = 0; j < d; ++j) v[j] -= p * e[j];
      }
      double n2 = 0;
      for (double x : v) n2 += x * x;
      if (n2 > best) best = n2, at = i, best_v = std::move(v);
    }
    if (at == m || best < 1e-20) return false;
    const double n = std::sqrt(best);
    for (double& x : best_v) x /= n;
    q.push_back(std::move(best_v));
    used[at] = true;
    basis.push_back(at);
  }
  return true;
}

// A strictly positive dependency lambda~ of the rows, checked: see the header.
bool certifies_span(const FloatRows& w, const std::vector<double>& lambda) {
  const std::size_t d = w.dim, m = w.rows();
  for (double l : lambda)
    if (!(l > 0) || !std::isfinite(l)) return false;
  std::vector<std::size_t> basis;
  if (!pick_basis(w, basis)) return false;
  std::vector<bool> in_basis(m, false);
  for (std::size_t b : basis) in_basis[b] = true;
  // b~ = -sum_N lambda_k r_k, with its bound beta from the exact rows
  std::vector<double> b(d, 0), bmag(d, 0);
  double lsum = 0;
  for (std::size_t k = 0; k < m; ++k) {
    if (in_basis[k]) continue;
    lsum += lambda[k];
    for (std::size_t j = 0; j < d; ++j) {
      b[j] -= lambda[k] * w.values[k * d + j];
      bmag[j] += std::abs(lambda[k] * w.values[k * d + j]);
    }
  }
  const double gm = gamma(m + 1);
  double beta = 0;
  for (std::size_t j = 0; j < d; ++j)
    beta = std::max(beta, gm * bmag[j] + kRowError * lsum * (1 + gm) + kTiny);
  // M~ = B~^T: column i is basis row i
  std::vector<double> mt(d * d);
  for (std::size_t i = 0; i < d; ++i)
    for (std::size_t j = 0; j < d; ++j) mt[j * d + i] = w.values[basis[i] * d + j];
  std::vector<double> x = b;
  if (!solve(mt, x, d)) return false;
  // R ~ M~^-1, by columns
  std::vector<double> r(d * d);
  for (std::size_t c = 0; c < d; ++c) {
    std::vector<double> e(d, 0);
    e[c] = 1;
    if (!solve(mt, e, d)) return false;
    for (std::size_t i = 0; i < d; ++i) r[i * d + c] = e[i];
  }
  const double gd = gamma(d + 1);
  double rnorm = 0, alpha = 0, res = 0, xnorm = 0;
  for (std::size_t i = 0; i < d; ++i) {
    double row = 0, a_row = 0;
    for (std::size_t j = 0; j < d; ++j) {
      row += std::abs(r[i * d + j]);
      // (I - R M~)_ij and its rounding bound
      double s = i == j ? 1 : 0, mag = std::abs(s);
      for (std::size_t k = 0; k < d; ++k) {
        s -= r[i * d + k] * mt[k * d + j];
        mag += std::abs(r[i * d + k] * mt[k * d + j]);
      }
      a_row += std::abs(s) + gd * mag + kTiny;
    }
    rnorm = std::max(rnorm, row);
    alpha = std::max(alpha, a_row);
    xnorm = std::max(xnorm, std::abs(x[i]));
  }
  if (!std::isfinite(rnorm)) return false;
  // ||I - R M|| <= ||I - R M~|| + ||R|| ||M~ - M||, ||M~ - M||_inf <= d kRowError
  alpha += rnorm * static_cast<double>(d) * kRowError * (1 + gd);
  if (!(alpha < 0.5)) return false;
  for (std::size_t i = 0; i < d; ++i) {
    double s = b[i], mag = std::abs(b[i]);
    for (std::size_t j = 0; j < d; ++j) {
      s -= mt[i * d + j] * x[j];
      mag += std::abs(mt[i * d + j] * x[j]);
    }
    res = std::max(res, std::abs(s) + gd * mag + kTiny);
  }
  // ||b - M x~|| <= ||b~ - M~ x~|| + beta + ||M - M~|| ||x~||
  res += beta + static_cast<double>(d) * kRowError * xnorm * (1 + gd);
  const double dx = rnorm * res / (1 - alpha) * (1 + 4 * gd);
  for (std::size_t i = 0; i < d; ++i)
    if (!(x[i] - dx > 0)) return false;
  return true;
}

// max_k u . p_k over the first m points, rounded upward for the exact points (each within
// relative_error |p~_k| of p~_k); n2 is u . u and g gamma(dim + 2); -inf when m = 0.
double support_upper(const std::vector<double>& points, std::size_t dim, std::size_t m,
                     double relative_error, const double* u, double n2, double g) {
  double h = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < m; ++k) {
    const double* p = &points[k * dim];
    double s = 0, mag = 0, p2 = 0;
    for (std::size_t j = 0; j < dim; ++j) {
      s += u[j] * p[j];
      mag += std::abs(u[j] * p[j]);
      p2 += p[j] * p[j];
    }
    const double len = std::sqrt(p2) * (1 + g) * std::sqrt(n2) * (1 + g);
    h = std::max(h, s + g * mag + relative_error * len * (1 + g) + kTiny);
  }
  return h;
}

// max_k u . p_k for the exact points (each within relative_error |p~_k| of p~_k), over |u|,
// rounded upward: an upper bound of epsilon for a u of length near 1 (+inf when not > 0).
double support_bound(const std::vector<double>& points, std::size_t dim, double relative_error,
                     const std::vector<double>& u) {
  const std::size_t m = points.size() / dim;
  const double g = gamma(dim + 2);
  double n2 = 0;
  for (double x : u) n2 += x * x;
  const double norm = std::sqrt(n2) * (1 - g);  // |u| >= this
  if (!(norm > 0)) return std::numeric_limits<double>::infinity();
  const double h = support_upper(points, dim, m, relative_error, u.data(), n2, g);
  if (!(h > 0)) return std::numeric_limits<double>::infinity();
  return h / norm * (1 + g);
}

}  // namespace

void FloatRows::append(const FloatRows& r) {
  values.insert(values.end(), r.values.begin(), r.values.end());
  finite = finite && r.finite;
}

FloatRows float_rows(const Matrix& rows, std::size_t dim) {
  FloatRows out;
  out.dim = dim;
  out.values.reserve(rows.size() * dim);
  for (const Vector& w : rows) {
    double big = 0;
    std::vector<double> v(dim);
    for (std::size_t j = 0; j < dim; ++j) {
      v[j] = w[j].get_d();
      big = std::max(big, std::abs(v[j]));
    }
    if (!std::isfinite(big) || big == 0) out.finite = false;
    for (double x : v) out.values.push_back(big > 0 ? x / big : 0);
  }
  return out;
}

namespace {

// The quick test of positively_spans_filtered: scratch space kept per thread, so that a call
// allocates nothing once the space has grown.
struct QuickSpace {
  std::vector<double> t;    // the tableau, d rows of width m + d + 1
  std::vector<double> obj;  // its reduced costs
  std::vector<std::size_t> basis;
  std::vector<double> sign, r, b, bmag, x, fix, mt, u, v, dots, g, z;
  std::vector<char> in_basis;
  std::vector<std::size_t> tight;
};

QuickSpace& quick_space() {
  thread_local QuickSpace space;
  return space;
}

// Whether the exact rows have a strictly positive dependency with lambda_k = 1 on every row
// outside `basis` (d rows) and rank d, given R ~ M^-1 (row-major), M the d x d matrix whose
// column i is row basis[i]. The exact lambda_B = M^-1 b, b = -sum_N w_k, is bounded as in
// certifies_span: ||I - R M|| <= alpha < 1/2 proves M invertible with ||M^-1|| <= ||R|| /
// (1 - alpha), and x~ within ||M^-1|| ||b - M x~|| of lambda_B. Inlined into quick_filter, as
// when it was the only caller (detail::certifies_unit_dependency, for the tests, is another).
template <std::size_t D>
[[gnu::always_inline]] inline bool certifies_unit_dependency(const FloatRows& w,
                                                             const std::vector<std::size_t>& basis,
                                                             const std::vector<double>& rinv,
                                                             QuickSpace& s) {
  const std::size_t d = D != 0 ? D : w.dim, m = w.rows();
  s.in_basis.assign(m, 0);
  for (std::size_t k : basis) s.in_basis[k] = 1;
  s.b.assign(d, 0);
  s.bmag.assign(d, 0);
  for (std::size_t k = 0; k < m; ++k) {
    if (s.in_basis[k]) continue;
    const double* row = &w.values[k * d];
    for (std::size_t j = 0; j < d; ++j) {
      s.b[j] -= row[j];
      s.bmag[j] += std::abs(row[j]);
    }
  }
  const double gm = gamma(m + 1);
  const double lsum = static_cast<double>(m - d);
  double beta = 0;
  for (std::size_t j = 0; j < d; ++j)
    beta = std::max(beta, gm * s.bmag[j] + kRowError * lsum * (1 + gm) + kTiny);
  // M~, row-major: M~_ji is entry j of row basis[i]
  s.mt.resize(d * d);
  for (std::size_t i = 0; i < d; ++i)
    for (std::size_t j = 0; j < d; ++j) s.mt[j * d + i] = w.values[basis[i] * d + j];
  // x~ = R b~, refined once by R (b~ - M~ x~)
  s.x.assign(d, 0);
  for (std::size_t i = 0; i < d; ++i)
    for (std::size_t j = 0; j < d; ++j) s.x[i] += rinv[i * d + j] * s.b[j];
  s.fix.assign(d, 0);
  for (std::size_t i = 0; i < d; ++i) {
    double v = s.b[i];
    for (std::size_t j = 0; j < d; ++j) v -= s.mt[i * d + j] * s.x[j];
    s.fix[i] = v;
  }
  for (std::size_t i = 0; i < d; ++i)
    for (std::size_t j = 0; j < d; ++j) s.x[i] += rinv[i * d + j] * s.fix[j];
  const double gd = gamma(d + 1);
  double rnorm = 0, alpha = 0, res = 0, xnorm = 0;
  for (std::size_t i = 0; i < d; ++i) {
    double row = 0, a_row = 0;
    for (std::size_t j = 0; j < d; ++j) {
      row += std::abs(rinv[i * d + j]);
      // (I - R M~)_ij and its rounding bound
      double v = i == j ? 1 : 0, mag = std::abs(v);
      for (std::size_t k = 0; k < d; ++k) {
        const double p = rinv[i * d + k] * s.mt[k * d + j];
        v -= p;
        mag += std::abs(p);
      }
      a_row += std::abs(v) + gd * mag + kTiny;
    }
    rnorm = std::max(rnorm, row);
    alpha = std::max(alpha, a_row);
    xnorm = std::max(xnorm, std::abs(s.x[i]));
  }
  if (!std::isfinite(rnorm) || !std::isfinite(xnorm)) return false;
  // ||I - R M|| <= ||I - R M~|| + ||R|| ||M~ - M||, ||M~ - M||_inf <= d kRowError
  alpha += rnorm * static_cast<double>(d) * kRowError * (1 + gd);
  if (!(alpha < 0.5)) return false;
  for (std::size_t i = 0; i < d; ++i) {
    double v = s.b[i], mag = std::abs(s.b[i]);
    for (std::size_t j = 0; j < d; ++j) {
      const double p = s.mt[i * d + j] * s.x[j];
      v -= p;
      mag += std::abs(p);
    }
    res = std::max(res, std::abs(v) + gd * mag + kTiny);
  }
  // ||b - M x~|| <= ||b~ - M~ x~|| + beta + ||M - M~|| ||x~||
  res += beta + static_cast<double>(d) * kRowError * xnorm * (1 + gd);
  const double dx = rnorm * res / (1 - alpha) * (1 + 4 * gd);
  for (std::size_t i = 0; i < d; ++i)
    if (!(s.x[i] - dx > 0)) return false;
  return true;
}

// From a direction u with r_k . u <= ~0 for every row and < 0 for some: u + delta v, v with
// r_k . v = -1 on the rows u is tight on (nearly: their least-norm solution), delta small
// enough that the others stay negative; then checked rigorously (separates).
template <std::size_t D>
bool strict_separation(const FloatRows& w, QuickSpace& s) {
  const std::size_t d = D != 0 ? D : w.dim, m = w.rows();
  double big = 0;
  for (double x : s.u) big = std::max(big, std::abs(x));
  if (!(big > 0) || !std::isfinite(big)) return false;
  for (double& x : s.u) x /= big;
  s.dots.assign(m, 0);
  s.tight.clear();
  for (std::size_t k = 0; k < m; ++k) {
    double v = 0;
    for (std::size_t j = 0; j < d; ++j) v += w.values[k * d + j] * s.u[j];
    s.dots[k] = v;
    if (v > -1e-9) s.tight.push_back(k);
  }
  if (s.tight.empty()) return separates(w, s.u);
  // v = the tight rows' pseudo-inverse of -1 (their Gram matrix regularized: more than d
  // tight rows, or dependent ones, are common on symmetric objects)
  const std::size_t nt = s.tight.size();
  s.g.assign(nt * nt, 0);
  s.z.assign(nt, -1);
  double trace = 0;
  for (std::size_t a = 0; a < nt; ++a)
    for (std::size_t c = 0; c < nt; ++c) {
      double v = 0;
      for (std::size_t j = 0; j < d; ++j)
        v += w.values[s.tight[a] * d + j] * w.values[s.tight[c] * d + j];
      s.g[a * nt + c] = v;
      if (a == c) trace += v;
    }
  for (std::size_t a = 0; a < nt; ++a) s.g[a * nt + a] += 1e-10 * trace;
  if (!solve_in_place(s.g, s.z, nt, 1e-300)) return false;
  s.v.assign(d, 0);
  for (std::size_t a = 0; a < nt; ++a)
    for (std::size_t j = 0; j < d; ++j) s.v[j] += s.z[a] * w.values[s.tight[a] * d + j];
  double delta = 1;
  for (std::size_t k = 0; k < m; ++k) {
    if (s.dots[k] > -1e-9) continue;
    double bk = 0;
    for (std::size_t j = 0; j < d; ++j) bk += w.values[k * d + j] * s.v[j];
    if (bk > 0) delta = std::min(delta, -0.5 * s.dots[k] / bk);
  }
  for (std::size_t j = 0; j < d; ++j) s.u[j] += delta * s.v[j];
  return separates(w, s.u);
}

// The quick test: is minus the sum s of the rows in the cone of the rows? Phase 1 of the
// simplex method on sum_k mu_k r_k = -s, mu >= 0 (Dantzig's rule, Bland's after a run of
// degenerate pivots). Feasible: lambda = 1 + mu > 0 is a positive dependency, certified
// with the final basis (certifies_unit_dependency; its inverse is the tableau's artificial
// columns). Infeasible: the phase-1 duals u have r_k . u <= 0 for every row and s . u < 0,
// made strict by strict_separation. Unknown otherwise (the caller tries the max-min LP).
template <std::size_t D>
FilterVerdict quick_filter(const FloatRows& w) {
  const std::size_t d = D != 0 ? D : w.dim, m = w.rows(), n = m + d, width = n + 1;
  QuickSpace& s = quick_space();
  s.t.assign(d * width, 0);
  s.obj.assign(width, 0);
  s.basis.resize(d);
  s.sign.resize(d);
  s.b.assign(d, 0);  // the sum of the rows, in their order
  for (std::size_t k = 0; k < m; ++k)
    for (std::size_t i = 0; i < d; ++i) s.b[i] += w.values[k * d + i];
  double scale = 1;
  for (std::size_t i = 0; i < d; ++i) {
    s.sign[i] = s.b[i] > 0 ? -1 : 1;  // row i times sign: right-hand side |sum| >= 0
    s.t[i * width + m + i] = 1;
    s.t[i * width + n] = std::abs(s.b[i]);
    scale = std::max(scale, std::abs(s.b[i]));
    s.basis[i] = m + i;
  }
  for (std::size_t k = 0; k < m; ++k) {
    double o = 0;
    for (std::size_t i = 0; i < d; ++i) {
      const double v = s.sign[i] * w.values[k * d + i];
      s.t[i * width + k] = v;
      o += v;
    }
    s.obj[k] = o;
  }
  const auto pivot = [&](std::size_t r, std::size_t c) {
    double* pr = &s.t[r * width];
    const double inv = 1 / pr[c];
    for (std::size_t j = 0; j < width; ++j) pr[j] *= inv;
    for (std::size_t i = 0; i < d; ++i) {
      if (i == r) continue;
      double* pi = &s.t[i * width];
      const double f = pi[c];
      if (f == 0) continue;
      for (std::size_t j = 0; j < width; ++j) pi[j] -= f * pr[j];
      pi[c] = 0;
    }
    const double f = s.obj[c];
    for (std::size_t j = 0; j < width; ++j) s.obj[j] -= f * pr[j];
    s.obj[c] = 0;
    s.basis[r] = c;
  };
  const double feasible_tol = 1e-13 * scale;
  bool feasible = false;
  std::size_t degenerate = 0;
  const std::size_t cap = 4 * (m + d) + 20;
  for (std::size_t it = 0; it < cap; ++it) {
    feasible = true;
    for (std::size_t i = 0; i < d; ++i)
      if (s.basis[i] >= m && s.t[i * width + n] > feasible_tol) feasible = false;
    if (feasible) break;
    std::size_t enter = m;
    double best = 1e-11;
    for (std::size_t j = 0; j < m; ++j)
      if (s.obj[j] > best) {
        enter = j;
        if (degenerate > 2 * d) break;  // Bland's rule: the first improving column
        best = s.obj[j];
      }
    if (enter == m) break;  // optimal, infeasible
    std::size_t leave = d;
    double ratio = 0, piv = 0;
    for (std::size_t i = 0; i < d; ++i) {
      const double a = s.t[i * width + enter];
      if (a <= 1e-10) continue;
      const double q = s.t[i * width + n] / a;
      const bool take = leave == d || q < ratio ||
                        (q == ratio && (s.basis[i] >= m) > (s.basis[leave] >= m)) ||
                        (q == ratio && (s.basis[i] >= m) == (s.basis[leave] >= m) &&
                         (degenerate > 2 * d ? s.basis[i] < s.basis[leave] : a > piv));
      if (take) leave = i, ratio = q, piv = a;
    }
    if (leave == d) return FilterVerdict::unknown;  // phase 1 is bounded: numerical trouble
    degenerate = ratio == 0 ? degenerate + 1 : 0;
    pivot(leave, enter);
  }
  if (feasible) {
    // artificials left at zero: pivoted out on the largest entry of a structural column
    for (std::size_t i = 0; i < d; ++i) {
      if (s.basis[i] < m) continue;
      std::size_t c = m;
      double big = 1e-9;
      for (std::size_t j = 0; j < m; ++j) {
        const double a = std::abs(s.t[i * width + j]);
        if (a > big) big = a, c = j;
      }
      if (c == m) return FilterVerdict::unknown;  // rank < d, or nearly
      pivot(i, c);
    }
    // M^-1 = (the artificial columns) D
    s.r.resize(d * d);
    for (std::size_t i = 0; i < d; ++i)
      for (std::size_t l = 0; l < d; ++l) s.r[i * d + l] = s.t[i * width + m + l] * s.sign[l];
    return certifies_unit_dependency<D>(w, s.basis, s.r, s) ? FilterVerdict::yes
                                                            : FilterVerdict::unknown;
  }
  double infeasible = 0;
  for (std::size_t i = 0; i < d; ++i)
    if (s.basis[i] >= m) infeasible += s.t[i * width + n];
  if (!(infeasible > 1e-9 * scale)) return FilterVerdict::unknown;
  // y = c_B B^-1 (cost -1 on the artificials), u = -D y
  s.u.assign(d, 0);
  for (std::size_t l = 0; l < d; ++l) {
    double y = 0;
    for (std::size_t i = 0; i < d; ++i)
      if (s.basis[i] >= m) y -= s.t[i * width + m + l];
    s.u[l] = -s.sign[l] * y;
  }
  return strict_separation<D>(w, s) ? FilterVerdict::no : FilterVerdict::unknown;
}

}  // namespace

FilterVerdict positively_spans_quick(const FloatRows& w) {
  const std::size_t d = w.dim, m = w.rows();
  if (!w.finite || d == 0) return FilterVerdict::unknown;
  if (m < d + 1) return FilterVerdict::no;
  // compiled for the common dimensions
  return d == 6 ? quick_filter<6>(w) : (d == 3 ? quick_filter<3>(w) : quick_filter<0>(w));
}

namespace detail {

bool certifies_unit_dependency(const FloatRows& w, const std::vector<std::size_t>& basis,
                               const std::vector<double>& inverse) {
  const std::size_t d = w.dim, m = w.rows();
  if (!w.finite || d == 0 || m <= d || basis.size() != d || inverse.size() != d * d) return false;
  std::vector<char> seen(m, 0);
  for (std::size_t k : basis) {
    if (k >= m || seen[k]) return false;
    seen[k] = 1;
  }
  QuickSpace& s = quick_space();
  // the dimensions positively_spans_quick() compiles
  return d == 6   ? synthesis::certifies_unit_dependency<6>(w, basis, inverse, s)
         : d == 3 ? synthesis::certifies_unit_dependency<3>(w, basis, inverse, s)
                  : synthesis::certifies_unit_dependency<0>(w, basis, inverse, s);
}

}  // namespace detail

FilterVerdict positively_spans_filtered(const FloatRows& w, std::vector<double>* direction) {
  const std::size_t d = w.dim, m = w.rows();
  // unknown: the last direction tried as a separation, for an exact certificate
  const auto unknown = [&](const std::vector<double>& u) {
    if (direction) *direction = u;
    return FilterVerdict::unknown;
  };
  if (!w.finite || d == 0) return FilterVerdict::unknown;
  if (m < d + 1) return FilterVerdict::no;  // fewer than d + 1 vectors never positively span
  const FilterVerdict quick = positively_spans_quick(w);
  if (quick != FilterVerdict::unknown) return quick;
  // the max-min LP: max t, sum_k lambda_k r_k = 0, sum lambda = 1, lambda_k >= t
  // columns: mu_0..mu_{m-1}, t+, t-, then d + 1 artificials; rows: the d coordinates of
  // sum (t + mu_k) r_k = 0, then sum (t + mu_k) = 1
  Tableau t;
  t.rows = d + 1;
  t.cols = m + 2 + d + 1;
  t.a.assign(t.rows * (t.cols + 1), 0);
  for (std::size_t k = 0; k < m; ++k) {
    for (std::size_t j = 0; j < d; ++j) {
      const double v = w.values[k * d + j];
      t.at(j, k) = v;
      t.at(j, m) += v;
      t.at(j, m + 1) -= v;
    }
    t.at(d, k) = 1;
  }
  t.at(d, m) = static_cast<double>(m);
  t.at(d, m + 1) = -static_cast<double>(m);
  t.at(d, t.cols) = 1;
  for (std::size_t i = 0; i <= d; ++i) {
    t.at(i, m + 2 + i) = 1;
    t.basis.push_back(m + 2 + i);
  }
  std::vector<double> cost1(t.cols, 0);
  for (std::size_t i = 0; i <= d; ++i) cost1[m + 2 + i] = -1;
  if (!t.run(cost1, m + 2)) return FilterVerdict::unknown;
  double infeasible = 0;
  for (std::size_t i = 0; i <= d; ++i)
    if (t.basis[i] >= m + 2) infeasible += t.rhs(i);
  const auto duals = [&](const std::vector<double>& cost) {
    std::vector<double> y(d + 1, 0);
    for (std::size_t j = 0; j <= d; ++j)
      for (std::size_t i = 0; i <= d; ++i) y[j] += cost[t.basis[i]] * t.at(i, m + 2 + j);
    return y;
  };
  if (infeasible > 1e-9) {
    // no affine dependency through 0: the phase-1 duals separate (either sign is tried)
    std::vector<double> y = duals(cost1), u(d);
    for (std::size_t j = 0; j < d; ++j) u[j] = y[j];
    if (separates(w, u)) return FilterVerdict::no;
    for (double& x : u) x = -x;
    if (separates(w, u)) return FilterVerdict::no;
    return unknown(u);
  }
  // drive the artificials left at zero out of the basis where a column allows
  for (std::size_t i = 0; i <= d; ++i) {
    if (t.basis[i] < m + 2) continue;
    for (std::size_t j = 0; j < m + 2; ++j)
      if (std::abs(t.at(i, j)) > 1e-9) {
        t.pivot(i, j);
        break;
      }
  }
  std::vector<double> cost2(t.cols, 0);
  cost2[m] = 1;
  cost2[m + 1] = -1;
  if (!t.run(cost2, m + 2)) return FilterVerdict::unknown;
  std::vector<double> x(m + 2, 0);
  for (std::size_t i = 0; i <= d; ++i)
    if (t.basis[i] < m + 2) x[t.basis[i]] = t.rhs(i);
  const double tmin = x[m] - x[m + 1];
  if (tmin > 1e-12) {
    std::vector<double> lambda(m);
    for (std::size_t k = 0; k < m; ++k) lambda[k] = tmin + x[k];
    return certifies_span(w, lambda) ? FilterVerdict::yes : FilterVerdict::unknown;
  }
  // the dual: r_k . y + y_d >= 0 with y_d = t*, so u = -y separates (t* < 0), or is a
  // candidate for a closed half-space holding every row (t* = 0: the boundary)
  const std::vector<double> y = duals(cost2);
  std::vector<double> u(d);
  for (std::size_t j = 0; j < d; ++j) u[j] = -y[j];
  if (tmin < -1e-12 && separates(w, u)) return FilterVerdict::no;
  return unknown(u);
}

bool closed_halfspace_certificate(const Matrix& rows, const FloatRows& approx,
                                  const std::vector<double>& u) {
  const std::size_t d = approx.dim, m = approx.rows();
  if (rows.size() != m || u.size() != d || m == 0) return false;
  double unorm = 0;
  for (double x : u) unorm += std::abs(x);
  if (!(unorm > 0) || !std::isfinite(unorm)) return false;
  // the rows u is (nearly) orthogonal to: their exact null space, when a line, is the
  // candidate normal v (this only proposes; the signs below are exact)
  Matrix tight;
  for (std::size_t k = 0; k < m; ++k) {
    double s = 0;
    for (std::size_t j = 0; j < d; ++j) s += approx.values[k * d + j] * u[j];
    if (std::abs(s) <= 1e-9 * unorm) tight.push_back(rows[k]);
  }
  if (tight.size() + 1 < d) return false;
  const Matrix null = nullspace(tight, d);
  if (null.size() != 1) return false;
  const Vector& v = null[0];
  int side = 0;
  for (const Vector& w : rows) {
    Integer s = 0;
    for (std::size_t j = 0; j < d; ++j) s += w[j] * v[j];
    const int sg = sgn(s);
    if (sg == 0) continue;
    if (side != 0 && sg != side) return false;
    side = sg;
  }
  return true;  // every row on one side of v's hyperplane (or on it: rank < d)
}

PointRows point_rows(const Matrix& rows, const std::vector<Rational>& point) {
  PointRows out;
  if (point.size() != 3) return out;
  out.den = 1;
  for (const Rational& c : point)
    mpz_lcm(out.den.get_mpz_t(), out.den.get_mpz_t(), c.get_den_mpz_t());
  for (std::size_t i = 0; i < 3; ++i) {
    out.x[i] = point[i].get_num() * (out.den / point[i].get_den());
    out.xd[i] = point[i].get_d();
    if (!std::isfinite(out.xd[i])) return out;
  }
  const auto& x = out.x;
  for (const Vector& w : rows) {
    if (w.size() != 6) return out;
    // den [w_3, w_4, w_5] = x cross [w_0, w_1, w_2], exactly
    if (out.den * w[3] != x[1] * w[2] - x[2] * w[1] ||
        out.den * w[4] != x[2] * w[0] - x[0] * w[2] || out.den * w[5] != x[0] * w[1] - x[1] * w[0])
      return out;
    out.forces.push_back(Vector(w.begin(), w.begin() + 3));
    double f[3], big = 0;
    for (std::size_t j = 0; j < 3; ++j) f[j] = w[j].get_d(), big = std::max(big, std::abs(f[j]));
    if (!std::isfinite(big)) return out;
    for (double v : f) out.forces_f.push_back(big > 0 ? v / big : 0);
  }
  out.usable = true;
  return out;
}

FilterVerdict line_test(const std::vector<const PointRows*>& contacts) {
  const std::size_t m = contacts.size();
  for (const PointRows* c : contacts)
    if (!c || !c->usable) return FilterVerdict::unknown;
  // Bounds (u = 2^-53): a point's double is within 2u |x~| (+ tiny) of the point; a
  // difference of two within 4u (|x~_a| + |x~_b|) + tiny of the exact difference; a scaled
  // force entry r~_j within 4u |r~_j| + tiny of f_j / s for some s > 0 (the row's).
  constexpr double e = 4 * kUnit;
  const auto exact_cross = [](const PointRows& a, const PointRows& b, const PointRows& k) {
    // (x_a - x_k) cross (x_b - x_a), times den_a^2 den_b den_k > 0
    std::array<Integer, 3> p, q, n;
    for (std::size_t i = 0; i < 3; ++i) {
      p[i] = a.x[i] * k.den - k.x[i] * a.den;
      q[i] = b.x[i] * a.den - a.x[i] * b.den;
    }
    n[0] = p[1] * q[2] - p[2] * q[1];
    n[1] = p[2] * q[0] - p[0] * q[2];
    n[2] = p[0] * q[1] - p[1] * q[0];
    return n;
  };
  std::vector<std::size_t> unsure;
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m; ++b) {
      const PointRows& A = *contacts[a];
      const PointRows& B = *contacts[b];
      double q[3], eq[3];
      bool apart = false;
      for (std::size_t i = 0; i < 3; ++i) {
        q[i] = B.xd[i] - A.xd[i];
        eq[i] = e * (std::abs(A.xd[i]) + std::abs(B.xd[i])) + kTiny;
        apart = apart || std::abs(q[i]) > eq[i];
      }
      if (!apart) {  // exactly the same point: v = 0, no certificate
        bool same = true;
        for (std::size_t i = 0; i < 3; ++i) same = same && A.x[i] * B.den == B.x[i] * A.den;
        if (same) continue;
      }
      int side = 0;
      bool fails = false;
      for (std::size_t k = 0; k < m && !fails; ++k) {
        if (k == a || k == b) continue;
        const PointRows& K = *contacts[k];
        double p[3], ep[3];
        for (std::size_t i = 0; i < 3; ++i) {
          p[i] = A.xd[i] - K.xd[i];
          ep[i] = e * (std::abs(A.xd[i]) + std::abs(K.xd[i])) + kTiny;
        }
        // n = p cross q and its bound en
        double n[3], en[3];
        for (std::size_t i = 0; i < 3; ++i) {
          const std::size_t j = (i + 1) % 3, l = (i + 2) % 3;
          n[i] = p[j] * q[l] - p[l] * q[j];
          en[i] = (std::abs(p[j]) + ep[j]) * eq[l] + ep[j] * std::abs(q[l]) +
                  (std::abs(p[l]) + ep[l]) * eq[j] + ep[l] * std::abs(q[j]) +
                  e * (std::abs(p[j] * q[l]) + std::abs(p[l] * q[j])) + kTiny;
        }
        unsure.clear();
        // one bound for every row: |r~_i| <= 1 (each row is scaled to max-abs 1), so the
        // error of r~ . n~ against f . n / s is at most sum_i (1 + e + tiny) en_i + (e +
        // tiny) |n~_i| and its rounding at most e sum_i |n~_i|
        double bound = kTiny;
        for (std::size_t i = 0; i < 3; ++i)
          bound += (1 + e + kTiny) * en[i] + (2 * e + kTiny) * std::abs(n[i]);
        bound *= 1 + 1e-6;  // the bound's own roundings
        const std::size_t rows = K.forces_f.size() / 3;
        for (std::size_t r = 0; r < rows && !fails; ++r) {
          const double* f = &K.forces_f[r * 3];
          const double dot = f[0] * n[0] + f[1] * n[1] + f[2] * n[2];
          const int sg = dot > bound ? 1 : (dot < -bound ? -1 : 0);
          if (sg == 0) {
            unsure.push_back(r);
          } else if (side != 0 && sg != side) {
            fails = true;
          } else {
            side = sg;
          }
        }
        if (fails || unsure.empty()) continue;
        const std::array<Integer, 3> exact = exact_cross(A, B, K);
        for (std::size_t r : unsure) {
          const Vector& f = K.forces[r];
          const int sg = sgn(Integer(f[0] * exact[0] + f[1] * exact[1] + f[2] * exact[2]));
          if (sg == 0) continue;
          if (side != 0 && sg != side) {
            fails = true;
            break;
          }
          side = sg;
        }
      }
      if (!fails) return FilterVerdict::no;
    }
  return FilterVerdict::unknown;
}

EpsilonBound epsilon_upper_bound(const std::vector<double>& points, std::size_t dim,
                                 double relative_error) {
  EpsilonBound out;
  const std::size_t m = dim == 0 ? 0 : points.size() / dim;
  if (m == 0) return out;
  for (double v : points)
    if (!std::isfinite(v)) return out;
  FloatFaceForm face;
  face.dim = dim + 1;
  for (std::size_t k = 0; k < m; ++k) {
    std::vector<double> row(points.begin() + static_cast<std::ptrdiff_t>(k * dim),
                            points.begin() + static_cast<std::ptrdiff_t>((k + 1) * dim));
    row.push_back(-1);
    face.inequalities.push_back(std::move(row));
  }
  std::vector<double> bottom(dim + 1, 0);
  bottom[dim] = -1;
  face.inequalities.push_back(std::move(bottom));
  FloatSpanForm span;
  try {
    span = to_span_form_float(face);
  } catch (const std::exception&) {
    return out;
  }
  if (!span.lines.empty()) return out;
  // the weakest facet: the polar vertex a = ray / ray_d farthest from 0
  double farthest = -1;
  std::vector<double> u;
  for (const auto& ray : span.rays) {
    if (!(ray[dim] > 1e-12)) return out;  // unbounded polar: the float answer is off
    double n2 = 0;
    for (std::size_t j = 0; j < dim; ++j) n2 += ray[j] * ray[j];
    const double a2 = n2 / (ray[dim] * ray[dim]);
    if (a2 > farthest) farthest = a2, u.assign(ray.begin(), ray.end() - 1);
  }
  if (u.empty() || !(farthest > 0)) return out;
  out.estimate = 1 / std::sqrt(farthest);
  double n2 = 0;
  for (double x : u) n2 += x * x;
  const double norm = std::sqrt(n2);
  if (!(norm > 0)) return out;
  for (double& x : u) x /= norm;
  out.upper = support_bound(points, dim, relative_error, u);
  return out;
}

std::vector<double> support_values(const std::vector<double>& points, std::size_t dim,
                                   double relative_error, const std::vector<double>& directions) {
  const std::size_t m = dim == 0 ? 0 : points.size() / dim;
  const std::size_t nd = dim == 0 ? 0 : directions.size() / dim;
  const double g = gamma(dim + 2);
  std::vector<double> out(nd, -std::numeric_limits<double>::infinity());
  for (std::size_t q = 0; q < nd; ++q) {
    const double* u = &directions[q * dim];
    double n2 = 0;
    for (std::size_t j = 0; j < dim; ++j) n2 += u[j] * u[j];
    out[q] = support_upper(points, dim, m, relative_error, u, n2, g);
    if (!std::isfinite(out[q]) && m > 0) out[q] = std::numeric_limits<double>::infinity();
  }
  return out;
}

double epsilon_local_bound(const std::vector<double>& points, std::size_t dim,
                           double relative_error, const std::vector<double>& start,
                           std::vector<double>* direction) {
  const double none = std::numeric_limits<double>::infinity();
  const std::size_t m = dim == 0 ? 0 : points.size() / dim;
  if (m == 0 || start.size() != dim) return none;
  std::vector<double> v = start;
  double best = none, last = 0;
  for (int round = 0; round < 8; ++round) {
    // max v . a over the polar {a | p_k . a <= 1}, by its dual: min sum y, sum y_k p_k = v,
    // y >= 0 (rows flipped to a right-hand side >= 0; d artificials)
    Tableau t;
    t.rows = dim;
    t.cols = m + dim;
    t.a.assign(t.rows * (t.cols + 1), 0);
    std::vector<double> sign(dim, 1);
    for (std::size_t j = 0; j < dim; ++j) {
      sign[j] = v[j] < 0 ? -1 : 1;
      for (std::size_t k = 0; k < m; ++k) t.at(j, k) = sign[j] * points[k * dim + j];
      t.at(j, m + j) = 1;
      t.at(j, t.cols) = sign[j] * v[j];
      t.basis.push_back(m + j);
    }
    std::vector<double> cost1(t.cols, 0), cost2(t.cols, 0);
    for (std::size_t j = 0; j < dim; ++j) cost1[m + j] = -1;
    for (std::size_t k = 0; k < m; ++k) cost2[k] = -1;
    if (!t.run(cost1, m) || !t.run(cost2, m)) break;
    std::vector<double> a(dim, 0);
    for (std::size_t j = 0; j < dim; ++j) {
      double w = 0;
      for (std::size_t i = 0; i < dim; ++i) w += cost2[t.basis[i]] * t.at(i, m + j);
      a[j] = -sign[j] * w;
    }
    double n2 = 0;
    for (double x : a) n2 += x * x;
    if (!(n2 > 0) || !std::isfinite(n2)) break;
    const double bound = support_bound(points, dim, relative_error, a);
    if (bound < best && direction) *direction = a;
    best = std::min(best, bound);
    if (n2 <= last * (1 + 1e-9)) break;  // a local farthest vertex
    last = n2;
    v = a;
  }
  return best;
}

double epsilon_directions_bound(const std::vector<double>& points, std::size_t dim,
                                double relative_error, const std::vector<double>& extra) {
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> u(dim, 0);
  for (std::size_t j = 0; j < dim; ++j)
    for (double sign : {1.0, -1.0}) {
      std::fill(u.begin(), u.end(), 0);
      u[j] = sign;
      best = std::min(best, support_bound(points, dim, relative_error, u));
    }
  if (extra.size() == dim) {
    double n2 = 0;
    for (double x : extra) n2 += x * x;
    if (n2 > 0) {
      for (std::size_t j = 0; j < dim; ++j) u[j] = extra[j] / std::sqrt(n2);
      best = std::min(best, support_bound(points, dim, relative_error, u));
    }
  }
  return best;
}

}  // namespace polycone::synthesis
