// The compiled half of polycone/polytope.py: polyhedra {x | A x <= b, Aeq x = beq} and
// conv(V) + cone(R) + lin(L), held homogenized as cones of R^(n+1) (cone/conversion.hpp):
//   H: a . x <= b      ->  face vector w = (a, -b), with t >= 0 added for the conversion,
//   V: point p, ray r  ->  span vectors (p, 1) and (r, 0), lines (l, 0),
// each row scaled to a primitive integer vector. A generator (v, t) of the homogenized cone
// with t > 0 is the point v / t, one with t = 0 a ray; a face vector (a, c) is a . x <= -c.
//
// Floats as their users mean them (the `tolerance=` of polytope.py): within one scope (a
// whole array of points, one row of [A | b], one vector) the floats that lie within
// tolerance * (the scope's largest magnitude) of one another, chained, are one value, the
// shortest decimal of the group's middle member (so 0.1 is 1/10, 1.0 is 1 and a float's
// rounding noise is gone); the computation is then exact, and the points (and ray
// directions) of its answer that lie within tolerance of one another are reported once.
// With `rationalize=` the floats are read as it says (convert.hpp) and nothing is merged;
// ints, Fractions, Decimals and strings are always exact.
#include <pybind11/stl.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "convert.hpp"
#include "polycone/cone/conversion.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/lp/simplex.hpp"
#include "polycone/lp/verified.hpp"

