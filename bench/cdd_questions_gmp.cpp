// Compiled with GMPRATIONAL: cddlib's dd_* API over mpq_t, for cdd_questions.hpp.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

// gmpxx (through the impl header) before cdd.h, whose gmp.h must not be read as C
#include "cdd_questions_impl.hpp"

extern "C" {
#include <setoper.h>

// after setoper.h, whose set_type it uses
#include <cdd.h>
}

namespace polycone::bench {
namespace {

using detail::LpStatus;

struct GmpTraits {
  using Value = mpq_class;
  using MatrixPtr = dd_MatrixPtr;
  using LpPtr = dd_LPPtr;
  using PolyPtr = dd_PolyhedraPtr;
  using ErrorType = dd_ErrorType;
  static constexpr ErrorType kNoError = dd_NoError;

  static void init() {
    static const bool done = [] {
      dd_set_global_constants();
      return true;
    }();
    (void)done;
  }
  static std::string error_text(ErrorType err) {
    char* buf = nullptr;
    std::size_t len = 0;
    FILE* f = open_memstream(&buf, &len);
    dd_WriteErrorMessages(f, err);
    std::fclose(f);
    std::string s(buf, len);
    std::free(buf);
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    std::replace(s.begin(), s.end(), '\n', ' ');
    return s;
  }
  // exact: no scaling
  static std::vector<Value> values(const Vector& v) { return {v.begin(), v.end()}; }
  static void normalize(std::vector<Value>&) {}

  static MatrixPtr create(long rows, long cols, bool generators) {
    MatrixPtr m = dd_CreateMatrix(rows, cols);
    m->representation = generators ? dd_Generator : dd_Inequality;
    m->numbtype = dd_Rational;
    return m;
  }
  static void put(MatrixPtr m, long i, long j, const Value& v) {
    mpq_set(m->matrix[i][j], v.get_mpq_t());
  }
  static Value get(MatrixPtr m, long i, long j) {
    Value v;
    mpq_set(v.get_mpq_t(), m->matrix[i][j]);
    return v;
  }
  static bool is_zero(MatrixPtr m, long i, long j) { return mpq_sgn(m->matrix[i][j]) == 0; }
  static void add_linearity(MatrixPtr m, long i) { set_addelem(m->linset, i + 1); }
  static bool is_linearity(MatrixPtr m, long i) { return set_member(i + 1, m->linset); }
  static void set_objective(MatrixPtr m, const std::vector<Value>& c) {
    m->objective = dd_LPmax;
    for (std::size_t j = 0; j < c.size(); ++j) mpq_set(m->rowvec[j], c[j].get_mpq_t());
  }
  static MatrixPtr copy(MatrixPtr m) { return dd_CopyMatrix(m); }
  static void free(MatrixPtr m) { dd_FreeMatrix(m); }
  static long rows(MatrixPtr m) { return m->rowsize; }

  static LpPtr make_lp(MatrixPtr m, ErrorType* err) { return dd_Matrix2LP(m, err); }
  static void solve(LpPtr lp, CddSolver s, ErrorType* err) {
    dd_LPSolve(lp, s == CddSolver::dual_simplex ? dd_DualSimplex : dd_CrissCross, err);
  }
  static LpStatus status(LpPtr lp) {
    switch (lp->LPS) {
      case dd_Optimal:
        return LpStatus::optimal;
      case dd_Inconsistent:
      case dd_StrucInconsistent:
        return LpStatus::infeasible;
      case dd_Unbounded:
      case dd_DualInconsistent:
      case dd_StrucDualInconsistent:
        return LpStatus::unbounded;
      default:
        return LpStatus::other;
    }
  }
  static int value_sign(LpPtr lp) { return mpq_sgn(lp->optvalue); }
  static void free_lp(LpPtr lp) { dd_FreeLPData(lp); }
  // The rank of the matrix without row `ignored_row` and without the right-hand side.
  static long rank(MatrixPtr m, long ignored_row) {
    dd_rowset ignored_rows, row_basis;
    dd_colset ignored_cols, col_basis;
    set_initialize(&ignored_rows, m->rowsize);
    set_initialize(&ignored_cols, m->colsize);
    set_addelem(ignored_rows, ignored_row + 1);
    set_addelem(ignored_cols, 1);
    const long r = dd_MatrixRank(m, ignored_rows, ignored_cols, &row_basis, &col_basis);
    set_free(ignored_rows);
    set_free(ignored_cols);
    set_free(row_basis);
    set_free(col_basis);
    return r;
  }
  static PolyPtr to_poly(MatrixPtr m, ErrorType* err) { return dd_DDMatrix2Poly(m, err); }
  static MatrixPtr generators(PolyPtr p) { return dd_CopyGenerators(p); }
  static void free_poly(PolyPtr p) { dd_FreePolyhedra(p); }
};

}  // namespace

namespace cdd_gmp {

CddQuestionPtr nonzero(const FaceForm& a, CddSolver solver) {
  return std::make_unique<detail::NonzeroQuestion<GmpTraits>>(a, solver);
}
CddQuestionPtr element(const SpanForm& a, const Vector& r, CddSolver solver, ElementLp lp) {
  return std::make_unique<detail::ElementQuestion<GmpTraits>>(a, r, solver, lp);
}
CddQuestionPtr subset(const FaceForm& a, const FaceForm& b, CddSolver solver) {
  return std::make_unique<detail::FaceFaceSubsetQuestion<GmpTraits>>(a, b, solver);
}
CddQuestionPtr subset(const FaceForm& a, const SpanForm& b, CddSolver solver, ElementLp lp) {
  return std::make_unique<detail::FaceSpanSubsetQuestion<GmpTraits>>(a, b, solver, lp);
}

}  // namespace cdd_gmp

CddPieces cdd_gmp_pieces(std::size_t dim, const Matrix& common, const std::vector<Matrix>& levels,
                         CddExpansion what) {
  return detail::expand_pieces<GmpTraits>(dim, common, levels, what);
}

}  // namespace polycone::bench
