// polycone.Cone: the two forms, the polar, the operations and the decisions with their
// certificates; and the functions behind polycone.ConeUnion.
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <sstream>

#include "bindings.hpp"
#include "cone_object.hpp"
#include "convert.hpp"
#include "polycone/cone/cone_union.hpp"
#include "polycone/cone/decisions.hpp"
#include "polycone/cone/operations.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/picture/svg.hpp"
#include "types.hpp"

namespace polycone::python {

namespace {

using ConePtr = std::unique_ptr<ConeObject>;

ConePtr make(Cone c) { return std::make_unique<ConeObject>(std::move(c)); }

ConversionOptions conversion_options(std::size_t max_rays) {
  if (max_rays == 0) throw InputError("max_rays: expected a positive number of rays, got 0");
  ConversionOptions o;
  o.max_rays = max_rays;
  return o;
}

std::optional<std::size_t> dim_arg(py::handle dim) {
  if (dim.is_none()) return std::nullopt;
  const Integer d = to_integer(dim, Where{"dim"});
  if (d < 0 || d > 1000000)
    throw InputError("dim: expected a dimension from 0 to 1000000, got " + d.get_str());
  return d.get_ui();
}

std::size_t require_dim(const std::optional<std::size_t>& dim, const char* what) {
  if (!dim)
    throw InputError(std::string(what) + ": no vectors, so the dimension is unknown: give dim=");
  return *dim;
}

ConePtr from_face(py::handle rows, py::handle equalities, py::handle dim, py::handle rationalize,
                  py::handle tolerance, std::size_t max_rays) {
  const NumberPolicy policy = NumberPolicy::from(rationalize, tolerance);
  std::optional<std::size_t> d = dim_arg(dim);
  FaceForm f;
  f.inequalities = to_integer_matrix(rows, policy, "rows", d);
  f.equalities = to_integer_matrix(equalities, policy, "equalities", d);
  f.dim = require_dim(d, "rows");
  Cone c = Cone::from_face(std::move(f));
  c.set_conversion_options(conversion_options(max_rays));
  return make(std::move(c));
}

ConePtr from_span(py::handle rays, py::handle lines, py::handle dim, py::handle rationalize,
                  py::handle tolerance, std::size_t max_rays) {
  const NumberPolicy policy = NumberPolicy::from(rationalize, tolerance);
  std::optional<std::size_t> d = dim_arg(dim);
  SpanForm s;
  s.rays = to_integer_matrix(rays, policy, "rays", d);
  s.lines = to_integer_matrix(lines, policy, "lines", d);
  s.dim = require_dim(d, "rays");
  Cone c = Cone::from_span(std::move(s));
  c.set_conversion_options(conversion_options(max_rays));
  return make(std::move(c));
}

py::object dict_get(const py::dict& d, const char* key) {
  return d.contains(key) ? py::object(d[key]) : py::object(py::list());
}

ConePtr from_dict(const py::dict& d, py::handle dim, py::handle rationalize, py::handle tolerance) {
  for (auto item : d) {
    const std::string key = py::str(item.first).cast<std::string>();
    if (key != "rays" && key != "lines" && key != "faces" && key != "equalities")
      throw InputError("Cone.from_dict: unknown key \"" + key +
                       "\" (expected \"rays\", \"lines\", \"faces\", \"equalities\")");
  }
  const py::object rays = dict_get(d, "rays"), lines = dict_get(d, "lines");
  if (py::len(rays) > 0 || py::len(lines) > 0 ||
      (!d.contains("faces") && !d.contains("equalities")))
    return from_span(rays, lines, dim, rationalize, tolerance, ConversionOptions{}.max_rays);
  return from_face(dict_get(d, "faces"), dict_get(d, "equalities"), dim, rationalize, tolerance,
                   ConversionOptions{}.max_rays);
}

std::string plural(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string repr(ConeObject& c) {
  const auto [face, span] = c.stored();
  std::ostringstream s;
  s << "<polycone.Cone in R^" << c.dim();
  if (span)
    s << ": span form, " << plural(span->rays.size(), "ray", "rays") << ", "
      << plural(span->lines.size(), "line", "lines");
  if (face)
    s << (span ? "; " : ": ") << "face form, "
      << plural(face->inequalities.size(), "inequality", "inequalities") << ", "
      << plural(face->equalities.size(), "equality", "equalities");
  s << ">";
  return s.str();
}

void require_same_dim(const ConeObject& a, const ConeObject& b, const char* what) {
  if (a.dim() != b.dim())
    throw InputError(std::string(what) + ": the cones live in R^" + std::to_string(a.dim()) +
                     " and R^" + std::to_string(b.dim()));
}

// ---- results ----

py::object element_result(const ElementResult& r, const Integer& scale, std::size_t dim) {
  // the vector was scaled by `scale` into integers: divide the coefficients back
  std::vector<Rational> rays = r.ray_coefficients, lines = r.line_coefficients;
  for (auto& x : rays) x /= scale;
  for (auto& x : lines) x /= scale;
  const PythonTypes& t = registered_types();
  return t.element_result(r.contains, to_rows(r.generators.rays, dim),
                          to_rows(r.generators.lines, dim), to_python(rays), to_python(lines),
                          to_python(r.separating));
}

py::object subset_result(const SubsetResult& r) {
  return registered_types().subset_result(r.subset, to_python(r.witness), to_python(r.separating));
}

py::object equal_result(const EqualResult& r) {
  return registered_types().equal_result(
      r.equal, r.a_not_in_b, r.equal ? py::object(py::none()) : subset_result(r.counterexample));
}

// ---- unions: the pieces are copied (each under its own lock), then the union computes
// without the GIL ----

ConeUnion union_of(const py::sequence& pieces, std::size_t dim) {
  std::vector<Cone> cones;
  cones.reserve(py::len(pieces));
  for (auto p : pieces) {
    ConeObject& c = p.cast<ConeObject&>();
    if (c.dim() != dim)
      throw InputError("ConeUnion: a piece lives in R^" + std::to_string(c.dim()) +
                       ", the union in R^" + std::to_string(dim));
    cones.push_back(c.copy());
  }
  return ConeUnion(dim, std::move(cones));
}

}  // namespace

py::object to_python(const NonzeroResult& r, std::size_t dim) {
  return registered_types().nonzero_result(
      r.nonzero, to_python(r.element), to_rows(r.rows.inequalities, dim),
      to_python(r.inequality_multipliers), to_rows(r.rows.equalities, dim),
      to_python(r.equality_multipliers));
}

void bind_cones(py::module_& m) {
  const std::size_t default_max_rays = ConversionOptions{}.max_rays;
  py::class_<ConeObject> cone(m, "Cone", R"doc(
A polyhedral convex cone, exact, held in face form, span form, or both.

    face{a_1..a_m} = {x | a_i . x <= 0, e_j . x = 0}
    span{u_1..u_k} + lin{l_1..l_r}

Build one with Cone.from_face, Cone.from_span, Cone.zero, Cone.whole_space or
Cone.from_dict. The form it lacks is computed on first use (exact double description) and
kept; the properties rays/lines/faces/equalities give the minimal, canonical forms as
polycone.Rows of Python ints (primitive integer vectors: equal cones give equal lists).
A Cone is immutable and safe to share between threads; long computations release the GIL.)doc");

  cone.attr("__module__") = "polycone";  // shown as polycone.Cone (and pickled under that name)
  cone.def(py::init([](const py::args& args, const py::kwargs& kwargs) -> ConePtr {
             throw py::type_error(
                 "Cone() is not built from arguments" + called_with(args, kwargs) +
                 ": use Cone.from_span(rays) for the nonnegative combinations of the rays, "
                 "Cone.from_face(rows) for {x | a . x <= 0 for each row a}, Cone.zero(dim), "
                 "Cone.whole_space(dim) or Cone.from_dict(d)");
           }),
           "Not a constructor: raises TypeError naming Cone.from_span, Cone.from_face, "
           "Cone.zero, Cone.whole_space and Cone.from_dict.");
  cone.def_static("from_face", &from_face, py::arg("rows"), py::arg("equalities") = py::tuple(),
                  py::kw_only(), py::arg("dim") = py::none(), py::arg("rationalize") = py::none(),
                  py::arg("tolerance") = py::none(), py::arg("max_rays") = default_max_rays,
                  R"doc(face{rows} = {x | a . x <= 0 for each row a, e . x = 0 for each equality e}.

rows, equalities: lists of vectors or 2-D numpy arrays of ints (any integer dtype), floats
(read exactly, or as `rationalize` says), Fractions, Decimals or strings ("3/2", "0.1").
No rows at all is the whole space: give dim= when there are no vectors.
rationalize: None (floats exact), a positive int N (each float snapped to the closest
fraction with denominator <= N), or "decimal" (each float read as its shortest decimal,
so 0.1 is 1/10).
tolerance: None (the default: floats exact) or a relative tolerance such as
polycone.DEFAULT_TOLERANCE (1e-9), as the polytope functions read floats: in each vector the
floats within tolerance * (its largest magnitude) of one another, chained, are one value,
the shortest decimal of the group's middle member (so 0.1 is 1/10 and rounding noise is
gone). Ints, Fractions, Decimals and strings are exact with or without it; rationalize,
when given, decides instead.
max_rays: the conversions this cone performs stop with LimitError past that many rays.
Raises InputError naming the position of a bad entry ("rows[2][1]: nan is not a finite number").)doc");
  cone.def_static(
      "from_span", &from_span, py::arg("rays"), py::arg("lines") = py::tuple(), py::kw_only(),
      py::arg("dim") = py::none(), py::arg("rationalize") = py::none(),
      py::arg("tolerance") = py::none(), py::arg("max_rays") = default_max_rays,
      R"doc(span{rays} + lin{lines}: nonnegative combinations of the rays plus any combination
of the lines. No vectors at all is the cone {0} (give dim=). Inputs as for from_face.)doc");
  cone.def_static(
      "zero", [](std::size_t dim) { return make(Cone::zero(dim)); }, py::arg("dim"),
      "The cone {0} of R^dim.");
  cone.def_static(
      "whole_space", [](std::size_t dim) { return make(Cone::whole_space(dim)); }, py::arg("dim"),
      "The whole space R^dim.");
  cone.def_static(
      "from_dict", &from_dict, py::arg("d"), py::kw_only(), py::arg("dim") = py::none(),
      py::arg("rationalize") = py::none(), py::arg("tolerance") = py::none(),
      R"doc(A cone from the report's object {"rays", "lines", "faces", "equalities"} (any of the
keys; the span form is used when it has a vector, else the face form).)doc");

