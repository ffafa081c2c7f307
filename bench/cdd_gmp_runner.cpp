// Compiled with GMPRATIONAL: cddlib's dd_* API over mpq_t.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cdd_runner.hpp"

extern "C" {
#include <setoper.h>

// after setoper.h, whose set_type it uses
#include <cdd.h>
}

namespace polycone::bench {
namespace {

void init_cdd_gmp() {
  static const bool done = [] {
    dd_set_global_constants();
    return true;
  }();
  (void)done;
}

std::string error_text(dd_ErrorType err) {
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

dd_MatrixPtr input_matrix(const Instance& in) {
  const bool h = in.direction == Direction::h_to_v;
  const Matrix& rows = h ? in.face.inequalities : in.span.rays;
  const Matrix& lin = h ? in.face.equalities : in.span.lines;
  const std::size_t d = in.dim();
  dd_MatrixPtr m = dd_CreateMatrix(static_cast<dd_rowrange>(rows.size() + lin.size()),
                                   static_cast<dd_colrange>(d + 1));
  m->representation = h ? dd_Inequality : dd_Generator;
  m->numbtype = dd_Integer;
  std::size_t i = 0;
  auto put = [&](const Vector& v) {
    mpq_set_si(m->matrix[i][0], 0, 1);
    for (std::size_t j = 0; j < d; ++j) {
      mpq_set_z(m->matrix[i][j + 1], v[j].get_mpz_t());
      if (h) mpq_neg(m->matrix[i][j + 1], m->matrix[i][j + 1]);  // a.x <= 0 is [0, -a]
    }
    ++i;
  };
  for (const auto& v : rows) put(v);
  for (const auto& v : lin) {
    set_addelem(m->linset, static_cast<long>(i + 1));
    put(v);
  }
  return m;
}

bool zero_row(dd_MatrixPtr o, dd_rowrange i) {
  for (dd_colrange j = 1; j < o->colsize; ++j)
    if (mpq_sgn(o->matrix[i][j]) != 0) return false;
  return true;
}

Counts count(dd_MatrixPtr o) {
  Counts c;
  for (dd_rowrange i = 0; i < o->rowsize; ++i) {
    if (zero_row(o, i)) continue;  // the apex vertex, or the row 1 >= 0
    if (set_member(i + 1, o->linset))
      ++c.lin;
    else
      ++c.out;
  }
  return c;
}

// The output as polycone writes it: rays u from [t, u]; face vectors a = -c from [b, c].
Matrix output_rows(dd_MatrixPtr o) {
  const bool facets = o->representation == dd_Inequality;
  Matrix out;
  for (dd_rowrange i = 0; i < o->rowsize; ++i) {
    if (zero_row(o, i) || set_member(i + 1, o->linset)) continue;
    std::vector<Rational> v(static_cast<std::size_t>(o->colsize - 1));
    for (dd_colrange j = 1; j < o->colsize; ++j) {
      mpq_set(v[static_cast<std::size_t>(j - 1)].get_mpq_t(), o->matrix[i][j]);
      if (facets) v[static_cast<std::size_t>(j - 1)] *= -1;
    }
    out.push_back(primitive_integer_vector(v));
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

ToolResult run_cdd_gmp(const Instance& in, const TimingConfig& config) {
  init_cdd_gmp();
  dd_MatrixPtr input = input_matrix(in);
  const bool h = in.direction == Direction::h_to_v;
  ToolResult r;
  bool failed = false, want_rows = true;
  auto once = [&] {
    dd_ErrorType err = dd_NoError;
    const double t0 = now_seconds();
    dd_PolyhedraPtr p = dd_DDMatrix2Poly(input, &err);
    dd_MatrixPtr o = nullptr;
    if (err == dd_NoError) o = h ? dd_CopyGenerators(p) : dd_CopyInequalities(p);
    const double t1 = now_seconds();
    if (err != dd_NoError) {
      failed = true;
      r.note = error_text(err);
    } else {
      r.counts = count(o);
      if (want_rows && r.counts.lin == 0) r.rows = output_rows(o);
      want_rows = false;
      dd_FreeMatrix(o);
    }
    if (p) dd_FreePolyhedra(p);
    return t1 - t0;
  };
  r.first_seconds = once();
  if (failed) {
    r.status = Status::error;
  } else {
    r.timing = measure(once, r.first_seconds, config);
    r.status = Status::ok;
  }
  dd_FreeMatrix(input);
  return r;
}

}  // namespace polycone::bench
