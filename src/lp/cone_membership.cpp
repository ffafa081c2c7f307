#include "polycone/lp/cone_membership.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "float_simplex.hpp"
#include "polycone/core/budget.hpp"

namespace polycone::lp {
namespace {

void append_scaled(std::vector<double>& out, const Vector& v) {
  double scale = 0;
  const std::size_t off = out.size();
  for (const auto& x : v) {
    out.push_back(x.get_d());
    scale = std::max(scale, std::fabs(out.back()));
  }
  if (scale > 0)
    for (std::size_t k = off; k < out.size(); ++k) out[k] /= scale;
}

// Cramer's rule without fractions, by Bareiss' elimination of [B | v]: the determinant D
// of B and the integers N_k = D z_k of the solution z of B z = v (back substitution with
// exact divisions). With T a machine integer, every product is checked and an overflow
// gives nothing (the caller retries in GMP). Nothing too when B is singular.
struct Cramer {
  int det_sign = 0;
  std::vector<int> numerator_signs;
};

__extension__ typedef __int128 Int128;

bool mul(Int128 a, Int128 b, Int128& r) { return !__builtin_mul_overflow(a, b, &r); }
bool sub(Int128 a, Int128 b, Int128& r) { return !__builtin_sub_overflow(a, b, &r); }
bool mul(const Integer& a, const Integer& b, Integer& r) {
  r = a * b;
  return true;
}
bool sub(const Integer& a, const Integer& b, Integer& r) {
  r = a - b;
  return true;
}
int sign_of(Int128 a) { return a > 0 ? 1 : a < 0 ? -1 : 0; }
int sign_of(const Integer& a) { return sgn(a); }

template <class T>
std::optional<Cramer> cramer(std::vector<std::vector<T>> a, std::size_t n) {
  T prev = 1;
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t p = k;
    while (p < n && a[p][k] == 0) ++p;
    if (p == n) return std::nullopt;
    if (p != k) std::swap(a[p], a[k]);  // z is that of the permuted system too
    for (std::size_t i = k + 1; i < n; ++i) {
      for (std::size_t j = k + 1; j <= n; ++j) {
        T x, y;
        if (!mul(a[i][j], a[k][k], x) || !mul(a[i][k], a[k][j], y) || !sub(x, y, x))
          return std::nullopt;
        a[i][j] = x / prev;  // exact (Bareiss)
      }
      a[i][k] = 0;
    }
    prev = a[k][k];
  }
  const T det = a[n - 1][n - 1];  // det B up to the swaps' sign
  // D z_k = (D u_kn - sum_{j>k} u_kj (D z_j)) / u_kk, an integer (Cramer)
  std::vector<T> num(n);
  for (std::size_t k = n; k-- > 0;) {
    T s;
    if (!mul(det, a[k][n], s)) return std::nullopt;
    for (std::size_t j = k + 1; j < n; ++j) {
      T t;
      if (!mul(a[k][j], num[j], t) || !sub(s, t, s)) return std::nullopt;
    }
    num[k] = s / a[k][k];
  }
  Cramer c;
  c.det_sign = sign_of(det);
  for (std::size_t k = 0; k < n; ++k) c.numerator_signs.push_back(sign_of(num[k]));
  return c;
}

// The signs of the solution z of B z = v (columns given as vectors; a null column is the
// unit vector e_units[r]); nothing when B is singular.
std::optional<std::vector<int>> solution_signs(const std::vector<const Vector*>& cols,
                                               const std::vector<std::size_t>& units,
                                               const Vector& v, std::size_t n) {
  auto entry = [&](std::size_t i, std::size_t r) -> const Integer* {
    return cols[r] ? &(*cols[r])[i] : nullptr;
  };
  std::optional<Cramer> c;
  {
    bool fits = true;
    std::vector<std::vector<Int128>> a(n, std::vector<Int128>(n + 1));
    for (std::size_t i = 0; i < n && fits; ++i) {
      for (std::size_t r = 0; r <= n && fits; ++r) {
        const Integer* x = r == n ? &v[i] : entry(i, r);
        if (!x) {
          a[i][r] = units[r] == i ? 1 : 0;
        } else if (x->fits_slong_p()) {
          a[i][r] = x->get_si();
        } else {
          fits = false;
        }
      }
    }
    if (fits) c = cramer(std::move(a), n);
  }
  if (!c) {
    std::vector<std::vector<Integer>> a(n, std::vector<Integer>(n + 1));
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t r = 0; r <= n; ++r) {
        const Integer* x = r == n ? &v[i] : entry(i, r);
        a[i][r] = x ? *x : Integer(units[r] == i ? 1 : 0);
      }
    c = cramer(std::move(a), n);
    if (!c) return std::nullopt;  // singular
  }
  std::vector<int> signs(n);
  for (std::size_t k = 0; k < n; ++k) signs[k] = c->numerator_signs[k] * c->det_sign;
  return signs;
}

}  // namespace