namespace polycone::python {

namespace {

using RVector = std::vector<Rational>;
using RMatrix = std::vector<RVector>;

// ---- reading ----

struct FloatReading {
  bool explicit_policy = false;  ///< rationalize= given: floats as `policy` says
  NumberPolicy policy;
  double tolerance = 0;  ///< relative; 0: floats exact
  bool saw_float = false;
};

FloatReading reading_of(py::handle tolerance, py::handle rationalize) {
  FloatReading r;
  if (!rationalize.is_none()) {
    r.explicit_policy = true;
    if (!(PyUnicode_Check(rationalize.ptr()) && rationalize.cast<std::string>() == "exact"))
      r.policy = NumberPolicy::from(rationalize);
    return r;
  }
  r.tolerance = tolerance_of(tolerance);
  return r;
}

// One entry: exact, or a float waiting for its group (tolerance mode).
using Cell = FloatCell;
using Cells = std::vector<std::vector<Cell>>;

bool is_binary_float(py::handle o) {
  if (PyFloat_Check(o.ptr())) return true;  // numpy.float64 too
  const char* name = Py_TYPE(o.ptr())->tp_name;
  return std::strcmp(name, "numpy.float32") == 0 || std::strcmp(name, "numpy.float16") == 0 ||
         std::strcmp(name, "numpy.longdouble") == 0 || std::strcmp(name, "numpy.float128") == 0;
}

const NumberPolicy kExact{};  // floats as their binary values

Cell read_cell(py::handle o, FloatReading& r, const Where& where) {
  Cell c;
  if (PyLong_CheckExact(o.ptr())) {  // the common case, without to_rational's dispatch
    int overflow = 0;
    const long long v = PyLong_AsLongLongAndOverflow(o.ptr(), &overflow);
    if (overflow == 0) {
      mpq_set_si(c.value.get_mpq_t(), static_cast<long>(v), 1);
      return c;
    }
  }
  if (is_binary_float(o)) {
    r.saw_float = true;
    if (r.explicit_policy) {
      c.value = to_rational(o, r.policy, where);
    } else if (r.tolerance == 0) {
      c.value = to_rational(o, kExact, where);
    } else {
      c.value = to_rational(o, kExact, where);  // checks finiteness, names the place
      c.x = py::cast<double>(o);
      c.pending = true;
    }
    return c;
  }
  if (PyList_Check(o.ptr()) || PyTuple_Check(o.ptr()) || is_numpy_array(o))
    throw InputError(where.str() + ": expected a number, got a sequence");
  c.value = to_rational(o, kExact, where);
  return c;
}

// numpy arrays become nested lists (their ints stay ints, their floats floats).
py::object listed(py::handle obj) {
  if (is_numpy_array(obj)) return obj.attr("tolist")();
  return py::reinterpret_borrow<py::object>(obj);
}

std::vector<py::object> items_of(py::handle obj, const Where& where, const char* expected) {
  std::vector<py::object> out;
  if (obj.is_none()) return out;
  if (PyUnicode_Check(obj.ptr()) || PyBytes_Check(obj.ptr()) || PyDict_Check(obj.ptr()) ||
      PyAnySet_Check(obj.ptr()) || !PyObject_HasAttrString(obj.ptr(), "__iter__"))
    throw InputError(where.str() + ": expected " + expected + ", got " +
                     py::repr(obj).cast<std::string>().substr(0, 40));
  for (auto item : obj) out.push_back(py::reinterpret_borrow<py::object>(item));
  return out;
}

std::vector<Cell> read_vector_cells(py::handle obj, FloatReading& r, const Where& where,
                                    std::optional<std::size_t> length) {
  const py::object l = listed(obj);
  std::vector<Cell> out;
  if (!PyList_Check(l.ptr()) && !PyTuple_Check(l.ptr()) && is_binary_float(l) == false &&
      PyObject_HasAttrString(l.ptr(), "__iter__") == 0)
    throw InputError(where.str() + ": expected a vector of numbers");
  const std::vector<py::object> items = items_of(l, where, "a vector of numbers");
  for (std::size_t k = 0; k < items.size(); ++k) out.push_back(read_cell(items[k], r, where.at(k)));
  if (length && out.size() != *length)
    throw InputError(where.str() + ": expected " + std::to_string(*length) + " numbers, got " +
                     std::to_string(out.size()));
  return out;
}

Cells read_matrix_cells(py::handle obj, FloatReading& r, const Where& where,
                        std::optional<std::size_t>& cols) {
  Cells out;
  if (obj.is_none()) return out;
  const py::object l = listed(obj);
  const std::vector<py::object> rows = items_of(l, where, "a list of vectors (a 2-D array)");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Where w = where.at(i);
    const py::object row = listed(rows[i]);
    if (!PyList_Check(row.ptr()) && !PyTuple_Check(row.ptr()))
      throw InputError(w.str() + ": expected a vector of numbers, got " +
                       py::repr(row).cast<std::string>().substr(0, 40));
    out.push_back(read_vector_cells(row, r, w, cols));
    if (!cols) cols = out.back().size();
  }
  return out;
}

void settle_all(Cells& m, double tolerance) {
  std::vector<Cell*> scope;
  for (auto& row : m)
    for (auto& c : row) scope.push_back(&c);
  settle_floats(scope, tolerance);
}

RVector values(const std::vector<Cell>& cells) {
  RVector out;
  out.reserve(cells.size());
  for (const auto& c : cells) out.push_back(c.value);
  return out;
}

std::optional<std::size_t> dim_of(py::handle dim) {
  if (dim.is_none()) return std::nullopt;
  const Integer d = to_integer(dim, Where{"dim"});
  if (d < 0 || d > 1000000)
    throw InputError("dim: expected a dimension from 0 to 1000000, got " + d.get_str());
  return d.get_ui();
}

// A x <= b (and Aeq x = beq) as homogenized integer face vectors (a, -b).
struct HRep {
  std::size_t n = 0;
  Matrix rows, equalities;
};
// Points (p d, d), d > 0, and rays (r, 0); lines (l, 0).
struct VRep {
  std::size_t n = 0;
  Matrix generators, lines;
};

Matrix homogenized_rows(Cells& a, std::vector<Cell>& b, const FloatReading& r, const char* an,
                        const char* bn) {
  if (a.size() != b.size())
    throw InputError(std::string(bn) + ": expected " + std::to_string(a.size()) +
                     " numbers (one per row of " + an + "), got " + std::to_string(b.size()));
  Matrix out;
  out.reserve(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (r.tolerance > 0 && !r.explicit_policy) {
      std::vector<Cell*> scope;
      for (auto& c : a[i]) scope.push_back(&c);
      scope.push_back(&b[i]);
      settle_floats(scope, r.tolerance);
    }
    RVector w = values(a[i]);
    w.push_back(-b[i].value);
    out.push_back(primitive_integer_vector(w));
  }
  return out;
}

HRep read_h(py::handle A, py::handle b, py::handle Aeq, py::handle beq, py::handle dim,
            FloatReading& r) {
  std::optional<std::size_t> n = dim_of(dim);
  Cells a = read_matrix_cells(A, r, Where{"A"}, n);
  Cells e = read_matrix_cells(Aeq, r, Where{"Aeq"}, n);
  if (!n) throw InputError("A: no rows, so the dimension is unknown: give dim=");
  std::vector<Cell> bc =
      read_vector_cells(b.is_none() ? py::object(py::list()) : b, r, Where{"b"}, std::nullopt);
  std::vector<Cell> ec = read_vector_cells(beq.is_none() ? py::object(py::list()) : beq, r,
                                           Where{"beq"}, std::nullopt);
  HRep h;
  h.n = *n;
  h.rows = homogenized_rows(a, bc, r, "A", "b");
  h.equalities = homogenized_rows(e, ec, r, "Aeq", "beq");
  return h;
}

Vector homogenized_point(const RVector& p) {
  RVector w = p;
  w.push_back(1);
  return primitive_integer_vector(w);
}

VRep read_v(py::handle V, py::handle rays, py::handle lines, py::handle dim, FloatReading& r) {
  std::optional<std::size_t> n = dim_of(dim);
  Cells p = read_matrix_cells(V, r, Where{"V"}, n);
  Cells ra = read_matrix_cells(rays, r, Where{"rays"}, n);
  Cells li = read_matrix_cells(lines, r, Where{"lines"}, n);
  if (!n) throw InputError("V: no points, so the dimension is unknown: give dim=");
  if (r.tolerance > 0 && !r.explicit_policy) {
    settle_all(p, r.tolerance);
    settle_all(ra, r.tolerance);
    settle_all(li, r.tolerance);
  }
  VRep v;
  v.n = *n;
  for (const auto& row : p) v.generators.push_back(homogenized_point(values(row)));
  for (const auto& row : ra) {
    RVector w = values(row);
    w.push_back(0);
    v.generators.push_back(primitive_integer_vector(w));
  }
  for (const auto& row : li) {
    RVector w = values(row);
    w.push_back(0);
    v.lines.push_back(primitive_integer_vector(w));
  }
  return v;
}

RVector read_vector(py::handle obj, FloatReading& r, const char* name,
                    std::optional<std::size_t> length) {
  std::vector<Cell> c = read_vector_cells(obj, r, Where{name}, length);
  if (r.tolerance > 0 && !r.explicit_policy) {
    std::vector<Cell*> scope;
    for (auto& x : c) scope.push_back(&x);
    settle_floats(scope, r.tolerance);
  }
  return values(c);
}

// Python rows of ints <-> Matrix, for the homogenized forms that polytope.py keeps.
Matrix int_rows(py::handle obj, std::size_t cols, const char* name) {
  Matrix out;
  for (auto row : obj) {
    Vector v;
    for (auto x : row) v.push_back(to_integer(x, Where{name}));
    if (v.size() != cols) throw InputError(std::string(name) + ": a row of the wrong length");
    out.push_back(std::move(v));
  }
  return out;
}

py::list py_rows(const Matrix& m) {
  py::list out;
  for (const auto& v : m) out.append(to_python(v));
  return out;
}

// ---- output ----

// The double nearest to x (ties to even); mpq_get_d truncates.
double nearest(const Rational& x) {
  const double toward_zero = x.get_d();
  if (!std::isfinite(toward_zero)) return toward_zero;
  const double away = std::nextafter(toward_zero, sgn(x) >= 0 ? HUGE_VAL : -HUGE_VAL);
  if (!std::isfinite(away)) return toward_zero;
  const Rational e_toward = abs(x - Rational(toward_zero));
  const Rational e_away = abs(Rational(away) - x);
  if (e_away < e_toward) return away;
  if (e_away == e_toward && (std::bit_cast<std::uint64_t>(toward_zero) & 1) != 0) return away;
  return toward_zero;
}

// The double nearest to x: one correctly rounded division when the numerator and the
// denominator are doubles exactly, else nearest().
double to_double(const Rational& x) {
  if (mpz_sizeinbase(x.get_num_mpz_t(), 2) <= 53 && mpz_sizeinbase(x.get_den_mpz_t(), 2) <= 53)
    return x.get_num().get_d() / x.get_den().get_d();
  return nearest(x);
}

// The Fractions of one call's output, shared when equal (a Fraction is immutable): a cube's
// 384 coordinates are two objects.
struct FractionCache {
  std::map<std::pair<long, long>, py::object> small;
};

// An exact number as the whole module gives one: an int when integral, else a Fraction.
py::object number_out(const Rational& x, bool as_float, FractionCache* cache = nullptr) {
  if (as_float) return py::float_(to_double(x));
  if (cache == nullptr || !x.get_num().fits_slong_p() || !x.get_den().fits_slong_p())
    return to_python_number(x);
  const std::pair<long, long> key(x.get_num().get_si(), x.get_den().get_si());
  const auto it = cache->small.find(key);
  if (it != cache->small.end()) return it->second;
  py::object f = to_python_number(x);
  cache->small.emplace(key, f);
  return f;
}

py::list vector_out(const RVector& v, bool as_float, FractionCache* cache = nullptr) {
  py::list out(v.size());
  for (std::size_t k = 0; k < v.size(); ++k)
    PyList_SET_ITEM(out.ptr(), static_cast<Py_ssize_t>(k),
                    number_out(v[k], as_float, cache).release().ptr());
  return out;
}

// ---- conversions ----

ConversionOptions options_of(std::size_t max_rays) {
  if (max_rays == 0) throw InputError("max_rays: expected a positive number of rays, got 0");
  ConversionOptions o;
  o.max_rays = max_rays;
  return o;
}

RVector point_of(const Vector& g, std::size_t n) {
  RVector p(n);
  for (std::size_t k = 0; k < n; ++k) {
    p[k] = Rational(g[k], g[n]);
    p[k].canonicalize();
  }
  return p;
}

// Indices of `vectors` (doubles) kept when those within `within` (max-norm) of one another,
// chained, are one: the first of each group in the given order.
std::vector<std::size_t> merged(const std::vector<std::vector<double>>& vectors, double within) {
  const std::size_t m = vectors.size();
  std::vector<std::size_t> parent(m);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  auto find = [&parent](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), std::size_t{0});
  auto first = [&vectors](std::size_t i) { return vectors[i].empty() ? 0.0 : vectors[i][0]; };
  std::sort(order.begin(), order.end(),
            [&first](std::size_t i, std::size_t j) { return first(i) < first(j); });
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m && first(order[b]) - first(order[a]) <= within; ++b) {
      const auto& u = vectors[order[a]];
      const auto& v = vectors[order[b]];
      double d = 0;
      for (std::size_t k = 0; k < u.size(); ++k) d = std::max(d, std::fabs(u[k] - v[k]));
      if (d <= within) {
        const std::size_t x = find(order[a]), y = find(order[b]);
        if (x != y) parent[std::max(x, y)] = std::min(x, y);
      }
    }
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < m; ++i)
    if (find(i) == i) kept.push_back(i);
  return kept;
}

