"""Pictures in Jupyter (issue 31): ``_repr_html_`` on scenes, cones and the reports of
analyze, modes, synth_grasp and assembly (the interactive 3-D page of the CLI's ``--html``,
in an iframe so that its script and style stay apart from the notebook's), and
``_repr_svg_`` on cones of R^2 and R^3 and on scenes (the CLI's ``--svg``: planar, or an
orthographic view of a spatial scene).

The page embeds three.js and works offline; a module built without the viewer's files
(web/node_modules, see scripts/bootstrap.sh) shows a short note instead of the page.
"""
from __future__ import annotations

import html as _html
from typing import Any, Optional

from . import _polycone

#: the height of the viewer's frame in a notebook, in CSS pixels
FRAME_HEIGHT = 560


def framed(page: str, height: int = FRAME_HEIGHT) -> str:
    """A whole HTML page as an <iframe srcdoc>, for a notebook's output."""
    return ('<iframe srcdoc="%s" style="width: 100%%; height: %dpx; border: 1px solid #ddd">'
            '</iframe>' % (_html.escape(page, quote=True), height))


def _unavailable() -> Optional[str]:
    missing = _polycone._viewer_missing()
    return "<p>polycone: no 3-D view: %s</p>" % _html.escape(missing) if missing else None


def scene_page(scene: Any, kind: str = "scene", report: str = "") -> str:
    """The page of ``polycone analyze SCENE --html`` (kind "scene"; a report's JSON text, or
    none to analyze the scene), or of another command on a scene (kind "modes", "quality",
    "contacts")."""
    return _polycone._scene_html(kind, scene, report)


def cone_page(cone: Any, label: str = "") -> str:
    """The page of ``polycone plot FILE --html``: a cone of R^2 or R^3 and its polar."""
    return _polycone._cone_html(cone, label)


def _scene_repr_html(self: Any) -> Optional[str]:
    return _unavailable() or framed(scene_page(self))


def _scene_repr_svg(self: Any) -> Optional[str]:
    # planar: the CLI's --svg; spatial: its orthographic view of the file's meshes (a Scene
    # built from arrays has none: its contacts and normals alone)
    return _polycone._scene_svg(self)


def _cone_repr_html(self: Any) -> Optional[str]:
    if self.dim not in (2, 3):
        return None
    return _unavailable() or framed(cone_page(self))


def _cone_repr_svg(self: Any) -> Optional[str]:
    if self.dim not in (2, 3):
        return None
    return _polycone._cone_svg(self, "")


def _report_repr_html(self: Any) -> Optional[str]:
    source = getattr(self, "_picture_source", None)
    if source is None:
        return None
    kind, arg, text = source
    missing = _unavailable()
    if missing:
        return missing
    if kind == "assembly":
        return framed(_polycone._assembly_html(arg, text))
    if kind == "grasps":
        return framed(_polycone._grasps_html(arg, text))
    return framed(_polycone._scene_html(kind, arg, text))


def attach(report: Any, kind: str, source: Any, text: str) -> Any:
    """Remembers what a report was computed from, for its ``_repr_html_``; returns it."""
    try:
        object.__setattr__(report, "_picture_source", (kind, source, text))
    except (AttributeError, TypeError):
        pass
    return report


def install(scene_type: Any, cone_type: Any, report_types: Any) -> None:
    scene_type._repr_html_ = _scene_repr_html
    scene_type._repr_svg_ = _scene_repr_svg
    cone_type._repr_html_ = _cone_repr_html
    cone_type._repr_svg_ = _cone_repr_svg
    for t in report_types:
        t._repr_html_ = _report_repr_html
