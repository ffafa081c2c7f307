#pragma once
// Pictures in SVG: a planar scene with its analysis (`polycone analyze SCENE --svg OUT`),
// and a 2-D or 3-D cone with its polar (`polycone plot FILE --svg OUT`, the paper's Fig. 4).
//
// The output is plain SVG 1.1 written with streams: no scripts, no CSS files, no fonts to
// fetch, so any browser or rsvg-convert shows it. Styles are told apart by dash pattern,
// line width, hatching and lightness, not by hue alone, so a grey-scale print keeps them.
//
// Structure of a scene picture (a contract: tests and scripts select on it):
//   <g class="scene" data-transform="matrix(s 0 0 -s tx ty)" data-scale data-tx data-ty>
//     maps a scene point (x, y) to user coordinates (s x + tx, -s y + ty) (y up becomes y
//     down). Shapes are written in user coordinates, so strokes, arrowheads and text keep
//     their size; data-x / data-y carry exact scene coordinates where they matter.
//   <g class="environment" clip-path>  a scene file with geometry: one <path class=
//     "environment-shape" data-name> per fixed body, hatched, clipped to the scene's frame.
//   <g class="part" data-source="outline|hull|none">  the body (its outline, else the
//     convex hull of the contact points); <g class="centroid" data-x data-y>, its area
//     centroid, exact, where translations and forces are drawn from.
//   <g class="friction-cone" data-mu>  at each contact with friction.
//   <g class="contact" id="contact-K" data-name data-kind="single|all|any" data-x data-y>
//     one per contact, in file order; inside it <circle class="contact-point" cx cy> sits
//     exactly on the contact point, and one <g class="normal"> per normal.
//   <g class="displacement-ray" data-kind="translation|rotation" data-dq data-piece>
//     one per drawn admissible ray: the rays of the translational directions (arrows from
//     the centroid), and the extreme rays of the pieces of A that rotate (dtheta != 0):
//     their instantaneous centre c = (-dy/dtheta, dx/dtheta) (data-cx, data-cy, exact) with
//     a curved arrow giving the sense, tagged R1, R2, .. and keyed in the side panel. A
//     piece's rays with dtheta = 0 lie in the translational directions and are drawn there
//     once. A centre far from the part is pinned to the border (data-offscreen="true").
//   <g class="displacement-line" ...>  the same for lines (both senses, two heads).
//   <g class="force-wedge">  the forces through the centroid that the contacts balance,
//     { f | (f, c x f) in F }, hatched at the centroid, when that cone is not {0}.
//   <g class="force-couple" data-sense="+|-|both">  the pure couples in F, if any.
//   <g class="force-ray|force-line" data-wrench>  the line of action p x f = m of each
//     generator of F's minimal span form with f != 0 (one head: its sense; two: both).
//     Left out when F holds both couples: every balanced force may then move to any
//     parallel line, and the wedge at the centroid already shows them all.
//   <g class="verdicts"> with <text class="verdict" data-test="form-closure|accessible|
//     force-closure" data-value="yes|no">, <g class="sets">, <g class="legend"> (only the
//     glyphs drawn), and <text class="title">.
#include <array>
#include <iosfwd>
#include <string>
#include <vector>

#include "polycone/analysis/analyze.hpp"
#include "polycone/assembly/plan.hpp"
#include "polycone/cone/cone.hpp"
#include "polycone/contact/scene.hpp"
#include "polycone/io/cdd_file.hpp"
#include "polycone/io/scene_json.hpp"
#include "polycone/io/synthesis_scene_file.hpp"
#include "polycone/synthesis/fixture.hpp"
#include "polycone/synthesis/grasp.hpp"
#include "polycone/synthesis/grasp_regions.hpp"