// The points and the ray directions of a span form merged within tolerance (relative to the
// largest coordinate of the points; the rays scaled to max-abs 1).
Matrix merge_generators(const Matrix& g, std::size_t n, double tolerance) {
  std::vector<std::size_t> points, rays;
  for (std::size_t i = 0; i < g.size(); ++i) (sgn(g[i][n]) > 0 ? points : rays).push_back(i);
  std::vector<std::vector<double>> p, r;
  double scale = 0;
  for (std::size_t i : points) {
    std::vector<double> x(n);
    for (std::size_t k = 0; k < n; ++k) {
      x[k] = Rational(g[i][k], g[i][n]).get_d();
      scale = std::max(scale, std::fabs(x[k]));
    }
    p.push_back(std::move(x));
  }
  for (std::size_t i : rays) {
    double big = 0;
    std::vector<double> x(n);
    for (std::size_t k = 0; k < n; ++k) big = std::max(big, std::fabs(x[k] = g[i][k].get_d()));
    if (big > 0)
      for (auto& y : x) y /= big;
    r.push_back(std::move(x));
  }
  Matrix out;
  for (std::size_t k : merged(p, tolerance * (scale > 0 ? scale : 1))) out.push_back(g[points[k]]);
  for (std::size_t k : merged(r, tolerance)) out.push_back(g[rays[k]]);
  return out;
}

