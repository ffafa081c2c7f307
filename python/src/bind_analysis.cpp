// The analyses of a scene (analysis/*.hpp): the report of `polycone analyze` as JSON text
// (polycone.analyze parses it into a dict), form and force closure with their certificates,
// the admissible displacement and force sets, the contact wrench cone, the batched form
// closure decision, and the scene picture. Each computes without the GIL.
#include <pybind11/stl.h>

#include <algorithm>
#include <exception>
#include <iterator>
#include <memory>
#include <sstream>
#include <thread>

#include "bindings.hpp"
#include "cone_object.hpp"
#include "convert.hpp"
#include "polycone/analysis/analyze.hpp"
#include "polycone/analysis/form_closure_test.hpp"
#include "polycone/analysis/modes.hpp"
#include "polycone/analysis/quality.hpp"
#include "polycone/analysis/resists.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/core/parallel.hpp"
#include "polycone/io/analysis_report.hpp"
#include "polycone/io/modes_report.hpp"
#include "polycone/io/quality_report.hpp"
#include "polycone/io/questions.hpp"
#include "polycone/picture/svg.hpp"
#include "scene_object.hpp"
#include "types.hpp"

namespace polycone::python {

namespace {

AnalysisOptions options_of(std::size_t max_pieces, const std::string& friction_model,
                           std::size_t max_friction_edges, const std::string& method = "auto") {
  AnalysisOptions o;
  if (max_pieces == 0) throw InputError("max_pieces: expected a positive number, got 0");
  o.max_pieces = max_pieces;
  if (friction_model == "coulomb")
    o.friction_model = AnalysisOptions::FrictionModel::coulomb;
  else if (friction_model == "pyramid")
    o.friction_model = AnalysisOptions::FrictionModel::pyramid;
  else
    throw InputError("friction_model: expected \"coulomb\" or \"pyramid\", got \"" +
                     friction_model + "\"");
  if (max_friction_edges < 3 || max_friction_edges > (std::size_t(1) << 16))
    throw InputError("max_friction_edges: expected 3 to 65536, got " +
                     std::to_string(max_friction_edges));
  o.max_friction_edges = max_friction_edges;
  o.method = method_of(method);
  return o;
}

py::object certificates(const std::vector<ClosureCertificate>& certs, std::size_t dim) {
  const PythonTypes& t = registered_types();
  py::list out;
  for (const ClosureCertificate& c : certs) {
    out.append(t.closure_certificate(to_python(c.choice),
                                     to_rows(c.certificate.rows.inequalities, dim),
                                     to_python(c.certificate.inequality_multipliers),
                                     to_rows(c.certificate.rows.equalities, dim),
                                     to_python(c.certificate.equality_multipliers)));
  }
  return out;
}

py::object to_python(const FormClosure& f, std::size_t dim) {
  return registered_types().form_closure(
      f.closed, certificates(f.certificates, dim),
      f.closed ? py::object(py::none()) : py::object(python::to_python(f.escape)),
      f.closed ? py::object(py::none()) : py::object(python::to_python(f.escape_choice)),
      f.pieces_examined);
}

py::object to_python(const ForceClosure& f, std::size_t dim) {
  const py::object closed = f.determined ? py::object(py::bool_(f.closed)) : py::object(py::none());
  const bool unbalanced = f.determined && !f.closed;
  return registered_types().force_closure(
      closed, f.determined, certificates(f.certificates, dim),
      unbalanced ? py::object(python::to_python(f.unbalanced_wrench)) : py::object(py::none()),
      unbalanced ? py::object(python::to_python(f.unbalanced_choice)) : py::object(py::none()),
      f.choices_examined,
      f.model == AnalysisOptions::FrictionModel::coulomb ? "coulomb" : "pyramid", f.decided_by,
      f.friction_edges, f.margin, f.rounds);
}

// Runs decide(first, last) -> answers over [0, count) in `threads` contiguous shares, without
// the GIL; below 64 sets a thread costs more than it saves.
template <class Decide>
std::vector<bool> in_threads(std::size_t count, std::size_t threads, Decide&& decide) {
  py::gil_scoped_release release;
  threads = std::max<std::size_t>(1, std::min(threads, count / 64));
  if (threads == 1) return decide(0, count);
  const std::size_t per = (count + threads - 1) / threads;
  std::vector<std::vector<bool>> answers(threads);
  parallel_for(threads, threads, [&](std::size_t t, std::size_t) {
    answers[t] = decide(std::min(count, t * per), std::min(count, (t + 1) * per));
  });
  std::vector<bool> out;
  for (const auto& a : answers) out.insert(out.end(), a.begin(), a.end());
  return out;
}

bool is_scene_like(py::handle obj) {
  return py::isinstance<SceneObject>(obj) || PyDict_Check(obj.ptr()) ||
         PyUnicode_Check(obj.ptr()) || PyObject_HasAttrString(obj.ptr(), "__fspath__");
}

}  // namespace

void bind_analyses(py::module_& m) {
  const AnalysisOptions defaults;
  m.def(
      "_analyze_json",
      [](py::handle scene_obj, std::size_t max_pieces, const std::string& friction_model,
         std::size_t max_friction_edges) {
        Scene storage;
        const Scene& scene = scene_arg(scene_obj, storage);
        const AnalysisOptions o = options_of(max_pieces, friction_model, max_friction_edges);
        return without_gil([&] {
          const Analysis a = analyze(scene, o);
          std::ostringstream out;
          io::write_analysis_json(out, scene, a);
          return out.str();
        });
      },
      py::arg("scene"), py::arg("max_pieces"), py::arg("friction_model"),
      py::arg("max_friction_edges"));

  m.def(
      "_modes_json",
      [](py::handle scene_obj, bool friction, std::size_t max_modes, std::size_t max_pieces) {
        Scene storage;
        const Scene& scene = scene_arg(scene_obj, storage);
        if (max_modes == 0) throw InputError("max_modes: expected a positive number, got 0");
        ModesOptions o;
        o.friction = friction;
        o.max_modes = max_modes;
        o.analysis = options_of(max_pieces, "coulomb", AnalysisOptions{}.max_friction_edges);
        return without_gil([&] {
          const ContactModes modes = contact_modes(scene, o);
          std::ostringstream out;
          io::write_modes_json(out, scene, modes);
          return out.str();
        });
      },
      py::arg("scene"), py::arg("friction"), py::arg("max_modes"), py::arg("max_pieces"));

  m.def(
      "form_closure",
      [](py::handle scene_obj, std::size_t max_pieces, const std::string& method) {
        Scene storage;
        const Scene& scene = scene_arg(scene_obj, storage);
        const AnalysisOptions o =
            options_of(max_pieces, "coulomb", AnalysisOptions{}.max_friction_edges, method);
        return to_python(without_gil([&] { return polycone::form_closure(scene, o); }),
                         dof(scene.space));
      },
      py::arg("scene"), py::kw_only(), py::arg("max_pieces") = defaults.max_pieces,
      py::arg("method") = "auto",
      R"doc(Form closure (Table 1): is A = {0}, so that the body cannot move at all?

scene: a Scene, a dict in the scene file format, or a path. Returns a FormClosure (true in
a boolean context when closed): when closed, `certificates`, one per cut branch of the tree
over the "any" contacts' choices, each Gordan's positive multipliers on rows d_i with
sum y_i d_i = 0 (rows of rank dof); when not, an `escape` motion dq != 0 with d . dq <= 0
for every row of the piece `escape_choice`. Friction is ignored (form closure is
kinematic). Raises LimitError past max_pieces tree nodes.)doc");

  m.def(
      "force_closure",
      [](py::handle scene_obj, std::size_t max_pieces, const std::string& friction_model,
         std::size_t max_friction_edges) {
        Scene storage;
        const Scene& scene = scene_arg(scene_obj, storage);
        const AnalysisOptions o = options_of(max_pieces, friction_model, max_friction_edges);
        return to_python(without_gil([&] { return polycone::force_closure(scene, o); }),
                         dof(scene.space));
      },
      py::arg("scene"), py::kw_only(), py::arg("max_pieces") = defaults.max_pieces,
      py::arg("friction_model") = "coulomb",
      py::arg("max_friction_edges") = defaults.max_friction_edges,
      R"doc(Force closure with Coulomb friction: for every choice of the "any" contacts' normals, do
the contact wrenches (friction-cone edges included) positively span the wrench space?

Returns a ForceClosure: `closed` (None when the spatial Coulomb verdict is undetermined
within max_friction_edges), Gordan `certificates` on the wrench rows when closed, an
`unbalanced_wrench` (a wrench no contact force balances under `unbalanced_choice`) when
not, and how it was decided. friction_model: "coulomb" (the true cones, certified by
inscribed and circumscribed pyramids) or "pyramid" (the inscribed pyramids alone).)doc");

  m.def(
      "contact_wrench_cone",
      [](py::handle scene_obj, bool circumscribed, std::size_t max_pieces) {
        Scene storage;
        const Scene& scene = scene_arg(scene_obj, storage);
        const AnalysisOptions o =
            options_of(max_pieces, "coulomb", AnalysisOptions{}.max_friction_edges);
        const FrictionPyramid p =
            circumscribed ? FrictionPyramid::circumscribed : FrictionPyramid::inscribed;
        return std::make_unique<ConeObject>(
            without_gil([&] { return polycone::contact_wrench_cone(scene, o, p); }));
      },
      py::arg("scene"), py::kw_only(), py::arg("circumscribed") = false,
      py::arg("max_pieces") = defaults.max_pieces,
      R"doc(The contact wrench cone (what `polycone cwc` writes): the wrenches [f; m] that the contacts
balance, whichever normal each "any" contact presses along; spatial friction cones as
inscribed pyramids (or circumscribed ones). With mu = 0 it is the force set F. A Cone:
.faces is its H form, .rays its generators.)doc");

  m.def(
      "admissible_displacements",
      [](py::handle scene_obj, std::size_t max_pieces, bool simplify, const std::string& method) {
        Scene storage;
        const Scene& scene = scene_arg(scene_obj, storage);
        AnalysisOptions o =
            options_of(max_pieces, "coulomb", AnalysisOptions{}.max_friction_edges, method);
        o.simplify = simplify;
        DisplacementSet a =
            without_gil([&] { return polycone::admissible_displacements(scene, o); });
        const PythonTypes& t = registered_types();
        py::list pieces;
        for (Piece& p : a.pieces)
          pieces.append(t.piece(to_python(p.choice),
                                py::cast(std::make_unique<ConeObject>(std::move(p.cone)))));
        return t.displacement_set(a.dof, pieces, a.pieces_examined, to_python(a.pieces_total));
      },
      py::arg("scene"), py::kw_only(), py::arg("max_pieces") = defaults.max_pieces,
      py::arg("simplify") = true, py::arg("method") = "auto",
      R"doc(The admissible displacement set A = A_1 u ... u A_N (eq. 7-8): a DisplacementSet whose
`pieces` are Piece(choice, cone), the nonzero pieces (simplified: none inside another,
unless simplify=False), `choice` giving the normal each "any" contact uses. Its
as_union() is a ConeUnion.)doc");

  m.def(
      "admissible_forces",
      [](py::handle scene_obj, std::size_t max_pieces) {
        Scene storage;
        const Scene& scene = scene_arg(scene_obj, storage);
        const AnalysisOptions o =
            options_of(max_pieces, "coulomb", AnalysisOptions{}.max_friction_edges);
        return std::make_unique<ConeObject>(without_gil([&] {
          return polycone::admissible_forces(polycone::admissible_displacements(scene, o));
        }));
      },
      py::arg("scene"), py::kw_only(), py::arg("max_pieces") = defaults.max_pieces,
      "The admissible force set F = A* = (A_1 + ... + A_N)* (eq. 29-31): the wrenches the contacts "
      "balance whichever piece applies (frictionless), a Cone.");

  m.def(
      "is_form_closed",
      [](py::handle arg, py::handle n, py::handle rationalize, py::handle tolerance) {
        if (is_scene_like(arg)) {
          if (!n.is_none()) throw InputError("n: give n only with contact rows, not with a scene");
          Scene storage;
          const Scene& scene = scene_arg(arg, storage);
          return without_gil([&] { return polycone::is_form_closed(scene); });
        }
        std::optional<std::size_t> dim;
        if (!n.is_none()) dim = n.cast<std::size_t>();
        const Matrix rows =
            to_integer_matrix(arg, NumberPolicy::from(rationalize, tolerance), "rows", dim);
        if (!dim) throw InputError("rows: no rows, so the dimension is unknown: give n=");
        return without_gil([&] { return polycone::is_form_closed(rows, *dim); });
      },
      py::arg("rows"), py::arg("n") = py::none(), py::kw_only(),
      py::arg("rationalize") = py::none(), py::arg("tolerance") = py::none(),
      R"doc(Form closure, yes or no, fast and exact: do the contact vectors d_i (the rows, each of n
numbers) positively span R^n, so that d_i . dq <= 0 for all i allows only dq = 0? Also
takes a scene (then it is form_closure(scene).closed, by the fastest route).)doc");