  cone.def_property_readonly("dim", &ConeObject::dim,
                             "The ambient dimension n (the cone lies in R^n).");
  cone.def_property_readonly(
      "rays", [](ConeObject& c) { return to_rows(c.span().rays, c.dim()); },
      "The extreme rays of the minimal span form (modulo the lineality space), canonical.");
  cone.def_property_readonly(
      "lines", [](ConeObject& c) { return to_rows(c.span().lines, c.dim()); },
      "A canonical basis of the lineality space (the minimal span form's lines).");
  cone.def_property_readonly(
      "faces", [](ConeObject& c) { return to_rows(c.face().inequalities, c.dim()); },
      "One row a per facet (a . x <= 0) of the minimal face form, canonical.");
  cone.def_property_readonly(
      "equalities", [](ConeObject& c) { return to_rows(c.face().equalities, c.dim()); },
      "A canonical basis of the implicit equalities (e . x = 0) of the minimal face form.");
  cone.def_property_readonly(
      "has_face_form", [](ConeObject& c) { return c.stored().first.has_value(); },
      "Does the cone hold a face form now (given, or computed and kept)? Computes nothing.");
  cone.def_property_readonly(
      "has_span_form", [](ConeObject& c) { return c.stored().second.has_value(); },
      "Does the cone hold a span form now? Computes nothing.");
  cone.def(
      "stored_forms",
      [](ConeObject& c) {
        const auto [face, span] = c.stored();
        py::dict d;
        if (face)
          d["faces"] = to_rows(face->inequalities, c.dim()),
          d["equalities"] = to_rows(face->equalities, c.dim());
        if (span)
          d["rays"] = to_rows(span->rays, c.dim()), d["lines"] = to_rows(span->lines, c.dim());
        return d;
      },
      "The forms held now, as given or computed, minimal or not (a dict with the keys of the "
      "forms held). Computes nothing.");