VRep h_to_v(const HRep& h, std::size_t max_rays, double merge_tolerance) {
  FaceForm f;
  f.dim = h.n + 1;
  f.inequalities = h.rows;
  Vector t(h.n + 1, Integer(0));
  t[h.n] = -1;
  f.inequalities.push_back(t);  // t >= 0
  f.equalities = h.equalities;
  validate(f);
  const SpanForm s = to_span_form(f, options_of(max_rays));
  VRep v;
  v.n = h.n;
  bool nonempty = false;
  for (const auto& g : s.rays) nonempty = nonempty || sgn(g[h.n]) > 0;
  if (!nonempty) return v;  // the empty set: no point, so no generator at all
  v.generators = s.rays;
  v.lines = s.lines;
  if (merge_tolerance > 0) v.generators = merge_generators(v.generators, h.n, merge_tolerance);
  return v;
}

Integer dot(const Vector& a, const Vector& b) {
  Integer s = 0;
  for (std::size_t k = 0; k < a.size(); ++k) s += a[k] * b[k];
  return s;
}

HRep v_to_h(const VRep& v, std::size_t max_rays) {
  HRep h;
  h.n = v.n;
  std::vector<const Vector*> points;
  for (const auto& g : v.generators)
    if (sgn(g[v.n]) > 0) points.push_back(&g);
  if (points.empty()) {  // the empty set: 0 . x <= -1
    Vector w(v.n + 1, Integer(0));
    w[v.n] = 1;
    h.rows.push_back(w);
    return h;
  }
  SpanForm s;
  s.dim = v.n + 1;
  s.rays = v.generators;
  s.lines = v.lines;
  validate(s);
  const FaceForm f = to_face_form(s, options_of(max_rays));
  for (const auto& w : f.inequalities) {
    // t >= 0, when it is a facet (modulo the equalities): the one facet without a point
    bool trivial = true;
    for (const Vector* p : points) trivial = trivial && sgn(dot(w, *p)) < 0;
    if (!trivial) h.rows.push_back(w);
  }
  h.equalities = f.equalities;
  return h;
}

// ---- LP ----

struct LpOut {
  lp::Status status = lp::Status::infeasible;
  RVector x, y, ray;
  Rational value;
};

