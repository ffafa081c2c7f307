#pragma once
// The cddlib formulations of cdd_questions.hpp, written once over a traits class T that
// wraps one of cddlib's two APIs (dd_* over mpq_t, ddf_* over double). Included only by
// cdd_questions_gmp.cpp and cdd_questions_float.cpp, after their cddlib headers.
//
// T provides: Value (mpq_class / double); values(Vector) and normalize(values) (the float
// build scales to max-abs 1); create(rows, cols, generators), put, get, is_zero,
// add_linearity, is_linearity, set_objective, copy, free, rows; make_lp, solve,
// status, value_sign, free_lp; rank(matrix, ignored_row); to_poly, generators,
// free_poly; ErrorType, kNoError, error_text; init().
#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

#include "cdd_questions.hpp"
#include "timing.hpp"

namespace polycone::bench::detail {

enum class LpStatus { optimal, infeasible, unbounded, other };

template <class T>
using Values = std::vector<typename T::Value>;

// The H matrix [0, -a] of a face form's rows; equalities in the linearity set.
template <class T>
typename T::MatrixPtr face_matrix(const FaceForm& f, std::size_t extra_rows) {
  const long rows = static_cast<long>(f.inequalities.size() + f.equalities.size() + extra_rows);
  auto m = T::create(rows, static_cast<long>(f.dim + 1), false);
  long i = 0;
  auto put_row = [&](const Vector& a) {
    const Values<T> v = T::values(a);
    T::put(m, i, 0, typename T::Value(0));
    for (std::size_t j = 0; j < f.dim; ++j) T::put(m, i, static_cast<long>(j + 1), -v[j]);
    ++i;
  };
  for (const auto& a : f.inequalities) put_row(a);
  for (const auto& e : f.equalities) {
    T::add_linearity(m, i);
    put_row(e);
  }
  return m;
}

// ELEMENT's LP for span{rays} + lin{lines} with r = 0 in column 0 (set per question):
// rows 0..n-1 the equations -r_j + sum lambda_i g_ij = 0, then lambda_i >= 0 for the rays.
template <class T>
typename T::MatrixPtr element_matrix(const SpanForm& s) {
  const std::size_t n = s.dim, k = s.rays.size() + s.lines.size();
  auto m = T::create(static_cast<long>(n + s.rays.size()), static_cast<long>(k + 1), false);
  std::vector<Values<T>> g;
  for (const auto& u : s.rays) g.push_back(T::values(u));
  for (const auto& l : s.lines) g.push_back(T::values(l));
  for (std::size_t j = 0; j < n; ++j) {
    T::add_linearity(m, static_cast<long>(j));
    T::put(m, static_cast<long>(j), 0, typename T::Value(0));
    for (std::size_t i = 0; i < k; ++i)
      T::put(m, static_cast<long>(j), static_cast<long>(i + 1), g[i][j]);
  }
  for (std::size_t i = 0; i < s.rays.size(); ++i)
    for (std::size_t c = 0; c <= k; ++c)
      T::put(m, static_cast<long>(n + i), static_cast<long>(c),
             typename T::Value(c == i + 1 ? 1 : 0));
  T::set_objective(m, Values<T>(k + 1, typename T::Value(0)));
  return m;
}

// Solves the LP of matrix m; the LP data is freed after `stop` has been called.
template <class T, class Read>
CddAnswer solve_lp(typename T::MatrixPtr m, CddSolver solver, Read read) {
  typename T::ErrorType err = T::kNoError;
  auto lp = T::make_lp(m, &err);
  CddAnswer out;
  if (err == T::kNoError) T::solve(lp, solver, &err);
  if (err != T::kNoError) {
    out.ok = false;
    out.note = T::error_text(err);
  } else {
    out = read(T::status(lp), T::value_sign(lp));
  }
  if (lp) T::free_lp(lp);
  return out;
}

inline CddAnswer unreadable(LpStatus s) {
  CddAnswer a;
  a.ok = false;
  a.note = s == LpStatus::unbounded ? "LP unbounded where it cannot be" : "LP status not optimal";
  return a;
}

template <class T>
class NonzeroQuestion final : public CddQuestion {
 public:
  NonzeroQuestion(const FaceForm& f, CddSolver solver) : n_(f.dim), solver_(solver) {
    T::init();
    m_ = face_matrix<T>(f, 1);
    Values<T> s(n_, typename T::Value(0));
    for (const auto& a : f.inequalities) {
      const Values<T> v = T::values(a);
      for (std::size_t j = 0; j < n_; ++j) s[j] += v[j];
    }
    bound_row_ = T::rows(m_) - 1;  // 1 + s.x >= 0, i.e. -s.x <= 1
    T::put(m_, bound_row_, 0, typename T::Value(1));
    Values<T> objective(n_ + 1, typename T::Value(0));
    for (std::size_t j = 0; j < n_; ++j) {
      T::put(m_, bound_row_, static_cast<long>(j + 1), s[j]);
      objective[j + 1] = -s[j];
    }
    T::set_objective(m_, objective);
  }
  ~NonzeroQuestion() override { T::free(m_); }
  NonzeroQuestion(const NonzeroQuestion&) = delete;
  NonzeroQuestion& operator=(const NonzeroQuestion&) = delete;

