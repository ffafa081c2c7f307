#pragma once
// The report of `polycone modes` (CONVENTIONS.md 8; docs/FORMATS.md, "Contact modes"): JSON
// for programs, text for people.
//
// JSON keys: polycone (1), name, space, dof, axes (the displacement axes), friction (bool),
// counts {contacting (contacting/separating modes), sliding (sticking/sliding modes, with
// friction only)}, contacts (their names), and "modes": a list of
//   {"contacting": [contact indices, 0-based, ascending], "separating": [the others],
//    "normals": {"i": [tight normals]} for contacting "all" contacts with several normals,
//    "sliding": {"i": "sticking" | "left" | "right" (planar) | "sticking" | [s1, s2] (spatial)},
//    "tangent_normals": {"i": k} for a sliding contact with several normals,
//    "twist": [the witness dq, integers]}.
// "sliding" is {} without friction. Integers past 64 bits are decimal strings.
#include <iosfwd>
#include <string>

#include "polycone/analysis/modes.hpp"
#include "polycone/contact/scene.hpp"

namespace polycone::io {

void write_modes_json(std::ostream& out, const Scene& scene, const ContactModes& modes);
void write_modes_text(std::ostream& out, const Scene& scene, const ContactModes& modes);

/// A contact's sliding in words: "sticking", planar "left" / "right", spatial "sliding(+,-)".
std::string sliding_label(Space space, const ContactSliding& s);

}  // namespace polycone::io