  cone.def(
      "polar",
      [](ConeObject& c) { return make(c.compute([](const Cone& x) { return x.polar(); })); },
      "The polar X* = {y | x . y <= 0 for all x in X} (eq. 18-19): the same vectors in the other "
      "form, no computation (face{a}* = span{a}).");
  cone.def(
      "intersection",
      [](ConeObject& a, ConeObject& b) {
        require_same_dim(a, b, "intersection");
        return make(ConeObject::compute(
            a, b, [](const Cone& x, const Cone& y) { return polycone::intersection(x, y); }));
      },
      py::arg("other"), "A n B = face{rows of A, rows of B} (eq. 21). Also `a & b`.");
  cone.def(
      "__and__",
      [](ConeObject& a, ConeObject& b) {
        require_same_dim(a, b, "intersection");
        return make(ConeObject::compute(
            a, b, [](const Cone& x, const Cone& y) { return polycone::intersection(x, y); }));
      },
      py::is_operator());
  cone.def(
      "convex_sum",
      [](ConeObject& a, ConeObject& b) {
        require_same_dim(a, b, "convex_sum");
        return make(ConeObject::compute(
            a, b, [](const Cone& x, const Cone& y) { return polycone::convex_sum(x, y); }));
      },
      py::arg("other"), "A + B = span{vectors of A, vectors of B} (eq. 22). Also `a + b`.");
  cone.def(
      "__add__",
      [](ConeObject& a, ConeObject& b) {
        require_same_dim(a, b, "convex_sum");
        return make(ConeObject::compute(
            a, b, [](const Cone& x, const Cone& y) { return polycone::convex_sum(x, y); }));
      },
      py::is_operator());
  cone.def(
      "projection",
      [](ConeObject& c, const std::vector<std::size_t>& coordinates) {
        return make(c.compute([&](const Cone& x) { return polycone::projection(x, coordinates); }));
      },
      py::arg("coordinates"),
      "The image under x -> (x_k for k in coordinates), 0-based: elimination of the other "
      "coordinates. Raises InputError on an index out of range or repeated.");