  CddAnswer answer(double* seconds) override {
    const double t0 = now_seconds();
    bool need_rank = false;
    CddAnswer out = solve_lp<T>(m_, solver_, [&](LpStatus s, int sign) {
      if (s != LpStatus::optimal) return unreadable(s);
      CddAnswer a;
      a.yes = sign > 0;
      need_rank = !a.yes;
      return a;
    });
    if (out.ok && need_rank) out.yes = T::rank(m_, bound_row_) < static_cast<long>(n_);
    *seconds += now_seconds() - t0;
    return out;
  }

 private:
  typename T::MatrixPtr m_;
  std::size_t n_;
  long bound_row_ = 0;
  CddSolver solver_;
};

// ELEMENT's matrix for span form s, the point r still to be set by set_point.
template <class T>
typename T::MatrixPtr element_template(const SpanForm& s, ElementLp form) {
  if (form == ElementLp::feasibility) return element_matrix<T>(s);
  return face_matrix<T>(FaceForm{s.dim, s.rays, s.lines}, 1);  // the polar, and r.a <= 1
}

template <class T>
void set_point(typename T::MatrixPtr m, const Values<T>& r, ElementLp form) {
  if (form == ElementLp::feasibility) {
    for (std::size_t j = 0; j < r.size(); ++j) T::put(m, static_cast<long>(j), 0, -r[j]);
    return;
  }
  const long last = T::rows(m) - 1;
  Values<T> objective(r.size() + 1, typename T::Value(0));
  T::put(m, last, 0, typename T::Value(1));
  for (std::size_t j = 0; j < r.size(); ++j) {
    T::put(m, last, static_cast<long>(j + 1), -r[j]);
    objective[j + 1] = r[j];
  }
  T::set_objective(m, objective);
}

// Is the point set in m in the cone?
template <class T>
CddAnswer solve_element(typename T::MatrixPtr m, CddSolver solver, ElementLp form) {
  return solve_lp<T>(m, solver, [form](LpStatus s, int sign) {
    CddAnswer a;
    if (form == ElementLp::feasibility && (s == LpStatus::optimal || s == LpStatus::infeasible)) {
      a.yes = s == LpStatus::optimal;
      return a;
    }
    if (form == ElementLp::farkas && s == LpStatus::optimal) {
      a.yes = sign <= 0;
      return a;
    }
    return unreadable(s);
  });
}

template <class T>
class ElementQuestion final : public CddQuestion {
 public:
  ElementQuestion(const SpanForm& s, const Vector& r, CddSolver solver, ElementLp form)
      : solver_(solver), form_(form) {
    T::init();
    m_ = element_template<T>(s, form);
    set_point<T>(m_, T::values(r), form);
  }
  ~ElementQuestion() override { T::free(m_); }
  ElementQuestion(const ElementQuestion&) = delete;
  ElementQuestion& operator=(const ElementQuestion&) = delete;

  CddAnswer answer(double* seconds) override {
    const double t0 = now_seconds();
    CddAnswer out = solve_element<T>(m_, solver_, form_);
    *seconds += now_seconds() - t0;
    return out;
  }

