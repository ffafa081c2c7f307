#pragma once
// The float filter of grasp synthesis (issue 29): decisions in doubles with a rigorous error
// bound, each either certain or "unknown" (the caller then decides exactly).
//
// Positive spanning. Exact integer rows w_k in R^d are rounded to doubles r~_k = w_k / s_k
// (s_k > 0 their largest entry's double, so |r~_k - w_k / s_k| <= 5e-16 entrywise: positive
// factors change no verdict). A small LP in doubles proposes a certificate: first the
// quick one (is -sum_k r_k in the rows' cone? positively_spans_quick()), then where that
// does not settle it the max-min one (max t: sum_k lambda_k r_k = 0, sum lambda = 1,
// lambda_k >= t). The certificate is then checked with a priori bounds of every rounding
// (Higham's gamma_n) and of the rows' own rounding:
// - spans: lambda~ > 0 and a basis B of d rows; the exact lambda_B = -B^-T sum_N lambda~_k w_k
//   is bounded through an approximate inverse R with ||I - R B^T|| < 1 (so B is a basis):
//   when every lambda_B is still > 0, the rows have a strictly positive dependency and rank
//   d, so they positively span R^d;
// - does not span: the LP's dual u with r_k . u < 0 for every k, checked with its bound: no
//   positive combination reaches u.
// Anything else (a bound too wide, a dependency or a separation on the boundary, numbers out
// of double range) is "unknown".
//
// The quality. An upper bound of the Ferrari-Canny epsilon of points p_k (unit wrenches in
// the normalized space) known to within a relative distance `relative_error` of the exact
// points: the float double description of the polar proposes the weakest facet's unit
// normal u, and epsilon <= max_k u . p_k for every unit u (the support function of the hull),
// rounded upward. It only ever cuts a grasp whose exact quality is below a threshold.
#include <array>
#include <cstddef>
#include <limits>
#include <vector>

#include "polycone/numeric/integer.hpp"

