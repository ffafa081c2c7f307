// Form closure of a square held by four fixed points, built with the C++ scene API (no
// JSON), and the certificate that proves it: a positive combination of the contact vectors
// d_i = [n_i; x_i cross n_i] that sums to zero, with rank 3 (Gordan's alternative).
#include <iostream>

#include "polycone/analysis/displacements.hpp"

int main() {
  using polycone::Rational;
  polycone::Scene square;
  square.space = polycone::Space::planar;
  auto add = [&](Rational x, Rational y, Rational nx, Rational ny) {
    polycone::Contact c;
    c.point = {x, y};
    c.normals = {{nx, ny}};  // from the square toward the fixed point it touches
    square.contacts.push_back(c);
  };
  const Rational half(1, 2);
  add(1, half, 1, 0);     // right side
  add(half, 1, 0, 1);     // top
  add(-1, -half, -1, 0);  // left
  add(-half, -1, 0, -1);  // bottom

  const polycone::FormClosure fc = polycone::form_closure(square);
  std::cout << "form closure: " << (fc.closed ? "yes" : "no") << "\n";
  for (const auto& c : fc.certificates) {
    const auto& rows = c.certificate.rows.inequalities;
    for (std::size_t i = 0; i < rows.size(); ++i)
      std::cout << "  " << c.certificate.inequality_multipliers[i].get_str() << " * ["
                << polycone::to_string(rows[i]) << "]\n";
    std::cout << "  = 0\n";
  }
  // Without the bottom point the square can escape; the escape is a certificate too.
  square.contacts.pop_back();
  const polycone::FormClosure open = polycone::form_closure(square);
  std::cout << "three points: form closure " << (open.closed ? "yes" : "no") << ", escape dq = ["
            << polycone::to_string(open.escape) << "]\n";
  return fc.closed && !open.closed ? 0 : 1;
}