LpOut solve_lp(std::size_t n, const RMatrix& A, const RVector& b, const RMatrix& Aeq,
               const RVector& beq, const RVector& c) {
  lp::Problem p;
  p.num_vars = n;
  p.A = A;
  p.b = b;
  p.equality.assign(A.size(), false);
  for (std::size_t i = 0; i < Aeq.size(); ++i) {
    p.A.push_back(Aeq[i]);
    p.b.push_back(beq[i]);
    p.equality.push_back(true);
  }
  p.c = c;
  const lp::Solution s = without_gil([&] { return lp::solve_verified(p); });
  if (!lp::verify(p, s)) throw std::logic_error("the LP's certificate failed its exact check");
  LpOut o;
  o.status = s.status;
  o.x = s.x;
  o.y = s.y;
  o.ray = s.ray;
  o.value = s.value;
  return o;
}

void split_rows(const HRep& h, RMatrix& A, RVector& b, RMatrix& Aeq, RVector& beq) {
  for (const auto* m : {&h.rows, &h.equalities}) {
    for (const auto& w : *m) {
      RVector a(h.n);
      for (std::size_t k = 0; k < h.n; ++k) a[k] = w[k];
      (m == &h.rows ? A : Aeq).push_back(std::move(a));
      (m == &h.rows ? b : beq).push_back(Rational(-w[h.n]));
    }
  }
}

const char* status_name(lp::Status s) {
  switch (s) {
    case lp::Status::optimal:
      return "optimal";
    case lp::Status::infeasible:
      return "infeasible";
    case lp::Status::unbounded:
      return "unbounded";
  }
  return "infeasible";
}

// An upper bound on the norm dual to `norm` of the integer vector a: the 2-norm rounded up
// to a multiple of 2^-32 (exact when it is one), the 1-norm, or the max-norm.
Rational dual_norm_bound(const Vector& a, std::size_t n, int norm) {
  Integer s = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Integer x = abs(a[k]);
    if (norm == 2)
      s += x * x;
    else if (norm == 0)  // the inf-norm ball: the 1-norm
      s += x;
    else if (x > s)  // the 1-norm ball: the max-norm
      s = x;
  }
  if (norm != 2) return Rational(s);
  Integer scaled = s << 64;
  Integer root;
  mpz_sqrt(root.get_mpz_t(), scaled.get_mpz_t());
  if (root * root != scaled) root += 1;
  Rational out(root, Integer(1) << 32);
  out.canonicalize();
  return out;
}

// (points sorted, rays, lines) of homogenized generators.
py::tuple points_out(std::size_t n, const Matrix& g, const Matrix& l, bool as_float) {
  py::list points, rays, ls;
  FractionCache cache;
  std::vector<RVector> pts;
  for (const auto& v : g) {
    if (sgn(v[n]) > 0) {
      pts.push_back(point_of(v, n));
    } else {
      rays.append(vector_out(RVector(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n)),
                             as_float, &cache));
    }
  }
  std::sort(pts.begin(), pts.end());
  for (const auto& p : pts) points.append(vector_out(p, as_float, &cache));
  for (const auto& v : l)
    ls.append(vector_out(RVector(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n)), as_float,
                         &cache));
  return py::make_tuple(points, rays, ls);
}

// (A, b, Aeq, beq) of homogenized face rows; float rows scaled to max |A[i, j]| = 1.
py::tuple rows_out(std::size_t n, const Matrix& rows, const Matrix& equalities, bool as_float) {
  py::list out;
  FractionCache cache;
  for (const Matrix* m : {&rows, &equalities}) {
    py::list a, b;
    for (const auto& w : *m) {
      Integer big = 0;
      for (std::size_t k = 0; k < n; ++k) big = std::max(big, Integer(abs(w[k])));
      if (!as_float || big == 0) big = 1;
      RVector av(n);
      for (std::size_t k = 0; k < n; ++k) av[k] = Rational(w[k], big), av[k].canonicalize();
      Rational bv(-w[n], big);
      bv.canonicalize();
      a.append(vector_out(av, as_float, &cache));
      b.append(number_out(bv, as_float, &cache));
    }
    out.append(a);
    out.append(b);
  }
  return py::tuple(out);
}

bool as_float_of(py::handle exact, bool saw_float) {
  if (exact.is_none()) return saw_float;
  if (!PyBool_Check(exact.ptr()))
    throw InputError("exact: expected None, True or False, got " +
                     py::repr(exact).cast<std::string>());
  return !exact.cast<bool>();
}

}  // namespace

