#pragma once
// Independent exact checks of a conversion's completeness. Nothing here calls the library's
// conversion or its linear algebra (polycone/linalg): the rank and kernels come from a
// fraction-free elimination of its own, and the extreme rays of a small face form from a
// brute force over subsets of its rows. So a conversion that drops (or adds) an extreme ray
// disagrees with these, whatever else it agrees with.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "polycone/cone/forms.hpp"

namespace polycone::testing {

/// The rows in row echelon form by fraction-free elimination over the integers (each row
/// made primitive after each step, so the entries stay small), zero rows dropped.
/// `pivots` receives each row's pivot column.
inline Matrix echelon_by_elimination(Matrix rows, std::size_t dim,
                                     std::vector<std::size_t>* pivots = nullptr) {
  auto primitive = [&](Vector& v) {
    Integer g = 0;
    for (const auto& x : v) g = gcd(g, x);
    if (g > 1)
      for (auto& x : v) x /= g;
  };
  std::size_t r = 0;
  if (pivots) pivots->clear();
  for (std::size_t c = 0; c < dim && r < rows.size(); ++c) {
    std::size_t p = r;
    while (p < rows.size() && rows[p][c] == 0) ++p;
    if (p == rows.size()) continue;
    std::swap(rows[r], rows[p]);
    for (std::size_t i = r + 1; i < rows.size(); ++i) {
      if (rows[i][c] == 0) continue;
      const Integer a = rows[r][c], b = rows[i][c];
      for (std::size_t j = 0; j < dim; ++j) rows[i][j] = a * rows[i][j] - b * rows[r][j];
      primitive(rows[i]);
    }
    if (pivots) pivots->push_back(c);
    ++r;
  }
  rows.resize(r);
  return rows;
}

/// The rank of the rows (dim entries each).
inline std::size_t rank_by_elimination(const Matrix& rows, std::size_t dim) {
  return echelon_by_elimination(rows, dim).size();
}

/// A basis of the kernel {x | rows x = 0}: one primitive integer vector per free column,
/// by back substitution in the echelon form.
inline Matrix kernel_by_elimination(const Matrix& rows, std::size_t dim) {
  std::vector<std::size_t> pivots;
  const Matrix e = echelon_by_elimination(rows, dim, &pivots);
  std::vector<bool> is_pivot(dim, false);
  for (auto c : pivots) is_pivot[c] = true;
  Matrix basis;
  for (std::size_t free = 0; free < dim; ++free) {
    if (is_pivot[free]) continue;
    // x_free = 1, the other free columns 0, the pivot columns from the bottom row up, over
    // the rationals, then scaled to primitive integers
    std::vector<Rational> x(dim, Rational(0));
    x[free] = 1;
    for (std::size_t k = e.size(); k-- > 0;) {
      Rational s = 0;
      for (std::size_t j = pivots[k] + 1; j < dim; ++j) s += Rational(e[k][j]) * x[j];
      x[pivots[k]] = -s / Rational(e[k][pivots[k]]);
    }
    Integer l = 1;
    for (const auto& q : x) l = lcm(l, Integer(q.get_den()));
    Vector v(dim);
    for (std::size_t j = 0; j < dim; ++j) {
      const Rational scaled = x[j] * Rational(l);  // an integer: l clears every denominator
      v[j] = scaled.get_num();
    }
    Integer g = 0;
    for (const auto& y : v) g = gcd(g, y);
    for (auto& y : v) y /= g;
    basis.push_back(std::move(v));
  }
  return basis;
}

inline Integer dot_product(const Vector& a, const Vector& b) {
  Integer s = 0;
  for (std::size_t j = 0; j < a.size(); ++j) s += a[j] * b[j];
  return s;
}

inline Vector primitive_copy(Vector v) {
  Integer g = 0;
  for (const auto& x : v) g = gcd(g, x);
  if (g > 1)
    for (auto& x : v) x /= g;
  return v;
}

/// The dimension of face(f)'s lineality space: d - rank of all its rows.
inline std::size_t lineality_dim_by_elimination(const FaceForm& f) {
  Matrix all = f.inequalities;
  all.insert(all.end(), f.equalities.begin(), f.equalities.end());
  return f.dim - rank_by_elimination(all, f.dim);
}

/// Is r an extreme ray of face(f) modulo its lineality space: it satisfies every row, and
/// the rows tight at r have rank d - dim lin - 1 (every rank by rank_by_elimination)?
inline bool is_extreme_by_elimination(const FaceForm& f, const Vector& r) {
  Matrix tight = f.equalities;
  for (const auto& e : f.equalities)
    if (dot_product(e, r) != 0) return false;
  for (const auto& a : f.inequalities) {
    const Integer v = dot_product(a, r);
    if (v > 0) return false;
    if (v == 0) tight.push_back(a);
  }
  return rank_by_elimination(tight, f.dim) + lineality_dim_by_elimination(f) + 1 == f.dim;
}

/// The extreme rays of face(f) modulo its lineality space L, each as the primitive one
/// orthogonal to L (the canonical span form's choice), by brute force: with K a basis of L
/// and t = d - 1 - rank(E) - dim L, every set S of t inequality rows with rank(E, K, S) =
/// d - 1 has a kernel of dimension 1; its generator v, or -v, is an extreme ray when it
/// satisfies every row. Every extreme ray arises so (its tight rows have rank d - dim L - 1:
/// a basis of E extended by t of them, with K, has rank d - 1). nullopt when there are more
/// than max_subsets sets S to try.
inline std::optional<std::set<Vector>> extreme_rays_by_brute_force(const FaceForm& f,
                                                                   std::size_t max_subsets) {
  const std::size_t d = f.dim, m = f.inequalities.size();
  const std::size_t lin = lineality_dim_by_elimination(f);
  Matrix all_rows = f.inequalities;
  all_rows.insert(all_rows.end(), f.equalities.begin(), f.equalities.end());
  Matrix fixed = f.equalities;  // E and K: every candidate satisfies them with equality
  const std::size_t rank_e = rank_by_elimination(f.equalities, d);
  for (auto& k : kernel_by_elimination(all_rows, d)) fixed.push_back(std::move(k));
  std::set<Vector> rays;
  if (rank_e + lin >= d) return rays;  // face(f) is its lineality space: no rays
  const std::size_t t = d - 1 - rank_e - lin;
  if (t > m) return rays;
  // C(m, t), given up on past max_subsets
  long double subsets = 1;
  for (std::size_t i = 0; i < t; ++i) subsets = subsets * static_cast<long double>(m - i) / (i + 1);
  if (subsets > static_cast<long double>(max_subsets)) return std::nullopt;
  std::vector<std::size_t> pick(t);
  for (std::size_t i = 0; i < t; ++i) pick[i] = i;
  while (true) {
    Matrix rows = fixed;
    for (auto i : pick) rows.push_back(f.inequalities[i]);
    const Matrix k = kernel_by_elimination(rows, d);
    if (k.size() == 1) {
      for (int sign : {1, -1}) {
        Vector v = k[0];
        if (sign < 0)
          for (auto& x : v) x = -x;
        bool ok = true;
        for (const auto& a : f.inequalities) ok = ok && dot_product(a, v) <= 0;
        if (ok) rays.insert(v);  // (v and -v both satisfying the rows would put v in L)
      }
    }
    // the next t-subset in lexicographic order
    std::size_t i = t;
    while (i > 0 && pick[i - 1] == m - t + i - 1) --i;
    if (i == 0) break;
    ++pick[i - 1];
    for (std::size_t j = i; j < t; ++j) pick[j] = pick[j - 1] + 1;
  }
  return rays;
}

/// The span form s has exactly the extreme rays `expected` (primitive, orthogonal to the
/// lineality space), each once up to positive scaling, and as many lines as face(f)'s
/// lineality space has dimensions.
inline ::testing::AssertionResult has_exactly_the_extreme_rays(const FaceForm& f, const SpanForm& s,
                                                               const std::set<Vector>& expected) {
  if (s.lines.size() != lineality_dim_by_elimination(f))
    return ::testing::AssertionFailure() << s.lines.size() << " lines, the lineality space has "
                                         << lineality_dim_by_elimination(f) << " dimensions";
  std::set<Vector> found;
  for (const auto& r : s.rays) {
    const Vector p = primitive_copy(r);
    if (!expected.count(p))
      return ::testing::AssertionFailure() << "the answer's ray " << to_string(r)
                                           << " is not an extreme ray found by brute force";
    if (!found.insert(p).second)
      return ::testing::AssertionFailure() << "the ray " << to_string(r) << " is given twice";
  }
  for (const auto& e : expected)
    if (!found.count(e))
      return ::testing::AssertionFailure()
             << "the extreme ray " << to_string(e) << " (found by brute force) is missing from the "
             << s.rays.size() << " rays of the answer";
  return ::testing::AssertionSuccess();
}

}  // namespace polycone::testing
