#pragma once
// The parts of the module, one per topic (module.cpp calls them in order), and the helpers
// they share.
#include <pybind11/pybind11.h>

#include <string>

#include "polycone/cone/decisions.hpp"

namespace polycone::python {

namespace py = pybind11;

void bind_errors(py::module_& m);
void bind_cones(py::module_& m);
void bind_cdd(py::module_& m);
void bind_scenes(py::module_& m);
void bind_analyses(py::module_& m);
void bind_assembly(py::module_& m);
void bind_polytopes(py::module_& m);  // bind_polytope.cpp (polycone/polytope.py)
void bind_pictures(py::module_& m);   // bind_picture.cpp (polycone/_pictures.py)

/// Runs f() with the GIL released (the library's computations touch no Python object).
template <class F>
auto without_gil(F&& f) {
  py::gil_scoped_release release;
  return f();
}

/// "auto" (or "automatic"), "lp", "conversion". @throws InputError otherwise.
Method method_of(const std::string& name);

/// The Python result of NONZERO (polycone.NonzeroResult) for a cone of R^dim.
py::object to_python(const NonzeroResult& r, std::size_t dim);

}  // namespace polycone::python
