// polycone.Scene: from a dict (written as the JSON a scene file holds, then read by the
// library's own reader, so a dict and a file mean the same and fail with the same
// messages), from JSON text, from a file, or from numpy arrays of points and normals.
#include <pybind11/stl.h>

#include <algorithm>
#include <cstring>
#include <sstream>

#include "bindings.hpp"
#include "convert.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/io/json_text.hpp"
#include "polycone/io/scene_json.hpp"
#include "scene_object.hpp"
#include "types.hpp"

namespace polycone::python {

namespace {

// ---- a Python value as JSON text, numbers exact ----

void write_json_string(std::string& out, const std::string& s) { out += io::json_string(s); }

// An integer as a JSON integer; a fraction whose denominator is 2^a 5^b (every double) as
// its exact decimal, which the reader takes back exactly; any other fraction as "p/q".
void write_json_number(std::string& out, const Rational& x) {
  if (x.get_den() == 1) {
    out += x.get_num().get_str();
    return;
  }
  Integer rest = x.get_den();
  const unsigned long twos = mpz_scan1(rest.get_mpz_t(), 0);
  mpz_tdiv_q_2exp(rest.get_mpz_t(), rest.get_mpz_t(), twos);
  const Integer five = 5;
  const unsigned long fives = mpz_remove(rest.get_mpz_t(), rest.get_mpz_t(), five.get_mpz_t());
  if (rest != 1) {
    write_json_string(out, x.get_str());
    return;
  }
  // x = num / (2^a 5^b) = num * 2^(k-a) * 5^(k-b) / 10^k, k = max(a, b)
  const unsigned long k = std::max(twos, fives);
  Integer scaled = abs(x.get_num());
  Integer factor;
  mpz_ui_pow_ui(factor.get_mpz_t(), 2, k - twos);
  scaled *= factor;
  mpz_ui_pow_ui(factor.get_mpz_t(), 5, k - fives);
  scaled *= factor;
  std::string digits = scaled.get_str();
  if (digits.size() <= k) digits.insert(0, k + 1 - digits.size(), '0');
  if (sgn(x) < 0) out += '-';
  out.append(digits, 0, digits.size() - k);
  out += '.';
  out.append(digits, digits.size() - k, k);
}

std::string child(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}
std::string item(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

// A list, tuple or 1-D array of numbers alone (no text, no nesting, no None or bool): the
// scope `tolerance=` settles together.
bool numbers_only(py::handle obj) {
  if (is_numpy_array(obj)) {
    if (py::len(obj.attr("shape")) != 1) return false;
    const std::string kind = py::str(obj.attr("dtype").attr("kind")).cast<std::string>();
    return kind == "i" || kind == "u" || kind == "f";
  }
  for (auto x : obj) {
    PyObject* e = x.ptr();
    if (e == Py_None || PyBool_Check(e) || PyUnicode_Check(e) || PyList_Check(e) ||
        PyTuple_Check(e) || PyDict_Check(e) || is_numpy_array(x) ||
        std::strcmp(Py_TYPE(e)->tp_name, "numpy.bool_") == 0)
      return false;
  }
  return true;
}

void write_json(std::string& out, py::handle obj, const NumberPolicy& policy,
                const std::string& path, int depth) {
  if (depth > 1000)
    throw InputError((path.empty() ? "scene" : path) + ": nested more than 1000 deep");
  PyObject* o = obj.ptr();
  if (o == Py_None) {
    out += "null";
  } else if (PyBool_Check(o) || std::strcmp(Py_TYPE(o)->tp_name, "numpy.bool_") == 0) {
    out += PyObject_IsTrue(o) ? "true" : "false";
  } else if (PyUnicode_Check(o)) {
    write_json_string(out, obj.cast<std::string>());
  } else if (PyDict_Check(o)) {
    out += '{';
    bool first = true;
    for (auto kv : py::reinterpret_borrow<py::dict>(obj)) {
      if (!PyUnicode_Check(kv.first.ptr()))
        throw InputError((path.empty() ? "scene" : path) + ": a key must be a string, got " +
                         py::repr(kv.first).cast<std::string>());
      const std::string key = kv.first.cast<std::string>();
      if (!first) out += ',';
      first = false;
      write_json_string(out, key);
      out += ':';
      write_json(out, kv.second, policy, child(path, key), depth + 1);
    }
    out += '}';
  } else if (PyList_Check(o) || PyTuple_Check(o) || is_numpy_array(obj)) {
    if (is_numpy_array(obj) && py::len(obj.attr("shape")) == 0) {  // a 0-d array: its one value
      write_json(out, obj.attr("item")(), policy, path, depth + 1);
      return;
    }
    if (policy.tolerance > 0 && numbers_only(obj)) {  // one scope: a point, a normal, ...
      out += '[';
      std::size_t i = 0;
      for (const Rational& x : to_rational_vector(obj, policy, Where{path})) {
        if (i++) out += ',';
        write_json_number(out, x);
      }
      out += ']';
      return;
    }
    out += '[';
    std::size_t i = 0;
    for (auto x : obj) {
      if (i) out += ',';
      write_json(out, x, policy, item(path, i), depth + 1);
      ++i;
    }
    out += ']';
  } else {
    write_json_number(out, to_rational(obj, policy, Where{path.empty() ? "scene" : path}));
  }
}

// A file read: its contacts derived, its quality frame.
SceneObject scene_object_of(const io::SceneFile& file) {
  return SceneObject{io::scene_with_contacts(file), io::quality_frame(file),
                     io::scene_outline(file),
                     std::make_shared<const geometry::Geometry>(file.geometry)};
}

SceneObject scene_from_dict(py::handle d, py::handle rationalize, py::handle tolerance) {
  return scene_object_of(io::parse_scene(dict_json(d, rationalize, "scene", tolerance), "<dict>"));
}

SceneObject scene_from_file(py::handle path) {
  const std::string p = fspath(path);
  py::gil_scoped_release release;
  return scene_object_of(io::read_scene_file(p));
}

// ---- a Scene as JSON text and as a dict: io's writer (one writer of the scene format) ----

std::string to_json(const SceneObject& s) {
  std::ostringstream out;
  io::write_scene_json(out, s.scene, s.frame, s.outline);
  return out.str();
}

// The writer's text back as Python values, exact: the writer writes integers as JSON
// integers and other numbers as "p/q" strings, which become Fractions under the keys whose
// values are numbers (every other string, a name or a kind, stays a string).
py::object exact_numbers(py::handle v, bool numeric) {
  static const char* const kNumberKeys[] = {"point",   "normal",   "normals",      "friction",
                                            "torsion", "centroid", "torque_scale", "outline"};
  if (PyDict_Check(v.ptr())) {
    py::dict out;
    for (auto kv : py::reinterpret_borrow<py::dict>(v)) {
      const std::string key = kv.first.cast<std::string>();
      const bool number = std::any_of(std::begin(kNumberKeys), std::end(kNumberKeys),
                                      [&](const char* k) { return key == k; });
      out[kv.first] = exact_numbers(kv.second, numeric || number);
    }
    return out;
  }
  if (PyList_Check(v.ptr())) {
    py::list out;
    for (auto x : v) out.append(exact_numbers(x, numeric));
    return out;
  }
  if (numeric && PyUnicode_Check(v.ptr())) {
    Rational x(v.cast<std::string>());
    x.canonicalize();
    return to_python_number(x);
  }
  return py::reinterpret_borrow<py::object>(v);
}

py::dict to_dict(const SceneObject& s) {
  const py::object loads = py::module_::import("json").attr("loads");
  return exact_numbers(loads(to_json(s)), false).cast<py::dict>();
}

// ---- from arrays ----

bool is_vector_like(py::handle obj) {
  return PyList_Check(obj.ptr()) || PyTuple_Check(obj.ptr()) || is_numpy_array(obj);
}

// normals[i]: one normal (a vector of numbers) or several (a list of vectors).
bool holds_several(py::handle entry) {
  if (!is_vector_like(entry) || py::len(entry) == 0) return false;
  if (is_numpy_array(entry)) return py::len(entry.attr("shape")) >= 2;
  return is_vector_like(entry[py::int_(0)]);
}

template <class T, class F>
std::vector<T> per_contact(py::handle value, std::size_t m, const char* name, F&& one) {
  std::vector<T> out;
  if (value.is_none() || PyUnicode_Check(value.ptr()) || !is_vector_like(value)) {
    out.assign(m, one(value, Where{name}));
    return out;
  }
  if (py::len(value) != m)
    throw InputError(std::string(name) + ": expected one value per contact (" + std::to_string(m) +
                     "), got " + std::to_string(py::len(value)));
  std::size_t i = 0;
  for (auto v : value) out.push_back(one(v, Where{name}.at(i++)));
  return out;
}

SceneObject scene_from_arrays(py::handle points, py::handle normals, py::handle space,
                              py::handle combine, py::handle friction, py::handle friction_edges,
                              py::handle names, const std::string& name, py::handle outline,
                              py::handle rationalize, py::handle tolerance) {
  const NumberPolicy policy = NumberPolicy::from(rationalize, tolerance);
  Scene s;
  s.name = name;
  std::optional<std::size_t> k;
  if (!space.is_none()) {
    const std::string sp = space.cast<std::string>();
    if (sp != "planar" && sp != "spatial")
      throw InputError("space: expected \"planar\" or \"spatial\", got \"" + sp + "\"");
    s.space = sp == "planar" ? Space::planar : Space::spatial;
    k = point_dim(s.space);
  }
  std::vector<std::vector<Rational>> pts;
  {
    const py::object seq = py::reinterpret_borrow<py::object>(points);
    if (!is_vector_like(seq)) throw InputError("points: expected a list of points or a 2-D array");
    std::size_t i = 0;
    for (auto p : seq) {
      pts.push_back(to_rational_vector(p, policy, Where{"points"}.at(i++), k));
      if (!k) k = pts.back().size();
    }
  }
  if (!k) throw InputError("points: no points, so the space is unknown: give space=");
  if (*k != 2 && *k != 3)
    throw InputError("points: expected points of 2 (planar) or 3 (spatial) numbers, got " +
                     std::to_string(*k));
  s.space = *k == 2 ? Space::planar : Space::spatial;
  const std::size_t m = pts.size();
  if (!is_vector_like(normals) || py::len(normals) != m)
    throw InputError("normals: expected one normal (or one list of normals) per point (" +
                     std::to_string(m) + ")");
  const std::vector<Combine> combines =
      per_contact<Combine>(combine, m, "combine", [](py::handle v, const Where& w) {
        const std::string c = v.is_none() ? "all" : py::str(v).cast<std::string>();
        if (c != "all" && c != "any")
          throw InputError(w.str() + ": expected \"all\" or \"any\", got \"" + c + "\"");
        return c == "all" ? Combine::all : Combine::any;
      });
  const std::vector<std::optional<Rational>> mus = per_contact<std::optional<Rational>>(
      friction, m, "friction", [&](py::handle v, const Where& w) {
        return v.is_none() ? std::optional<Rational>()
                           : std::optional<Rational>(to_rational(v, policy, w));
      });
  const std::vector<std::string> labels =
      per_contact<std::string>(names, m, "names", [](py::handle v, const Where& w) {
        if (v.is_none()) return std::string();
        if (!PyUnicode_Check(v.ptr())) throw InputError(w.str() + ": expected a string");
        return v.cast<std::string>();
      });
  if (!names.is_none() && PyUnicode_Check(names.ptr()))
    throw InputError("names: expected one name per contact, got the string " +
                     py::repr(names).cast<std::string>());
  std::size_t i = 0;
  for (auto entry : normals) {
    Contact c;
    c.name = labels[i];
    c.point = pts[i];
    const Where where = Where{"normals"}.at(i);
    if (holds_several(entry)) {
      std::size_t j = 0;
      for (auto n : entry) c.normals.push_back(to_rational_vector(n, policy, where.at(j++), k));
    } else {
      c.normals.push_back(to_rational_vector(entry, policy, where, k));
    }
    c.combine = combines[i];
    c.friction = mus[i];
    s.contacts.push_back(std::move(c));
    ++i;
  }
  if (!friction_edges.is_none()) {
    const Integer e = to_integer(friction_edges, Where{"friction_edges"});
    if (e < 3 || e > 1000)
      throw InputError("friction_edges: expected an integer from 3 to 1000, got " + e.get_str());
    s.friction_edges = e.get_ui();
  }
  std::vector<std::vector<Rational>> body;
  if (!outline.is_none()) {
    std::size_t j = 0;
    for (auto p : outline)
      body.push_back(to_rational_vector(p, policy, Where{"outline"}.at(j++), k));
  }
  validate(s);
  QualityFrame frame;
  frame.vertices = body;  // as a file's "outline" gives them (io::quality_frame())
  return SceneObject{std::move(s), std::move(frame), std::move(body)};
}

}  // namespace

std::string dict_json(py::handle d, py::handle rationalize, const char* what,
                      py::handle tolerance) {
  if (!PyDict_Check(d.ptr()))
    throw InputError(std::string(what) + ": expected a dict, got " +
                     py::repr(d).cast<std::string>());
  std::string text;
  write_json(text, d, NumberPolicy::from(rationalize, tolerance), "", 0);
  return text;
}

std::string fspath(py::handle path) {
  return py::str(py::module_::import("os").attr("fspath")(path)).cast<std::string>();
}

const SceneObject& scene_object_arg(py::handle obj, SceneObject& storage) {
  if (py::isinstance<SceneObject>(obj)) return obj.cast<SceneObject&>();
  if (PyDict_Check(obj.ptr())) {
    storage = scene_from_dict(obj, py::none(), py::none());
    return storage;
  }
  if (PyUnicode_Check(obj.ptr()) || PyObject_HasAttrString(obj.ptr(), "__fspath__")) {
    storage = scene_from_file(obj);
    return storage;
  }
  throw py::type_error(
      "scene: expected a polycone.Scene, a dict in the scene file format, or a path; got " +
      py::repr(obj).cast<std::string>());
}

const Scene& scene_arg(py::handle obj, Scene& storage) {
  if (py::isinstance<SceneObject>(obj)) return obj.cast<SceneObject&>().scene;
  SceneObject read;
  storage = std::move(scene_object_arg(obj, read).scene);
  return storage;
}

void bind_scenes(py::module_& m) {
  py::class_<SceneObject> scene(m, "Scene", R"doc(
A body touched at points: each contact has a point x and one or more normals n (pointing
from the body into what it touches), giving d = [n; x cross n] and the constraint
d . dq <= 0. Planar scenes have 3 dof (dx dy dtheta), spatial ones 6.

Build one from a dict in the scene file's JSON format (Scene.from_dict, or pass the dict
to the analyses directly), from JSON text, from a file, or from arrays of points and
normals (Scene.from_arrays). Numbers are exact. Immutable.)doc");

