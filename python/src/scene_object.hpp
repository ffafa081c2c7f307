#pragma once
// The object behind polycone.Scene (an immutable Scene), and how the analyses accept a
// scene: a Scene, a dict in the JSON format, or a path.
#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

#include "polycone/analysis/quality.hpp"
#include "polycone/contact/scene.hpp"
#include "polycone/geometry/shape.hpp"

namespace polycone::python {

namespace py = pybind11;

struct SceneObject {
  Scene scene;
  /// The quality's frame (io::quality_frame() of the file it was read from).
  QualityFrame frame;
  /// The body's outline for pictures (io::scene_outline(), or from_arrays's outline).
  std::vector<std::vector<Rational>> outline;
  /// The file's shapes, for pictures (the spatial _repr_svg_'s meshes); null when built
  /// from arrays.
  std::shared_ptr<const geometry::Geometry> geometry = nullptr;
};

/// The scene of a Scene object, or one built from a dict (the scene file's JSON format) or
/// read from a path (str or os.PathLike) into `storage`.
/// @throws InputError for a bad scene; TypeError for any other argument.
const Scene& scene_arg(py::handle obj, Scene& storage);
/// scene_arg with the scene's quality frame.
const SceneObject& scene_object_arg(py::handle obj, SceneObject& storage);

/// A dict (the JSON formats: a scene, an assembly) as JSON text, its numbers exact (or
/// rationalized by `rationalize`, as the scene readers do). `what` names it in messages.
/// @throws InputError for a non-dict or a value JSON cannot hold.
/// `tolerance` as NumberPolicy::from(rationalize, tolerance) reads it (None: off).
std::string dict_json(py::handle d, py::handle rationalize, const char* what,
                      py::handle tolerance = py::none());

/// os.fspath(path) as a string.
std::string fspath(py::handle path);

}  // namespace polycone::python
