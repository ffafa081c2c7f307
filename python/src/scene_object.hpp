#pragma once
// The object behind polycone.Scene (an immutable Scene), and how the analyses accept a
// scene: a Scene, a dict in the JSON format, or a path.
#include <pybind11/pybind11.h>

#include <string>

#include "polycone/contact/scene.hpp"

namespace polycone::python {

namespace py = pybind11;

struct SceneObject {
  Scene scene;
};

/// The scene of a Scene object, or one built from a dict (the scene file's JSON format) or
/// read from a path (str or os.PathLike) into `storage`.
/// @throws InputError for a bad scene; TypeError for any other argument.
const Scene& scene_arg(py::handle obj, Scene& storage);

}  // namespace polycone::python