namespace polycone::synthesis {

/// Rows rounded to doubles for the filter, each scaled by a positive factor to max-abs 1.
struct FloatRows {
  std::size_t dim = 0;
  std::vector<double> values;  ///< row-major
  /// false: some entry is out of double range (the filter then answers unknown).
  bool finite = true;
  std::size_t rows() const { return dim == 0 ? 0 : values.size() / dim; }
  void append(const FloatRows& r);
};

FloatRows float_rows(const Matrix& rows, std::size_t dim);

enum class FilterVerdict { yes, no, unknown };

/// Whether the exact rows that `rows` rounds positively span R^dim (see above). On unknown,
/// `direction` (when given) gets the LP's last direction u that every row nearly opposes
/// (r_k . u <= ~0), for an exact certificate (closed_halfspace_certificate()).
FilterVerdict positively_spans_filtered(const FloatRows& rows,
                                        std::vector<double>* direction = nullptr);

/// The first stage of positively_spans_filtered() alone: whether minus the sum s of the
/// rows lies in their cone (phase 1 of the simplex method on sum mu_k r_k = -s, mu >= 0).
/// Feasible: lambda = 1 + mu > 0 is a positive dependency, certified with a basis of d rows
/// (lambda_B = M^-1 b bounded through an approximate inverse, as above); infeasible: the
/// phase-1 duals u have r_k . u <= 0 on every row, made strict on the tight rows and checked
/// with their bound. About d pivots where the max-min LP takes five times as many; unknown
/// where it does not settle (positively_spans_filtered then runs the LP).
FilterVerdict positively_spans_quick(const FloatRows& rows);

namespace detail {
/// positively_spans_quick()'s "yes" check alone (exposed for its tests): true only when it
/// proves that the exact rows v_k = w_k / s_k that `rows` rounds (see above) have rank d and
/// the strictly positive dependency sum_{k not in basis} v_k + sum_i lambda_i v_basis[i] = 0,
/// lambda = M^-1 b > 0, M the matrix whose column i is row basis[i] and b = -sum_N v_k;
/// `inverse` (d x d, row-major) is a claimed approximation of M^-1, trusted in nothing (only
/// its bound ||I - inverse M|| < 1/2 is used). false also for rows out of double range,
/// m <= d, or `basis` not d distinct row indices.
bool certifies_unit_dependency(const FloatRows& rows, const std::vector<std::size_t>& basis,
                               const std::vector<double>& inverse);
}  // namespace detail

/// An exact certificate that the integer `rows` (those `approx` rounds) do not positively
/// span R^dim: the rows that `u` is nearly orthogonal to have a one-dimensional null space
/// {t v}, and every row lies on one side of it (w . v <= 0 for all, or >= 0 for all), so a
/// closed half-space holds them all. false: no certificate (decide another way).
bool closed_halfspace_certificate(const Matrix& rows, const FloatRows& approx,
                                  const std::vector<double>& u);

/// One spatial point contact's wrench rows for the line test (issue 29): `usable` when every
/// row is exactly [f; x cross f] for the contact's point x (checked once, exactly).
struct PointRows {
  bool usable = false;
  std::array<Integer, 3> x;  ///< the point is x / den, den > 0
  Integer den;
  std::array<double, 3> xd{};    ///< the point in doubles (each within 2^-52 |x_i|)
  Matrix forces;                 ///< each row's force part f, exact
  std::vector<double> forces_f;  ///< f rounded, each row scaled to max-abs 1, 3 per row
};

/// `rows` (integers, 6 per row) of one contact at `point` (3 rationals).
PointRows point_rows(const Matrix& rows, const std::vector<Rational>& point);

/// The line test: for two contacts a and b at distinct points, every wrench of a and b has
/// no moment about the line through them, so v = [x_a cross d; d], d = x_b - x_a, has
/// v . w = 0 on their rows and v . w = f . ((x_a - x_k) cross d) on the rows [f; x_k cross
/// f] of any other contact k. When those all have one sign (or are 0), for some pair, every
/// row lies in the closed half-space of v != 0, so the rows do not positively span R^6.
/// The signs are taken in doubles with a rigorous bound, exactly (integers) where the bound
/// does not settle them. `no`: certain; `unknown`: no pair certifies (decide another way).
/// Unknown unless every contact is usable.
FilterVerdict line_test(const std::vector<const PointRows*>& contacts);

struct EpsilonBound {
  /// The float estimate of epsilon, and a rigorous upper bound (+inf: none found).
  double estimate = 0;
  double upper = std::numeric_limits<double>::infinity();
};

/// `points`: row-major, `dim` per point; each exact point within relative_error * |p~_k|
/// (Euclidean) of p~_k.
EpsilonBound epsilon_upper_bound(const std::vector<double>& points, std::size_t dim,
                                 double relative_error);

/// The same bound from fixed directions only (the axes both ways, the diagonals, and
/// `extra` when given): the least over them of max_k u . p_k, rounded upward. Cheaper than
/// the hull, and as rigorous.
double epsilon_directions_bound(const std::vector<double>& points, std::size_t dim,
                                double relative_error, const std::vector<double>& extra = {});

/// The support of `points` along each of `directions` (row-major, `dim` per direction), each
/// exact point within relative_error of its double as above: max_k u . p_k rounded upward,
/// not divided by |u| (a candidate's share of epsilon_directions_bound: the bound of a union
/// of point sets along u is the largest of their supports, over a lower bound of |u|).
std::vector<double> support_values(const std::vector<double>& points, std::size_t dim,
                                   double relative_error, const std::vector<double>& directions);

/// The same bound from a local search on the polar {a | p_k . a <= 1}: from `start`, each
/// round maximizes v . a by a small LP and moves v to the vertex found, so |a| grows to a
/// local maximum (epsilon <= 1 / |a|, the bound taken from a / |a| as above). +inf when the
/// LP fails. `direction`, when given, gets the direction of the least bound found (left as
/// it was when none).
double epsilon_local_bound(const std::vector<double>& points, std::size_t dim,
                           double relative_error, const std::vector<double>& start,
                           std::vector<double>* direction = nullptr);

}  // namespace polycone::synthesis
