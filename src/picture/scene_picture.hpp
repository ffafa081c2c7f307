#pragma once
// Internal to the scene picture: scene_picture.cpp draws the scene, scene_panel.cpp the
// side panel beside it. Both share the styles, told apart in grey scale: motion is heavy
// and solid, force dashed and hatched, normals thin and black, friction dotted and light.
#include <array>
#include <string>
#include <vector>

#include "polycone/analysis/analyze.hpp"
#include "polycone/analysis/planar.hpp"
#include "polycone/contact/scene.hpp"
#include "svg_writer.hpp"

namespace polycone::picture::svg {

inline constexpr Stroke kBodyEdge{"#222", 1.6, ""};
inline constexpr Stroke kMotion{"#1f4e96", 3.0, ""};
inline constexpr Stroke kMotionThin{"#1f4e96", 1.0, ""};
inline constexpr Stroke kForce{"#9c2f1c", 2.0, "7 4"};
inline constexpr Stroke kForceSolid{"#9c2f1c", 2.2, ""};
inline constexpr Stroke kNormal{"#000", 1.8, ""};
inline constexpr Stroke kNormalAny{"#000", 1.8, "4 3"};
inline constexpr Stroke kFriction{"#666", 1.2, "2 3"};
inline constexpr const char* kBodyFill = "#e4e4e4";
inline constexpr const char* kMotionFill = "#c8d6ee";

using QPoint = PlanarPoint;

/// A rotating extreme ray or line of the pieces of A (dtheta != 0), drawn as its
/// instantaneous centre, and the pieces (0-based) that hold it.
struct Twist {
  Vector dq;
  bool line = false;
  std::vector<std::size_t> pieces;
};

/// The twist's axes for labels, with the Greek letter the paper uses: dx dy dθ.
const std::vector<std::string>& dq_axes();

/// A wrench of F in the panel's and the picture's words: "+(4 fx − fy − m)" for the ray
/// (4, -1, -1), "±(..)" for a line.
std::string force_text(const Vector& f, bool line);

/// The instantaneous centre of a twist with dtheta != 0 (analysis/planar.hpp).
inline QPoint centre_of(const Vector& dq) { return *instantaneous_centre(dq); }

/// What the side panel shows besides the analysis: the directions drawn (in the order of
/// the tags R1, R2, ..), which glyphs the picture holds (the legend lists only those), and
/// where the panel goes.
struct PanelInput {
  const Scene& scene;
  const Analysis& analysis;
  const std::vector<Vector>& moves;       ///< translational rays (dx, dy)
  const std::vector<Vector>& move_lines;  ///< translational lines
  const std::vector<Twist>& twists;
  bool part_drawn = false;
  bool part_is_hull = false;
  bool environment_drawn = false;  ///< fixed bodies of the scene file's geometry
  bool wedge_drawn = false;
  bool line_of_action_drawn = false;
  double x = 0;      ///< left edge of the text
  double width = 0;  ///< text wraps at this width
  double top = 0;    ///< baseline of the first heading
  double font_size = 14;
};

/// The verdicts, the sets in words and the legend, as <g class="verdicts">, <g class="sets">
/// and <g class="legend">.
/// Returns the baseline of the panel's last line, in pixels.
double draw_scene_panel(Writer& w, const PanelInput& in);

}  // namespace polycone::picture::svg
