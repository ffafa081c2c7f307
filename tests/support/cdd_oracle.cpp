#include "cdd_oracle.hpp"

#include <stdexcept>

extern "C" {
#include <setoper.h>

// after setoper.h, whose set_type it uses
#include <cdd.h>
}

namespace polycone::testing {
namespace {

struct CddInit {
  CddInit() { dd_set_global_constants(); }
};

// Homogeneous cdd matrix: first column 0, the rows' vectors after it.
dd_MatrixPtr make_matrix(const Matrix& a, const Matrix& lin, std::size_t dim, bool negate,
                         dd_RepresentationType rep) {
  static CddInit init;
  const std::size_t m = a.size() + lin.size();
  dd_MatrixPtr M = dd_CreateMatrix(static_cast<dd_rowrange>(m), static_cast<dd_colrange>(dim + 1));
  M->representation = rep;
  M->numbtype = dd_Rational;
  std::size_t i = 0;
  auto put = [&](const Vector& v) {
    mpq_set_si(M->matrix[i][0], 0, 1);
    for (std::size_t j = 0; j < dim; ++j) {
      mpq_set_z(M->matrix[i][j + 1], v[j].get_mpz_t());
      if (negate) mpq_neg(M->matrix[i][j + 1], M->matrix[i][j + 1]);
    }
    ++i;
  };
  for (const auto& v : a) put(v);
  for (const auto& v : lin) {
    set_addelem(M->linset, static_cast<long>(i + 1));
    put(v);
  }
  return M;
}

// Reads back the rows with a nonzero homogeneous part, scaled to integers.
void read_rows(dd_MatrixPtr M, std::size_t dim, bool negate, Matrix& rows, Matrix& lin) {
  for (dd_rowrange i = 0; i < M->rowsize; ++i) {
    std::vector<Rational> v(dim);
    bool nonzero = false;
    for (std::size_t j = 0; j < dim; ++j) {
      mpq_set(v[j].get_mpq_t(), M->matrix[i][j + 1]);
      if (negate) v[j] = -v[j];
      nonzero = nonzero || v[j] != 0;
    }
    if (!nonzero) continue;  // the origin vertex or the row 1 >= 0
    Vector iv = primitive_integer_vector(v);
    (set_member(i + 1, M->linset) ? lin : rows).push_back(std::move(iv));
  }
}

}  // namespace

SpanForm cdd_span_form(const FaceForm& face) {
  // face vector a (a.x <= 0) is the cdd row 0 -a
  dd_MatrixPtr M = make_matrix(face.inequalities, face.equalities, face.dim, true, dd_Inequality);
  dd_ErrorType err = dd_NoError;
  dd_PolyhedraPtr P = dd_DDMatrix2Poly(M, &err);
  if (err != dd_NoError) throw std::runtime_error("cddlib failed");
  dd_MatrixPtr G = dd_CopyGenerators(P);
  SpanForm s;
  s.dim = face.dim;
  read_rows(G, face.dim, false, s.rays, s.lines);
  dd_FreeMatrix(G);
  dd_FreePolyhedra(P);
  dd_FreeMatrix(M);
  return s;
}

FaceForm cdd_face_form(const SpanForm& span) {
  dd_MatrixPtr M = make_matrix(span.rays, span.lines, span.dim, false, dd_Generator);
  dd_ErrorType err = dd_NoError;
  dd_PolyhedraPtr P = dd_DDMatrix2Poly(M, &err);
  if (err != dd_NoError) throw std::runtime_error("cddlib failed");
  dd_MatrixPtr H = dd_CopyInequalities(P);
  FaceForm f;
  f.dim = span.dim;
  read_rows(H, span.dim, true, f.inequalities, f.equalities);
  dd_FreeMatrix(H);
  dd_FreePolyhedra(P);
  dd_FreeMatrix(M);
  return f;
}

}  // namespace polycone::testing
