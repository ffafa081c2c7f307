#include "polycone/cone/decisions.hpp"

#include <algorithm>
#include <string>

#include "polycone/core/errors.hpp"
#include "polycone/linalg/elimination.hpp"
#include "polycone/lp/simplex.hpp"
#include "polycone/lp/verified.hpp"

namespace polycone {
namespace {

using lp::RVector;

bool is_zero_vector(const Vector& v) {
  return std::all_of(v.begin(), v.end(), [](const Integer& x) { return x == 0; });
}

RVector to_rational(const Vector& v) { return RVector(v.begin(), v.end()); }

Vector negated(Vector v) {
  for (auto& x : v) x = -x;
  return v;
}

// Scales rational multipliers by one positive factor into integers.
void scale_to_integers(std::vector<Rational>& a, std::vector<Rational>& b, Vector& ia, Vector& ib) {
  Integer l = 1;
  for (const auto* v : {&a, &b})
    for (const auto& x : *v) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), x.get_den_mpz_t());
  ia.clear();
  ib.clear();
  Integer g = 0;
  for (const auto& x : a) ia.push_back(x.get_num() * (l / x.get_den()));
  for (const auto& x : b) ib.push_back(x.get_num() * (l / x.get_den()));
  for (const auto* v : {&ia, &ib})
    for (const auto& x : *v) mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), x.get_mpz_t());
  if (g > 1) {
    for (auto& x : ia) x /= g;
    for (auto& x : ib) x /= g;
  }
}

Vector primitive(const RVector& x) { return primitive_integer_vector(x); }

// The rows of a face form as LP constraints: a_i . x <= 0, e_j . x = 0, x free.
lp::Problem lp_of_cone(const FaceForm& f) {
  lp::Problem p;
  p.num_vars = f.dim;
  for (const auto& a : f.inequalities) {
    p.A.push_back(to_rational(a));
    p.b.emplace_back(0);
    p.equality.push_back(false);
  }
  for (const auto& e : f.equalities) {
    p.A.push_back(to_rational(e));
    p.b.emplace_back(0);
    p.equality.push_back(true);
  }
  return p;
}

// NONZERO on a face form by LP (section 4 [1] without conversion). If the rows have rank
// < n, a kernel vector is a nonzero element. Otherwise the cone is pointed, and it is not
// {0} iff some x in it has -(sum a_i).x > 0; maximize that with the bound <= 1. The dual of
// a zero optimum is y >= 0 with A^T y + E^T z = -(sum a_i): y + 1 > 0 is Gordan's certificate.
NonzeroResult nonzero_of_face(const FaceForm& f) {
  NonzeroResult r;
  const std::size_t n = f.dim;
  Matrix all = f.inequalities;
  all.insert(all.end(), f.equalities.begin(), f.equalities.end());
  const Matrix kernel = nullspace(all, n);
  if (!kernel.empty()) {
    r.nonzero = true;
    r.element = kernel.front();
    return r;
  }
  RVector c(n, Rational(0));
  for (const auto& a : f.inequalities)
    for (std::size_t j = 0; j < n; ++j) c[j] -= a[j];
  lp::Problem p = lp_of_cone(f);
  p.A.push_back(c);
  p.b.emplace_back(1);
  p.equality.push_back(false);
  p.c = c;
  const lp::Solution s = lp::solve_verified(p);
  if (s.status != lp::Status::optimal)
    throw std::logic_error("NONZERO LP: a bounded feasible problem was not solved to optimality");
  if (s.value > 0) {
    r.nonzero = true;
    r.element = primitive(s.x);
    return r;
  }
  // value 0: the bound row's multiplier is 0 (b.y = value), so A^T y + E^T z = c.
  const std::size_t m = f.inequalities.size();
  std::vector<Rational> y(s.y.begin(), s.y.begin() + static_cast<long>(m));
  std::vector<Rational> z(s.y.begin() + static_cast<long>(m), s.y.end() - 1);
  for (auto& v : y) v += 1;
  r.rows = f;
  scale_to_integers(y, z, r.inequality_multipliers, r.equality_multipliers);
  return r;
}

// Is r in span form s? As an LP feasibility question: r = U^T lambda + L^T mu, lambda >= 0;
// when not, the Farkas vector a has a.u <= 0, a.l = 0 and a.r > 0: a face of the cone.
ElementResult element_of_span(const SpanForm& s, const Vector& r) {
  ElementResult out;
  const std::size_t n = s.dim;
  lp::StandardProblem p;
  p.M.assign(n, RVector());
  for (std::size_t i = 0; i < n; ++i) {
    for (const auto& u : s.rays) p.M[i].push_back(u[i]);
    for (const auto& l : s.lines) p.M[i].push_back(l[i]);
  }
  p.c = to_rational(r);
  p.w.assign(s.rays.size() + s.lines.size(), Rational(0));
  p.free.assign(s.rays.size(), false);
  p.free.resize(s.rays.size() + s.lines.size(), true);
  const lp::StandardSolution sol = lp::solve_verified(p);
  if (sol.status == lp::Status::infeasible) {
    out.separating = primitive(sol.x);
    return out;
  }
  out.contains = true;
  out.generators = s;
  out.ray_coefficients.assign(sol.y.begin(), sol.y.begin() + static_cast<long>(s.rays.size()));
  out.line_coefficients.assign(sol.y.begin() + static_cast<long>(s.rays.size()), sol.y.end());
  return out;
}

