#pragma once
// Interactive 3-D pictures in one self-contained HTML file (`polycone ... --html OUT`): the
// page embeds three.js (MIT, vendored from npm in web/ by scripts/bootstrap.sh), the viewer's
// own script and style (web/viewer.js, web/viewer.css) and the answer as JSON, and fetches
// nothing: it works offline, by double-click.
//
// The data (a contract: the browser tests and scripts read it) is the JSON text of
// <script type="application/json" id="polycone-data">:
//   {"polycone_view": 1, "kind": "scene|cone|polytope|contacts|cwc|modes|quality|grasps|
//    fixtures|assembly", "title", "space": "planar|spatial",
//    "bodies": [{"name", "role": "part|environment|finger|fixed", "polygon": [[x, y], ..]}
//               or {"name", "role", "vertices": [[x, y, z], ..], "triangles": [[i, j, k], ..]}],
//    "scene": the scene as `write_scene_json` writes it (its contacts, derived ones too),
//    "report": the command's JSON report as its `--json` writes it,
//    "cone", "polar": {"rays", "lines", "faces", "equalities"} (kind "cone"),
//    "cwc", "cwc_views" (kind "cwc": the cone, and its 3-D pictures, wrench_cone_views_json),
//    "vertices": [[x, y, z], ..] (kind "polytope")}
// Numbers are exact: integers, or strings "p/q". The page's script exposes
// window.polyconeViewer (ready, project(x, y, z) -> [px, py], orbit(azimuth, elevation),
// render(), eye() -> the camera's position, step: the assembly step shown) for tests. A
// label is hidden where an opaque surface (opacity 0.5 or more) lies between the eye and
// its point (data-occluded on its element). An assembly's step shows its own picture: the
// parts left, the removed ones red and moving, those they touch orange, the translations
// their contacts allow, and the blocking graph of the parts left along its direction (the
// step's "cell" in the report's ndbg.extended.cells, its arcs among the parts left).
#include <iosfwd>
#include <string>
#include <vector>

#include "polycone/analysis/analyze.hpp"
#include "polycone/assembly/assembly.hpp"
#include "polycone/cone/cone.hpp"
#include "polycone/contact/scene.hpp"
#include "polycone/io/scene_json.hpp"
#include "polycone/synthesis/candidates.hpp"

namespace polycone::picture {

/// Empty when the viewer's files were embedded at build time; otherwise what is missing and
/// how to get it (the CLI's `--html` exits 2 with it).
std::string html_viewer_missing();
/// The version of the embedded three.js ("0.169.0"), empty when it is missing.
std::string html_three_version();

/// What a page shows: the kind (see above), a title, the bodies and contacts of a scene file
/// (when `file` is given; `scene` gives the contacts, derived ones included), and the
/// command's JSON report.
struct HtmlView {
  std::string kind;
  std::string title;
  const io::SceneFile* file = nullptr;
  const Scene* scene = nullptr;
  std::string report_json;
  /// Extra members of the data object, each a key and its JSON text.
  std::vector<std::pair<std::string, std::string>> extra;
};

/// Writes the page. @throws InputError with html_viewer_missing() when the viewer's files
/// were not embedded.
void write_html(std::ostream& out, const HtmlView& view);

/// A scene and its analysis (`analyze --html`): kind "scene", the report of
/// `analyze --json`.
void write_scene_html(std::ostream& out, const io::SceneFile& file, const Scene& scene,
                      const Analysis& analysis, const std::string& title = "");

/// A cone of R^2 or R^3 and its polar (`plot --html`): kind "cone".
/// @throws InputError for a cone of another dimension.
void write_cone_html(std::ostream& out, const Cone& cone, const std::string& label);

/// A polytope of R^2 or R^3 given by its vertices and its facets, rows [b, a] meaning
/// b + a . x >= 0 (`plot --html` on an inhomogeneous cdd file): kind "polytope".
void write_polytope_html(std::ostream& out, const std::vector<std::vector<Rational>>& vertices,
                         const std::vector<std::vector<Rational>>& facets,
                         const std::string& label);

/// A cone as JSON {"rays", "lines", "faces", "equalities"}, its minimal forms (the io
/// layer's writer), for HtmlView::extra.
std::string cone_json(const Cone& cone);

/// The contact wrench cones of the grasps `subsets` of the candidates (the scene
/// synthesis::grasp_scene() makes of each, frictionless or with the base's friction,
/// inscribed pyramids in space), projected onto the forces (fx, fy, fz) in space, whole in
/// the plane (fx, fy, m): a JSON array of cones, for the data's "grasp_cones".
std::string grasp_wrench_cones_json(const Scene& base, const synthesis::Candidates& candidates,
                                    const std::vector<std::vector<std::size_t>>& subsets);

/// A contact wrench cone as the data's "cwc_views" (`cwc --html`), the 3-D pictures of it the
/// page draws beside the scene: in the plane the cone itself, in (fx, fy, m); in space its
/// projections on the forces (fx, fy, fz) and on the moments (mx, my, mz). A JSON array of
/// {"name", "axes": [3 names], "cone": {"rays", "lines", "faces", "equalities"}}.
std::string wrench_cone_views_json(const Cone& cwc, Space space);

/// Shapes as the data's "bodies", each with `role`.
std::string shapes_json(const std::vector<geometry::Shape>& shapes, const std::string& role);

/// The bodies of an assembly's parts (role "part", or "fixed") as the data's "bodies".
std::string assembly_bodies_json(const assembly::Assembly& a);

}  // namespace polycone::picture