  cone.def_property_readonly(
      "dimension",
      [](ConeObject& c) { return c.compute([](const Cone& x) { return polycone::dimension(x); }); },
      "The dimension of the cone's linear hull.");
  cone.def_property_readonly(
      "lineality_space",
      [](ConeObject& c) {
        return to_rows(c.compute([](const Cone& x) { return polycone::lineality_space(x); }),
                       c.dim());
      },
      "A canonical basis of the largest linear subspace in the cone.");
  cone.def_property_readonly(
      "is_pointed",
      [](ConeObject& c) {
        return c.compute([](const Cone& x) { return polycone::is_pointed(x); });
      },
      "Does the cone contain no line?");
  cone.def_property_readonly(
      "relative_interior_point",
      [](ConeObject& c) {
        return to_python(
            c.compute([](const Cone& x) { return polycone::relative_interior_point(x); }));
      },
      "A point of the relative interior (the sum of the rays, primitive); 0 for a subspace.");

  cone.def(
      "is_nonzero",
      [](ConeObject& c, const std::string& method) {
        const Method mth = method_of(method);
        return to_python(c.compute([&](const Cone& x) { return polycone::is_nonzero(x, mth); }),
                         c.dim());
      },
      py::arg("method") = "auto", R"doc(NONZERO: does the cone hold an element other than 0?

Returns a NonzeroResult (true in a boolean context when nonzero): `element`, a nonzero
element; or, for the cone {0}, Gordan's certificate: positive `multipliers` y on `rows` and
`equality_multipliers` z on `equality_rows` with sum y_i a_i + sum z_j e_j = 0, the rows of
rank n. method: "auto", "lp" or "conversion".)doc");
  cone.def(
      "contains",
      [](ConeObject& c, py::handle vector, const std::string& method, py::handle rationalize,
         py::handle tolerance) {
        const Method mth = method_of(method);
        const std::vector<Rational> r = to_rational_vector(
            vector, NumberPolicy::from(rationalize, tolerance), Where{"vector"}, c.dim());
        Integer scale;
        const Vector v = scale_to_integers(r, &scale);
        const ElementResult res =
            c.compute([&](const Cone& x) { return polycone::contains(x, v, mth); });
        return element_result(res, scale, c.dim());
      },
      py::arg("vector"), py::arg("method") = "auto", py::kw_only(),
      py::arg("rationalize") = py::none(), py::arg("tolerance") = py::none(),
      R"doc(ELEMENT: is the vector in the cone?

Returns an ElementResult (true in a boolean context when contained): when decided on a span
form, Fraction coefficients with vector = sum ray_coefficients[i] * rays[i] +
sum line_coefficients[j] * lines[j], every ray coefficient >= 0 (the generators are given
in the result); decided on a face form, no coefficients (every row holds). When not
contained: `separating`, a face vector a of the cone with a . vector > 0.
`x in cone` gives the bare bool.)doc");
  cone.def(
      "__contains__",
      [](ConeObject& c, py::handle vector) {
        const Vector v =
            scale_to_integers(to_rational_vector(vector, NumberPolicy{}, Where{"vector"}, c.dim()));
        return c.compute(
            [&](const Cone& x) { return polycone::contains(x, v, Method::automatic).contains; });
      },
      py::arg("vector"));
  cone.def(
      "is_subset",
      [](ConeObject& a, ConeObject& b, const std::string& method) {
        require_same_dim(a, b, "is_subset");
        const Method mth = method_of(method);
        return subset_result(ConeObject::compute(
            a, b, [&](const Cone& x, const Cone& y) { return polycone::is_subset(x, y, mth); }));
      },
      py::arg("other"), py::arg("method") = "auto",
      "SUBSET: is this cone contained in `other`? A SubsetResult; when not, `witness`, an element "
      "of this cone, and `separating`, a face vector of other with separating . witness > 0.");
  cone.def(
      "equals",
      [](ConeObject& a, ConeObject& b, const std::string& method) {
        require_same_dim(a, b, "equals");
        const Method mth = method_of(method);
        return equal_result(ConeObject::compute(
            a, b, [&](const Cone& x, const Cone& y) { return polycone::equals(x, y, mth); }));
      },
      py::arg("other"), py::arg("method") = "auto",
      "A = B as two inclusions: an EqualResult; when not equal, `a_not_in_b` says which "
      "inclusion fails and `counterexample` is its SubsetResult. `a == b` gives the bare bool.");
  cone.def(
      "__eq__",
      [](ConeObject& a, py::object other) -> py::object {
        if (!py::isinstance<ConeObject>(other))
          return py::reinterpret_borrow<py::object>(Py_NotImplemented);
        ConeObject& b = other.cast<ConeObject&>();
        if (a.dim() != b.dim()) return py::bool_(false);
        return py::bool_(ConeObject::compute(
            a, b, [](const Cone& x, const Cone& y) { return polycone::equals(x, y).equal; }));
      },
      py::is_operator());
  cone.def("__hash__", [](ConeObject& c) {
    // equal cones have the same canonical minimal span form
    const SpanForm& s = c.span();
    std::size_t h = std::hash<std::size_t>{}(c.dim());
    for (const Matrix* vectors : {&s.rays, &s.lines}) {
      h = h * 1000003u ^ vectors->size();
      for (const auto& v : *vectors)
        for (const auto& x : v) h = h * 1000003u ^ std::hash<std::string>{}(x.get_str(16));
    }
    return h;
  });
  cone.def("__repr__", &repr);
  cone.def(
      "svg",
      [](ConeObject& c, const std::string& label) {
        std::ostringstream out;
        c.compute([&](const Cone& x) {
          picture::write_cone_svg(out, x, label);
          return 0;
        });
        return out.str();
      },
      py::arg("label") = "",
      "A picture of a cone of R^2 or R^3 beside its polar (the paper's Fig. 4), as SVG text "
      "(what `polycone plot` writes). Raises InputError in other dimensions.");
  cone.def(py::pickle(
      [](ConeObject& c) {
        const auto [face, span] = c.stored();
        if (span)
          return py::make_tuple(c.dim(), "span", to_rows(span->rays, c.dim()),
                                to_rows(span->lines, c.dim()));
        return py::make_tuple(c.dim(), "face", to_rows(face->inequalities, c.dim()),
                              to_rows(face->equalities, c.dim()));
      },
      [](const py::tuple& t) {
        const py::object dim = t[0];
        if (t[1].cast<std::string>() == "span")
          return from_span(t[2], t[3], dim, py::none(), py::none(), ConversionOptions{}.max_rays);
        return from_face(t[2], t[3], dim, py::none(), py::none(), ConversionOptions{}.max_rays);
      }));

