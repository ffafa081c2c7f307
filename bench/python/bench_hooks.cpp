// For bench/python: the same calls as the Python API makes, timed in a C++ loop in the same
// process, so that the benchmark can report what the Python layer adds per call. A module of
// its own (`import _polycone_bench`, built beside the package in build/python when the
// benchmarks and the Python module are built), never shipped in the polycone package.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <string>
#include <vector>

#include "polycone/analysis/form_closure_test.hpp"
#include "polycone/cone/cone.hpp"
#include "polycone/cone/decisions.hpp"
#include "polycone/core/errors.hpp"

namespace py = pybind11;

namespace {

polycone::Vector to_vector(const std::vector<long long>& v) {
  polycone::Vector out;
  out.reserve(v.size());
  for (long long x : v) out.emplace_back(static_cast<long>(x));
  return out;
}

py::tuple time_calls(const std::string& what, const std::vector<std::vector<long long>>& rows,
                     const std::vector<long long>& vector, std::size_t repeats) {
  if (rows.empty()) throw polycone::InputError("rows: empty");
  const std::size_t dim = rows.front().size();
  polycone::Matrix m;
  for (const auto& r : rows) {
    if (r.size() != dim) throw polycone::InputError("rows: rows of different lengths");
    m.push_back(to_vector(r));
  }
  const polycone::FaceForm face{dim, m, {}};
  const polycone::Vector v = to_vector(vector);
  std::size_t sink = 0;  // keeps the results alive to the compiler
  double seconds = 0;
  {
    py::gil_scoped_release release;
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t k = 0; k < repeats; ++k) {
      if (what == "rays") {
        sink += polycone::Cone::from_face(face).span().rays.size();
      } else if (what == "is_nonzero") {
        sink += polycone::is_nonzero(polycone::Cone::from_face(face)).nonzero;
      } else if (what == "contains") {
        sink += polycone::contains(polycone::Cone::from_face(face), v).contains;
      } else if (what == "is_form_closed") {
        sink += polycone::is_form_closed(face.inequalities, dim);
      } else {
        throw polycone::InputError("time_calls: unknown call " + what);
      }
    }
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return py::make_tuple(seconds, sink);
}

}  // namespace

PYBIND11_MODULE(_polycone_bench, m) {
  py::register_exception<polycone::InputError>(m, "InputError", PyExc_ValueError);
  m.def("time_calls", &time_calls, py::arg("what"), py::arg("rows"), py::arg("vector"),
        py::arg("repeats"),
        "`repeats` C++ calls of `what` (rays, is_nonzero, contains, is_form_closed) on "
        "face{rows} (integers); returns (seconds in all, a checksum).");
}
