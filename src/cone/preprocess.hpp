#pragma once
// Before a conversion: answers that an LP gives at once, and rows that an LP proves
// redundant (internal: used by conversion.cpp). Everything here only ever *proves*: a row
// is dropped only when it is certified to be a nonnegative combination of the rows kept
// (plus the equalities), and {0} is answered only with Gordan's certificate checked
// exactly. Whatever cannot be proved is left to the double description, so no answer
// changes.
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "exact_rows.hpp"
#include "polycone/cone/forms.hpp"
#include "polycone/lp/cone_membership.hpp"

namespace polycone::detail {

class FloatScreen;  // preprocess.cpp: the float tests that spare LPs whose answer they foresee

/// The LP steps on the rows of f, where cheap signals say they pay (bench/RESULTS.md
/// sections 12, 14 and 27). One float copy of the rows serves every LP and the screens in
/// front of them.
class Preprocessor {
 public:
  explicit Preprocessor(const RowsRef& f);
  ~Preprocessor();
  Preprocessor(const Preprocessor&) = delete;
  Preprocessor& operator=(const Preprocessor&) = delete;
  /// With more than 2 dim + 2 inequality rows (and more than 16 for dim <= 4): whether the
  /// cone is {0}, proved: the rows have rank dim and -(sum of the inequality rows) is a
  /// nonnegative combination of them plus a combination of the equalities, so a strictly
  /// positive combination of the inequalities lies in the equalities' span (Gordan). False
  /// when not proved, and at once, with no LP, where the float screen finds a direction
  /// strictly inside every row.
  bool zero();
  /// With more than 4 dim rows (dim >= 5): whether at least 2 of 8 evenly spaced rows
  /// look redundant to the float LP (an estimate: what is dropped is proved). A row the
  /// float screen shows irredundant costs no LP; the count stops once it is decided.
  bool removal_pays();
  /// The indices of the inequality rows kept: each row dropped was certified, one by one,
  /// to be a nonnegative combination of the rows still kept plus the equalities (so it is
  /// implied by them and the cone is the same). A row the screen shows irredundant is kept
  /// without its LP.
  std::vector<std::size_t> irredundant();
  /// The LPs these steps left out because a float screen foresaw their answer
  /// (ConversionStats::lps_spared).
  std::size_t lps_spared() const { return spared_; }

 private:
  const RowsRef& f_;
  std::optional<lp::ConeMembership> cone_;  // built on first use
  lp::ConeMembership& cone();
  std::unique_ptr<FloatScreen> screen_;  // built on first use, on cone()'s float rows
  const FloatScreen& screen();
  std::size_t spared_ = 0;
};

/// An upper bound on the extreme rays of the cone of f (modulo its lineality space), from
/// counting alone: each extreme ray of the pointed part, of dimension p <= dim, is the one
/// ray of the cone tight on some p - 1 independent rows, so there are at most
/// C(N, min(dim - 1, N / 2)) of them for N rows. In doubles, rounded up by a margin far above
/// the rounding error, and +inf past the doubles' range. The same bound holds for a span
/// form's facets (the polar's rays). Used to skip the size checks where the answer surely fits.
double ray_count_upper_bound(const RowsRef& f);

/// The cone of f as a product: with y = (t, x_1, .., x_k), t one column (the "hub", for a
/// cdd file its homogenizing column), the rows split into k >= 2 groups whose other columns
/// are disjoint, so that C = {y | (t, x_j) in C_j for each j} (plus rows on t alone). Then
/// C n {t = 1} is the product of the polyhedra C_j n {t = 1}, and when every C_j is pointed
/// the extreme rays of C with t > 0 are the products of those of the C_j (the vertices of a
/// product are the tuples of the factors' vertices); likewise for t < 0. So the cube in
/// R^199 (199 segments) has 2^199 vertices, certainly, at the cost of 199 conversions in R^2.
struct ProductSplit {
  std::vector<FaceForm> factors;  ///< each C_j, the hub its column 0, then x_j's columns
  /// whether t = 1 (t = -1) satisfies the rows on the hub alone
  bool positive_side = true, negative_side = true;
};
/// A split with the hub at column 0 or at the column in most rows (the first that splits),
/// or none. Zero columns are ignored (free coordinates: the rays modulo lineality are the
/// same without them). O(entries) for each hub tried.
std::optional<ProductSplit> product_split(const RowsRef& f);

/// Where the answer may not fit in options.max_rays (ray_count_upper_bound), the product
/// bound: LimitError, naming `what` ("extreme rays", "facets"), when the cone is a product
/// whose answer is certainly larger. Defined in conversion.cpp, which runs it first in every
/// exact conversion; the --float path runs it before its double-precision one.
void check_answer_size(const RowsRef& f, const ConversionOptions& options, const char* what);

}  // namespace polycone::detail
