#include "convert.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string_view>

#include "array_view.hpp"
#include "polycone/core/errors.hpp"
#include "types.hpp"

namespace polycone::python {

namespace {

std::string type_name(py::handle obj) { return Py_TYPE(obj.ptr())->tp_name; }

[[noreturn]] void fail(const Where& where, const std::string& what) {
  throw InputError(where.str() + ": " + what);
}

// A short, printable rendering of a value for messages (repr, cut past 40 characters).
std::string shown(py::handle obj) {
  std::string r;
  try {
    r = py::repr(obj).cast<std::string>();
  } catch (const py::error_already_set&) {
    return "<" + type_name(obj) + ">";
  }
  if (r.size() > 40) r = r.substr(0, 37) + "...";
  return r;
}

Integer integer_from_pylong(PyObject* o) {
  int overflow = 0;
  const long long small = PyLong_AsLongLongAndOverflow(o, &overflow);
  if (overflow == 0) {
    if (small == -1 && PyErr_Occurred()) throw py::error_already_set();
    Integer r;
    mpz_set_si(r.get_mpz_t(), static_cast<long>(small));
    return r;
  }
  // Base 16: linear time, and exempt from Python's limit on int <-> decimal str conversion.
  py::object hex = py::reinterpret_steal<py::object>(PyNumber_ToBase(o, 16));
  if (!hex) throw py::error_already_set();
  const char* text = PyUnicode_AsUTF8(hex.ptr());
  if (text == nullptr) throw py::error_already_set();
  const bool negative = text[0] == '-';
  Integer r;
  mpz_set_str(r.get_mpz_t(), text + (negative ? 3 : 2), 16);  // skip "-0x" / "0x"
  if (negative) r = -r;
  return r;
}

bool is_numpy_bool(py::handle obj) {
  return std::strcmp(Py_TYPE(obj.ptr())->tp_name, "numpy.bool_") == 0;
}

Rational parse_text(std::string_view text, const Where& where) {
  Rational out;
  const NumberStatus status = parse_rational_status(text, out);
  if (status != NumberStatus::ok) fail(where, number_fault(status, text));
  return out;
}

// A binary float: its exact value, or what the policy makes of it. `shortest` gives the
// shortest decimal that reads back as the same float of its own type.
template <class Shortest>
Rational from_binary_float(const Rational& exact, const NumberPolicy& policy, const Where& where,
                           Shortest&& shortest) {
  switch (policy.kind) {
    case NumberPolicy::Kind::exact:
      // a float alone, read with a tolerance: its shortest decimal (settle_floats of one)
      return policy.tolerance > 0 ? parse_text(shortest(), where) : exact;
    case NumberPolicy::Kind::max_denominator:
      return limit_denominator(exact, policy.max_denominator);
    case NumberPolicy::Kind::decimal:
      return parse_text(shortest(), where);
  }
  return exact;
}

template <class Float>
Rational from_float(Float x, const NumberPolicy& policy, const Where& where) {
  if (!std::isfinite(x))
    fail(where, std::string(std::isnan(x) ? "nan" : "inf") + " is not a finite number");
  Rational exact;
  mpq_set_d(exact.get_mpq_t(), static_cast<double>(x));  // exact: every double is a rational
  return from_binary_float(exact, policy, where, [&] {
    char buf[64];
    const auto res = std::to_chars(buf, buf + sizeof buf, x);  // shortest round trip
    return std::string(buf, res.ptr);
  });
}

// numbers.Rational (Fraction, and third-party rationals): numerator / denominator.
bool rational_protocol(py::handle obj, Rational& out, const Where& where) {
  if (!PyObject_HasAttrString(obj.ptr(), "numerator") ||
      !PyObject_HasAttrString(obj.ptr(), "denominator"))
    return false;
  const Integer num = to_integer(obj.attr("numerator"), where);
  const Integer den = to_integer(obj.attr("denominator"), where);
  if (den == 0) fail(where, "a fraction with denominator 0");
  out = Rational(num, den);
  out.canonicalize();
  return true;
}

bool is_decimal(py::handle obj) {
  return std::strcmp(Py_TYPE(obj.ptr())->tp_name, "decimal.Decimal") == 0;
}

// Other floats (numpy float16/float32/longdouble) and decimal.Decimal: as_integer_ratio().
bool ratio_protocol(py::handle obj, const NumberPolicy& policy, const Where& where, Rational& out) {
  if (!PyObject_HasAttrString(obj.ptr(), "as_integer_ratio")) return false;
  py::object ratio;
  try {
    ratio = obj.attr("as_integer_ratio")();
  } catch (const py::error_already_set& e) {
    if (e.matches(PyExc_ValueError) || e.matches(PyExc_OverflowError))
      fail(where, shown(obj) + " is not a finite number");
    throw;
  }
  const py::tuple t = ratio.cast<py::tuple>();
  Rational exact(to_integer(t[0], where), to_integer(t[1], where));
  exact.canonicalize();
  if (is_decimal(obj)) {  // a decimal is exact by nature: rationalize is for binary floats
    out = exact;
    return true;
  }
  out = from_binary_float(exact, policy, where, [&] { return py::str(obj).cast<std::string>(); });
  return true;
}

Rational element(const ArrayView& v, const char* p, const NumberPolicy& policy,
                 const Where& where) {
  if (v.kind == 'i') {
    std::int64_t x = 0;
    switch (v.itemsize) {
      case 1:
        x = *reinterpret_cast<const std::int8_t*>(p);
        break;
      case 2:
        x = *reinterpret_cast<const std::int16_t*>(p);
        break;
      case 4:
        x = *reinterpret_cast<const std::int32_t*>(p);
        break;
      default:
        std::memcpy(&x, p, 8);
        break;
    }
    Rational r;
    mpq_set_si(r.get_mpq_t(), static_cast<long>(x), 1);
    return r;
  }
  if (v.kind == 'u') {
    std::uint64_t x = 0;
    switch (v.itemsize) {
      case 1:
        x = *reinterpret_cast<const std::uint8_t*>(p);
        break;
      case 2:
        x = *reinterpret_cast<const std::uint16_t*>(p);
        break;
      case 4:
        x = *reinterpret_cast<const std::uint32_t*>(p);
        break;
      default:
        std::memcpy(&x, p, 8);
        break;
    }
    Rational r;
    mpq_set_ui(r.get_mpq_t(), static_cast<unsigned long>(x), 1);
    return r;
  }
  if (v.itemsize == 4) {
    float x;
    std::memcpy(&x, p, 4);
    return from_float(x, policy, where);
  }
  double x;
  std::memcpy(&x, p, 8);
  return from_float(x, policy, where);
}

// A sequence for the element path: list, tuple, or any iterable that is not text, a mapping
// or a set (whose order means nothing).
py::object as_sequence(py::handle obj, const Where& where, const char* expected) {
  if (PyList_Check(obj.ptr()) || PyTuple_Check(obj.ptr()))
    return py::reinterpret_borrow<py::object>(obj);
  if (PyUnicode_Check(obj.ptr()) || PyBytes_Check(obj.ptr()) || PyDict_Check(obj.ptr()) ||
      PyAnySet_Check(obj.ptr()) || !PyObject_HasAttrString(obj.ptr(), "__iter__"))
    fail(where, std::string("expected ") + expected + ", got " + shown(obj));
  PyObject* seq = PySequence_Fast(obj.ptr(), "not iterable");
  if (seq == nullptr) throw py::error_already_set();
  return py::reinterpret_steal<py::object>(seq);
}

// Is obj a binary float (a Python float, numpy float64, float32, float16 or longdouble)? Its
// value as a double in x, and whether it is a float32.
bool binary_float(py::handle obj, double& x, bool& single) {
  if (PyFloat_Check(obj.ptr())) {  // numpy.float64 too
    x = PyFloat_AS_DOUBLE(obj.ptr());
    single = false;
    return true;
  }
  const char* name = Py_TYPE(obj.ptr())->tp_name;
  single = std::strcmp(name, "numpy.float32") == 0;
  if (single || std::strcmp(name, "numpy.float16") == 0 ||
      std::strcmp(name, "numpy.longdouble") == 0 || std::strcmp(name, "numpy.float128") == 0) {
    x = PyFloat_AsDouble(obj.ptr());
    if (x == -1.0 && PyErr_Occurred()) throw py::error_already_set();
    return true;
  }
  return false;
}

// tolerance > 0: the entries of one vector, read one by one, settled as one scope.
// float_at(k, x, single) says whether entry k was a binary float, and which.
template <class FloatAt>
void settle_vector(std::vector<Rational>& v, double tolerance, FloatAt&& float_at) {
  std::vector<FloatCell> cells(v.size());
  std::vector<FloatCell*> scope;
  scope.reserve(v.size());
  bool any = false;
  for (std::size_t k = 0; k < v.size(); ++k) {
    cells[k].value = v[k];
    cells[k].pending = float_at(k, cells[k].x, cells[k].single);
    any = any || cells[k].pending;
    scope.push_back(&cells[k]);
  }
  if (!any) return;
  settle_floats(scope, tolerance);
  for (std::size_t k = 0; k < v.size(); ++k) v[k] = cells[k].value;
}

// Entry k of a 1-D float row of a numpy array (kind 'f', itemsize 4 or 8) as a double.
bool array_float(const ArrayView& v, const char* row, std::ptrdiff_t stride, std::size_t k,
                 double& x, bool& single) {
  if (v.kind != 'f') return false;
  const char* p = row + static_cast<std::ptrdiff_t>(k) * stride;
  single = v.itemsize == 4;
  if (single) {
    float f;
    std::memcpy(&f, p, 4);
    x = f;
  } else {
    std::memcpy(&x, p, 8);
  }
  return true;
}

}  // namespace

double tolerance_of(py::handle tolerance) {
  if (tolerance.is_none()) return 0;
  if (PyBool_Check(tolerance.ptr()) ||
      !(PyFloat_Check(tolerance.ptr()) || PyLong_Check(tolerance.ptr())))
    throw InputError("tolerance: expected None or a number from 0 to 0.01, got " +
                     shown(tolerance));
  const double t = tolerance.cast<double>();
  if (!(t >= 0 && t <= 0.01))
    throw InputError("tolerance: expected a number from 0 to 0.01 (a relative tolerance), got " +
                     shown(tolerance));
  return t;
}

void settle_floats(const std::vector<FloatCell*>& scope, double tolerance) {
  std::vector<FloatCell*> floats;
  double scale = 0;
  for (FloatCell* c : scope) {
    scale = std::max(scale, std::fabs(c->pending ? c->x : c->value.get_d()));
    if (c->pending) floats.push_back(c);
  }
  if (floats.empty()) return;
  const double within = tolerance * scale;
  std::sort(floats.begin(), floats.end(),
            [](const FloatCell* a, const FloatCell* b) { return a->x < b->x; });
  std::size_t start = 0;
  for (std::size_t k = 1; k <= floats.size(); ++k) {
    if (k < floats.size() && floats[k]->x - floats[k - 1]->x <= within) continue;
    const FloatCell& middle = *floats[start + (k - 1 - start) / 2];
    char buf[64];
    const auto res = middle.single
                         ? std::to_chars(buf, buf + sizeof buf, static_cast<float>(middle.x))
                         : std::to_chars(buf, buf + sizeof buf, middle.x);
    Rational value;
    if (!parse_rational(std::string(buf, res.ptr), value)) value = rational_from_double(middle.x);
    for (std::size_t j = start; j < k; ++j) {
      floats[j]->value = value;
      floats[j]->pending = false;
    }
    start = k;
  }
}

// ---- policy, positions ----

NumberPolicy NumberPolicy::from(py::handle rationalize, py::handle tolerance) {
  const double t = tolerance_of(tolerance);  // checked even when rationalize decides
  NumberPolicy p = from(rationalize);
  if (rationalize.is_none()) p.tolerance = t;
  return p;
}

NumberPolicy NumberPolicy::from(py::handle rationalize) {
  NumberPolicy p;
  if (rationalize.is_none()) return p;
  if (PyUnicode_Check(rationalize.ptr())) {
    if (rationalize.cast<std::string>() == "decimal") {
      p.kind = Kind::decimal;
      return p;
    }
  } else if (!PyBool_Check(rationalize.ptr()) && PyIndex_Check(rationalize.ptr())) {
    const Integer n = to_integer(rationalize, Where{"rationalize"});
    if (n >= 1) {
      p.kind = Kind::max_denominator;
      p.max_denominator = n;
      return p;
    }
  }
  throw InputError(
      "rationalize: expected None (floats exact), a positive integer (the largest "
      "denominator) or \"decimal\" (the shortest decimal), got " +
      shown(rationalize));
}

Where Where::at(std::size_t index) const {
  Where w = *this;
  if (w.i < 0)
    w.i = static_cast<long>(index);
  else if (w.j < 0)
    w.j = static_cast<long>(index);
  else
    w.name = str(), w.i = static_cast<long>(index), w.j = -1;
  return w;
}

std::string Where::str() const {
  std::string s = name;
  if (i >= 0) s += "[" + std::to_string(i) + "]";
  if (j >= 0) s += "[" + std::to_string(j) + "]";
  return s;
}

Rational limit_denominator(const Rational& x, const Integer& max_den) {
  if (x.get_den() <= max_den) return x;
  // Continued fraction of x = n/d: convergents p/q; stop before q exceeds max_den, then
  // compare the last convergent with the best semiconvergent below the bound.
  Integer p0 = 0, q0 = 1, p1 = 1, q1 = 0;
  Integer n = x.get_num(), d = x.get_den();
  for (;;) {
    Integer a;
    mpz_fdiv_q(a.get_mpz_t(), n.get_mpz_t(), d.get_mpz_t());
    const Integer q2 = q0 + a * q1;
    if (q2 > max_den) break;
    const Integer p2 = p0 + a * p1;
    p0 = p1, q0 = q1, p1 = p2, q1 = q2;
    const Integer rest = n - a * d;
    n = d, d = rest;
  }
  Integer k;
  mpz_fdiv_q(k.get_mpz_t(), Integer(max_den - q0).get_mpz_t(), q1.get_mpz_t());
  Rational semiconvergent(p0 + k * p1, q0 + k * q1);
  Rational convergent(p1, q1);
  semiconvergent.canonicalize();
  convergent.canonicalize();
  return abs(convergent - x) <= abs(semiconvergent - x) ? convergent : semiconvergent;
}

// ---- in ----

Integer to_integer(py::handle obj, const Where& where) {
  if (PyLong_Check(obj.ptr()) && !PyBool_Check(obj.ptr())) return integer_from_pylong(obj.ptr());
  if (PyBool_Check(obj.ptr()) || is_numpy_bool(obj)) fail(where, "expected an integer, got a bool");
  if (PyIndex_Check(obj.ptr())) {
    py::object i = py::reinterpret_steal<py::object>(PyNumber_Index(obj.ptr()));
    if (!i) throw py::error_already_set();
    return integer_from_pylong(i.ptr());
  }
  fail(where, "expected an integer, got " + shown(obj));
}

Rational to_rational(py::handle obj, const NumberPolicy& policy, const Where& where) {
  PyObject* o = obj.ptr();
  if (PyLong_Check(o)) {
    if (PyBool_Check(o)) fail(where, "expected a number, got a bool (" + shown(obj) + ")");
    Rational r;
    mpq_set_z(r.get_mpq_t(), integer_from_pylong(o).get_mpz_t());
    return r;
  }
  if (PyFloat_Check(o))
    return from_float(PyFloat_AS_DOUBLE(o), policy, where);  // numpy float64 too
  if (PyUnicode_Check(o)) {
    Py_ssize_t size = 0;
    const char* text = PyUnicode_AsUTF8AndSize(o, &size);
    if (text == nullptr) throw py::error_already_set();
    return parse_text(std::string_view(text, static_cast<std::size_t>(size)), where);
  }
  if (is_numpy_bool(obj)) fail(where, "expected a number, got a bool (" + shown(obj) + ")");
  if (PyComplex_Check(o)) fail(where, "expected a real number, got the complex " + shown(obj));
  if (PyIndex_Check(o)) {  // numpy integers, gmpy2.mpz, ...
    Rational r;
    mpq_set_z(r.get_mpq_t(), to_integer(obj, where).get_mpz_t());
    return r;
  }
  Rational r;
  if (rational_protocol(obj, r, where)) return r;       // Fraction
  if (ratio_protocol(obj, policy, where, r)) return r;  // numpy float32/16/longdouble, Decimal
  if (obj.is_none()) fail(where, "expected a number, got None");
  fail(where,
       "expected a number (int, float, Fraction or a string such as \"3/2\"), got " + shown(obj));
}

std::vector<Rational> to_rational_vector(py::handle obj, const NumberPolicy& policy,
                                         const Where& where, std::optional<std::size_t> dim) {
  std::vector<Rational> out;
  if (is_numpy_array(obj)) {
    ArrayView v;
    view_of(obj, v);
    check_array_kind(v, where);
    if (v.shape.size() != 1)
      fail(where, "expected a vector (a 1-D array), got an array of shape " + shape_text(v));
    if (dim && v.shape[0] != *dim)
      fail(where,
           "expected " + std::to_string(*dim) + " numbers, got " + std::to_string(v.shape[0]));
    out.reserve(v.shape[0]);
    if (direct_kind(v)) {
      for (std::size_t k = 0; k < v.shape[0]; ++k)
        out.push_back(element(v, v.data + static_cast<std::ptrdiff_t>(k) * v.strides[0], policy,
                              where.at(k)));
      if (policy.tolerance > 0)
        settle_vector(out, policy.tolerance, [&](std::size_t k, double& x, bool& single) {
          return array_float(v, v.data, v.strides[0], k, x, single);
        });
      return out;
    }
  }
  const py::object seq = as_sequence(obj, where, "a vector (a list of numbers)");
  const Py_ssize_t n = PySequence_Fast_GET_SIZE(seq.ptr());
  if (dim && static_cast<std::size_t>(n) != *dim)
    fail(where, "expected " + std::to_string(*dim) + " numbers, got " + std::to_string(n));
  PyObject** items = PySequence_Fast_ITEMS(seq.ptr());
  out.reserve(static_cast<std::size_t>(n));
  for (Py_ssize_t k = 0; k < n; ++k) {
    PyObject* item = items[k];
    if (PyList_Check(item) || PyTuple_Check(item) || is_numpy_array(item))
      fail(where.at(static_cast<std::size_t>(k)),
           "expected a number, got a sequence " + shown(item));
    out.push_back(to_rational(item, policy, where.at(static_cast<std::size_t>(k))));
  }
  if (policy.tolerance > 0)
    settle_vector(out, policy.tolerance, [&](std::size_t k, double& x, bool& single) {
      return binary_float(items[k], x, single);
    });
  return out;
}

Vector scale_to_integers(const std::vector<Rational>& v, Integer* factor) {
  Integer lcm = 1;
  for (const auto& x : v)
    if (x.get_den() != 1) mpz_lcm(lcm.get_mpz_t(), lcm.get_mpz_t(), x.get_den().get_mpz_t());
  Vector out;
  out.reserve(v.size());
  for (const auto& x : v)
    out.push_back(lcm == 1 ? Integer(x.get_num()) : Integer(x.get_num() * (lcm / x.get_den())));
  if (factor) *factor = lcm;
  return out;
}

namespace {

// The common case, a row of Python ints that fit in a machine word: straight to integers.
// Returns false (out untouched) when some entry is anything else.
bool small_int_row(py::handle row, std::optional<std::size_t> dim, Vector& out) {
  if (!PyList_Check(row.ptr()) && !PyTuple_Check(row.ptr())) return false;
  const Py_ssize_t n = PySequence_Fast_GET_SIZE(row.ptr());
  if (dim && static_cast<std::size_t>(n) != *dim) return false;
  PyObject** items = PySequence_Fast_ITEMS(row.ptr());
  Vector v(static_cast<std::size_t>(n));
  for (Py_ssize_t k = 0; k < n; ++k) {
    PyObject* item = items[k];
    if (!PyLong_CheckExact(item)) return false;
    int overflow = 0;
    const long x = PyLong_AsLongAndOverflow(item, &overflow);
    if (overflow != 0 || (x == -1 && PyErr_Occurred())) {
      PyErr_Clear();
      return false;
    }
    mpz_set_si(v[static_cast<std::size_t>(k)].get_mpz_t(), x);
  }
  out = std::move(v);
  return true;
}

}  // namespace

Matrix to_integer_matrix(py::handle obj, const NumberPolicy& policy, const std::string& name,
                         std::optional<std::size_t>& dim) {
  const Where where{name};
  Matrix out;
  if (is_numpy_array(obj)) {
    ArrayView v;
    view_of(obj, v);
    check_array_kind(v, where);
    if (v.shape.size() != 2)
      fail(where,
           "expected a list of vectors (a 2-D array), got an array of shape " + shape_text(v));
    if (dim && v.shape[1] != *dim)
      fail(where, "expected vectors of " + std::to_string(*dim) +
                      " numbers, got an array of shape " + shape_text(v));
    dim = v.shape[1];
    if (direct_kind(v) && v.kind != 'f') {
      integer_rows(v, v.data, v.strides[0], v.strides[1], v.shape[0], v.shape[1], out);
      return out;
    }
    if (direct_kind(v)) {
      out.reserve(v.shape[0]);
      std::vector<Rational> row(v.shape[1]);
      for (std::size_t r = 0; r < v.shape[0]; ++r) {
        const char* p = v.data + static_cast<std::ptrdiff_t>(r) * v.strides[0];
        for (std::size_t c = 0; c < v.shape[1]; ++c)
          row[c] = element(v, p + static_cast<std::ptrdiff_t>(c) * v.strides[1], policy,
                           where.at(r).at(c));
        if (policy.tolerance > 0)
          settle_vector(row, policy.tolerance, [&](std::size_t c, double& x, bool& single) {
            return array_float(v, p, v.strides[1], c, x, single);
          });
        out.push_back(scale_to_integers(row));
      }
      return out;
    }
  }
  const py::object seq = as_sequence(obj, where, "a list of vectors");
  const Py_ssize_t n = PySequence_Fast_GET_SIZE(seq.ptr());
  PyObject** items = PySequence_Fast_ITEMS(seq.ptr());
  out.reserve(static_cast<std::size_t>(n));
  for (Py_ssize_t k = 0; k < n; ++k) {
    const Where row_where = where.at(static_cast<std::size_t>(k));
    py::handle item(items[k]);
    if (PyLong_Check(item.ptr()) || PyFloat_Check(item.ptr()) || PyUnicode_Check(item.ptr()))
      fail(row_where, "expected a vector (a list of numbers), got the number " + shown(item) +
                          " (a single vector must be given as a list of one vector)");
    Vector ints;
    if (small_int_row(item, dim, ints)) {
      if (!dim) dim = ints.size();
      out.push_back(std::move(ints));
      continue;
    }
    std::vector<Rational> row = to_rational_vector(item, policy, row_where, dim);
    if (!dim) dim = row.size();
    out.push_back(scale_to_integers(row));
  }
  return out;
}

// ---- out ----

py::object to_python(const Integer& x) {
  if (mpz_fits_slong_p(x.get_mpz_t()))
    return py::reinterpret_steal<py::object>(PyLong_FromLong(mpz_get_si(x.get_mpz_t())));
  const std::string hex = x.get_str(16);
  PyObject* r = PyLong_FromString(hex.c_str(), nullptr, 16);
  if (r == nullptr) throw py::error_already_set();
  return py::reinterpret_steal<py::object>(r);
}

py::object to_fraction(const Rational& x) {
  return registered_types().fraction(to_python(x.get_num()), to_python(x.get_den()));
}

py::object to_python_number(const Rational& x) {
  return x.get_den() == 1 ? to_python(x.get_num()) : to_fraction(x);
}

py::list to_python(const Vector& v) {
  py::list out(v.size());
  for (std::size_t k = 0; k < v.size(); ++k)
    PyList_SET_ITEM(out.ptr(), static_cast<Py_ssize_t>(k), to_python(v[k]).release().ptr());
  return out;
}

py::list to_python(const std::vector<Rational>& v) {
  py::list out(v.size());
  for (std::size_t k = 0; k < v.size(); ++k)
    PyList_SET_ITEM(out.ptr(), static_cast<Py_ssize_t>(k), to_python_number(v[k]).release().ptr());
  return out;
}

py::list to_python(const std::vector<std::size_t>& v) {
  py::list out(v.size());
  for (std::size_t k = 0; k < v.size(); ++k)
    PyList_SET_ITEM(out.ptr(), static_cast<Py_ssize_t>(k), PyLong_FromSize_t(v[k]));
  return out;
}

std::string called_with(const py::args& args, const py::kwargs& kwargs) {
  if (args.empty() && kwargs.empty()) return "";
  std::string out = " (called with ";
  if (!args.empty())
    out += std::to_string(args.size()) +
           (args.size() == 1 ? " positional argument" : " positional arguments");
  if (!kwargs.empty()) {
    out += args.empty() ? "the keywords" : " and the keywords";
    for (auto kv : kwargs) out += " " + py::str(kv.first).cast<std::string>() + "=";
  }
  return out + ")";
}

py::object to_rows(const Matrix& m, std::size_t dim) {
  // list's own tp_new makes an empty Rows without running Rows.__init__ (a Python call)
  PyTypeObject* type = reinterpret_cast<PyTypeObject*>(registered_types().rows.ptr());
  const py::tuple no_args;
  py::object rows = py::reinterpret_steal<py::object>(type->tp_new(type, no_args.ptr(), nullptr));
  if (!rows) throw py::error_already_set();
  for (const auto& v : m)
    if (PyList_Append(rows.ptr(), to_python(v).ptr()) != 0) throw py::error_already_set();
  rows.attr("dim") = dim;
  return rows;
}

}  // namespace polycone::python
