#pragma once
// The report of `polycone test resists` (analysis/resists.hpp): does the grasp resist an
// external wrench, with its certificate (the contacts' multipliers, or a separating twist).
//
// JSON keys: test ("resists"), files [the scene's name in messages], wrench (exact), answer
// ("yes" | "no"), resists (bool), decided_by, certificate: {"balances": [{"choice",
// "forces": [{"contact", "normal", "edge", "force", "wrench", "multiplier"}]}]} when yes, or
// {"twist", "work" (w . dq > 0), "choice", "coulomb"} when no; friction_edges.
#include <iosfwd>
#include <string>
#include <vector>

#include "polycone/analysis/resists.hpp"
#include "polycone/contact/scene.hpp"

namespace polycone::io {

/// `file` names the scene in the report ("files").
void write_resists_json(std::ostream& out, const Resistance& r, const std::vector<Rational>& wrench,
                        const std::string& file);
/// The same for people: "yes" or "no", then the certificate in words.
void write_resists_text(std::ostream& out, const Scene& scene, const Resistance& r,
                        const std::vector<Rational>& wrench);

}  // namespace polycone::io
