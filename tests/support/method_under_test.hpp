#pragma once
// The conversion method a suite runs with. tests/cone/CMakeLists.txt builds the property
// and cddlib differential suites once per method, defining POLYCONE_TEST_METHOD to the
// ConversionMethod's name (automatic when it is not defined), so each method must pass the
// same checks; POLYCONE_TEST_ORDER likewise names a RowOrder (the default when not defined).
#include "polycone/cone/conversion.hpp"

#ifndef POLYCONE_TEST_METHOD
#define POLYCONE_TEST_METHOD automatic
#endif

namespace polycone::testing {

inline ConversionOptions suite_options() {
  ConversionOptions o;
  o.method = ConversionMethod::POLYCONE_TEST_METHOD;
#ifdef POLYCONE_TEST_ORDER  // a row order of the double description (RowOrder's name)
  o.order = RowOrder::POLYCONE_TEST_ORDER;
#endif
  return o;
}

}  // namespace polycone::testing

namespace polycone {
using testing::suite_options;
}  // namespace polycone
