#pragma once
// The analysis report of `polycone analyze` (CONVENTIONS.md 3): JSON for programs, text
// for people.
//
// JSON keys (CONVENTIONS.md fixes the first five; the rest are polycone's own):
//   dof, form_closure, accessible, displacement_set, force_set,
//   polycone (format version 1), name, space, axes {displacement, force},
//   detachable (= accessible, eq. 9),
//   pieces {total, examined, nonzero, form_closure_examined},
//   form_closure_certificate: {"escape": dq, "choice": [..]} when not closed, else
//       {"gordan": [{"choice": [..], "rows": [[..]], "multipliers": [..],
//                    "equality_rows": [[..]], "equality_multipliers": [..]}]},
//   translational_directions: array of cones in (dx, dy[, dz]),
//   hybrid_control {position_both_senses (array of cones {rays, lines}: B = A n -A),
//                   position_bidirectional (the pieces' common lineality, a basis),
//                   position_unidirectional (one list per piece: rays r with -r not in A),
//                   piece_lineality (one basis per piece),
//                   force_bidirectional, force_unidirectional},
//   friction (bool), force_closure (bool),
//   force_closure_certificate: {"multipliers": [..] (one branch only), "gordan": [{"choice",
//       "rows", "multipliers"}]} when closed, or {"unbalanced_wrench": [..], "choice": [..]}.
// A cone is {"rays", "lines", "faces", "equalities"} (minimal forms). Integers that do not
// fit in 64 bits are written as decimal strings.
#include <iosfwd>
#include <string>

#include "polycone/analysis/analyze.hpp"
#include "polycone/contact/scene.hpp"

namespace polycone::io {

void write_analysis_json(std::ostream& out, const Scene& scene, const Analysis& a);

struct TextReportOptions {
  /// Exact integers everywhere. Off (the default): a vector with an integer of more than 12
  /// digits is shown as decimals scaled to max-abs 1, 6 significant digits, marked "~[...]".
  bool exact = false;
};
void write_analysis_text(std::ostream& out, const Scene& scene, const Analysis& a,
                         const TextReportOptions& options = {});

/// Axis names: dx dy dtheta / fx fy m (planar), dx dy dz dthx dthy dthz / fx fy fz mx my mz.
std::vector<std::string> displacement_axes(Space space);
std::vector<std::string> force_axes(Space space);

/// "dx - 2 dtheta" for the vector (1, 0, -2) on the given axes; "0" for zero.
std::string linear_form(const Vector& v, const std::vector<std::string>& axes);

}  // namespace polycone::io
