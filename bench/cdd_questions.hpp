#pragma once
// The paper's decision questions (NONZERO, ELEMENT, SUBSET) and the expansion of a union of
// cones, answered through cddlib as a cddlib user would: dd_LPSolve on the textbook LP
// formulation, or dd_DDMatrix2Poly where a conversion is needed. For bench_decisions and
// bench_analysis.
//
// Both arithmetics come from libcddgmp: the GMP-rational dd_* API (cdd_questions_gmp.cpp,
// compiled with GMPRATIONAL) and the double ddf_* API (cdd_questions_float.cpp). The
// algorithms are written once (cdd_questions_impl.hpp) over a traits class per API.
// In the float build every vector is scaled to max-abs 1 first (a positive scaling of a row
// or a generator leaves the cone, the membership and the sign of each optimum unchanged),
// as bench_convert does for cddlib's fixed tolerances.
//
// cddlib is GPL: it is linked into the tests and benchmarks only, never into the library.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "polycone/cone/forms.hpp"

namespace polycone::bench {

/// cddlib's two LP algorithms; dual simplex is its default (dd_choiceLPSolverDefault).
enum class CddSolver { dual_simplex, criss_cross };

/// ELEMENT's LP: the feasibility question in the multipliers (k variables, the textbook
/// form), or its Farkas alternative in R^n (n variables, like the other questions' LPs).
enum class ElementLp { feasibility, farkas };

struct CddAnswer {
  /// false: cddlib reported an error, or an LP status the question cannot read (note).
  bool ok = true;
  bool yes = false;
  std::string note;
};

/// A question whose cddlib matrices are built once; `answer` solves it.
class CddQuestion {
 public:
  virtual ~CddQuestion() = default;
  /// Answers once and adds the seconds spent to *seconds: building the LP from the prebuilt
  /// matrix (dd_Matrix2LP), solving, reading the answer (and any conversion the question
  /// needs); freeing the LP data and the rank's sets comes after the clock stops.
  virtual CddAnswer answer(double* seconds) = 0;
};
using CddQuestionPtr = std::unique_ptr<CddQuestion>;

// The formulations (x in R^n; cddlib's H rows [b, -a] mean a.x <= b):
//  - NONZERO of face{A} (equalities E): maximize -s.x with s = sum a_i, subject to
//    A x <= 0, E x = 0, -s.x <= 1. A positive optimum is a nonzero element. An optimum 0
//    means every x in the cone has a_i.x = 0, so the cone is the kernel of [A; E]: nonzero
//    iff that matrix has rank < n (dd_MatrixRank, called only in that case).
//  - ELEMENT r of span{U} + lin{L}, ElementLp::feasibility: feasibility of
//    U^T lambda + L^T mu = r, lambda >= 0 (variables lambda, mu; zero objective): optimal
//    means r is in the cone. ElementLp::farkas: maximize r.a subject to U a <= 0, L a = 0,
//    r.a <= 1 (over the polar face{U}): r is in the cone iff the optimum is 0.
//  - SUBSET face{A} in face{B}: one LP per row b of B (equalities in both senses), in
//    order, maximize b.x subject to A x <= 0, E x = 0, b.x <= 1; the first positive
//    optimum says no.
//  - SUBSET face{A} in span{B}: deciding an H-cone inside a V-cone needs a conversion (it is
//    coNP-complete in general): dd_DDMatrix2Poly of A, then one ELEMENT LP (either form) in B per
//    generator of A (lines in both senses), in cddlib's order, stopping at the first no.
namespace cdd_gmp {
CddQuestionPtr nonzero(const FaceForm& a, CddSolver solver);
CddQuestionPtr element(const SpanForm& a, const Vector& r, CddSolver solver, ElementLp lp);
CddQuestionPtr subset(const FaceForm& a, const FaceForm& b, CddSolver solver);
CddQuestionPtr subset(const FaceForm& a, const SpanForm& b, CddSolver solver, ElementLp lp);
}  // namespace cdd_gmp

namespace cdd_float {
CddQuestionPtr nonzero(const FaceForm& a, CddSolver solver);
CddQuestionPtr element(const SpanForm& a, const Vector& r, CddSolver solver, ElementLp lp);
CddQuestionPtr subset(const FaceForm& a, const FaceForm& b, CddSolver solver);
CddQuestionPtr subset(const FaceForm& a, const SpanForm& b, CddSolver solver, ElementLp lp);
}  // namespace cdd_float

/// The plain approach to a union of cones A_1 u ... u A_N: the pieces expanded in turn, each
/// converted to its generators with dd_DDMatrix2Poly (NONZERO: it has one). For form
/// closure the expansion stops at the first nonzero piece; for the force set every piece is
/// converted, and F = (A_1 + ... + A_N)* is the polar of the stacked generators of the
/// nonzero pieces, converted once more to its generators.
enum class CddExpansion { form_closure, force_set };

struct CddPieces {
  bool ok = true;
  std::string note;
  bool closed = true;      ///< every piece is {0}
  std::size_t pieces = 0;  ///< pieces converted
  std::size_t nonzero_pieces = 0;
  std::size_t stacked_generators = 0;  ///< rows of the sum, the input of the polar's conversion
  /// F's extreme rays and lineality dimension (force_set); rays primitive and sorted,
  /// filled only when F is pointed (then they are unique and comparable with polycone's).
  std::size_t force_rays = 0;
  std::size_t force_lines = 0;
  Matrix force_ray_rows;
  double seconds = 0;         ///< the whole computation (the output rows' copying excluded)
  double seconds_pieces = 0;  ///< of which the pieces (the rest is F)
};

/// Every piece: the rows `common` plus one row of each level (a level lists the normals of
/// one "any" contact), as face rows d.x <= 0 in R^dim. GMP arithmetic.
CddPieces cdd_gmp_pieces(std::size_t dim, const Matrix& common, const std::vector<Matrix>& levels,
                         CddExpansion what);

}  // namespace polycone::bench