void bind_polytopes(py::module_& m) {
  const std::size_t default_max_rays = ConversionOptions{}.max_rays;

  // The functions' whole path in one call (polycone.vertices, generators, halfspaces).
  m.def(
      "_poly_vertices",
      [](py::handle A, py::handle b, py::handle Aeq, py::handle beq, py::handle dim,
         py::handle tolerance, py::handle rationalize, py::handle exact, std::size_t max_rays) {
        FloatReading r = reading_of(tolerance, rationalize);
        const HRep h = read_h(A, b, Aeq, beq, dim, r);
        const bool as_float = as_float_of(exact, r.saw_float);
        const double merge = r.saw_float && !r.explicit_policy ? r.tolerance : 0.0;
        const VRep v = without_gil([&] { return h_to_v(h, max_rays, merge); });
        return py::make_tuple(h.n, points_out(h.n, v.generators, v.lines, as_float), as_float);
      },
      py::arg("A"), py::arg("b"), py::arg("Aeq"), py::arg("beq"), py::arg("dim"),
      py::arg("tolerance"), py::arg("rationalize"), py::arg("exact"),
      py::arg("max_rays") = default_max_rays,
      "Internal: (n, (points, rays, lines), as_float) of A x <= b, Aeq x = beq.");
  m.def(
      "_poly_halfspaces",
      [](py::handle V, py::handle rays, py::handle lines, py::handle dim, py::handle tolerance,
         py::handle rationalize, py::handle exact, std::size_t max_rays) {
        FloatReading r = reading_of(tolerance, rationalize);
        const VRep v = read_v(V, rays, lines, dim, r);
        const bool as_float = as_float_of(exact, r.saw_float);
        const HRep h = without_gil([&] { return v_to_h(v, max_rays); });
        return py::make_tuple(h.n, rows_out(h.n, h.rows, h.equalities, as_float), as_float);
      },
      py::arg("V"), py::arg("rays"), py::arg("lines"), py::arg("dim"), py::arg("tolerance"),
      py::arg("rationalize"), py::arg("exact"), py::arg("max_rays") = default_max_rays,
      "Internal: (n, (A, b, Aeq, beq), as_float) of conv(V) + cone(rays) + lin(lines).");
  m.def(
      "_poly_read_h",
      [](py::handle A, py::handle b, py::handle Aeq, py::handle beq, py::handle dim,
         py::handle tolerance, py::handle rationalize) {
        FloatReading r = reading_of(tolerance, rationalize);
        const HRep h = read_h(A, b, Aeq, beq, dim, r);
        return py::make_tuple(h.n, py_rows(h.rows), py_rows(h.equalities), r.saw_float);
      },
      py::arg("A"), py::arg("b"), py::arg("Aeq"), py::arg("beq"), py::arg("dim"),
      py::arg("tolerance"), py::arg("rationalize"),
      "Internal: (n, rows (a, -b), equality rows, saw a float) of A x <= b, Aeq x = beq.");
  m.def(
      "_poly_read_v",
      [](py::handle V, py::handle rays, py::handle lines, py::handle dim, py::handle tolerance,
         py::handle rationalize) {
        FloatReading r = reading_of(tolerance, rationalize);
        const VRep v = read_v(V, rays, lines, dim, r);
        return py::make_tuple(v.n, py_rows(v.generators), py_rows(v.lines), r.saw_float);
      },
      py::arg("V"), py::arg("rays"), py::arg("lines"), py::arg("dim"), py::arg("tolerance"),
      py::arg("rationalize"),
      "Internal: (n, generators (p d, d) and (r, 0), lines (l, 0), saw a float).");
  m.def(
      "_poly_h_to_v",
      [](std::size_t n, py::handle rows, py::handle equalities, std::size_t max_rays,
         double merge_tolerance) {
        HRep h;
        h.n = n;
        h.rows = int_rows(rows, n + 1, "rows");
        h.equalities = int_rows(equalities, n + 1, "equalities");
        const VRep v = without_gil([&] { return h_to_v(h, max_rays, merge_tolerance); });
        return py::make_tuple(py_rows(v.generators), py_rows(v.lines));
      },
      py::arg("n"), py::arg("rows"), py::arg("equalities"), py::arg("max_rays") = default_max_rays,
      py::arg("merge_tolerance") = 0.0, "Internal: the generators of a homogenized H form.");
  m.def(
      "_poly_v_to_h",
      [](std::size_t n, py::handle generators, py::handle lines, std::size_t max_rays) {
        VRep v;
        v.n = n;
        v.generators = int_rows(generators, n + 1, "generators");
        v.lines = int_rows(lines, n + 1, "lines");
        const HRep h = without_gil([&] { return v_to_h(v, max_rays); });
        return py::make_tuple(py_rows(h.rows), py_rows(h.equalities));
      },
      py::arg("n"), py::arg("generators"), py::arg("lines"), py::arg("max_rays") = default_max_rays,
      "Internal: the facets and equalities of a homogenized V form.");
  m.def(
      "_poly_points",
      [](std::size_t n, py::handle generators, py::handle lines, bool as_float) {
        return points_out(n, int_rows(generators, n + 1, "generators"),
                          int_rows(lines, n + 1, "lines"), as_float);
      },
      py::arg("n"), py::arg("generators"), py::arg("lines"), py::arg("as_float"),
      "Internal: (points, rays, lines) of homogenized generators, points sorted.");
  m.def(
      "_poly_rows",
      [](std::size_t n, py::handle rows, py::handle equalities, bool as_float) {
        return rows_out(n, int_rows(rows, n + 1, "rows"), int_rows(equalities, n + 1, "rows"),
                        as_float);
      },
      py::arg("n"), py::arg("rows"), py::arg("equalities"), py::arg("as_float"),
      "Internal: (A, b, Aeq, beq) of homogenized face rows.");
  m.def(
      "_poly_contains",
      [](std::size_t n, py::handle rows, py::handle equalities, py::handle x, py::handle tolerance,
         py::handle rationalize, bool tolerant_set) {
        FloatReading r = reading_of(tolerance, rationalize);
        const RVector p = read_vector(x, r, "x", n);
        const bool tolerant = (tolerant_set || r.saw_float) && !r.explicit_policy;
        const Rational tol =
            tolerant && r.tolerance > 0 ? rational_from_double(r.tolerance) : Rational(0);
        Rational px = 0;
        for (const auto& v : p) px = std::max(px, Rational(abs(v)));
        for (py::handle h : {rows, equalities}) {
          const bool eq = h.ptr() == equalities.ptr();
          for (const auto& w : int_rows(h, n + 1, "rows")) {
            Rational s = w[n], a1 = 0;
            for (std::size_t k = 0; k < n; ++k) s += w[k] * p[k], a1 += abs(w[k]);
            const Rational slack = tol * (a1 * px + abs(w[n]));
            if (eq ? abs(s) > slack : s > slack) return false;
          }
        }
        return true;
      },
      py::arg("n"), py::arg("rows"), py::arg("equalities"), py::arg("x"), py::arg("tolerance"),
      py::arg("rationalize"), py::arg("tolerant_set"),
      "Internal: is x in the set (within the tolerance, for floats)?");
  m.def(
      "_poly_image",
      [](std::size_t n, py::handle generators, py::handle lines, py::handle E, py::handle f,
         py::handle tolerance, py::handle rationalize) {
        FloatReading r = reading_of(tolerance, rationalize);
        std::optional<std::size_t> cols = n;
        Cells e = read_matrix_cells(E, r, Where{"E"}, cols);
        if (r.tolerance > 0 && !r.explicit_policy) settle_all(e, r.tolerance);
        const std::size_t m_out = e.size();
        RVector fv = f.is_none() ? RVector(m_out, Rational(0)) : read_vector(f, r, "f", m_out);
        const Matrix g = int_rows(generators, n + 1, "generators");
        const Matrix l = int_rows(lines, n + 1, "lines");
        auto image = [&](const Vector& v) {
          RVector w(m_out + 1);
          for (std::size_t i = 0; i < m_out; ++i) {
            Rational s = fv[i] * v[n];
            for (std::size_t k = 0; k < n; ++k) s += e[i][k].value * v[k];
            w[i] = s;
          }
          w[m_out] = v[n];
          return primitive_integer_vector(w);
        };
        Matrix go, lo;
        for (const auto& v : g) go.push_back(image(v));
        for (const auto& v : l) lo.push_back(image(v));
        return py::make_tuple(m_out, py_rows(go), py_rows(lo), r.saw_float);
      },
      py::arg("n"), py::arg("generators"), py::arg("lines"), py::arg("E"), py::arg("f"),
      py::arg("tolerance"), py::arg("rationalize"),
      "Internal: the generators of {E x + f | x in the set}.");
  m.def(
      "_poly_linprog",
      [](py::handle c, py::handle A, py::handle b, py::handle Aeq, py::handle beq, py::handle lower,
         py::handle upper, bool maximize, py::handle tolerance, py::handle rationalize,
         py::handle as_float_arg) {
        FloatReading r = reading_of(tolerance, rationalize);
        const RVector cv = read_vector(c, r, "c", std::nullopt);
        const std::size_t n = cv.size();
        std::optional<std::size_t> cols = n;
        Cells ac = read_matrix_cells(A, r, Where{"A_ub"}, cols);
        Cells ec = read_matrix_cells(Aeq, r, Where{"A_eq"}, cols);
        std::vector<Cell> bc = read_vector_cells(b.is_none() ? py::object(py::list()) : b, r,
                                                 Where{"b_ub"}, ac.size());
        std::vector<Cell> fc = read_vector_cells(beq.is_none() ? py::object(py::list()) : beq, r,
                                                 Where{"b_eq"}, ec.size());
        const bool snap = r.tolerance > 0 && !r.explicit_policy;
        auto rows_of = [&](Cells& rows, std::vector<Cell>& rhs, RMatrix& out, RVector& out_b) {
          for (std::size_t i = 0; i < rows.size(); ++i) {
            if (snap) {
              std::vector<Cell*> scope;
              for (auto& x : rows[i]) scope.push_back(&x);
              scope.push_back(&rhs[i]);
              settle_floats(scope, r.tolerance);
            }
            out.push_back(values(rows[i]));
            out_b.push_back(rhs[i].value);
          }
        };
        RMatrix Am, Em;
        RVector bv, ev;
        rows_of(ac, bc, Am, bv);
        rows_of(ec, fc, Em, ev);
        // bounds: lower[j] <= x_j <= upper[j], None for none
        std::vector<std::size_t> lower_rows, upper_rows;
        const std::size_t m_ub = Am.size();
        auto bound_rows = [&](py::handle bounds, bool is_lower, std::vector<std::size_t>& idx) {
          const std::vector<py::object> items = items_of(
              listed(bounds), Where{is_lower ? "bounds (lower)" : "bounds (upper)"}, "a list");
          if (items.size() != n) throw InputError("bounds: expected one bound per variable");
          for (std::size_t j = 0; j < n; ++j) {
            if (items[j].is_none()) continue;
            if (is_binary_float(items[j]) && std::isinf(items[j].cast<double>())) continue;
            const RVector one = read_vector(py::make_tuple(items[j]), r, "bounds", 1);
            RVector a(n, Rational(0));
            a[j] = is_lower ? -1 : 1;
            Am.push_back(a);
            bv.push_back(is_lower ? Rational(-one[0]) : one[0]);
            idx.push_back(j);
          }
        };
        bound_rows(lower, true, lower_rows);
        bound_rows(upper, false, upper_rows);
        RVector obj = cv;
        if (!maximize)
          for (auto& x : obj) x = -x;
        const LpOut o = solve_lp(n, Am, bv, Em, ev, obj);
        const bool as_float = as_float_arg.is_none() ? r.saw_float : as_float_arg.cast<bool>();
        // multipliers: of the rows of A_ub, A_eq, and of the bounds (sign as scipy's marginals:
        // d fun / d b, for the minimization; for maximize, d fun / d b of the maximum)
        RVector y_ub, y_eq, y_lo(n, Rational(0)), y_hi(n, Rational(0));
        if (o.status != lp::Status::unbounded && !o.y.empty()) {
          const Rational sign = maximize || o.status != lp::Status::optimal ? 1 : -1;
          for (std::size_t i = 0; i < m_ub; ++i) y_ub.push_back(sign * o.y[i]);
          for (std::size_t k = 0; k < lower_rows.size(); ++k)
            y_lo[lower_rows[k]] = sign * o.y[m_ub + k];
          for (std::size_t k = 0; k < upper_rows.size(); ++k)
            y_hi[upper_rows[k]] = sign * o.y[m_ub + lower_rows.size() + k];
          for (std::size_t i = 0; i < Em.size(); ++i) y_eq.push_back(sign * o.y[Am.size() + i]);
        }
        Rational fun = 0;
        if (o.status == lp::Status::optimal) fun = maximize ? o.value : Rational(-o.value);
        return py::make_tuple(
            status_name(o.status), vector_out(o.x, as_float),
            o.status == lp::Status::optimal ? number_out(fun, as_float) : py::object(py::none()),
            vector_out(y_ub, as_float), vector_out(y_eq, as_float), vector_out(y_lo, as_float),
            vector_out(y_hi, as_float), vector_out(o.ray, as_float), as_float);
      },
      py::arg("c"), py::arg("A_ub"), py::arg("b_ub"), py::arg("A_eq"), py::arg("b_eq"),
      py::arg("lower"), py::arg("upper"), py::arg("maximize"), py::arg("tolerance"),
      py::arg("rationalize"), py::arg("as_float"), "Internal: the exact LP of polycone.linprog.");
  m.def(
      "_poly_chebyshev",
      [](std::size_t n, py::handle rows, py::handle equalities, int norm, bool as_float) {
        HRep h;
        h.n = n;
        h.rows = int_rows(rows, n + 1, "rows");
        h.equalities = int_rows(equalities, n + 1, "equalities");
        RMatrix A, Aeq;
        RVector b, beq;
        split_rows(h, A, b, Aeq, beq);
        for (std::size_t i = 0; i < A.size(); ++i)
          A[i].push_back(dual_norm_bound(h.rows[i], n, norm));
        for (auto& e : Aeq) e.push_back(0);
        RVector r_nonnegative(n + 1, Rational(0));
        r_nonnegative[n] = -1;
        A.push_back(r_nonnegative);
        b.push_back(0);
        RVector c(n + 1, Rational(0));
        c[n] = 1;
        const LpOut o = solve_lp(n + 1, A, b, Aeq, beq, c);
        if (o.status != lp::Status::optimal)
          return py::make_tuple(status_name(o.status), py::none(), py::none());
        const RVector center(o.x.begin(), o.x.begin() + static_cast<std::ptrdiff_t>(n));
        return py::make_tuple("optimal", vector_out(center, as_float),
                              number_out(o.x[n], as_float));
      },
      py::arg("n"), py::arg("rows"), py::arg("equalities"), py::arg("norm"), py::arg("as_float"),
      "Internal: (status, centre, radius) of the largest ball in the set.");
}

}  // namespace polycone::python
