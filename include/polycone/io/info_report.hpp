#pragma once
// The report of `polycone info`: a cone's dimensions, pointedness, counts, a relative-interior
// point and its minimal forms.
//
// JSON keys: file, ambient_dimension, dimension, lineality_dimension, pointed, extreme_rays,
// facets, implicit_equalities, relative_interior_point, cone {rays, lines, faces,
// equalities} (the minimal forms, CONVENTIONS.md 3).
#include <iosfwd>
#include <string>

#include "polycone/cone/cone.hpp"

namespace polycone::io {

/// `file` names the cone in the report. Computes the cone's minimal forms if not yet known.
void write_info_json(std::ostream& out, const std::string& file, const Cone& cone);
void write_info_text(std::ostream& out, const std::string& file, const Cone& cone);

}  // namespace polycone::io
