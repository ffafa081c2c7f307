// Uses the installed polycone: the cone over the 3-cube has 8 extreme rays.
#include <iostream>

#include "polycone/cone/conversion.hpp"

int main() {
  polycone::FaceForm f;
  f.dim = 4;
  for (int i = 1; i <= 3; ++i)
    for (int s : {1, -1}) {
      polycone::Vector a(4, 0);
      a[0] = -1;  // 1 - s x_i >= 0  <=>  (-1, s e_i) . (x0, x) <= 0
      a[static_cast<std::size_t>(i)] = s;
      f.inequalities.push_back(a);
    }
  std::cout << "rays " << polycone::to_span_form(f).rays.size() << "\n";
}