 private:
  typename T::MatrixPtr m_;
  CddSolver solver_;
  ElementLp form_;
};

template <class T>
class FaceFaceSubsetQuestion final : public CddQuestion {
 public:
  FaceFaceSubsetQuestion(const FaceForm& a, const FaceForm& b, CddSolver solver) : solver_(solver) {
    T::init();
    std::vector<Vector> faces = b.inequalities;
    for (const auto& e : b.equalities) {
      faces.push_back(e);
      Vector neg = e;
      for (auto& x : neg) x = -x;
      faces.push_back(std::move(neg));
    }
    for (const auto& f : faces) {  // maximize f.x subject to A, f.x <= 1
      auto m = face_matrix<T>(a, 1);
      const long last = T::rows(m) - 1;
      const Values<T> v = T::values(f);
      Values<T> objective(a.dim + 1, typename T::Value(0));
      T::put(m, last, 0, typename T::Value(1));
      for (std::size_t j = 0; j < a.dim; ++j) {
        T::put(m, last, static_cast<long>(j + 1), -v[j]);
        objective[j + 1] = v[j];
      }
      T::set_objective(m, objective);
      lps_.push_back(m);
    }
  }
  ~FaceFaceSubsetQuestion() override {
    for (auto m : lps_) T::free(m);
  }
  FaceFaceSubsetQuestion(const FaceFaceSubsetQuestion&) = delete;
  FaceFaceSubsetQuestion& operator=(const FaceFaceSubsetQuestion&) = delete;

  CddAnswer answer(double* seconds) override {
    const double t0 = now_seconds();
    CddAnswer out;
    out.yes = true;
    for (auto m : lps_) {
      const CddAnswer exceeds = solve_lp<T>(m, solver_, [](LpStatus s, int sign) {
        if (s != LpStatus::optimal) return unreadable(s);
        CddAnswer a;
        a.yes = sign > 0;
        return a;
      });
      if (!exceeds.ok || exceeds.yes) {
        out = exceeds;
        out.yes = false;
        break;
      }
    }
    *seconds += now_seconds() - t0;
    return out;
  }

 private:
  std::vector<typename T::MatrixPtr> lps_;
  CddSolver solver_;
};

template <class T>
class FaceSpanSubsetQuestion final : public CddQuestion {
 public:
  FaceSpanSubsetQuestion(const FaceForm& a, const SpanForm& b, CddSolver solver, ElementLp form)
      : n_(a.dim), solver_(solver), form_(form) {
    T::init();
    h_ = face_matrix<T>(a, 0);
    element_ = element_template<T>(b, form);
  }
  ~FaceSpanSubsetQuestion() override {
    T::free(h_);
    T::free(element_);
  }
  FaceSpanSubsetQuestion(const FaceSpanSubsetQuestion&) = delete;
  FaceSpanSubsetQuestion& operator=(const FaceSpanSubsetQuestion&) = delete;

  CddAnswer answer(double* seconds) override {
    const double t0 = now_seconds();
    CddAnswer out;
    typename T::ErrorType err = T::kNoError;
    auto poly = T::to_poly(h_, &err);
    typename T::MatrixPtr g = nullptr;
    if (err == T::kNoError) g = T::generators(poly);
    if (err != T::kNoError || !g) {
      out.ok = false;
      out.note = T::error_text(err);
    } else {
      out.yes = true;
      for (long i = 0; i < T::rows(g) && out.ok && out.yes; ++i) {
        Values<T> v(n_);
        bool zero = true;
        for (std::size_t j = 0; j < n_; ++j) {
          v[j] = T::get(g, i, static_cast<long>(j + 1));
          zero = zero && T::is_zero(g, i, static_cast<long>(j + 1));
        }
        if (zero) continue;  // cddlib's apex vertex [1, 0, ..., 0]
        T::normalize(v);
        const int senses = T::is_linearity(g, i) ? 2 : 1;
        for (int sense = 0; sense < senses && out.ok && out.yes; ++sense) {
          auto m = T::copy(element_);
          if (sense)
            for (auto& x : v) x = -x;
          set_point<T>(m, v, form_);
          out = solve_element<T>(m, solver_, form_);
          T::free(m);
        }
      }
    }
    *seconds += now_seconds() - t0;
    if (g) T::free(g);
    if (poly) T::free_poly(poly);
    return out;
  }

