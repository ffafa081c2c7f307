#pragma once
// cddlib's conversion, timed in-process as the yardstick's driver src/cdd_bench.c does:
// dd_DDMatrix2Poly (default lexmin row order) + dd_CopyGenerators / dd_CopyInequalities,
// on a matrix built once before timing. The input cone is written homogeneously: a face
// vector a is the H row [0, -a], a ray u the V row [0, u], equalities and lines go in the
// linearity set.
//
// cddlib is GPL: it is linked into the tests and benchmarks only, never into the library.
// Both builds come from libcddgmp, which exports the GMP-rational dd_* API (compiled here
// with GMPRATIONAL, cdd_gmp_runner.cpp) and the double ddf_* API (cdd_float_runner.cpp);
// linking libcdd as well would clash on the dd_* symbols.
#include "instances.hpp"
#include "timing.hpp"
#include "tool_result.hpp"

namespace polycone::bench {

/// cddlib with GMP rationals. Fills `rows` for the row-by-row comparison with polycone.
ToolResult run_cdd_gmp(const Instance& instance, const TimingConfig& config);

/// cddlib in double precision. As in the yardstick, every input row is first scaled to
/// max-abs 1 (a positive scaling leaves the cone unchanged, and cddlib's fixed tolerances
/// assume entries of about that size); env CDD_ROWSCALE=0 turns this off.
ToolResult run_cdd_float(const Instance& instance, const TimingConfig& config);

}  // namespace polycone::bench
