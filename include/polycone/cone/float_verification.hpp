#pragma once
// Double-precision conversion whose answer is verified exactly before it is returned.
//
// The double description method in doubles (conversion.hpp, to_span_form_float) is fast
// but can return a wrong cone on ill-conditioned input (a cyclic polytope: 1,282 facets
// instead of 3,250). Here its answer only proposes the combinatorics, which are then
// certified in exact integers. For face -> span (span -> face is the same on the polar,
// with the generators as rows and the lines as equalities), with the input rows A
// (inequalities) and E (equalities) of rank r in R^d:
//
//  1. Lineality: the lineality space L is the kernel of the rows, exactly (dimension
//     d - r); the double answer must have d - r lines. The rest works modulo L, in R^r
//     (the rows restricted to r independent columns: a pointed cone).
//  2. Soundness of each ray: its tight rows, as the double path saw them (|a.u| <= eps on
//     vectors scaled to max-abs 1), must have rank r - 1 exactly; their exact kernel modulo
//     L is then one ray x, which must satisfy every row exactly (a.x <= 0, E x = 0). So x
//     is an extreme ray. Its exact zero set Z(x) (the inequality rows with a.x = 0) names it.
//  3. Simplicity: each ray must be simple, with exactly r - 1 - rank(E) tight inequality
//     rows (independent modulo E). A degenerate ray is not certified.
//  4. Completeness through adjacency: at a simple ray x, dropping one tight row leaves the
//     rows of a 2-face, which holds exactly one other extreme ray, the neighbour along
//     that edge; it is in the answer exactly when another ray's zero set contains
//     Z(x) minus that row. Every edge of every ray must lead to a ray of the answer. The
//     graph of a pointed cone's extreme rays is connected, so a nonempty set of extreme
//     rays closed under adjacency is all of them. No ray at all is right only when the
//     cone is its lineality space: when rank(E) = r, or by Gordan's certificate (positive
//     multipliers on the inequalities that, with the equalities, sum the rows to zero),
//     found by an exact LP and checked.
// The rays are deduplicated by zero set. Once certified, the exact rays are put in the
// canonical form of the exact conversion: the answer is then the same, byte for byte, as
// to_span_form's. When any step fails (or the double path stops: a number too large for a
// double, the ray limit), the answer is computed by the exact conversion instead and the
// report says what failed. So what these functions return is always right.
//
// Cost: one exact kernel of r - 1 rows in R^r and the m products with the rows per ray
// (O(rays (r^3 + m r))), in 64-bit integers where they fit (then 128 bits, then GMP),
// plus the double-precision conversion; see bench/RESULTS.md for the measured cost against
// the exact conversion and how often it declines.
#include <optional>
#include <string>

#include "polycone/cone/conversion.hpp"
#include "polycone/cone/forms.hpp"

namespace polycone {

/// What the exact check of a double-precision answer found.
struct FloatVerification {
  /// True when the double-precision answer was certified (and is what was returned).
  bool certified = false;
  /// When not certified: what failed, one line without a final period (the exact answer
  /// was returned instead).
  std::string failure;
};

/// Face form -> minimal span form: the double-precision answer when certified exactly,
/// else the exact conversion's. Either way the result equals to_span_form(face, exact).
/// @throws InputError if a row has the wrong length. @throws LimitError when the exact
///   conversion, if needed, passes exact.max_rays.
SpanForm to_span_form_verified_float(const FaceForm& face, const FloatOptions& options = {},
                                     const ConversionOptions& exact = {},
                                     FloatVerification* report = nullptr);

/// Span form -> minimal face form, the same way (on the polar).
FaceForm to_face_form_verified_float(const SpanForm& span, const FloatOptions& options = {},
                                     const ConversionOptions& exact = {},
                                     FloatVerification* report = nullptr);

/// The check alone, on a given double-precision span form `answer` of face{face} computed
/// with tolerance eps: the exact canonical span form (that of to_span_form) when the answer
/// is certified, else nullopt, with report->failure saying why.
/// @throws InputError if a row or a vector of the answer has the wrong length.
std::optional<SpanForm> verify_float_span_form(const FaceForm& face, const FloatSpanForm& answer,
                                               double eps = FloatOptions{}.eps,
                                               FloatVerification* report = nullptr);

}  // namespace polycone
