#pragma once
// The Python classes the C++ side builds its results with. They are defined in Python
// (polycone/_results.py, dataclasses with docstrings) and handed over once, at import, by
// polycone/__init__.py through _polycone._register_types; nothing is imported lazily from
// C++ (an import under a half-initialized static could deadlock two threads).
#include <pybind11/pybind11.h>

namespace polycone::python {

namespace py = pybind11;

struct PythonTypes {
  py::object fraction;  ///< fractions.Fraction
  py::object rows;      ///< polycone.Rows
  py::object nonzero_result, element_result, subset_result, equal_result;
  py::object closure_certificate, form_closure, force_closure;
  py::object piece, displacement_set, cdd_matrix;
  py::object numpy_ndarray;  ///< numpy.ndarray once numpy is imported, else None
};

/// The registered classes (never destroyed: they must outlive the interpreter's teardown).
PythonTypes& types();
/// @throws RuntimeError if _register_types has not run (the module was imported alone).
const PythonTypes& registered_types();

}  // namespace polycone::python
