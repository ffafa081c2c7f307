#pragma once
// Seeded random LPs for the simplex and verified-LP tests: every status (optimal,
// infeasible, unbounded) in about equal parts with small entries, every third case fully
// degenerate (b = 0), some rows equalities.
#include <cstddef>
#include <random>

#include "polycone/lp/simplex.hpp"

namespace polycone::testing {

/// Problem k: up to max_vars variables and fewer than max_rows rows, entries in
/// [-range, range]; b = 0 when k is a multiple of 3; each row an equality with chance 1/5.
inline lp::Problem random_problem(std::mt19937_64& rng, int k, int range, std::size_t max_vars,
                                  std::size_t max_rows) {
  const std::size_t n = 1 + rng() % max_vars, m = rng() % max_rows;
  std::uniform_int_distribution<int> u(-range, range);
  lp::Problem p;
  p.num_vars = n;
  for (std::size_t i = 0; i < m; ++i) {
    lp::RVector a(n);
    for (auto& x : a) x = u(rng);
    p.A.push_back(a);
    p.b.emplace_back(k % 3 == 0 ? 0 : u(rng));  // every third: b = 0, fully degenerate
    p.equality.push_back(rng() % 5 == 0);
  }
  if (m == 0) p.equality.clear();
  p.c.resize(n);
  for (auto& x : p.c) x = u(rng);
  return p;
}

}  // namespace polycone::testing
