#pragma once
// From cdd matrices to cones and back, with cddlib's homogenization of polyhedra.
//
// A cdd file is homogeneous when its first column is all zero (H: every b = 0; V: no
// point, only rays and lines). It then describes a cone in R^d, d = cols - 1:
//   H row `0 c`  ->  face vector a = -c  (c.x >= 0  <=>  a.x <= 0),
//   V row `0 u`  ->  ray u (a line if the row is in `linearity`).
// Otherwise it describes a polyhedron, converted as cddlib does through the cone in
// R^cols of the homogenized rows, with y0 >= 0 added on the H side; a ray (t, v) of that
// cone with t > 0 is the point v / t, one with t = 0 a ray.
#include "polycone/cone/conversion.hpp"
#include "polycone/cone/float_verification.hpp"
#include "polycone/cone/forms.hpp"
#include "polycone/io/cdd_file.hpp"
#include "polycone/lp/simplex.hpp"

namespace polycone::io {

/// Is the file's first column all zero?
bool is_homogeneous(const CddMatrix& m);

/// The face form of an H matrix (homogenized when inhomogeneous).
/// @throws InputError if m is not an H-representation.
FaceForm face_form_of(const CddMatrix& m);
/// The span form of a V matrix (homogenized when inhomogeneous).
/// @throws InputError if m is not a V-representation, or a row has a negative first
///   entry, or a line (linearity row) has a nonzero first entry.
SpanForm span_form_of(const CddMatrix& m);

/// Writes a face form as an H matrix (`0 -a` rows for a cone; `c = -f` rows for a
/// homogenized polyhedron when homogeneous is false).
CddMatrix cdd_matrix_of(const FaceForm& f, bool homogeneous);
/// Writes a span form as a V matrix; when homogeneous is false the rays (t, v) with t > 0
/// become points `1 v/t`, printed first. The cone {0} is written as the single point
/// `1 0 .. 0`, as cddlib does, because cddlib reads an empty V-representation as an error.
CddMatrix cdd_matrix_of(const SpanForm& s, bool homogeneous);

/// The other representation of the same cone or polyhedron: H -> V or V -> H, exact.
CddMatrix convert(const CddMatrix& in, const ConversionOptions& options = {},
                  ConversionStats* stats = nullptr);
/// The same in double precision (`polycone convert --float`); the output's number type
/// is real.
CddMatrix convert_float(const CddMatrix& in, const FloatOptions& options = {});
/// `polycone convert --float`: the double-precision answer once verified exactly
/// (float_verification.hpp), else the exact answer; `report` says which, and why. The rows
/// are exact; the number type is real when a double holds every number exactly.
CddMatrix convert_float_verified(const CddMatrix& in, const FloatOptions& options,
                                 const ConversionOptions& exact, FloatVerification* report);

/// The answer to a cdd file's LP (`maximize`/`minimize` after "end"), in cddlib's sign
/// conventions: row i reads b_i + a_i . x >= 0 (= 0 for a linearity row), the objective is
/// f(x) = c_0 + c . x.
struct CddLpResult {
  lp::Status status = lp::Status::infeasible;
  /// optimal: an optimal point; unbounded: a feasible point.
  std::vector<Rational> x;
  /// optimal: f(x).
  Rational value;
  /// One multiplier y_i per row. optimal: c = -sum y_i a_i and value = c_0 + sum y_i b_i,
  /// with y_i >= 0 (maximize) or <= 0 (minimize) on inequality rows, any sign on linearity
  /// rows: the dual certificate that no feasible point does better. infeasible: y_i >= 0 on
  /// inequality rows, sum y_i a_i = 0 and sum y_i b_i < 0 (Farkas): the rows' combination
  /// reads 0 >= a positive number.
  std::vector<Rational> y;
  /// unbounded: a_i . direction >= 0 on every row (= 0 on linearity rows), and
  /// c . direction > 0 (maximize) or < 0 (minimize).
  std::vector<Rational> direction;
};

/// Solves the LP of an H matrix with an objective exactly (lp::solve), its certificate
/// checked exactly (lp::verify) before it is returned.
/// @throws InputError if the matrix is a V-representation or has no objective.
CddLpResult solve_cdd_lp(const CddMatrix& m);

/// Writes the answer in the layout of cddlib's LP results (scdd's .lps files): comment lines,
/// then "begin", primal_solution / dual_solution / optimal_value (optimal), dual_direction
/// (infeasible) or primal_solution and primal_direction (unbounded), "end". Multipliers
/// that are zero are not listed.
void write_cdd_lp_result(std::ostream& out, const CddMatrix& m, const CddLpResult& result);

}  // namespace polycone::io
