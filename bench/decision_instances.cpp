#include "decision_instances.hpp"

#include <algorithm>
#include <cstdint>
#include <stdexcept>

#include "polycone/cone/conversion.hpp"
#include "polycone/linalg/elimination.hpp"
#include "py_random.hpp"

namespace polycone::bench {

const char* question_name(Question q) {
  switch (q) {
    case Question::nonzero:
      return "NONZERO";
    case Question::element:
      return "ELEMENT";
    case Question::subset_face_face:
      return "SUBSET f-f";
    case Question::subset_face_span:
      return "SUBSET f-s";
  }
  return "?";
}

namespace {

bool is_zero(const Vector& v) {
  return std::all_of(v.begin(), v.end(), [](const Integer& x) { return x == 0; });
}

Vector uniform(PyRandom& rng, std::size_t n, long bound = 9) {
  Vector v(n);
  do {
    for (auto& x : v) x = rng.randint(-bound, bound);
  } while (is_zero(v));
  return v;
}

// a.w > 0
Vector hemisphere(PyRandom& rng, const Vector& w) {
  for (;;) {
    Vector a = uniform(rng, w.size());
    const Integer d = dot(a, w);
    if (d == 0) continue;
    if (d < 0)
      for (auto& x : a) x = -x;
    return a;
  }
}

Vector add(Vector a, const Vector& b, long factor = 1) {
  for (std::size_t j = 0; j < a.size(); ++j) a[j] += factor * b[j];
  return a;
}

// A nonnegative combination, coefficients 0..3, not all 0.
Vector combination(PyRandom& rng, const Matrix& rows) {
  for (;;) {
    Vector v(rows.front().size(), Integer(0));
    for (const auto& r : rows) v = add(v, r, rng.randint(0, 3));
    if (!is_zero(v)) return v;
  }
}

// Integer noise of about 5% of the largest entry (at least +-1).
Vector noisy(PyRandom& rng, Vector v) {
  Integer max_abs = 0;
  for (const auto& x : v) max_abs = std::max<Integer>(max_abs, abs(x));
  const long s = std::max<long>(1, static_cast<long>(max_abs.get_d() / 20));
  for (auto& x : v) x += rng.randint(-s, s);
  if (is_zero(v)) v.front() = 1;
  return v;
}

void shuffle(PyRandom& rng, Matrix& rows) {
  for (std::size_t i = rows.size(); i > 1; --i)
    std::swap(rows[i - 1],
              rows[static_cast<std::size_t>(rng.randint(0, static_cast<long>(i) - 1))]);
}

// K = span{v_1..v_n}, the v_i in a hemisphere and independent; facets: its n face rows.
struct Simplicial {
  Matrix rays;
  Matrix facets;
};

Simplicial simplicial(PyRandom& rng, const Vector& w) {
  const std::size_t n = w.size();
  for (;;) {
    Simplicial k;
    for (std::size_t i = 0; i < n; ++i) k.rays.push_back(hemisphere(rng, w));
    if (rank(k.rays, n) < n) continue;
    k.facets = to_face_form(SpanForm{n, k.rays, {}}).inequalities;
    if (k.facets.size() != n) throw std::logic_error("a simplicial cone without n facets");
    return k;
  }
}

DecisionCase nonzero_case(PyRandom& rng, std::size_t n, std::size_t m, int kind) {
  DecisionCase c;
  c.face.dim = n;
  const Vector w = uniform(rng, n, 3);
  Matrix& rows = c.face.inequalities;
  if (kind == 0) {
    c.kind = "hemisphere";
    for (std::size_t i = 0; i < m; ++i) rows.push_back(hemisphere(rng, w));
  } else if (kind == 1) {
    c.kind = "balanced";
    Vector sum(n, Integer(0));
    for (std::size_t i = 0; i + 1 < m; ++i) {
      rows.push_back(hemisphere(rng, w));
      sum = add(sum, rows.back());
    }
    rows.push_back(add(Vector(n, Integer(0)), sum, -1));
  } else {
    c.kind = "uniform";
    for (std::size_t i = 0; i < m; ++i) rows.push_back(uniform(rng, n));
  }
  shuffle(rng, rows);
  return c;
}

DecisionCase element_case(PyRandom& rng, std::size_t n, std::size_t m, int kind) {
  DecisionCase c;
  c.span.dim = n;
  const Vector w = uniform(rng, n, 3);
  for (std::size_t i = 0; i < m; ++i) c.span.rays.push_back(hemisphere(rng, w));
  const Matrix& u = c.span.rays;
  auto pick = [&] { return u[static_cast<std::size_t>(rng.randint(0, static_cast<long>(m) - 1))]; };
  if (kind == 0) {
    c.kind = "inside";
    c.point = Vector(n, Integer(0));
    for (int t = 0; t < 3; ++t) c.point = add(c.point, pick(), rng.randint(1, 5));
  } else if (kind == 1) {
    c.kind = "near";
    c.point = add(pick(), pick());
    for (auto& x : c.point) x = 5 * x + rng.randint(-2, 2);
  } else {
    c.kind = "outside";
    c.point = hemisphere(rng, w);
    for (auto& x : c.point) x = -x;
  }
  return c;
}

DecisionCase subset_face_face_case(PyRandom& rng, std::size_t n, std::size_t m, int kind) {
  DecisionCase c;
  c.face = FaceForm{n, {}, {}};
  c.face_b = FaceForm{n, {}, {}};
  const Vector w = uniform(rng, n, 3);
  const Simplicial k = simplicial(rng, w);
  Matrix& b = c.face_b.inequalities;
  b = k.facets;
  while (b.size() < m) b.push_back(combination(rng, k.facets));
  Matrix& a = c.face.inequalities;
  if (kind == 0) {
    c.kind = "cut";
    a = k.facets;
    while (a.size() < m) a.push_back(uniform(rng, n));
  } else if (kind == 1) {
    c.kind = "loosened";
    a = k.facets;
    a.back() = add(a.back(), a.front());
    const Matrix own = a;
    while (a.size() < m) a.push_back(combination(rng, own));
  } else {
    c.kind = "noisy";
    for (const auto& f : k.facets) a.push_back(noisy(rng, f));
    while (a.size() < m) a.push_back(noisy(rng, combination(rng, k.facets)));
  }
  shuffle(rng, a);
  shuffle(rng, b);
  return c;
}

DecisionCase subset_face_span_case(PyRandom& rng, std::size_t n, std::size_t m, int kind) {
  DecisionCase c;
  c.face = FaceForm{n, {}, {}};
  c.span = SpanForm{n, {}, {}};
  const Vector w = uniform(rng, n, 3);
  const Simplicial k = simplicial(rng, w);
  Matrix& a = c.face.inequalities;
  Matrix& b = c.span.rays;
  if (kind == 0) {
    c.kind = "yes";
    a = k.facets;
    while (a.size() < m) a.push_back(uniform(rng, n));
    b = k.rays;
    while (b.size() < m) b.push_back(hemisphere(rng, w));
  } else if (kind == 1) {
    c.kind = "no";
    a = k.facets;
    while (a.size() < m) a.push_back(combination(rng, k.facets));
    b = k.rays;
    b.front() = add(b.front(), b[1]);
    const Matrix own = b;
    while (b.size() < m) b.push_back(combination(rng, own));
  } else {
    c.kind = "noisy";
    for (const auto& f : k.facets) a.push_back(noisy(rng, f));
    while (a.size() < m) a.push_back(noisy(rng, combination(rng, k.facets)));
    for (const auto& v : k.rays) b.push_back(noisy(rng, v));
    while (b.size() < m) b.push_back(noisy(rng, combination(rng, k.rays)));
  }
  shuffle(rng, a);
  shuffle(rng, b);
  return c;
}

}  // namespace

std::vector<DecisionSet> decision_sets(bool quick) {
  const std::vector<std::size_t> sizes =
      quick ? std::vector<std::size_t>{4, 16, 50}
            : std::vector<std::size_t>{4, 6, 8, 12, 16, 24, 32, 50};
  const int cases = quick ? 3 : 6;
  std::vector<DecisionSet> out;
  const Question questions[] = {Question::nonzero, Question::element, Question::subset_face_face,
                                Question::subset_face_span};
  for (Question q : questions)
    for (std::size_t n : {3, 6})
      for (std::size_t m : sizes) {
        const bool subset = q == Question::subset_face_face || q == Question::subset_face_span;
        if (subset && m < n) continue;
        DecisionSet s{q, n, m, {}};
        for (int i = 0; i < cases; ++i) {
          // one stream per case: adding sizes or cases does not change the others
          PyRandom rng(static_cast<std::uint32_t>(1000003 * static_cast<int>(q) + 10007 * n +
                                                  101 * m + static_cast<std::size_t>(i)));
          switch (q) {
            case Question::nonzero:
              s.cases.push_back(nonzero_case(rng, n, m, i % 3));
              break;
            case Question::element:
              s.cases.push_back(element_case(rng, n, m, i % 3));
              break;
            case Question::subset_face_face:
              s.cases.push_back(subset_face_face_case(rng, n, m, i % 3));
              break;
            case Question::subset_face_span:
              s.cases.push_back(subset_face_span_case(rng, n, m, i % 3));
              break;
          }
        }
        out.push_back(std::move(s));
      }
  return out;
}

}  // namespace polycone::bench
