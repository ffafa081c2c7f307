#pragma once
// The paper's decision procedures (section 4) with certificates: NONZERO, ELEMENT, SUBSET
// and equality. Where the cone's stored form does not answer directly they either convert
// (the paper's route through CONVERT) or solve a small exact LP (polycone/lp); see Method.
// A "no" from NONZERO always runs one LP, for Gordan's certificate. Every answer is exact.
#include <vector>

#include "polycone/cone/cone.hpp"

namespace polycone {

enum class Method {
  /// Direct evaluation where a stored form answers; otherwise conversion up to dimension 8
  /// (where one exact conversion is measured cheaper than one exact LP) and LP above.
  automatic,
  lp,          ///< LP whenever the answer is not immediate from the stored form
  conversion,  ///< the paper's route: convert to the needed form, then read the answer
};

struct NonzeroResult {
  bool nonzero = false;
  /// nonzero: an element of the cone other than 0 (primitive integers).
  Vector element;
  /// not nonzero, so the cone is {0}: Gordan's alternative on the face form `rows`:
  /// positive integers y_i > 0 for every inequality and integers z_j for every equality with
  /// sum y_i a_i + sum z_j e_j = 0, the rows having rank n. Then the rows positively span
  /// R^n and no x other than 0 satisfies them.
  FaceForm rows;
  Vector inequality_multipliers;
  Vector equality_multipliers;
};

/// NONZERO(A): does the cone hold an element other than 0?
NonzeroResult is_nonzero(const Cone& c, Method method = Method::automatic);

struct ElementResult {
  bool contains = false;
  /// contains, decided on a span form: r = sum lambda_i u_i + sum mu_j l_j with every
  /// lambda_i >= 0, the coefficients refer to `generators`. Empty when decided on a face
  /// form, where "r satisfies every row" is the certificate.
  SpanForm generators;
  std::vector<Rational> ray_coefficients;
  std::vector<Rational> line_coefficients;
  /// not contained: a face vector a of the cone (a.x <= 0 on the whole cone) with a.r > 0.
  Vector separating;
};

/// ELEMENT(r, A): is r in the cone? On a cone held in span form only, automatic solves the
/// LP, so that "yes" carries the coefficients. @throws InputError if r has the wrong length.
ElementResult contains(const Cone& c, const Vector& r, Method method = Method::automatic);

struct SubsetResult {
  bool subset = false;
  /// not a subset: an element of A that is not in B, and a face vector of B that excludes it
  /// (separating . witness > 0, separating . x <= 0 on B).
  Vector witness;
  Vector separating;
};

/// SUBSET(A, B): is A contained in B? @throws InputError on different dimensions.
SubsetResult is_subset(const Cone& a, const Cone& b, Method method = Method::automatic);

struct EqualResult {
  bool equal = false;
  /// not equal: which inclusion fails (true: A is not in B) and its certificate.
  bool a_not_in_b = false;
  SubsetResult counterexample;
};

/// A = B, as two inclusions.
EqualResult equals(const Cone& a, const Cone& b, Method method = Method::automatic);

}  // namespace polycone