  // ---- unions (polycone.ConeUnion, in _union.py, calls these) ----
  m.def(
      "_union_is_zero",
      [](const py::sequence& pieces, std::size_t dim, const std::string& method) {
        const Method mth = method_of(method);
        const ConeUnion u = union_of(pieces, dim);
        const ConeUnion::ZeroResult r = without_gil([&] { return u.is_zero(mth); });
        return py::make_tuple(
            r.zero, r.zero ? py::object(py::none()) : py::object(py::int_(r.nonzero_piece)),
            r.zero ? py::object(py::none()) : to_python(r.certificate, dim));
      },
      py::arg("pieces"), py::arg("dim"), py::arg("method"));
  m.def(
      "_union_find",
      [](const py::sequence& pieces, std::size_t dim, py::handle vector, const std::string& method,
         py::handle rationalize, py::handle tolerance) -> py::object {
        const Method mth = method_of(method);
        const Vector v = scale_to_integers(to_rational_vector(
            vector, NumberPolicy::from(rationalize, tolerance), Where{"vector"}, dim));
        const ConeUnion u = union_of(pieces, dim);
        const std::size_t k = without_gil([&] { return u.find_piece_containing(v, mth); });
        if (k == ConeUnion::npos) return py::none();
        return py::int_(k);
      },
      py::arg("pieces"), py::arg("dim"), py::arg("vector"), py::arg("method"),
      py::arg("rationalize"), py::arg("tolerance") = py::none());
  m.def(
      "_exact_vector",
      [](py::handle vector, py::handle rationalize, py::handle tolerance, const std::string& name) {
        return to_python(
            to_rational_vector(vector, NumberPolicy::from(rationalize, tolerance), Where{name}));
      },
      py::arg("vector"), py::kw_only(), py::arg("rationalize") = py::none(),
      py::arg("tolerance") = py::none(), py::arg("name") = "vector",
      "A vector's numbers as Fractions, read as Cone.from_face reads one row (for polycone.cdd: "
      "the rows of matrix_from_array(..., tolerance=)).");
  m.def(
      "_union_polar",
      [](const py::sequence& pieces, std::size_t dim) {
        const ConeUnion u = union_of(pieces, dim);
        return make(without_gil([&] { return u.polar(); }));
      },
      py::arg("pieces"), py::arg("dim"));
  m.def(
      "_union_convex_hull",
      [](const py::sequence& pieces, std::size_t dim) {
        const ConeUnion u = union_of(pieces, dim);
        return make(without_gil([&] { return u.convex_hull(); }));
      },
      py::arg("pieces"), py::arg("dim"));
  m.def(
      "_union_essential",
      [](const py::sequence& pieces, std::size_t dim, const std::string& method) {
        const Method mth = method_of(method);
        const ConeUnion u = union_of(pieces, dim);
        return to_python(without_gil([&] { return u.essential_pieces(mth); }));
      },
      py::arg("pieces"), py::arg("dim"), py::arg("method"));
}

}  // namespace polycone::python
