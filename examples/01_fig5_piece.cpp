// The paper's Fig. 5: the piece A1 = face{d11, d22, d34, d44} of the admissible
// displacement set is the single ray span{[1,0,0]}: the part can only slide along +x.
#include <iostream>

#include "polycone/cone/cone.hpp"

int main() {
  using polycone::Vector;
  const Vector d11{0, 1, 1}, d22{-1, 1, -2}, d34{0, -1, 0}, d44{0, -1, -2};
  const polycone::Cone a1 = polycone::Cone::from_face({3, {d11, d22, d34, d44}, {}});
  std::cout << "A1 = span{";
  for (const auto& r : a1.span().rays) std::cout << " [" << polycone::to_string(r) << "]";
  std::cout << " } with " << a1.span().lines.size() << " lines\n";
  // its polar, with no computation: the forces A1 balances
  const polycone::Cone f = a1.polar();
  std::cout << "A1* has " << f.face().inequalities.size() << " facet(s): ";
  for (const auto& a : f.face().inequalities) std::cout << "[" << polycone::to_string(a) << "] ";
  std::cout << "and " << f.face().equalities.size() << " equalities\n";
  return a1.span().rays.size() == 1 ? 0 : 1;
}
