#include "array_view.hpp"

#include <bit>
#include <cstdint>
#include <cstring>

#include "polycone/core/errors.hpp"
#include "types.hpp"

namespace polycone::python {

char kind_of_format(char c) {
  if (std::strchr("bhilqn", c)) return 'i';
  if (std::strchr("BHILQN", c)) return 'u';
  if (std::strchr("efdg", c)) return 'f';
  if (c == '?') return 'b';
  if (c == 'Z') return 'c';
  if (c == 'O') return 'O';
  return 'V';  // strings, records: read element by element
}

void view_of(py::handle obj, ArrayView& v) {
  if (PyObject_GetBuffer(obj.ptr(), &v.buffer, PyBUF_RECORDS_RO) == 0) {
    v.has_buffer = true;
    const char* f = v.buffer.format ? v.buffer.format : "B";
    const bool little = std::endian::native == std::endian::little;
    v.native = true;
    if (*f == '<' || *f == '>' || *f == '!') v.native = (*f == '<') == little;
    if (std::strchr("@=<>!", *f)) ++f;
    v.kind = kind_of_format(*f);
    v.itemsize = static_cast<std::size_t>(v.buffer.itemsize);
    for (int k = 0; k < v.buffer.ndim; ++k) {
      v.shape.push_back(static_cast<std::size_t>(v.buffer.shape[k]));
      v.strides.push_back(v.buffer.strides[k]);
    }
    v.data = static_cast<const char*>(v.buffer.buf);
    return;
  }
  // numpy exports no buffer for dates and times: their kind and shape are enough to refuse them
  PyErr_Clear();
  v.kind = obj.attr("dtype").attr("kind").cast<std::string>()[0];
  for (auto s : obj.attr("shape").cast<py::tuple>()) v.shape.push_back(s.cast<std::size_t>());
}

// Is this dtype read directly from the buffer? Native byte order only (a '>' array goes
// through the element path).
bool direct_kind(const ArrayView& v) {
  if (!v.native) return false;
  if (v.kind == 'i' || v.kind == 'u')
    return v.itemsize == 1 || v.itemsize == 2 || v.itemsize == 4 || v.itemsize == 8;
  if (v.kind == 'f') return v.itemsize == 4 || v.itemsize == 8;
  return false;
}

void check_array_kind(const ArrayView& v, const Where& where) {
  const char* what = v.kind == 'b'   ? "a boolean array is not an array of numbers"
                     : v.kind == 'c' ? "a complex array is not an array of real numbers"
                     : v.kind == 'M' || v.kind == 'm'
                         ? "an array of dates or times is not an array of numbers"
                         : nullptr;
  if (what) throw InputError(where.str() + ": " + what);
}

std::string shape_text(const ArrayView& v) {
  std::string s = "(";
  for (std::size_t k = 0; k < v.shape.size(); ++k)
    s += (k ? ", " : "") + std::to_string(v.shape[k]);
  return s + (v.shape.size() == 1 ? ",)" : ")");
}

bool is_numpy_array(py::handle obj) {
  PythonTypes& t = types();
  if (!t.numpy_ndarray || t.numpy_ndarray.is_none()) {
    PyObject* modules = PyImport_GetModuleDict();
    PyObject* numpy = PyDict_GetItemString(modules, "numpy");  // borrowed; no import
    if (numpy == nullptr) return false;
    t.numpy_ndarray = py::reinterpret_borrow<py::object>(numpy).attr("ndarray");
  }
  return PyObject_IsInstance(obj.ptr(), t.numpy_ndarray.ptr()) == 1;
}

void set_integer_element(const ArrayView& v, const char* p, Integer& out) {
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
    mpz_set_si(out.get_mpz_t(), static_cast<long>(x));
  } else {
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
    mpz_set_ui(out.get_mpz_t(), static_cast<unsigned long>(x));
  }
}

// Rows [first, last) of a 2-D integer view at `base` (strides s0, s1), each built in place.
void integer_rows(const ArrayView& v, const char* base, std::ptrdiff_t s0, std::ptrdiff_t s1,
                  std::size_t count, std::size_t cols, Matrix& out) {
  out.reserve(out.size() + count);
  for (std::size_t r = 0; r < count; ++r) {
    Vector& row = out.emplace_back(cols);
    const char* p = base + static_cast<std::ptrdiff_t>(r) * s0;
    for (std::size_t c = 0; c < cols; ++c)
      set_integer_element(v, p + static_cast<std::ptrdiff_t>(c) * s1, row[c]);
  }
}

// ---- stacks of sets, read without the GIL ----

struct IntegerStack::View {
  ArrayView array;
};

IntegerStack::IntegerStack() = default;
IntegerStack::~IntegerStack() = default;

bool IntegerStack::open(py::handle obj) {
  if (!is_numpy_array(obj)) return false;
  auto v = std::make_unique<View>();
  view_of(obj, v->array);
  const ArrayView& a = v->array;
  if (a.shape.size() != 3 || !direct_kind(a) || a.kind == 'f') return false;
  view_ = std::move(v);
  return true;
}

std::size_t IntegerStack::sets() const { return view_->array.shape[0]; }
std::size_t IntegerStack::rows() const { return view_->array.shape[1]; }
std::size_t IntegerStack::cols() const { return view_->array.shape[2]; }

Matrix IntegerStack::at(std::size_t k) const {
  const ArrayView& a = view_->array;
  Matrix out;
  integer_rows(a, a.data + static_cast<std::ptrdiff_t>(k) * a.strides[0], a.strides[1],
               a.strides[2], a.shape[1], a.shape[2], out);
  return out;
}

}  // namespace polycone::python
