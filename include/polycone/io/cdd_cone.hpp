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
#include "polycone/io/cdd_format.hpp"

namespace polycone {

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

}  // namespace polycone
