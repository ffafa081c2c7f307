// polycone._polycone: the compiled part of `import polycone` (pybind11). The package
// polycone/__init__.py re-exports it with the pure-Python parts (results, Rows, the
// report as a dict, the pycddlib-like shim).
#include <pybind11/pybind11.h>

#include <cerrno>
#include <cstring>
#include <exception>
#include <string>
#include <string_view>

#include "bindings.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "types.hpp"

#ifndef POLYCONE_VERSION
#define POLYCONE_VERSION "unknown"
#endif

namespace polycone::python {

namespace {

// The exception classes live as long as the process (the translator may run at teardown).
PyObject* input_error = nullptr;
PyObject* parse_error = nullptr;
PyObject* limit_error = nullptr;
PyObject* missing_file_error = nullptr;

// The library's errors name their options by key (errors.hpp: the C++ options field); in
// Python the options are keyword arguments: `max_rays=`, `fingers=5`, `time_limit=SECONDS`.
// The keys whose Python spelling is not the field's name: FixtureOptions::pitch and radius
// (synth_fixture's lattice= and locator_radius=), and the CLI's picture option (in Python
// the function assembly_svg).
std::string python_spelling(std::string_view key, std::string_view argument) {
  using namespace std::string_view_literals;
  if (key == "svg") return "assembly_svg()";
  std::string out(key == "pitch" ? "lattice"sv : key == "radius" ? "locator_radius"sv : key);
  out += '=';
  out += argument;
  return out;
}

// A file that does not exist: the readers' ParseError "FILE: cannot open: <strerror(ENOENT)>".
bool is_missing_file(const ParseError& e) {
  return e.line() == 0 && e.fault() == std::string("cannot open: ") + std::strerror(ENOENT);
}

std::string python_message(const std::exception& e) { return spelt_message(e, python_spelling); }

// A ParseError as polycone.ParseError, or polycone.MissingFileError (a FileNotFoundError
// too) for a missing file, with `message`. A file named inside another (a scene's mesh):
// its strerror says where ("No such file or directory (named at scene.json: object.mesh)"),
// which str() shows, as OSError's str() shows strerror and filename.
void set_parse_error(const ParseError& e, const std::string& message) {
  const bool missing = is_missing_file(e);
  PyObject* type = missing ? missing_file_error : parse_error;
  py::object exc =
      py::reinterpret_steal<py::object>(PyObject_CallOneArg(type, py::str(message).ptr()));
  if (!exc) return;  // the call set a Python error already
  exc.attr("file") = e.file();
  exc.attr("line") = e.line();
  exc.attr("fault") = e.fault();
  if (missing) {  // as open() would set them
    std::string reason = std::strerror(ENOENT);
    const std::size_t at = message.find(": " + e.file() + ": ");
    if (at != std::string::npos && at > 0) reason += " (named at " + message.substr(0, at) + ")";
    exc.attr("errno") = ENOENT;
    exc.attr("strerror") = reason;
    exc.attr("filename") = e.file();
  }
  PyErr_SetObject(type, exc.ptr());
}

// The missing-file ParseError nested beneath e (std::throw_with_nested), if that is what it
// holds; it lives as long as the exception object, which the translator holds.
const ParseError* nested_missing_file(const InputError& e) {
  const auto* nested = dynamic_cast<const std::nested_exception*>(&e);
  if (nested == nullptr || !nested->nested_ptr()) return nullptr;
  try {
    std::rethrow_exception(nested->nested_ptr());
  } catch (const ParseError& inner) {
    return is_missing_file(inner) ? &inner : nullptr;
  } catch (...) {
    return nullptr;
  }
}

}  // namespace

Method method_of(const std::string& name) {
  if (name == "auto" || name == "automatic") return Method::automatic;
  if (name == "lp") return Method::lp;
  if (name == "conversion") return Method::conversion;
  throw InputError("method: expected \"auto\", \"lp\" or \"conversion\", got \"" + name + "\"");
}

void bind_errors(py::module_& m) {
  input_error = PyErr_NewExceptionWithDoc(
      "polycone.InputError",
      "Bad input: a wrong dimension, a non-finite number, a malformed file or scene. The "
      "message names the argument and position (\"rows[2][1]: ...\"), or the file and line, or "
      "the JSON path. A ValueError; the CLI's exit code 2.",
      PyExc_ValueError, nullptr);
  parse_error = PyErr_NewExceptionWithDoc(
      "polycone.ParseError",
      "A malformed file (an InputError): the message reads \"FILE:LINE: fault\"; the attributes "
      "file, line (0 when unknown) and fault hold its parts.",
      input_error, nullptr);
  limit_error = PyErr_NewExceptionWithDoc(
      "polycone.LimitError",
      "A documented limit was reached on a correct input (max_rays, max_pieces, the time "
      "limit): the answer is too big or too slow to compute within it. A RuntimeError; the "
      "CLI's exit code 3.",
      PyExc_RuntimeError, nullptr);
  // Both a FileNotFoundError (what Python users catch) and a ParseError (as before).
  const py::tuple missing_bases =
      py::make_tuple(py::handle(PyExc_FileNotFoundError), py::handle(parse_error));
  missing_file_error = PyErr_NewExceptionWithDoc(
      "polycone.MissingFileError",
      "A file that does not exist: a FileNotFoundError (errno ENOENT, filename the path) and a "
      "ParseError (an InputError) whose message reads \"FILE: cannot open: No such file or "
      "directory\".",
      missing_bases.ptr(), nullptr);
  if (!input_error || !parse_error || !limit_error || !missing_file_error)
    throw py::error_already_set();
  m.add_object("InputError", py::handle(input_error));
  m.add_object("ParseError", py::handle(parse_error));
  m.add_object("LimitError", py::handle(limit_error));
  m.add_object("MissingFileError", py::handle(missing_file_error));

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ParseError& e) {
      set_parse_error(e, python_message(e));
    } catch (const InputError& e) {
      // a file named inside a scene (a mesh) that does not exist: the reader's ParseError is
      // nested beneath the message with the JSON path (io/scene_geometry_json.cpp)
      if (const ParseError* inner = nested_missing_file(e)) {
        set_parse_error(*inner, python_message(e));
        return;
      }
      PyErr_SetString(input_error, python_message(e).c_str());
    } catch (const LimitError& e) {
      PyErr_SetString(limit_error, python_message(e).c_str());
    } catch (const Interrupted& e) {  // request_stop(): as Ctrl-C is in Python
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    }
  });
}

}  // namespace polycone::python

