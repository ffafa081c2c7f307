// Input of the module_arrows tests (tests/CMakeLists.txt): read by
// cmake/check_module_includes.cmake as if it were a file of module cone, never compiled.
#include <vector>

#include "cone/arithmetic.hpp"
#include "polycone/io/analysis_report.hpp"
#include "polycone/numeric/integer.hpp"