  scene.attr("__module__") = "polycone";
  scene.def(py::init([](const py::args& args, const py::kwargs& kwargs) -> SceneObject {
              throw py::type_error(
                  "Scene() is not built from arguments" + called_with(args, kwargs) +
                  ": use Scene.from_dict(d) (the scene file's JSON as a dict), "
                  "Scene.from_file(path), Scene.from_json(text) or Scene.from_arrays(points, "
                  "normals); the analyses also take the dict or the path itself");
            }),
            "Not a constructor: raises TypeError naming Scene.from_dict, Scene.from_file, "
            "Scene.from_json and Scene.from_arrays.");
  scene.def_static(
      "from_dict",
      [](py::handle d, py::handle rationalize, py::handle tolerance) {
        return scene_from_dict(d, rationalize, tolerance);
      },
      py::arg("d"), py::kw_only(), py::arg("rationalize") = py::none(),
      py::arg("tolerance") = py::none(),
      R"doc(A scene from a dict with the keys of a scene file ({"polycone": 1, "space": ..., "contacts": [...]},
docs/FORMATS.md section 2), checked as a file is: unknown keys, wrong sizes, zero normals
raise InputError naming the JSON path ("<dict>: contacts[2].normal: the normal is zero").

Numbers may be ints, floats, Fractions, numpy scalars or arrays, or strings ("3/2", "0.1").
A float is its exact binary value unless rationalize says otherwise (None, a positive int
N for the closest fraction with denominator <= N, or "decimal" for its shortest decimal)
or tolerance= is given (a relative tolerance such as polycone.DEFAULT_TOLERANCE: in each
list of numbers, a point or a normal, the floats within tolerance * (its largest magnitude)
of one another are one value, the shortest decimal of the group's middle member, as
Cone.from_face reads them; a lone float is its shortest decimal).
A dict read with json.load keeps a file's decimals exact with
json.load(f, parse_float=fractions.Fraction) (or pass the path itself).)doc");
  m.def(
      "_dict_json",
      [](py::handle d, py::handle rationalize, py::handle tolerance) {
        return dict_json(d, rationalize, "scene", tolerance);
      },
      py::arg("d"), py::arg("rationalize"), py::arg("tolerance"),
      "A dict in one of the JSON formats as JSON text, its floats read as rationalize= and "
      "tolerance= say (Scene.from_dict's reading): for the report functions' tolerance=.");
  scene.def_static(
      "from_json",
      [](const std::string& text, const std::string& source) {
        return scene_object_of(io::parse_scene(text, source));
      },
      py::arg("text"), py::kw_only(), py::arg("source") = "<json>",
      "A scene from JSON text, read exactly as `polycone analyze` reads a file (0.1 is 1/10); "
      "`source` names it in messages.");
  scene.def_static(
      "from_file", [](py::handle path) { return scene_from_file(path); }, py::arg("path"),
      "Reads a scene file (JSON, \"polycone\": 1). Raises InputError (ParseError) naming the "
      "file.");
  scene.def_static(
      "from_arrays",
      [](py::handle points, py::handle normals, py::handle space, py::handle combine,
         py::handle friction, py::handle friction_edges, py::handle names, const std::string& name,
         py::handle outline, py::handle rationalize, py::handle tolerance) {
        return scene_from_arrays(points, normals, space, combine, friction, friction_edges, names,
                                 name, outline, rationalize, tolerance);
      },
      py::arg("points"), py::arg("normals"), py::kw_only(), py::arg("space") = py::none(),
      py::arg("combine") = "all", py::arg("friction") = py::none(),
      py::arg("friction_edges") = py::none(), py::arg("names") = py::none(), py::arg("name") = "",
      py::arg("outline") = py::none(), py::arg("rationalize") = py::none(),
      py::arg("tolerance") = py::none(),
      R"doc(A scene with one contact per point.

points: m points of 2 (planar) or 3 (spatial) numbers (a list or an (m, 2|3) numpy array;
the space follows from it, or give space=). normals: one normal per point (an (m, k)
array), or per point a list of normals (with combine "all": a concave corner, the
intersection; "any": a convex vertex, the union). combine, friction (Coulomb's mu, None:
frictionless) and names: one value for all, or one per contact. friction_edges: the
spatial friction pyramids' edges (3..1000, default 8). outline: the body's polygon, for
pictures. Numbers as in Cone.from_face. Raises InputError naming the position.)doc");
  scene.def(
      "to_dict", [](const SceneObject& s) { return to_dict(s); },
      "The scene as a dict in the file format (numbers exact: int or Fraction); "
      "Scene.from_dict(s.to_dict()) is the same scene.");
  scene.def(
      "to_json", [](const SceneObject& s) { return to_json(s); },
      "The scene as JSON text that `polycone analyze` reads (fractions as \"p/q\").");
  scene.def_property_readonly("name", [](const SceneObject& s) { return s.scene.name; });
  scene.def_property_readonly(
      "space", [](const SceneObject& s) { return to_string(s.scene.space); },
      "\"planar\" or \"spatial\".");
  scene.def_property_readonly(
      "dof", [](const SceneObject& s) { return dof(s.scene.space); }, "3 or 6.");
  scene.def_property_readonly("friction_edges",
                              [](const SceneObject& s) { return s.scene.friction_edges; });
  scene.def_property_readonly(
      "contacts", [](const SceneObject& s) { return py::object(to_dict(s)["contacts"]); },
      "The contacts as dicts (the file format's keys).");
  scene.def(
      "contact_vectors",
      [](const SceneObject& s) {
        py::list out;
        for (const Contact& c : s.scene.contacts) {
          Matrix rows;
          for (const auto& n : c.normals) rows.push_back(contact_vector(s.scene.space, c.point, n));
          out.append(to_rows(rows, dof(s.scene.space)));
        }
        return out;
      },
      "For each contact, the rows d = [n; x cross n] of its normals (primitive integers): "
      "the constraints d . dq <= 0.");
  scene.def("__len__", [](const SceneObject& s) { return s.scene.contacts.size(); });
  scene.def("__repr__", [](const SceneObject& s) {
    std::ostringstream r;
    r << "<polycone.Scene " << (s.scene.name.empty() ? "" : "'" + s.scene.name + "' ")
      << to_string(s.scene.space) << ", " << s.scene.contacts.size()
      << (s.scene.contacts.size() == 1 ? " contact>" : " contacts>");
    return r.str();
  });
  scene.def(
      "__eq__",
      [](const SceneObject& a, py::object b) -> py::object {
        if (!py::isinstance<SceneObject>(b))
          return py::reinterpret_borrow<py::object>(Py_NotImplemented);
        return py::bool_(to_json(a) == to_json(b.cast<SceneObject&>()));
      },
      py::is_operator());
  scene.attr("__hash__") = py::none();
  scene.def(py::pickle(
      [](const SceneObject& s) { return to_json(s); },
      [](const std::string& text) { return scene_object_of(io::parse_scene(text, "<pickle>")); }));
}

}  // namespace polycone::python
