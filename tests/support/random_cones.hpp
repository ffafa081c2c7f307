#pragma once
// Seeded random cones for property and differential tests, degenerate ones included:
// lower-dimensional, non-pointed, with duplicate, zero, parallel and redundant rows.
#include <cstdint>
#include <random>

#include "polycone/cone/forms.hpp"

namespace polycone::testing {

struct RandomConeSpec {
  std::size_t dim = 3;
  std::size_t rows = 6;
  int max_abs = 3;  ///< entries in [-max_abs, max_abs]: small, so ties are common
  std::size_t equalities = 0;
  bool degenerate = false;   ///< add duplicates, zero rows, positive multiples
  bool in_subspace = false;  ///< rows drawn from a random proper subspace (non-pointed cone)
};

inline Matrix random_rows(std::mt19937_64& rng, const RandomConeSpec& s, std::size_t count) {
  std::uniform_int_distribution<int> u(-s.max_abs, s.max_abs);
  Matrix basis;
  const std::size_t k = s.in_subspace && s.dim > 1 ? s.dim - 1 - rng() % (s.dim - 1) : s.dim;
  for (std::size_t i = 0; i < k; ++i) {
    Vector b(s.dim);
    for (auto& x : b) x = u(rng);
    basis.push_back(b);
  }
  Matrix rows;
  for (std::size_t i = 0; i < count; ++i) {
    Vector r(s.dim, Integer(0));
    if (s.in_subspace) {
      for (const auto& b : basis) {
        const int c = u(rng);
        for (std::size_t j = 0; j < s.dim; ++j) r[j] += c * b[j];
      }
    } else {
      for (auto& x : r) x = u(rng);
    }
    rows.push_back(r);
  }
  return rows;
}

inline FaceForm random_face_form(std::mt19937_64& rng, const RandomConeSpec& s) {
  FaceForm f;
  f.dim = s.dim;
  f.inequalities = random_rows(rng, s, s.rows);
  RandomConeSpec es = s;
  es.in_subspace = false;
  f.equalities = random_rows(rng, es, s.equalities);
  if (s.degenerate && !f.inequalities.empty()) {
    const std::size_t m = f.inequalities.size();
    f.inequalities.push_back(f.inequalities[rng() % m]);  // duplicate
    f.inequalities.push_back(Vector(s.dim, Integer(0)));  // zero row
    Vector scaled = f.inequalities[rng() % m];            // parallel
    for (auto& x : scaled) x *= 3;
    f.inequalities.push_back(scaled);
    Vector sum = f.inequalities[rng() % m];  // redundant
    const Vector& other = f.inequalities[rng() % m];
    for (std::size_t j = 0; j < s.dim; ++j) sum[j] += other[j];
    f.inequalities.push_back(sum);
  }
  return f;
}

inline SpanForm random_span_form(std::mt19937_64& rng, const RandomConeSpec& s) {
  FaceForm f = random_face_form(rng, s);
  return SpanForm{f.dim, std::move(f.inequalities), std::move(f.equalities)};
}

}  // namespace polycone::testing
