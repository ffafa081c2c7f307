// The contact modes of a planar box on a table, built with the C++ scene API: which corners
// stay on the table, and with friction which stick or slide, each with an exact witness
// twist. Two corners give 4 contacting/separating modes (slide, tip about either corner,
// lift) and 10 sticking/sliding modes.
#include <iostream>

#include "polycone/analysis/modes.hpp"

int main() {
  polycone::Scene box;
  box.space = polycone::Space::planar;
  for (int x : {-1, 1}) {
    polycone::Contact c;
    c.point = {x, 0};
    c.normals = {{0, -1}};  // from the box into the table
    box.contacts.push_back(c);
  }
  polycone::ModesOptions options;
  options.friction = true;
  const polycone::ContactModes modes = polycone::contact_modes(box, options);
  std::cout << modes.contacting_modes << " contacting/separating modes, " << modes.modes.size()
            << " sticking/sliding modes\n";
  for (const polycone::ContactMode& m : modes.modes) {
    std::cout << "  contacting {";
    for (std::size_t i : m.contacting) std::cout << ' ' << i;
    std::cout << " }";
    for (const polycone::ContactSliding& s : m.sliding)
      std::cout << "  " << s.contact << ':'
                << (s.sticking()     ? "sticking"
                    : s.signs[0] > 0 ? "left"
                                     : "right");
    std::cout << "   twist [" << polycone::to_string(m.twist) << "]\n";
  }
  return modes.contacting_modes == 4 && modes.modes.size() == 10 ? 0 : 1;
}