namespace polycone::picture {

struct SvgOptions {
  /// Size of the picture in pixels (the viewBox is the same). The default fits a laptop
  /// screen and an A4 page; sizes below 640 x 480 are raised to it.
  double width = 980;
  double height = 660;
  /// Body text size in pixels; titles are larger. 14 keeps text readable on screen and in
  /// print; values below 12 are raised to 12.
  double font_size = 14;
  /// The picture's title; empty: the scene's name, or the cone file's name.
  std::string title;
};

/// Draws a planar scene and its analysis (see the structure above): the part, the contacts
/// with their normals and kinds, the admissible displacements, the admissible forces, the
/// verdicts and a legend. Scales to the scene: the part, the contacts, the centroid and
/// the nearby instantaneous centres fill the drawing area; far centres and lines of action
/// are pinned to its border with their coordinates written out.
/// @throws InputError for a spatial scene, or an analysis of another scene's size.
/// The part is the convex hull of the contact points.
void write_scene_svg(std::ostream& out, const Scene& scene, const Analysis& analysis,
                     const SvgOptions& options = {});
/// A body's polygon (vertices in order), in the scene's frame.
using Outline = std::vector<std::vector<Rational>>;
/// The same picture with the part drawn as `outline` (when it is not empty).
void write_scene_svg(std::ostream& out, const Scene& scene, const Outline& outline,
                     const Analysis& analysis, const SvgOptions& options = {});
/// The same picture of `scene` (scene_with_contacts(file)) with the part drawn as the file's
/// outline (io::scene_outline(): the "outline" key, else the planar object) and the fixed
/// bodies of the scene file's geometry (its "environment" shapes, planar) behind it.
void write_scene_svg(std::ostream& out, const io::SceneFile& file, const Scene& scene,
                     const Analysis& analysis, const SvgOptions& options = {});

/// Draws a cone of R^2 or R^3 and its polar, as the paper's Fig. 4 does.
/// - R^2: the wedge A (shaded) and its polar A* (hatched) around the origin, with the span
///   vectors u_j of A and its face vectors a_i, which span A*.
/// - R^3: two panels, A and A*, each cut by a plane w . x = 1 with w inside the cone
///   (w = -sum of the unit face vectors when the cone is pointed; the section is then a
///   bounded polygon whose vertices are the rays). A cone with a line meets such a plane in
///   an unbounded region, clipped to a square and said so. The vertices of A's section are
///   its rays u_j and its edges lie on its faces a_i; in A*'s panel, the other way around.
/// Groups: <g class="panel" data-cone="A|polar">, <g class="ray" data-v>, <g class="face"
/// data-v>. `label` names the cone in the title when options.title is empty.
/// @throws InputError for a cone of another dimension.
void write_cone_svg(std::ostream& out, const Cone& cone, const std::string& label = "",
                    const SvgOptions& options = {});

/// Draws a polytope of R^2 or R^3 given by an inhomogeneous cdd matrix (`polycone plot
/// FILE --svg OUT` on a polytope): its vertices and facets, each found from the other by the
/// exact conversion (io::convert). R^2: the polygon with the axes x1, x2; R^3: an
/// orthographic view (azimuth -55 degrees, elevation 25, x3 up), the facets seen from
/// outside shaded, the hidden edges dashed, and a triad of x1, x2, x3. Vertices are named
/// v1, v2, .. and facets f1, f2, .. (the matrix's H rows, in order), as the side panel lists
/// them: v1 = (1, 0, 0), f1: x1 ≤ 1.
/// Groups: <g class="polytope" data-dim>, <g class="vertex" data-v>, <path class="face"
/// data-facet data-side="front|back">, <g class="axes">, <g class="listing">. `label` (the
/// file's path) begins the messages; its file name titles the picture when options.title
/// is empty.
/// @throws InputError for another dimension, an unbounded polyhedron (naming a ray or line)
///   or an empty one.
void write_polytope_svg(std::ostream& out, const io::CddMatrix& m, const std::string& label = "",
                        const SvgOptions& options = {});

/// A body of a spatial picture: its mesh (not owned), its name, and its role: "part" (the
/// object, or a part that stays), "fixed" (the environment, a fixed part: light and
/// see-through), "moved" (a part a step removes).
struct SpatialBody {
  const geometry::Polyhedron* mesh = nullptr;
  std::string name;
  std::string role = "part";
};
/// A motion drawn as an arrow from a point along a direction, labelled.
struct SpatialArrow {
  std::vector<Rational> from;
  std::array<double, 3> direction{};
  std::string label;
};
/// A finger's independent contact region (grasp_regions.hpp): a translucent filled triangle
/// in the finger's colour, on its face (drawn only when the face is toward the viewer;
/// otherwise its outline dashed). Fewer than 3 vertices draw nothing.
struct SpatialRegion {
  std::size_t candidate = 0;
  std::vector<std::vector<Rational>> vertices;
  std::string colour;
};
/// What a spatial picture shows; `panel` is the side panel's text, a line beginning with
/// "# " a heading.
struct SpatialPicture {
  std::string title;
  std::vector<SpatialBody> bodies;
  std::vector<Contact> contacts;              ///< drawn with their normals, named
  std::vector<std::vector<Rational>> points;  ///< small grey dots (grasp candidates)
  std::vector<SpatialArrow> arrows;
  std::vector<SpatialRegion> regions;  ///< drawn on the faces, under the contacts
  std::vector<std::string> panel;
};

/// An orthographic view (azimuth -55 degrees, elevation 25, z up) of a spatial answer: the
/// bodies' faces shaded back to front (the fixed ones see-through) in an order right for
/// every pair of faces (a BSP tree of their planes, faces cut where another's plane crosses
/// them; past 6,000 triangles, by the triangles' depth), the edges where faces meet (hidden
/// ones thin and dashed), drawn with their face, the contacts with their normals and names,
/// the points, the arrows, an x-y-z triad, and the side panel. Groups: <g class="view"
/// data-projection="orthographic" data-toward="x y z" (the unit vector toward the viewer)
/// data-map="s cx cy mx my"> (x is drawn at (cx + s (x . right - mx), cy - s (x . up - my))),
/// <g class="faces" data-order="bsp|depth">, <path class="face" data-body data-index> (the
/// body's index in `bodies`), <path class="edge|hidden-edge">, <g class="contact"
/// id="contact-K" data-name> with <circle class="contact-point">, <circle class="candidate">,
/// <g class="motion" data-label>, <g class="axes">, <g class="sets">, <path class="region"
/// data-candidate data-vertices="x y z x y z x y z" (exact) data-front="true|false">.
void write_spatial_svg(std::ostream& out, const SpatialPicture& picture,
                       const SvgOptions& options = {});

/// Draws a planar disassembly: a frame with the whole assembly, then one frame per step of
/// the sequence, in rows of three. A step's frame shows its group: the `from` parts (fixed
/// parts hatched), the removed parts where they were (dashed, data-role="ghost") and moved
/// along the step's direction (dark, data-role="remove"), with an arrow between; the parts
/// of `from` they touch are orange (data-touch="true").
/// Groups: <g class="frame" data-step="K" data-direction="x y"> (step 0: the assembly, no
/// direction), <path class="part" data-name data-role="from|fixed|ghost|remove">,
/// <g class="direction-arrow">, <text class="verdict" data-disassemblable>.
/// @throws InputError for a spatial assembly.
void write_assembly_svg(std::ostream& out, const assembly::Assembly& a,
                        const assembly::AssemblyPlan& plan, const SvgOptions& options = {});

/// Draws the grasps of a synthesis (`polycone synth grasp ... --svg OUT`). Planar: one frame
/// per grasp, up to `frames` of them, in rows of three, best first, each titled with its
/// rank and epsilon ("rank 1: ε = 0.2425", "(~)" when epsilon is rounded), showing the
/// object, every candidate point (grey dots) and the grasp's fingers (named c0, c1, .. by
/// candidate index, as the report numbers them, with their normals and friction cones). Spatial: an
/// orthographic view of the best grasp (write_spatial_svg) with the ranked list in the panel.
/// With `regions` (`--regions`, one per grasp in order), each finger's independent contact
/// region in the finger's colour: planar, a thick segment along its edge; spatial, a
/// translucent triangle on its face (the best grasp's); labelled "maximal" when
/// GraspRegions::exact, else "guaranteed"; a region of one vertex draws nothing more.
/// Groups: <g class="grasp" data-rank data-epsilon data-candidates="c0, c3, c5"
/// data-map="s tx ty" (x drawn at (tx + s x, ty - s y)) data-regions="maximal|guaranteed">,
/// <circle class="candidate">, <g class="finger" data-x data-y>, <path class="region"
/// data-candidate data-vertices="x1 y1 x2 y2" (exact)>.
void write_grasps_svg(std::ostream& out, const io::SynthesisScene& s,
                      const synthesis::GraspSynthesis& g, std::size_t frames = 6,
                      const SvgOptions& options = {},
                      const std::vector<synthesis::GraspRegions>& regions = {});

/// Draws the best fixtures of a part (`polycone synth fixture ... --svg OUT`): one frame per
/// design, up to `frames` of them, in rows of three, best first. A frame shows the lattice's
/// holes near the part, the posed part, the three locators (disks of radius R, or dots),
/// the clamp pushing on its contact (an arrow along the inward normal) and the segment of
/// clamp positions that close (a thick line on the clamp's edge).
/// Groups: <g class="fixture" data-rank="K" data-quality>, <path class="part">,
/// <circle class="locator" data-i data-j>, <g class="clamp">, <path class="clamp-segment">.
void write_fixtures_svg(std::ostream& out, const geometry::Polygon& part,
                        const synthesis::FixtureSynthesis& f, const std::string& title,
                        std::size_t frames = 6);

}  // namespace polycone::picture
