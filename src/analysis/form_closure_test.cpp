#include "polycone/analysis/form_closure_test.hpp"

#include <cmath>

#include "displacement_walk.hpp"
#include "polycone/analysis/displacements.hpp"
#include "polycone/cone/conversion.hpp"
#include "polycone/cone/forms.hpp"

namespace polycone {
namespace {

// Integers up to 2^26 in absolute value: the product of two, and the difference of two
// such products, stay below 2^53, so double arithmetic on them is exact.
constexpr double kExact = 67108864.0;  // 2^26

/// Scratch for the m = n + 1 test: M = D^T (n x m), row-major.
class DependencySigns {
 public:
  // 1: closed, 0: not closed, -1: undecided here (numbers too large): use the exact path.
  int decide(const Matrix& rows, std::size_t n) {
    const std::size_t m = rows.size();
    if (m > 64) return -1;
    a_.assign(n * m, 0.0);
    for (std::size_t i = 0; i < m; ++i)
      for (std::size_t j = 0; j < n; ++j) {
        const Integer& x = rows[i][j];
        if (mpz_cmpabs_ui(x.get_mpz_t(), static_cast<unsigned long>(kExact)) > 0) return -1;
        a_[j * m + i] = static_cast<double>(x.get_si());
      }
    // fraction-free Gauss-Jordan (every entry stays a minor of M, an integer)
    pivot_col_.clear();
    double prev = 1;
    std::size_t r = 0;
    free_col_ = m;
    for (std::size_t c = 0; c < m; ++c) {
      if (r == n) {                    // every row has a pivot: the remaining column is free
        if (free_col_ != m) return 0;  // two free columns: rank < n
        free_col_ = c;
        continue;
      }
      std::size_t p = r;
      while (p < n && a_[p * m + c] == 0) ++p;
      if (p == n) {
        if (free_col_ != m) return 0;  // rank < n: the rows span a proper subspace
        free_col_ = c;
        continue;
      }
      if (p != r)
        for (std::size_t j = 0; j < m; ++j) std::swap(a_[p * m + j], a_[r * m + j]);
      if (!eliminate(r, c, n, m, prev)) return -1;
      prev = a_[r * m + c];
      pivot_col_.push_back(c);
      ++r;
    }
    if (r < n || free_col_ == m) return 0;
    // the dependency: lambda_free = delta, lambda_{pivot col of row i} = -a[i][free]
    lambda_.assign(m, 0);
    const double delta = a_[(n - 1) * m + pivot_col_[n - 1]];
    lambda_[free_col_] = static_cast<long>(delta);
    for (std::size_t i = 0; i < n; ++i)
      lambda_[pivot_col_[i]] = -static_cast<long>(a_[i * m + free_col_]);
    // verify sum lambda_i d_i = 0 on the integers (128-bit sums of 64-bit products)
    for (std::size_t j = 0; j < n; ++j) {
      // |lambda_i|, |d_ij| <= 2^26 and m <= 64 terms: the sum fits in 64 bits
      long s = 0;
      for (std::size_t i = 0; i < m; ++i) s += lambda_[i] * rows[i][j].get_si();
      if (s != 0) return -1;
    }
    bool pos = true, neg = true;
    for (long l : lambda_) {
      pos = pos && l > 0;
      neg = neg && l < 0;
    }
    return pos || neg ? 1 : 0;
  }

 private:
  // One fraction-free Gauss-Jordan step on pivot (r, c): for every other row i,
  // a_i := (a_rc a_i - a_ic a_r) / prev, exact. False when a number leaves the exact range.
  bool eliminate(std::size_t r, std::size_t c, std::size_t n, std::size_t m, double prev) {
    const double* pr = &a_[r * m];
    const double piv = pr[c];
    for (std::size_t i = 0; i < n; ++i) {
      if (i == r) continue;
      double* ai = &a_[i * m];
      const double f = ai[c];
      for (std::size_t j = 0; j < m; ++j) {
        const double num = piv * ai[j] - f * pr[j];
        const double q = num / prev;
        if (q * prev != num || q != std::rint(q) || std::fabs(q) > kExact) return false;
        ai[j] = q;
      }
    }
    return std::fabs(piv) <= kExact;
  }

  std::vector<double> a_;
  std::vector<std::size_t> pivot_col_;
  std::vector<long> lambda_;
  std::size_t free_col_ = 0;
};

bool decide(DependencySigns& signs, const Matrix& rows, std::size_t n) {
  validate_rows(rows, n, "form closure: rows");
  if (rows.size() < n + 1) return false;  // fewer than n + 1 vectors never span R^n positively
  if (rows.size() == n + 1) {
    const int answer = signs.decide(rows, n);
    if (answer >= 0) return answer == 1;
  }
  const SpanForm s = to_span_form(FaceForm{n, rows, {}});
  return s.rays.empty() && s.lines.empty();
}

}  // namespace

bool is_form_closed(const Matrix& rows, std::size_t n) {
  thread_local DependencySigns signs;  // scratch kept from call to call
  return decide(signs, rows, n);
}

std::vector<bool> form_closed_batch(const std::vector<Matrix>& sets, std::size_t n) {
  DependencySigns signs;
  std::vector<bool> out;
  out.reserve(sets.size());
  for (const Matrix& rows : sets) out.push_back(decide(signs, rows, n));
  return out;
}

bool is_form_closed(const Scene& scene) {
  validate(scene);
  Matrix rows;
  for (const Contact& c : scene.contacts) {
    if (c.combine == Combine::any && c.normals.size() > 1)
      return detail::walk_displacements(scene, {}, detail::DisplacementQuestions::form_closure)
          .form_closure.closed;
    for (const auto& normal : c.normals)
      rows.push_back(contact_vector(scene.space, c.point, normal));
  }
  return is_form_closed(rows, dof(scene.space));
}

}  // namespace polycone
