// cddlib's ddf_* API over double (exported by libcddgmp beside dd_*), for cdd_questions.hpp.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

// gmpxx (through the impl header) before cdd.h, whose gmp.h must not be read as C
#include "cdd_questions_impl.hpp"

extern "C" {
#include <setoper.h>

// after setoper.h, whose set_type it uses
#include <cdd_f.h>
}

namespace polycone::bench {
namespace {

using detail::LpStatus;

struct FloatTraits {
  using Value = double;
  using MatrixPtr = ddf_MatrixPtr;
  using LpPtr = ddf_LPPtr;
  using PolyPtr = ddf_PolyhedraPtr;
  using ErrorType = ddf_ErrorType;
  static constexpr ErrorType kNoError = ddf_NoError;

  static void init() {
    static const bool done = [] {
      ddf_set_global_constants();
      return true;
    }();
    (void)done;
  }
  static std::string error_text(ErrorType err) {
    char* buf = nullptr;
    std::size_t len = 0;
    FILE* f = open_memstream(&buf, &len);
    ddf_WriteErrorMessages(f, err);
    std::fclose(f);
    std::string s(buf, len);
    std::free(buf);
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    std::replace(s.begin(), s.end(), '\n', ' ');
    return s;
  }
  // Scaled to max-abs 1: cddlib's tolerances (ddf_zero, about 1e-7) assume entries of about
  // that size, and a positive scaling changes neither the cone nor the answer.
  static void normalize(std::vector<Value>& v) {
    double max_abs = 0;
    for (double x : v) max_abs = std::max(max_abs, std::abs(x));
    if (max_abs > 0)
      for (double& x : v) x /= max_abs;
  }
  static std::vector<Value> values(const Vector& v) {
    std::vector<Value> out;
    for (const auto& x : v) out.push_back(x.get_d());
    normalize(out);
    return out;
  }

  static MatrixPtr create(long rows, long cols, bool generators) {
    MatrixPtr m = ddf_CreateMatrix(rows, cols);
    m->representation = generators ? ddf_Generator : ddf_Inequality;
    m->numbtype = ddf_Real;
    return m;
  }
  static void put(MatrixPtr m, long i, long j, const Value& v) { m->matrix[i][j][0] = v; }
  static Value get(MatrixPtr m, long i, long j) { return m->matrix[i][j][0]; }
  static bool is_zero(MatrixPtr m, long i, long j) { return ddf_EqualToZero(m->matrix[i][j]); }
  static void add_linearity(MatrixPtr m, long i) { set_addelem(m->linset, i + 1); }
  static bool is_linearity(MatrixPtr m, long i) { return set_member(i + 1, m->linset); }
  static void set_objective(MatrixPtr m, const std::vector<Value>& c) {
    m->objective = ddf_LPmax;
    for (std::size_t j = 0; j < c.size(); ++j) m->rowvec[j][0] = c[j];
  }
  static MatrixPtr copy(MatrixPtr m) { return ddf_CopyMatrix(m); }
  static void free(MatrixPtr m) { ddf_FreeMatrix(m); }
  static long rows(MatrixPtr m) { return m->rowsize; }

  static LpPtr make_lp(MatrixPtr m, ErrorType* err) { return ddf_Matrix2LP(m, err); }
  static void solve(LpPtr lp, CddSolver s, ErrorType* err) {
    ddf_LPSolve(lp, s == CddSolver::dual_simplex ? ddf_DualSimplex : ddf_CrissCross, err);
  }
  static LpStatus status(LpPtr lp) {
    switch (lp->LPS) {
      case ddf_Optimal:
        return LpStatus::optimal;
      case ddf_Inconsistent:
      case ddf_StrucInconsistent:
        return LpStatus::infeasible;
      case ddf_Unbounded:
      case ddf_DualInconsistent:
      case ddf_StrucDualInconsistent:
        return LpStatus::unbounded;
      default:
        return LpStatus::other;
    }
  }
  // cddlib's own tolerance decides the sign, as a ddf_* user would read it
  static int value_sign(LpPtr lp) {
    return ddf_Positive(lp->optvalue) ? 1 : ddf_Negative(lp->optvalue) ? -1 : 0;
  }
  static void free_lp(LpPtr lp) { ddf_FreeLPData(lp); }
  static long rank(MatrixPtr m, long ignored_row) {
    ddf_rowset ignored_rows, row_basis;
    ddf_colset ignored_cols, col_basis;
    set_initialize(&ignored_rows, m->rowsize);
    set_initialize(&ignored_cols, m->colsize);
    set_addelem(ignored_rows, ignored_row + 1);
    set_addelem(ignored_cols, 1);
    const long r = ddf_MatrixRank(m, ignored_rows, ignored_cols, &row_basis, &col_basis);
    set_free(ignored_rows);
    set_free(ignored_cols);
    set_free(row_basis);
    set_free(col_basis);
    return r;
  }
  static PolyPtr to_poly(MatrixPtr m, ErrorType* err) { return ddf_DDMatrix2Poly(m, err); }
  static MatrixPtr generators(PolyPtr p) { return ddf_CopyGenerators(p); }
  static void free_poly(PolyPtr p) { ddf_FreePolyhedra(p); }
};

}  // namespace

namespace cdd_float {

CddQuestionPtr nonzero(const FaceForm& a, CddSolver solver) {
  return std::make_unique<detail::NonzeroQuestion<FloatTraits>>(a, solver);
}
CddQuestionPtr element(const SpanForm& a, const Vector& r, CddSolver solver, ElementLp lp) {
  return std::make_unique<detail::ElementQuestion<FloatTraits>>(a, r, solver, lp);
}
CddQuestionPtr subset(const FaceForm& a, const FaceForm& b, CddSolver solver) {
  return std::make_unique<detail::FaceFaceSubsetQuestion<FloatTraits>>(a, b, solver);
}
CddQuestionPtr subset(const FaceForm& a, const SpanForm& b, CddSolver solver, ElementLp lp) {
  return std::make_unique<detail::FaceSpanSubsetQuestion<FloatTraits>>(a, b, solver, lp);
}

}  // namespace cdd_float
}  // namespace polycone::bench
