#include "polycone/lp/verified.hpp"

#include <optional>
#include <utility>

#include "float_simplex.hpp"
#include "polycone/core/budget.hpp"
#include "standard_form.hpp"

namespace polycone::lp {
namespace {

using detail::ExpandedColumns;
using detail::FloatBasis;

// Solves the square system A z = b exactly (Gaussian elimination over the rationals);
// nothing when A is singular.
std::optional<RVector> solve_square(RMatrix a, RVector b) {
  const std::size_t n = b.size();
  for (std::size_t c = 0; c < n; ++c) {
    std::size_t p = c;
    while (p < n && a[p][c] == 0) ++p;
    if (p == n) return std::nullopt;
    std::swap(a[p], a[c]);
    std::swap(b[p], b[c]);
    const Rational inv = 1 / a[c][c];
    for (std::size_t r = c + 1; r < n; ++r) {
      if (a[r][c] == 0) continue;
      const Rational f = a[r][c] * inv;
      for (std::size_t k = c; k < n; ++k)
        if (a[c][k] != 0) a[r][k] -= f * a[c][k];
      b[r] -= f * b[c];
    }
  }
  RVector z(n);
  for (std::size_t c = n; c-- > 0;) {
    Rational s = b[c];
    for (std::size_t k = c + 1; k < n; ++k)
      if (a[c][k] != 0) s -= a[c][k] * z[k];
    z[c] = s / a[c][c];
  }
  return z;
}

// The exact reconstruction of an answer from a basis of the expanded problem M' = S M
// (float_simplex.hpp): the basis matrix, the primal values, the multipliers.
class BasisSystem {
 public:
  BasisSystem(const StandardProblem& p, const ExpandedColumns& cols, std::vector<std::size_t> basis)
      : p_(p), cols_(cols), basis_(std::move(basis)), n_(p.c.size()) {
    b_.assign(n_, RVector(n_, Rational(0)));
    for (std::size_t r = 0; r < n_; ++r) {
      const RVector col = column(basis_[r]);
      for (std::size_t i = 0; i < n_; ++i) b_[i][r] = col[i];
    }
  }

  // Column k of [M' | I].
  RVector column(std::size_t k) const {
    RVector col(n_, Rational(0));
    if (k >= cols_.count()) {
      col[k - cols_.count()] = 1;
      return col;
    }
    for (std::size_t i = 0; i < n_; ++i)
      col[i] = cols_.row_sign[i] * cols_.sense[k] * p_.M[i][cols_.variable[k]];
    return col;
  }

  // B z = rhs (in the rows of M').
  std::optional<RVector> solve(const RVector& rhs) const { return solve_square(b_, rhs); }

  // B^T x' = cost_B, returned as x = S x' (the multipliers of the original rows).
  std::optional<RVector> multipliers(const RVector& cost_b) const {
    RMatrix bt(n_, RVector(n_));
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t r = 0; r < n_; ++r) bt[r][i] = b_[i][r];
    auto x = solve_square(std::move(bt), cost_b);
    if (x)
      for (std::size_t i = 0; i < n_; ++i)
        if (cols_.row_sign[i] < 0) (*x)[i] = -(*x)[i];
    return x;
  }

  // The original variables from basic values z (artificials dropped: the check sees them).
  RVector primal(const RVector& z) const {
    RVector y(p_.w.size(), Rational(0));
    for (std::size_t r = 0; r < n_; ++r)
      if (basis_[r] < cols_.count()) y[cols_.variable[basis_[r]]] += cols_.sense[basis_[r]] * z[r];
    return y;
  }

  // Every basic artificial at value 0: else z is not a point of M y = c.
  bool artificials_zero(const RVector& z) const {
    for (std::size_t r = 0; r < n_; ++r)
      if (basis_[r] >= cols_.count() && z[r] != 0) return false;
    return true;
  }

  RVector rhs() const {
    RVector c(n_);
    for (std::size_t i = 0; i < n_; ++i) c[i] = cols_.row_sign[i] * p_.c[i];
    return c;
  }

  RVector phase2_costs() const {
    RVector cb(n_, Rational(0));
    for (std::size_t r = 0; r < n_; ++r)
      if (basis_[r] < cols_.count())
        cb[r] = cols_.sense[basis_[r]] * p_.w[cols_.variable[basis_[r]]];
    return cb;
  }

  RVector phase1_costs() const {
    RVector cb(n_, Rational(0));
    for (std::size_t r = 0; r < n_; ++r)
      if (basis_[r] >= cols_.count()) cb[r] = 1;
    return cb;
  }

  const std::vector<std::size_t>& basis() const { return basis_; }

 private:
  const StandardProblem& p_;
  const ExpandedColumns& cols_;
  std::vector<std::size_t> basis_;
  std::size_t n_;
  RMatrix b_;
};

// The answer the float basis claims, rebuilt exactly; nothing when the basis is singular.
std::optional<StandardSolution> rebuild(const StandardProblem& p, const ExpandedColumns& cols,
                                        const FloatBasis& fb) {
  if (fb.basis.size() != p.c.size()) return std::nullopt;
  const BasisSystem sys(p, cols, fb.basis);
  StandardSolution s;
  if (fb.outcome == FloatBasis::Outcome::infeasible) {
    auto x = sys.multipliers(sys.phase1_costs());
    if (!x) return std::nullopt;
    s.status = Status::infeasible;
    s.x = std::move(*x);
    return s;
  }
  auto z = sys.solve(sys.rhs());
  if (!z || !sys.artificials_zero(*z)) return std::nullopt;
  s.y = sys.primal(*z);
  if (fb.outcome == FloatBasis::Outcome::unbounded) {
    auto u = sys.solve(sys.column(fb.entering));
    if (!u || !sys.artificials_zero(*u)) return std::nullopt;
    s.status = Status::unbounded;
    s.direction.assign(p.w.size(), Rational(0));
    s.direction[cols.variable[fb.entering]] += cols.sense[fb.entering];
    for (std::size_t r = 0; r < fb.basis.size(); ++r)
      if (fb.basis[r] < cols.count())
        s.direction[cols.variable[fb.basis[r]]] -= cols.sense[fb.basis[r]] * (*u)[r];
    return s;
  }
  auto x = sys.multipliers(sys.phase2_costs());
  if (!x) return std::nullopt;
  s.status = Status::optimal;
  s.x = std::move(*x);
  s.value = dot(p.w, s.y);
  return s;
}

}  // namespace

StandardSolution solve_verified(const StandardProblem& in, VerifiedStats* stats) {
  const StandardProblem p = detail::with_full_costs(in);  // throws on bad sizes
  check_time_limit("the linear program");
  const ExpandedColumns cols = detail::expand(p);
  const FloatBasis fb = detail::float_simplex(detail::float_problem(p, cols));
  if (fb.outcome != FloatBasis::Outcome::failed) {
    if (auto s = rebuild(p, cols, fb); s && verify(p, *s)) {
      if (stats) stats->float_basis_certified = true;
      return std::move(*s);
    }
  }
  if (stats) stats->fell_back = true;
  return solve(p);
}

Solution solve_verified(const Problem& p, VerifiedStats* stats) {
  return detail::solve_inequality_form(p, [stats](const StandardProblem& d) {
    VerifiedStats local;
    StandardSolution s = solve_verified(d, &local);
    if (stats) {
      stats->float_basis_certified = stats->float_basis_certified || local.float_basis_certified;
      stats->fell_back = stats->fell_back || local.fell_back;
    }
    return s;
  });
}

}  // namespace polycone::lp
