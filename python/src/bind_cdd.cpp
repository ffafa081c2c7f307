// cddlib's .ine / .ext files: polycone.CddMatrix <-> CddMatrix, read_cdd (a cone),
// write_cdd, and convert (what `polycone convert` does).
#include <pybind11/stl.h>

#include <algorithm>
#include <cerrno>
#include <fstream>
#include <memory>
#include <sstream>

#include "bindings.hpp"
#include "cone_object.hpp"
#include "convert.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/io/cdd_cone.hpp"
#include "polycone/io/cdd_file.hpp"
#include "types.hpp"

namespace polycone::python {

namespace {

std::string fspath(py::handle path) {
  return py::str(py::module_::import("os").attr("fspath")(path)).cast<std::string>();
}

const char* number_type_name(io::NumberType t) {
  switch (t) {
    case io::NumberType::integer:
      return "integer";
    case io::NumberType::rational:
      return "rational";
    case io::NumberType::real:
      return "real";
  }
  return "rational";
}

py::object to_python(const io::CddMatrix& m) {
  py::list rows;
  for (const auto& r : m.rows) {
    py::list row;
    for (const auto& x : r) row.append(to_python_number(x));
    rows.append(row);
  }
  return registered_types().cdd_matrix(m.representation == io::Representation::H ? "H" : "V", rows,
                                       python::to_python(m.linearity),
                                       number_type_name(m.number_type), m.cols);
}

io::CddMatrix from_python(py::handle obj, const NumberPolicy& policy) {
  io::CddMatrix m;
  const std::string rep = obj.attr("representation").cast<std::string>();
  if (rep != "H" && rep != "V")
    throw InputError("representation: expected \"H\" or \"V\", got \"" + rep + "\"");
  m.representation = rep == "H" ? io::Representation::H : io::Representation::V;
  const std::string type = obj.attr("number_type").cast<std::string>();
  if (type == "integer")
    m.number_type = io::NumberType::integer;
  else if (type == "rational")
    m.number_type = io::NumberType::rational;
  else if (type == "real")
    m.number_type = io::NumberType::real;
  else
    throw InputError("number_type: expected \"integer\", \"rational\" or \"real\", got \"" + type +
                     "\"");
  const py::object cols = obj.attr("cols");
  std::optional<std::size_t> n;
  if (!cols.is_none()) n = cols.cast<std::size_t>();
  const Where where{"rows"};
  for (auto row : obj.attr("rows")) {
    m.rows.push_back(to_rational_vector(row, policy, where.at(m.rows.size()), n));
    if (!n) n = m.rows.back().size();
  }
  if (!n || *n == 0)
    throw InputError(
        "cols: a cdd matrix needs at least one column (give cols= when there are no rows)");
  m.cols = *n;
  for (auto i : obj.attr("linearity")) {
    const Integer k = to_integer(i, Where{"linearity"});
    if (k < 0 || k >= static_cast<long>(m.rows.size()))
      throw InputError("linearity: row index " + k.get_str() + " out of range (0-based, " +
                       std::to_string(m.rows.size()) + " rows)");
    m.linearity.push_back(k.get_ui());
  }
  std::sort(m.linearity.begin(), m.linearity.end());
  m.linearity.erase(std::unique(m.linearity.begin(), m.linearity.end()), m.linearity.end());
  return m;
}

bool in_linearity(const io::CddMatrix& m, std::size_t i) {
  return std::binary_search(m.linearity.begin(), m.linearity.end(), i);
}

// As the CLI's cone commands read a file: the rows that only restate the origin (the V point
// `t 0 .. 0`, t > 0, how {0} is written; the H row `b 0 .. 0`, b > 0, always true) are
// dropped; any other row with a nonzero first entry makes it a polyhedron, refused.
io::CddMatrix homogeneous_part(const io::CddMatrix& m, const std::string& name) {
  io::CddMatrix out = m;
  out.rows.clear();
  out.linearity.clear();
  for (std::size_t i = 0; i < m.rows.size(); ++i) {
    const std::vector<Rational>& row = m.rows[i];
    if (row.empty() || sgn(row.front()) == 0) {
      if (in_linearity(m, i)) out.linearity.push_back(out.rows.size());
      out.rows.push_back(row);
      continue;
    }
    const bool origin =
        sgn(row.front()) > 0 && !in_linearity(m, i) &&
        std::all_of(row.begin() + 1, row.end(), [](const Rational& x) { return sgn(x) == 0; });
    if (!origin)
      throw InputError(
          name +
          ": expected a cone (homogeneous cdd file: first column all zero); polytopes and "
          "polyhedra are for polycone.convert, or read_cdd(..., homogenize=True) (row " +
          std::to_string(i + 1) + " begins with " + row.front().get_str() + ")");
  }
  return out;
}

std::unique_ptr<ConeObject> cone_of(const io::CddMatrix& in, const std::string& name,
                                    bool homogenize) {
  const io::CddMatrix m = homogenize ? in : homogeneous_part(in, name);
  try {
    if (m.representation == io::Representation::H)
      return std::make_unique<ConeObject>(Cone::from_face(io::face_form_of(m)));
    return std::make_unique<ConeObject>(Cone::from_span(io::span_form_of(m)));
  } catch (const ParseError&) {
    throw;
  } catch (const InputError& e) {
    throw InputError(name + ": " + e.what());
  }
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (out) {
    out << text;
    out.close();
  }
  if (!out) {  // an OSError with errno and the file name, as open() raises
    PyErr_SetFromErrnoWithFilename(PyExc_OSError, path.c_str());
    throw py::error_already_set();
  }
}

}  // namespace

void bind_cdd(py::module_& m) {
  m.def(
      "_read_cdd_matrix",
      [](py::handle path) {
        const std::string p = fspath(path);
        io::CddMatrix mat;
        {
          py::gil_scoped_release release;
          mat = io::read_cdd_file(p);
        }
        return to_python(mat);
      },
      py::arg("path"));
  m.def(
      "_parse_cdd",
      [](const std::string& text, const std::string& source) {
        std::istringstream in(text);
        return to_python(io::read_cdd(in, source));
      },
      py::arg("text"), py::arg("source"));
  m.def(
      "_cdd_to_string",
      [](py::handle obj) { return io::to_cdd_string(from_python(obj, NumberPolicy{})); },
      py::arg("matrix"));
  m.def(
      "_convert",
      [](py::handle obj, bool use_float, std::size_t max_rays, py::handle rationalize,
         const std::string& method, unsigned threads, py::handle tolerance) {
        const io::CddMatrix in = from_python(obj, NumberPolicy::from(rationalize, tolerance));
        if (max_rays == 0) throw InputError("max_rays: expected a positive number of rays, got 0");
        if (method != "auto" && method != "dd" && method != "rs")
          throw InputError("method: expected 'auto', 'dd' or 'rs', got '" + method + "'");
        if (threads == 0 || threads > 256)
          throw InputError("threads: expected 1 to 256, got " + std::to_string(threads));
        const ConversionMethod how = method == "dd"   ? ConversionMethod::double_description
                                     : method == "rs" ? ConversionMethod::reverse_search
                                                      : ConversionMethod::automatic;
        io::CddMatrix out;
        {
          py::gil_scoped_release release;
          if (use_float) {
            // as `polycone convert --float`: the double answer once verified, else the exact one
            FloatOptions o;
            o.max_rays = max_rays;
            ConversionOptions exact;
            exact.max_rays = max_rays;
            exact.method = how;
            exact.threads = threads;
            out = io::convert_float_verified(in, o, exact, nullptr);
          } else {
            ConversionOptions o;
            o.max_rays = max_rays;
            o.method = how;
            o.threads = threads;
            out = convert(in, o);
          }
        }
        return to_python(out);
      },
      py::arg("matrix"), py::arg("use_float"), py::arg("max_rays"), py::arg("rationalize"),
      py::arg("method") = "auto", py::arg("threads") = 1u, py::arg("tolerance") = py::none());
  // polycone.cdd's LP (linprog_solve, redundant, implicit_linearity, ...): rows b a read
  // b + a.x >= 0 (= 0 in linearity), the objective c_0 + c.x, solved exactly by
  // io::solve_cdd_lp. Returns (status, x, value, y, direction), status "optimal",
  // "infeasible" or "unbounded" (the fields as CddLpResult's).
  m.def(
      "_cdd_lp",
      [](py::handle rows, py::handle linearity, py::handle objective, bool maximize) {
        io::CddMatrix mat;
        mat.representation = io::Representation::H;
        mat.objective = maximize ? io::CddObjective::maximize : io::CddObjective::minimize;
        mat.objective_row = to_rational_vector(objective, NumberPolicy{}, Where{"objective"});
        mat.cols = mat.objective_row.size();
        if (mat.cols == 0) throw InputError("objective: expected at least one number");
        const Where where{"rows"};
        for (auto row : rows)
          mat.rows.push_back(
              to_rational_vector(row, NumberPolicy{}, where.at(mat.rows.size()), mat.cols));
        for (auto i : linearity) {
          const Integer k = to_integer(i, Where{"linearity"});
          if (k < 0 || k >= static_cast<long>(mat.rows.size()))
            throw InputError("linearity: row index " + k.get_str() + " out of range");
          mat.linearity.push_back(k.get_ui());
        }
        std::sort(mat.linearity.begin(), mat.linearity.end());
        mat.linearity.erase(std::unique(mat.linearity.begin(), mat.linearity.end()),
                            mat.linearity.end());
        io::CddLpResult r;
        {
          py::gil_scoped_release release;
          r = io::solve_cdd_lp(mat);
        }
        const char* status = r.status == lp::Status::optimal      ? "optimal"
                             : r.status == lp::Status::infeasible ? "infeasible"
                                                                  : "unbounded";
        return py::make_tuple(status, python::to_python(r.x), to_python_number(r.value),
                              python::to_python(r.y), python::to_python(r.direction));
      },
      py::arg("rows"), py::arg("linearity"), py::arg("objective"), py::arg("maximize"));
  m.def(
      "_cone_of_matrix",
      [](py::handle obj, bool homogenize, py::handle rationalize, py::handle tolerance) {
        return cone_of(from_python(obj, NumberPolicy::from(rationalize, tolerance)), "matrix",
                       homogenize);
      },
      py::arg("matrix"), py::arg("homogenize"), py::arg("rationalize"),
      py::arg("tolerance") = py::none());
  m.def(
      "read_cdd",
      [](py::handle path, bool homogenize) {
        const std::string p = fspath(path);
        io::CddMatrix mat;
        {
          py::gil_scoped_release release;
          mat = io::read_cdd_file(p);
        }
        return cone_of(mat, p, homogenize);
      },
      py::arg("path"), py::kw_only(), py::arg("homogenize") = false,
      R"doc(Reads a cdd file (.ine: face form, .ext: span form) as a Cone, as the CLI's cone commands do.

The file must be homogeneous (first column all zero); the rows that only restate the origin
(the V point `1 0 .. 0` that writes the cone {0}, an H row `b 0 .. 0` with b > 0) are
dropped. A polytope or polyhedron raises InputError, unless homogenize=True: then the
cone of its homogenization, as cddlib converts it (H: with y0 >= 0 added). For the matrix
itself use read_cdd_matrix. Raises ParseError (an InputError) "FILE:LINE: fault".)doc");
  m.def(
      "write_cdd",
      [](ConeObject& c, py::handle path, py::handle form) -> py::object {
        std::string which;
        if (form.is_none()) {
          which = c.stored().first ? "face" : "span";
        } else {
          which = form.cast<std::string>();
          if (which != "face" && which != "span")
            throw InputError("form: expected \"face\" (an H file) or \"span\" (a V file), got \"" +
                             which + "\"");
        }
        const std::string text = which == "face"
                                     ? io::to_cdd_string(io::cdd_matrix_of(c.face(), true))
                                     : io::to_cdd_string(io::cdd_matrix_of(c.span(), true));
        if (path.is_none()) return py::str(text);
        write_text(fspath(path), text);
        return py::none();
      },
      py::arg("cone"), py::arg("path") = py::none(), py::kw_only(), py::arg("form") = py::none(),
      R"doc(Writes the cone's minimal face form as an H file (form="face") or its minimal span form
as a V file (form="span"); by default the form the cone holds (face when it holds both).
Returns the text when path is None, else writes the file. The bytes are those the CLI
writes for the same cone.)doc");
}

}  // namespace polycone::python