 private:
  typename T::MatrixPtr h_;
  typename T::MatrixPtr element_;
  std::size_t n_;
  CddSolver solver_;
  ElementLp form_;
};

// Generators of an H matrix: rays and lines (nonzero rows only), as values.
template <class T>
bool append_generators(typename T::MatrixPtr h, std::size_t n, std::vector<Values<T>>& rays,
                       std::vector<Values<T>>& lines, std::string& note) {
  typename T::ErrorType err = T::kNoError;
  auto poly = T::to_poly(h, &err);
  typename T::MatrixPtr g = nullptr;
  if (err == T::kNoError) g = T::generators(poly);
  const bool ok = err == T::kNoError && g;
  if (!ok) note = T::error_text(err);
  for (long i = 0; ok && i < T::rows(g); ++i) {
    Values<T> v(n);
    bool zero = true;
    for (std::size_t j = 0; j < n; ++j) {
      v[j] = T::get(g, i, static_cast<long>(j + 1));
      zero = zero && T::is_zero(g, i, static_cast<long>(j + 1));
    }
    if (!zero) (T::is_linearity(g, i) ? lines : rays).push_back(std::move(v));
  }
  if (g) T::free(g);
  if (poly) T::free_poly(poly);
  return ok;
}

template <class T>
CddPieces expand_pieces(std::size_t n, const Matrix& common, const std::vector<Matrix>& levels,
                        CddExpansion what) {
  const bool with_forces = what == CddExpansion::force_set;
  T::init();
  CddPieces out;
  const double t0 = now_seconds();
  std::vector<Values<T>> rays, lines;
  std::vector<std::size_t> choice(levels.size(), 0);
  for (bool more = true; more && out.ok;) {
    FaceForm piece{n, common, {}};
    for (std::size_t l = 0; l < levels.size(); ++l)
      piece.inequalities.push_back(levels[l][choice[l]]);
    auto h = face_matrix<T>(piece, 0);
    const std::size_t before = rays.size() + lines.size();
    out.ok = append_generators<T>(h, n, rays, lines, out.note);
    T::free(h);
    ++out.pieces;
    if (rays.size() + lines.size() > before) {
      ++out.nonzero_pieces;
      if (!with_forces) break;  // form closure: an escape is found
    }
    // the next choice, as an odometer over the levels
    more = false;
    for (std::size_t l = levels.size(); l-- > 0;) {
      if (++choice[l] < levels[l].size()) {
        more = true;
        break;
      }
      choice[l] = 0;
    }
  }
  out.closed = out.nonzero_pieces == 0;
  out.stacked_generators = rays.size() + lines.size();
  const double t1 = now_seconds();
  out.seconds_pieces = t1 - t0;
  if (!with_forces || !out.ok) {
    out.seconds = out.seconds_pieces;
    return out;
  }
  std::vector<Values<T>> f_rays, f_lines;
  if (out.closed) {
    out.seconds = now_seconds() - t0;
    out.force_lines = n;  // F = {0}* = R^n
    return out;
  }
  // F = face{stacked rays} with the lines as equalities (eq. 18-19, 30-31)
  auto h =
      T::create(static_cast<long>(rays.size() + lines.size()), static_cast<long>(n + 1), false);
  long i = 0;
  for (auto* set : {&rays, &lines})
    for (const auto& v : *set) {
      if (set == &lines) T::add_linearity(h, i);
      T::put(h, i, 0, typename T::Value(0));
      for (std::size_t j = 0; j < n; ++j) T::put(h, i, static_cast<long>(j + 1), -v[j]);
      ++i;
    }
  out.ok = append_generators<T>(h, n, f_rays, f_lines, out.note);
  T::free(h);
  out.seconds = now_seconds() - t0;
  out.force_rays = f_rays.size();
  out.force_lines = f_lines.size();
  if (f_lines.empty())
    for (const auto& v : f_rays)
      out.force_ray_rows.push_back(
          primitive_integer_vector(std::vector<Rational>(v.begin(), v.end())));
  std::sort(out.force_ray_rows.begin(), out.force_ray_rows.end());
  return out;
}

}  // namespace polycone::bench::detail
