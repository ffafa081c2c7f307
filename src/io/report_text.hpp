#pragma once
// Internal to io: the pieces of text reports that several reports print alike.
#include <string>
#include <vector>

#include "polycone/numeric/integer.hpp"

namespace polycone::detail {

/// "1/2 -3 0": exact rationals separated by spaces; "(empty)" for none.
inline std::string rationals_text(const std::vector<Rational>& v) {
  if (v.empty()) return "(empty)";
  std::string s;
  for (const Rational& x : v) {
    if (!s.empty()) s += ' ';
    s += x.get_str();
  }
  return s;
}

}  // namespace polycone::detail