namespace py = pybind11;

PYBIND11_MODULE(_polycone, m) {
  namespace pp = polycone::python;
  m.doc() = "The compiled core of polycone; use it through `import polycone`.";
  m.attr("__version__") = POLYCONE_VERSION;
  pp::bind_errors(m);

  m.def(
      "_register_types",
      [](py::kwargs k) {
        pp::PythonTypes& t = pp::types();
        t.fraction = k["Fraction"];
        t.rows = k["Rows"];
        t.nonzero_result = k["NonzeroResult"];
        t.element_result = k["ElementResult"];
        t.subset_result = k["SubsetResult"];
        t.equal_result = k["EqualResult"];
        t.closure_certificate = k["ClosureCertificate"];
        t.form_closure = k["FormClosure"];
        t.force_closure = k["ForceClosure"];
        t.piece = k["Piece"];
        t.displacement_set = k["DisplacementSet"];
        t.cdd_matrix = k["CddMatrix"];
      },
      "Internal: the result classes of polycone/_results.py, handed over at import.");

  m.def("set_time_limit", &polycone::set_time_limit, py::arg("seconds"),
        "Sets a wall-clock deadline `seconds` from now for every computation of the process "
        "(all threads share it, as the CLI's --time-limit): a long conversion, analysis or "
        "decision past it raises LimitError. Replaces an earlier deadline. Raises InputError "
        "unless seconds is a positive finite number. See also the context manager "
        "polycone.time_limit.");
  m.def("clear_time_limit", &polycone::clear_time_limit, "Removes the deadline.");
  m.def("time_limit_seconds", &polycone::time_limit_seconds,
        "The limit last given to set_time_limit, in seconds (0: none).");
  m.def(
      "request_stop", [] { polycone::request_stop(); },
      "Asks every running computation of the process to stop at its next check (every "
      "step of a conversion, every node of a tree): it then raises KeyboardInterrupt. For "
      "another thread to stop a long call (the calls release the GIL). Stays in force "
      "until clear_stop_request().");
  m.def("clear_stop_request", &polycone::clear_stop_request,
        "Forgets request_stop(): computations run again.");

  // A budget of one call (budget.hpp), for the functions' time_limit= and progress=
  // (polycone/__init__.py, _with_budget): run() calls a function with the budget installed in
  // this thread; progress() may be read from another thread while it runs.
  py::class_<polycone::Budget>(m, "_Budget", "Internal: the budget of one call.")
      .def(py::init<>())
      .def("set_time_limit", &polycone::Budget::set_time_limit, py::arg("seconds"))
      .def("set_limit", &polycone::Budget::set_limit, py::arg("key"), py::arg("value"),
           "Overrides the limit of option `key` (e.g. \"max_convex_pieces\") for the call.")
      .def(
          "request_stop", [](polycone::Budget& b) { b.request_stop(); },
          "Stops the call at its next check (it raises KeyboardInterrupt).")
      .def(
          "progress",
          [](const polycone::Budget& b) {
            const polycone::Progress p = b.progress();
            return py::make_tuple(p.stage != nullptr ? py::object(py::str(p.stage)) : py::none(),
                                  p.done, p.expected);
          },
          "(stage or None, done, expected): the call's progress now.")
      .def(
          "run",
          [](polycone::Budget& b, const py::function& f, const py::args& args) {
            const polycone::BudgetScope scope(b);
            return f(*args);
          },
          "f(*args) with this budget installed in the calling thread.");

  pp::bind_cones(m);
  pp::bind_cdd(m);
  pp::bind_scenes(m);
  pp::bind_analyses(m);
  pp::bind_assembly(m);
  pp::bind_polytopes(m);
  pp::bind_pictures(m);
}
