// cddlib's ddf_* API: the double-precision build that libcddgmp exports beside the GMP one.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cdd_runner.hpp"

extern "C" {
#include <setoper.h>

// after setoper.h, whose set_type it uses
#include <cdd_f.h>
}

namespace polycone::bench {
namespace {

void init_cdd_float() {
  static const bool done = [] {
    ddf_set_global_constants();
    return true;
  }();
  (void)done;
}

std::string error_text(ddf_ErrorType err) {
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

bool row_scaling_enabled() {
  const char* s = std::getenv("CDD_ROWSCALE");
  return !s || std::atof(s) != 0;
}

ddf_MatrixPtr input_matrix(const Instance& in) {
  const bool h = in.direction == Direction::h_to_v;
  const Matrix& rows = h ? in.face.inequalities : in.span.rays;
  const Matrix& lin = h ? in.face.equalities : in.span.lines;
  const std::size_t d = in.dim();
  const bool scale = row_scaling_enabled();
  ddf_MatrixPtr m = ddf_CreateMatrix(static_cast<ddf_rowrange>(rows.size() + lin.size()),
                                     static_cast<ddf_colrange>(d + 1));
  m->representation = h ? ddf_Inequality : ddf_Generator;
  m->numbtype = ddf_Real;
  std::size_t i = 0;
  auto put = [&](const Vector& v) {
    double max_abs = 0;
    for (const auto& x : v) max_abs = std::max(max_abs, std::abs(x.get_d()));
    const double s = scale && max_abs > 0 ? 1 / max_abs : 1;
    m->matrix[i][0][0] = 0;
    for (std::size_t j = 0; j < d; ++j) m->matrix[i][j + 1][0] = (h ? -s : s) * v[j].get_d();
    ++i;
  };
  for (const auto& v : rows) put(v);
  for (const auto& v : lin) {
    set_addelem(m->linset, static_cast<long>(i + 1));
    put(v);
  }
  return m;
}

// ddf_EqualToZero applies cddlib's own zero tolerance, as the yardstick's driver does.
Counts count(ddf_MatrixPtr o) {
  Counts c;
  for (ddf_rowrange i = 0; i < o->rowsize; ++i) {
    bool zero = true;
    for (ddf_colrange j = 1; j < o->colsize && zero; ++j) zero = ddf_EqualToZero(o->matrix[i][j]);
    if (zero) continue;  // the apex vertex, or the row 1 >= 0
    if (set_member(i + 1, o->linset))
      ++c.lin;
    else
      ++c.out;
  }
  return c;
}

}  // namespace

ToolResult run_cdd_float(const Instance& in, const TimingConfig& config) {
  init_cdd_float();
  ddf_MatrixPtr input = input_matrix(in);
  const bool h = in.direction == Direction::h_to_v;
  ToolResult r;
  bool failed = false;
  auto once = [&] {
    ddf_ErrorType err = ddf_NoError;
    const double t0 = now_seconds();
    ddf_PolyhedraPtr p = ddf_DDMatrix2Poly(input, &err);
    ddf_MatrixPtr o = nullptr;
    if (err == ddf_NoError) o = h ? ddf_CopyGenerators(p) : ddf_CopyInequalities(p);
    const double t1 = now_seconds();
    if (err != ddf_NoError) {
      failed = true;
      r.note = error_text(err);
    } else {
      r.counts = count(o);
      ddf_FreeMatrix(o);
    }
    if (p) ddf_FreePolyhedra(p);
    return t1 - t0;
  };
  r.first_seconds = once();
  if (failed) {
    r.status = Status::error;
  } else {
    r.timing = measure(once, r.first_seconds, config);
    r.status = Status::ok;
  }
  ddf_FreeMatrix(input);
  return r;
}

}  // namespace polycone::bench