ConeMembership::ConeMembership(std::size_t dim, const Matrix& generators, const Matrix& lines,
                               const char* task)
    : dim_(dim),
      task_(task),
      generators_(generators),
      lines_(lines),
      active_(generators.size(), true) {
  for (const auto& g : generators) append_scaled(gen_, g);
  for (const auto& l : lines) append_scaled(line_, l);
}

detail::FloatBasis ConeMembership::float_basis(const Vector& v,
                                               std::vector<std::size_t>& source) const {
  check_time_limit(task_);
  const std::size_t n = dim_;
  // the expanded columns: active generators, then each line in both senses
  source.clear();
  for (std::size_t i = 0; i < generators_.size(); ++i)
    if (active_[i]) source.push_back(i);
  for (std::size_t l = 0; l < lines_.size(); ++l) {
    source.push_back(generators_.size() + 2 * l);
    source.push_back(generators_.size() + 2 * l + 1);
  }
  detail::FloatProblem fp;
  fp.rows = n;
  fp.columns = source.size();
  fp.m.resize(n * fp.columns);
  fp.c.resize(n);
  double vscale = 0;
  for (const auto& x : v) vscale = std::max(vscale, std::fabs(x.get_d()));
  if (vscale == 0) vscale = 1;  // v = 0: phase 1 finds it at once
  for (std::size_t i = 0; i < n; ++i) {
    const double vi = v[i].get_d() / vscale;
    const double sign = vi < 0 ? -1.0 : 1.0;
    fp.c[i] = sign * vi;
    for (std::size_t k = 0; k < fp.columns; ++k) {
      const std::size_t s = source[k];
      double e;
      if (s < generators_.size()) {
        e = gen_[s * n + i];
      } else {
        const std::size_t l = (s - generators_.size()) / 2;
        e = line_[l * n + i] * ((s - generators_.size()) % 2 ? -1.0 : 1.0);
      }
      fp.m[i * fp.columns + k] = sign * e;
    }
  }
  return detail::float_simplex(fp);
}

bool ConeMembership::looks_member(const Vector& v) const {
  std::vector<std::size_t> source;
  return float_basis(v, source).outcome == detail::FloatBasis::Outcome::optimal;
}

bool ConeMembership::certify_member(const Vector& v, bool* spans) const {
  if (spans) *spans = false;
  const std::size_t n = dim_;
  std::vector<std::size_t> source;
  const detail::FloatBasis fb = float_basis(v, source);
  if (fb.outcome != detail::FloatBasis::Outcome::optimal || fb.basis.size() != n) return false;
  const std::size_t columns = source.size();
  // the exact check: B z = v with z >= 0 on generators and 0 on artificials
  std::vector<const Vector*> cols(n, nullptr);
  std::vector<std::size_t> units(n, 0);
  std::vector<int> kind(n, 0);  // 0 artificial, 1 generator, 2 line
  for (std::size_t r = 0; r < n; ++r) {
    const std::size_t k = fb.basis[r];
    if (k >= columns) {
      units[r] = k - columns;
      continue;
    }
    const std::size_t s = source[k];
    if (s < generators_.size()) {
      cols[r] = &generators_[s];
      kind[r] = 1;
    } else {
      cols[r] = &lines_[(s - generators_.size()) / 2];  // either sense: z may have any sign
      kind[r] = 2;
    }
  }
  const auto z = solution_signs(cols, units, v, n);
  if (!z) return false;
  for (std::size_t r = 0; r < n; ++r) {
    if (kind[r] == 0 && (*z)[r] != 0) return false;
    if (kind[r] == 1 && (*z)[r] < 0) return false;
  }
  if (spans) *spans = std::find(kind.begin(), kind.end(), 0) == kind.end();
  return true;
}

}  // namespace polycone::lp
