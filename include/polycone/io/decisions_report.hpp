#pragma once
// The reports of `polycone test nonzero|contains|subset|equal` (cone/decisions.hpp): the
// answer and its certificate, in words or as JSON (CONVENTIONS.md 4).
//
// JSON keys: test, files, method, vector (contains only), answer ("yes" | "no"), the test's
// name (bool), certificate (when there is one):
//   nonzero yes: {"element"}; no: {"gordan": {"rows", "multipliers", "equality_rows",
//     "equality_multipliers", "rank"}};
//   contains no: {"separating", "dot"}; yes: {"satisfies_every_row": true} (decided on a
//     face form) or {"generators": {"rays", "lines"}, "ray_coefficients",
//     "line_coefficients"} (coefficients for the vector as given);
//   subset no: {"witness", "separating"}; equal no: the same and "a_not_in_b".
#include <iosfwd>
#include <string>
#include <vector>

#include "polycone/cone/decisions.hpp"

namespace polycone::io {

/// What every cone test's report names: the test, the files and the --method given.
struct DecisionHeader {
  std::string test;
  std::vector<std::string> files;  ///< as given: the JSON report's "files"
  std::string method = "auto";
  /// The files as the text names them ("<stdin>" for -), one per cone.
  std::vector<std::string> names;
};

enum class ReportFormat { text, json };

/// `names[0]` is the cone.
void write_nonzero_report(std::ostream& out, const DecisionHeader& h, const NonzeroResult& r,
                          ReportFormat format);
/// `r` is the vector as given; `e` the answer for its primitive integer multiple `scaled`
/// (membership does not change under positive scaling).
void write_contains_report(std::ostream& out, const DecisionHeader& h,
                           const std::vector<Rational>& r, const Vector& scaled,
                           const ElementResult& e, ReportFormat format);
/// `names` are A and B.
void write_subset_report(std::ostream& out, const DecisionHeader& h, const SubsetResult& s,
                         ReportFormat format);
void write_equal_report(std::ostream& out, const DecisionHeader& h, const EqualResult& e,
                        ReportFormat format);

}  // namespace polycone::io