  m.def(
      "form_closed_batch",
      [](py::handle sets, py::handle n, py::handle threads, py::handle rationalize,
         py::handle tolerance) {
        const NumberPolicy policy = NumberPolicy::from(rationalize, tolerance);
        std::optional<std::size_t> dim;
        if (!n.is_none()) dim = n.cast<std::size_t>();
        std::size_t t = std::max(1u, std::thread::hardware_concurrency());
        if (!threads.is_none()) {
          const long want = threads.cast<long>();
          if (want < 1)
            throw InputError("threads: expected a positive number, got " + std::to_string(want));
          t = static_cast<std::size_t>(want);
        }
        // A (k, m, n) integer array is read without the GIL (so other Python threads run).
        // It is read in this thread: reading it in the workers too was 3x slower here, the
        // allocation of its many small GMP integers contending across threads.
        IntegerStack stack;
        if (stack.open(sets)) {
          if (dim && stack.cols() != *dim)
            throw InputError("sets: expected rows of " + std::to_string(*dim) + " numbers, got " +
                             std::to_string(stack.cols()));
          const std::size_t cols = stack.cols();
          std::vector<Matrix> all;
          {
            py::gil_scoped_release release;
            all.reserve(stack.sets());
            for (std::size_t k = 0; k < stack.sets(); ++k) all.push_back(stack.at(k));
          }
          return in_threads(all.size(), t, [&](std::size_t first, std::size_t last) {
            std::vector<Matrix> share(
                std::make_move_iterator(all.begin() + static_cast<std::ptrdiff_t>(first)),
                std::make_move_iterator(all.begin() + static_cast<std::ptrdiff_t>(last)));
            return form_closed_batch(share, cols);
          });
        }
        std::vector<Matrix> all;
        std::size_t k = 0;
        for (auto s : sets)
          all.push_back(to_integer_matrix(s, policy, "sets[" + std::to_string(k++) + "]", dim));
        if (all.empty()) return std::vector<bool>();
        if (!dim) throw InputError("sets: no rows, so the dimension is unknown: give n=");
        return in_threads(all.size(), t, [&](std::size_t first, std::size_t last) {
          // each thread takes its own range of `all` over
          std::vector<Matrix> share(
              std::make_move_iterator(all.begin() + static_cast<std::ptrdiff_t>(first)),
              std::make_move_iterator(all.begin() + static_cast<std::ptrdiff_t>(last)));
          return form_closed_batch(share, *dim);
        });
      },
      py::arg("sets"), py::arg("n") = py::none(), py::kw_only(), py::arg("threads") = py::none(),
      py::arg("rationalize") = py::none(), py::arg("tolerance") = py::none(),
      R"doc(is_form_closed for each set of contact rows (a list of row lists, or a 3-D numpy array of
shape (k, m, n)), in order, as a list of bools. The sets are shared among `threads` threads
(default: one per core; small batches run in one), without the GIL.)doc");

  m.def(
      "epsilon_quality",
      [](py::handle scene_obj, std::size_t max_pieces, const std::string& friction_model,
         std::size_t max_friction_edges) {
        SceneObject storage;
        const SceneObject& scene = scene_object_arg(scene_obj, storage);
        const AnalysisOptions o = options_of(max_pieces, friction_model, max_friction_edges);
        // as `polycone quality` measures it: the pyramids that decided force closure
        const GraspQuality q =
            without_gil([&] { return io::measure_quality(scene.scene, scene.frame, o).quality; });
        py::dict d;
        d["closed"] = q.closed;
        d["epsilon"] = q.epsilon;
        d["epsilon_squared"] = to_python_number(q.epsilon_squared);
        d["exact"] = q.exact;
        d["error_bound"] = q.error_bound;
        d["weakest_direction"] = q.weakest_direction;
        d["weakest_facet"] = python::to_python(q.weakest_facet);
        d["weakest_choice"] = python::to_python(q.weakest_choice);
        d["centroid"] = python::to_python(q.centroid);
        d["torque_scale"] = q.torque_scale;
        d["torque_scale_squared"] = to_python_number(q.torque_scale_squared);
        d["facets"] = q.facets;
        return d;
      },
      py::arg("scene"), py::kw_only(), py::arg("max_pieces") = defaults.max_pieces,
      py::arg("friction_model") = "coulomb",
      py::arg("max_friction_edges") = defaults.max_friction_edges,
      R"doc(The Ferrari-Canny epsilon of the scene's grasp, as `polycone quality --json` reports it:
a dict with `closed` (exact force closure), `epsilon` (a float, 0 when not closed),
`epsilon_squared` (exact: an int or Fraction), `exact` (every normal had a rational length),
`error_bound`, `weakest_direction` (a unit float vector in [f; m / torque_scale]),
`weakest_facet` (exact), `weakest_choice`, `centroid`, `torque_scale`,
`torque_scale_squared` and `facets`. Moments are about the centroid (the scene's
"centroid", the object's, or the origin), divided by the torque scale (docs/FORMATS.md).)doc");

  m.def(
      "resists",
      [](py::handle scene_obj, py::handle wrench, std::size_t max_pieces,
         const std::string& friction_model, std::size_t max_friction_edges, py::handle rationalize,
         py::handle tolerance) {
        Scene storage;
        const Scene& scene = scene_arg(scene_obj, storage);
        const AnalysisOptions o = options_of(max_pieces, friction_model, max_friction_edges);
        const auto w = to_rational_vector(wrench, NumberPolicy::from(rationalize, tolerance),
                                          Where{"wrench"}, dof(scene.space));
        const Resistance r = without_gil([&] { return polycone::resists(scene, w, o); });
        py::dict d;
        d["resists"] = r.resists;
        d["decided_by"] = r.decided_by;
        if (r.resists) {
          py::list balances;
          for (const auto& b : r.balances) {
            py::list forces;
            for (const auto& f : b.forces) {
              py::dict fd;
              fd["contact"] = f.contact;
              fd["normal"] = f.normal;
              fd["edge"] = f.edge;
              fd["force"] = python::to_python(f.force);
              fd["wrench"] = python::to_python(f.wrench);
              fd["multiplier"] = to_python_number(f.multiplier);
              forces.append(fd);
            }
            py::dict bd;
            bd["choice"] = python::to_python(b.choice);
            bd["forces"] = forces;
            balances.append(bd);
          }
          d["balances"] = balances;
        } else {
          d["twist"] = python::to_python(r.twist);
          d["choice"] = python::to_python(r.failing_choice);
          d["coulomb"] = r.coulomb;
        }
        return d;
      },
      py::arg("scene"), py::arg("wrench"), py::kw_only(),
      py::arg("max_pieces") = defaults.max_pieces, py::arg("friction_model") = "coulomb",
      py::arg("max_friction_edges") = defaults.max_friction_edges,
      py::arg("rationalize") = py::none(), py::arg("tolerance") = py::none(),
      R"doc(Do the contacts resist the external wrench [f; m] (moments about the scene's origin), as
`polycone test resists` answers? A dict: `resists`; when yes, `balances` (per choice of the
"any" contacts, the generators d = [f; x cross f] with multipliers >= 0 summing to the
wrench exactly); when no, a `twist` dq with wrench . dq > 0 and d . dq <= 0 for every
generator of the failing `choice`, and `coulomb` (the no holds for the true Coulomb cones).)doc");

  m.def(
      "_answer_question",
      [](py::handle question, std::size_t max_pieces) {
        // a dict's numbers as the other functions take them (floats exactly), a str as written
        const std::string line = py::isinstance<py::str>(question)
                                     ? question.cast<std::string>()
                                     : dict_json(question, py::none(), "question");
        const AnalysisOptions o =
            options_of(max_pieces, "coulomb", AnalysisOptions{}.max_friction_edges);
        return without_gil([&] { return io::answer_question(line, "question", o); });
      },
      py::arg("line"), py::arg("max_pieces"));

  m.def(
      "scene_svg",
      [](py::handle scene_obj, double width, double height, double font_size,
         const std::string& title, std::size_t max_pieces) {
        SceneObject storage;
        const SceneObject& object = scene_object_arg(scene_obj, storage);
        const Scene& scene = object.scene;
        const AnalysisOptions o =
            options_of(max_pieces, "coulomb", AnalysisOptions{}.max_friction_edges);
        picture::SvgOptions svg;
        svg.width = width, svg.height = height, svg.font_size = font_size, svg.title = title;
        return without_gil([&] {
          std::ostringstream out;
          picture::write_scene_svg(out, scene, object.outline, analyze(scene, o), svg);
          return out.str();
        });
      },
      py::arg("scene"), py::kw_only(), py::arg("width") = picture::SvgOptions{}.width,
      py::arg("height") = picture::SvgOptions{}.height,
      py::arg("font_size") = picture::SvgOptions{}.font_size, py::arg("title") = "",
      py::arg("max_pieces") = defaults.max_pieces,
      "The picture `polycone analyze --svg` draws of a planar scene and its analysis, as SVG "
      "text.");

  m.def(
      "contact_vector",
      [](const std::string& space, py::handle point, py::handle normal, py::handle rationalize,
         py::handle tolerance) {
        if (space != "planar" && space != "spatial")
          throw InputError("space: expected \"planar\" or \"spatial\", got \"" + space + "\"");
        const Space s = space == "planar" ? Space::planar : Space::spatial;
        const NumberPolicy p = NumberPolicy::from(rationalize, tolerance);
        const auto x = to_rational_vector(point, p, Where{"point"}, point_dim(s));
        const auto nn = to_rational_vector(normal, p, Where{"normal"}, point_dim(s));
        if (std::all_of(nn.begin(), nn.end(), [](const Rational& v) { return sgn(v) == 0; }))
          throw InputError("normal: the normal is zero");
        return python::to_python(polycone::contact_vector(s, x, nn));
      },
      py::arg("space"), py::arg("point"), py::arg("normal"), py::kw_only(),
      py::arg("rationalize") = py::none(), py::arg("tolerance") = py::none(),
      "d = [n; x cross n] as a primitive integer vector (planar: x cross n = x_x n_y - x_y n_x).");
}

}  // namespace polycone::python
