#pragma once
// numpy arrays read through the buffer protocol (no numpy C API, no numpy at build time):
// their element kind, shape, strides and memory, and integer rows read straight from it.
// Internal to the module's conversions (convert.cpp, IntegerStack).
#include <pybind11/pybind11.h>

#include <cstddef>
#include <string>
#include <vector>

#include "convert.hpp"

namespace polycone::python {

// A numpy array's memory, read through the buffer protocol (one C call, no numpy API).
struct ArrayView {
  Py_buffer buffer{};
  bool has_buffer = false;
  char kind = 0;  // as numpy's dtype.kind: 'i', 'u', 'f', 'b', 'c', 'O', 'M', ...
  std::size_t itemsize = 0;
  bool native = false;  // the host's byte order, so that the bytes can be read as they are
  std::vector<std::size_t> shape;
  std::vector<std::ptrdiff_t> strides;
  const char* data = nullptr;

  ArrayView() = default;
  ArrayView(const ArrayView&) = delete;
  ArrayView& operator=(const ArrayView&) = delete;
  ~ArrayView() {
    if (has_buffer) PyBuffer_Release(&buffer);
  }
};

/// Fills v from obj (a numpy array): through its buffer, or, for the dtypes numpy exports no
/// buffer for (dates, times), from its dtype and shape alone (v.data stays null).
void view_of(py::handle obj, ArrayView& v);
/// Can the elements be read straight from the memory (native integers of 1-8 bytes, float,
/// double)?
bool direct_kind(const ArrayView& v);
/// @throws InputError for boolean, complex and date arrays.
void check_array_kind(const ArrayView& v, const Where& where);
/// "(3,)", "(2, 3)".
std::string shape_text(const ArrayView& v);
/// A native integer element at p, set in place.
void set_integer_element(const ArrayView& v, const char* p, Integer& out);
/// `count` rows of `cols` integers at base (strides s0, s1), appended to out. No Python API.
void integer_rows(const ArrayView& v, const char* base, std::ptrdiff_t s0, std::ptrdiff_t s1,
                  std::size_t count, std::size_t cols, Matrix& out);

}  // namespace polycone::python
