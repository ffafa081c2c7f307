// For bench/python: the same calls as the Python API makes, timed in a C++ loop in this
// very build, so that the benchmark can report what the Python layer adds per call.
#include <pybind11/stl.h>

#include <chrono>

#include "bindings.hpp"
#include "convert.hpp"
#include "polycone/analysis/form_closure_test.hpp"
#include "polycone/cone/cone.hpp"
#include "polycone/cone/decisions.hpp"
#include "polycone/core/errors.hpp"

namespace polycone::python {

void bind_bench_hooks(py::module_& m) {
  m.def(
      "_bench_cpp",
      [](const std::string& what, py::handle rows, py::handle vector, std::size_t repeats) {
        std::optional<std::size_t> dim;
        const Matrix m_rows = to_integer_matrix(rows, NumberPolicy{}, "rows", dim);
        if (!dim) throw InputError("rows: empty");
        const FaceForm face{*dim, m_rows, {}};
        Vector v;
        if (!vector.is_none())
          v = scale_to_integers(to_rational_vector(vector, NumberPolicy{}, Where{"vector"}, *dim));
        std::size_t sink = 0;  // keeps the results alive to the compiler
        double seconds = 0;
        {
          py::gil_scoped_release release;
          const auto start = std::chrono::steady_clock::now();
          for (std::size_t k = 0; k < repeats; ++k) {
            if (what == "rays") {
              sink += Cone::from_face(face).span().rays.size();
            } else if (what == "is_nonzero") {
              sink += is_nonzero(Cone::from_face(face)).nonzero;
            } else if (what == "contains") {
              sink += contains(Cone::from_face(face), v).contains;
            } else if (what == "is_form_closed") {
              sink += is_form_closed(face.inequalities, *dim);
            } else {
              throw InputError("_bench_cpp: unknown call " + what);
            }
          }
          seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        }
        return py::make_tuple(seconds, sink);
      },
      py::arg("what"), py::arg("rows"), py::arg("vector"), py::arg("repeats"),
      "Internal (bench/python): `repeats` C++ calls of `what` (rays, is_nonzero, contains, "
      "is_form_closed) on face{rows}; returns (seconds in all, a checksum).");
}

}  // namespace polycone::python
