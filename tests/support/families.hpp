#pragma once
// Polytopes with closed-form face counts, as cdd matrices (inhomogeneous, cddlib's
// conventions) and as homogenized cones. Shared by tests and benchmarks.
#include <cstddef>
#include <vector>

#include "polycone/cone/forms.hpp"
#include "polycone/io/cdd_file.hpp"

namespace polycone::families {

inline std::vector<Rational> row(std::initializer_list<long> xs) {
  std::vector<Rational> r;
  for (long x : xs) r.emplace_back(x);
  return r;
}

inline io::CddMatrix matrix(io::Representation rep, std::size_t cols) {
  io::CddMatrix m;
  m.representation = rep;
  m.number_type = io::NumberType::integer;
  m.cols = cols;
  return m;
}

/// [-1,1]^d: 2d facets 1 -+ x_i >= 0.
inline io::CddMatrix cube_h(std::size_t d) {
  io::CddMatrix m = matrix(io::Representation::H, d + 1);
  for (std::size_t i = 0; i < d; ++i)
    for (int s : {1, -1}) {
      std::vector<Rational> r(d + 1, Rational(0));
      r[0] = 1;
      r[i + 1] = s;
      m.rows.push_back(r);
    }
  return m;
}

/// [-1,1]^d: its 2^d vertices.
inline io::CddMatrix cube_v(std::size_t d) {
  io::CddMatrix m = matrix(io::Representation::V, d + 1);
  for (std::size_t mask = 0; mask < (std::size_t(1) << d); ++mask) {
    std::vector<Rational> r(d + 1, Rational(1));
    for (std::size_t i = 0; i < d; ++i) r[i + 1] = (mask >> i) & 1 ? -1 : 1;
    m.rows.push_back(r);
  }
  return m;
}

/// The cross-polytope conv{+-e_i}: 2d vertices.
inline io::CddMatrix cross_v(std::size_t d) {
  io::CddMatrix m = matrix(io::Representation::V, d + 1);
  for (std::size_t i = 0; i < d; ++i)
    for (int s : {1, -1}) {
      std::vector<Rational> r(d + 1, Rational(0));
      r[0] = 1;
      r[i + 1] = s;
      m.rows.push_back(r);
    }
  return m;
}

/// The cross-polytope: its 2^d facets 1 - s.x >= 0, s in {-1,1}^d.
inline io::CddMatrix cross_h(std::size_t d) {
  io::CddMatrix m = cube_v(d);
  m.representation = io::Representation::H;
  return m;
}

/// The standard simplex conv{0, e_1..e_d}: d+1 vertices, d+1 facets.
inline io::CddMatrix simplex_v(std::size_t d) {
  io::CddMatrix m = matrix(io::Representation::V, d + 1);
  for (std::size_t i = 0; i <= d; ++i) {
    std::vector<Rational> r(d + 1, Rational(0));
    r[0] = 1;
    if (i > 0) r[i] = 1;
    m.rows.push_back(r);
  }
  return m;
}
inline io::CddMatrix simplex_h(std::size_t d) {
  io::CddMatrix m = matrix(io::Representation::H, d + 1);
  for (std::size_t i = 0; i < d; ++i) {
    std::vector<Rational> r(d + 1, Rational(0));
    r[i + 1] = 1;
    m.rows.push_back(r);
  }
  std::vector<Rational> r(d + 1, Rational(-1));
  r[0] = 1;
  m.rows.push_back(r);
  return m;
}

/// The cyclic polytope C(n, d): the points (t, t^2, .., t^d), t = 1..n.
inline io::CddMatrix cyclic_v(std::size_t n, std::size_t d) {
  io::CddMatrix m = matrix(io::Representation::V, d + 1);
  for (std::size_t t = 1; t <= n; ++t) {
    std::vector<Rational> r(d + 1, Rational(1));
    Integer p = 1;
    for (std::size_t k = 1; k <= d; ++k) {
      p *= static_cast<unsigned long>(t);
      r[k] = p;
    }
    m.rows.push_back(r);
  }
  return m;
}

inline Integer binomial(std::size_t n, std::size_t k) {
  Integer r;
  mpz_bin_uiui(r.get_mpz_t(), n, k);
  return r;
}

/// The number of facets of C(n, d), n > d >= 2 (Upper Bound Theorem, McMullen 1970):
/// d even: n/(n-d/2) * C(n-d/2, d/2); d odd: 2 * C(n-1-(d-1)/2, (d-1)/2).
inline Integer cyclic_facets(std::size_t n, std::size_t d) {
  if (d % 2 == 0) {
    const std::size_t h = d / 2;
    return Integer(n) * binomial(n - h, h) / Integer(n - h);
  }
  const std::size_t h = (d - 1) / 2;
  return 2 * binomial(n - 1 - h, h);
}

/// The product of simplices Delta_a x Delta_b in R^{a+b}: a+b+2 facets, (a+1)(b+1) vertices.
inline io::CddMatrix product_of_simplices_h(std::size_t a, std::size_t b) {
  const std::size_t d = a + b;
  io::CddMatrix m = matrix(io::Representation::H, d + 1);
  for (std::size_t i = 0; i < d; ++i) {
    std::vector<Rational> r(d + 1, Rational(0));
    r[i + 1] = 1;
    m.rows.push_back(r);
  }
  std::vector<Rational> sx(d + 1, Rational(0)), sy(d + 1, Rational(0));
  sx[0] = sy[0] = 1;
  for (std::size_t i = 0; i < a; ++i) sx[i + 1] = -1;
  for (std::size_t j = 0; j < b; ++j) sy[a + j + 1] = -1;
  m.rows.push_back(sx);
  m.rows.push_back(sy);
  return m;
}
inline io::CddMatrix product_of_simplices_v(std::size_t a, std::size_t b) {
  const std::size_t d = a + b;
  io::CddMatrix m = matrix(io::Representation::V, d + 1);
  for (std::size_t i = 0; i <= a; ++i)
    for (std::size_t j = 0; j <= b; ++j) {
      std::vector<Rational> r(d + 1, Rational(0));
      r[0] = 1;
      if (i > 0) r[i] = 1;
      if (j > 0) r[a + j] = 1;
      m.rows.push_back(r);
    }
  return m;
}

/// The homogenized cone of a cdd matrix, read as a cone in R^cols: an H row c gives the
/// face vector -c, a V row (t, v) the ray (t, v). For a polytope this is the cone over it,
/// whose extreme rays are its vertices and whose facets are its facets.
inline FaceForm homogenized_face(const io::CddMatrix& m) {
  FaceForm f;
  f.dim = m.cols;
  for (std::size_t i = 0; i < m.rows.size(); ++i) {
    std::vector<Rational> neg;
    for (const auto& x : m.rows[i]) neg.push_back(-x);
    f.inequalities.push_back(primitive_integer_vector(neg));
  }
  return f;
}
inline SpanForm homogenized_span(const io::CddMatrix& m) {
  SpanForm s;
  s.dim = m.cols;
  for (const auto& r : m.rows) s.rays.push_back(primitive_integer_vector(r));
  return s;
}

}  // namespace polycone::families