ElementResult element_of_face(const FaceForm& f, const Vector& r) {
  ElementResult out;
  for (const auto& a : f.inequalities)
    if (dot(a, r) > 0) {
      out.separating = a;
      return out;
    }
  for (const auto& e : f.equalities) {
    const Integer v = dot(e, r);
    if (v != 0) {
      out.separating = v > 0 ? e : negated(e);
      return out;
    }
  }
  out.contains = true;
  return out;
}

void check_length(const Cone& c, const Vector& r) {
  if (r.size() != c.ambient_dim())
    throw InputError("element: the vector has " + std::to_string(r.size()) +
                     " entries but the cone lives in R^" + std::to_string(c.ambient_dim()));
}

// max b.x over the face form f with b.x <= 1: a positive optimum is an element of f
// outside {b.x <= 0}.
bool exceeds(const FaceForm& f, const Vector& b, Vector& witness) {
  lp::Problem p = lp_of_cone(f);
  p.A.push_back(to_rational(b));
  p.b.emplace_back(1);
  p.equality.push_back(false);
  p.c = to_rational(b);
  const lp::Solution s = lp::solve_verified(p);
  if (s.status == lp::Status::optimal && s.value > 0) {
    witness = primitive(s.x);
    return true;
  }
  return false;
}

// The generators of a span form, lines in both senses.
Matrix generators(const SpanForm& s) {
  Matrix g = s.rays;
  for (const auto& l : s.lines) {
    g.push_back(l);
    g.push_back(negated(l));
  }
  return g;
}

}  // namespace

namespace {

// Method::automatic: where the stored form does not answer directly, convert in low
// dimension and solve an LP above it. In R^3 and R^6 with up to 50 rows one exact
// conversion costs about a tenth of one exact LP (bench/RESULTS.md, bench_decisions), while
// in high dimension a conversion can blow up and an LP cannot.
constexpr std::size_t kConvertUpToDimension = 8;

Method resolve(Method m, std::size_t dim) {
  if (m != Method::automatic) return m;
  return dim <= kConvertUpToDimension ? Method::conversion : Method::lp;
}

// {0} given as a span form of zero vectors: certified by the equalities x_i = 0.
NonzeroResult zero_by_unit_equalities(std::size_t n) {
  FaceForm f{n, {}, {}};
  for (std::size_t i = 0; i < n; ++i) {
    Vector e(n, Integer(0));
    e[i] = 1;
    f.equalities.push_back(e);
  }
  return nonzero_of_face(f);
}

}  // namespace

NonzeroResult is_nonzero(const Cone& c, Method method) {
  if (const SpanForm* s = c.stored_span()) {  // a nonzero span vector answers at once
    for (const auto* m : {&s->rays, &s->lines})
      for (const auto& v : *m)
        if (!is_zero_vector(v)) {
          NonzeroResult r;
          r.nonzero = true;
          r.element = v;
          make_primitive(r.element);
          return r;
        }
    if (!c.stored_face()) return zero_by_unit_equalities(c.ambient_dim());
  }
  const FaceForm& rows = *c.stored_face();
  if (resolve(method, c.ambient_dim()) == Method::conversion) {
    // section 4 [1]: convert to span form; A != {0} iff it has span vectors
    const SpanForm& s = c.span();
    if (!s.lines.empty() || !s.rays.empty()) {
      NonzeroResult r;
      r.nonzero = true;
      r.element = s.lines.empty() ? s.rays.front() : s.lines.front();
      return r;
    }
    // A = {0}: Gordan's certificate on the given rows (one LP, only in this case)
  }
  return nonzero_of_face(rows);
}

ElementResult contains(const Cone& c, const Vector& r, Method method) {
  check_length(c, r);
  if (const FaceForm* f = c.stored_face()) return element_of_face(*f, r);
  // section 4 [2] converts to face form and evaluates; automatic takes the LP on the span
  // form instead, because its "yes" comes with the coefficients on the generators.
  if (method == Method::conversion) return element_of_face(c.face(), r);
  return element_of_span(*c.stored_span(), r);
}

SubsetResult is_subset(const Cone& a, const Cone& b, Method method) {
  if (a.ambient_dim() != b.ambient_dim())
    throw InputError("subset: the cones live in R^" + std::to_string(a.ambient_dim()) + " and R^" +
                     std::to_string(b.ambient_dim()));
  const Method m = resolve(method, a.ambient_dim());
  SubsetResult out;
  const SpanForm* sa = a.stored_span();
  if (!sa && m == Method::conversion) sa = &a.span();
  if (sa) {  // section 4 [3]: every span vector of A is in B
    for (const auto& g : generators(*sa)) {
      const ElementResult e = contains(b, g, m);
      if (!e.contains) {
        out.witness = g;
        out.separating = e.separating;
        return out;
      }
    }
    out.subset = true;
    return out;
  }
  // A in face form only: for each face vector of B, no x in A is on its positive side.
  const FaceForm& fb = b.stored_face() ? *b.stored_face() : b.face();
  Matrix faces = fb.inequalities;
  for (const auto& e : fb.equalities) {
    faces.push_back(e);
    faces.push_back(negated(e));
  }
  for (const auto& f : faces) {
    Vector w;
    if (exceeds(*a.stored_face(), f, w)) {
      out.witness = w;
      out.separating = f;
      return out;
    }
  }
  out.subset = true;
  return out;
}

EqualResult equals(const Cone& a, const Cone& b, Method method) {
  EqualResult r;
  r.counterexample = is_subset(a, b, method);
  if (!r.counterexample.subset) {
    r.a_not_in_b = true;
    return r;
  }
  r.counterexample = is_subset(b, a, method);
  r.equal = r.counterexample.subset;
  return r;
}

}  // namespace polycone
