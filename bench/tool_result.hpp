#pragma once
// What one tool did on one instance.
#include <cstddef>
#include <optional>
#include <string>

#include "polycone/numeric/integer.hpp"
#include "timing.hpp"

namespace polycone::bench {

/// The compared tools, in table order.
enum class Tool { polycone, polycone_float, cdd_float, cdd_gmp };
inline constexpr Tool kTools[] = {Tool::polycone, Tool::polycone_float, Tool::cdd_float,
                                  Tool::cdd_gmp};
inline constexpr std::size_t kToolCount = 4;
const char* tool_name(Tool t);

/// Output size as the yardstick counts it: extreme rays (HtoV) or facets (VtoH), and the
/// lineality dimension (HtoV) or number of equations (VtoH). Rows with a zero homogeneous
/// part, such as cddlib's apex vertex or its row 1 >= 0, are not counted.
struct Counts {
  std::size_t out = 0;
  std::size_t lin = 0;
  bool operator==(const Counts&) const = default;
};

enum class Status {
  ok,
  error,    ///< the tool threw or reported an error (note says what)
  skipped,  ///< not run: --max-seconds exceeded on a smaller size of the family
};

struct ToolResult {
  Status status = Status::skipped;
  Counts counts;
  Timing timing;
  double first_seconds = 0;  ///< the warm-up call, which --max-seconds looks at
  std::string note;
  /// The output rows of an exact tool (rays, or face vectors a with a.x <= 0), primitive
  /// and sorted, when the output has no lineality / equations: then the minimal form is
  /// unique and polycone's and cddlib's can be compared row by row.
  std::optional<Matrix> rows;
  // polycone exact only, from ConversionStats:
  std::size_t peak_rays = 0;
  std::string arithmetic;
};

}  // namespace polycone::bench
