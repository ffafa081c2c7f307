// Pictures from Python (issue 31, item 2): the pages of `--html` and the SVG pictures of
// `--svg`, as text, for the `_repr_html_` and `_repr_svg_` of scenes, cones and reports
// (python/polycone/_pictures.py wraps them for Jupyter).
#include <sstream>
#include <string>

#include "bindings.hpp"
#include "cone_object.hpp"
#include "polycone/analysis/analyze.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/io/assembly_file.hpp"
#include "polycone/io/scene_json.hpp"
#include "polycone/io/synthesis_scene_file.hpp"
#include "polycone/picture/html.hpp"
#include "polycone/picture/svg.hpp"
#include "scene_object.hpp"

namespace polycone::python {
namespace {

// What a scene argument says, geometry included: a path or a dict is read as the CLI reads
// a file; a Scene object gives its contacts and outline (it keeps no geometry).
io::SceneFile scene_file_arg(py::handle obj) {
  if (py::isinstance<SceneObject>(obj)) {
    const SceneObject& s = obj.cast<const SceneObject&>();
    io::SceneFile file;
    file.source = "<Scene>";
    file.scene = s.scene;
    file.outline = s.outline;
    if (s.geometry) file.geometry = *s.geometry;
    return file;
  }
  if (PyDict_Check(obj.ptr()))
    return io::parse_scene(dict_json(obj, py::none(), "scene"), "<dict>");
  if (PyUnicode_Check(obj.ptr()) || PyObject_HasAttrString(obj.ptr(), "__fspath__")) {
    const std::string path = fspath(obj);
    py::gil_scoped_release release;
    return io::read_scene_file(path);
  }
  throw py::type_error(
      "scene: expected a polycone.Scene, a dict in the scene file format, or a path; got " +
      py::repr(obj).cast<std::string>());
}

// A page of `kind` for a scene argument and a report's JSON text ("" none).
std::string scene_page(const std::string& kind, py::handle scene_like, const std::string& report) {
  const io::SceneFile file = scene_file_arg(scene_like);
  py::gil_scoped_release release;
  const Scene scene = io::scene_with_contacts(file);
  std::ostringstream out;
  if (kind == "scene" && report.empty()) {
    picture::write_scene_html(out, file, scene, analyze(scene));
    return out.str();
  }
  picture::HtmlView view;
  view.kind = kind;
  view.title = scene.name;
  view.file = &file;
  view.scene = &scene;
  view.report_json = report;
  picture::write_html(out, view);
  return out.str();
}

}  // namespace

void bind_pictures(py::module_& m) {
  m.def("_viewer_missing", &picture::html_viewer_missing,
        "Internal: empty when the 3-D viewer was built in, else what is missing.");
  m.def("_scene_html", &scene_page, py::arg("kind"), py::arg("scene"), py::arg("report") = "",
        "Internal: the --html page of a scene (a Scene, dict or path) with a report's JSON "
        "(kind scene, contacts, modes, quality); kind scene without a report analyzes it.");
  m.def(
      "_scene_svg",
      [](py::handle scene_like) {
        const io::SceneFile file = scene_file_arg(scene_like);
        py::gil_scoped_release release;
        const Scene scene = io::scene_with_contacts(file);
        std::ostringstream out;  // spatial: the orthographic view (write_spatial_svg)
        picture::write_scene_svg(out, file, scene, analyze(scene));
        return out.str();
      },
      py::arg("scene"),
      "Internal: the --svg picture of a scene and its analysis (spatial: an orthographic view).");
  m.def(
      "_cone_html",
      [](ConeObject& cone, const std::string& label) {
        return cone.compute([&](const Cone& c) {
          std::ostringstream out;
          picture::write_cone_html(out, c, label);
          return out.str();
        });
      },
      py::arg("cone"), py::arg("label") = "", "Internal: plot --html of a cone of R^2 or R^3.");
  m.def(
      "_cone_svg",
      [](ConeObject& cone, const std::string& label) {
        return cone.compute([&](const Cone& c) {
          std::ostringstream out;
          picture::write_cone_svg(out, c, label);
          return out.str();
        });
      },
      py::arg("cone"), py::arg("label") = "", "Internal: plot --svg of a cone of R^2 or R^3.");
  m.def(
      "_assembly_html",
      [](py::handle assembly_like, const std::string& report) {
        assembly::Assembly a;
        if (PyDict_Check(assembly_like.ptr())) {
          a = io::parse_assembly(dict_json(assembly_like, py::none(), "assembly"), "<dict>");
        } else {
          const std::string path = fspath(assembly_like);
          py::gil_scoped_release release;
          a = io::read_assembly_file(path);
        }
        picture::HtmlView view;
        view.kind = "assembly";
        view.title = a.name;
        view.report_json = report;
        view.extra.emplace_back("space", a.space == Space::planar ? "\"planar\"" : "\"spatial\"");
        view.extra.emplace_back("bodies", picture::assembly_bodies_json(a));
        std::ostringstream out;
        picture::write_html(out, view);
        return out.str();
      },
      py::arg("assembly"), py::arg("report"),
      "Internal: assembly --html of an assembly (dict or path) and its report (with arcs).");
  m.def(
      "_grasps_html",
      [](py::handle scene_like, const std::string& report) {
        io::SynthesisScene s;
        if (PyDict_Check(scene_like.ptr())) {
          s = io::parse_synthesis_scene(dict_json(scene_like, py::none(), "scene"), "<dict>");
        } else {
          const std::string path = fspath(scene_like);
          py::gil_scoped_release release;
          s = io::read_synthesis_scene_file(path);
        }
        picture::HtmlView view;
        view.kind = "grasps";
        view.title = s.base.name;
        view.scene = &s.base;
        view.report_json = report;
        view.extra.emplace_back("bodies", picture::shapes_json({s.object}, "part"));
        std::ostringstream out;
        picture::write_html(out, view);
        return out.str();
      },
      py::arg("scene"), py::arg("report"),
      "Internal: synth grasp --html of a synthesis scene (dict or path) and its report.");
}

}  // namespace polycone::python
