#include "polycone/cone/conversion.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "canonical.hpp"
#include "double_description.hpp"
#include "polycone/errors.hpp"

namespace polycone {
namespace {

using detail::Arith;
using detail::Overflow;

template <class T>
std::vector<std::vector<T>> to_machine(const Matrix& m) {
  std::vector<std::vector<T>> out(m.size());
  for (std::size_t i = 0; i < m.size(); ++i) {
    out[i].reserve(m[i].size());
    for (const auto& x : m[i]) out[i].push_back(Arith<T>::from_integer(x));
  }
  return out;
}

template <class T>
Matrix to_exact(const std::vector<std::vector<T>>& m) {
  Matrix out(m.size());
  for (std::size_t i = 0; i < m.size(); ++i) {
    out[i].reserve(m[i].size());
    for (const auto& x : m[i]) out[i].push_back(Arith<T>::to_integer(x));
  }
  return out;
}

// Row order for the double description method. lex_min is cddlib's default: its rows are
// the cdd rows c = -a, so ascending c is descending face vectors a.
std::vector<std::size_t> insertion_order(const Matrix& rows, RowOrder order) {
  std::vector<std::size_t> idx(rows.size());
  std::iota(idx.begin(), idx.end(), 0);
  if (order == RowOrder::lex_min) {
    std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
      return detail::lex_less(rows[b], rows[a]);
    });
  }
  return idx;
}

// Integer rows made primitive: smaller numbers, same cone.
Matrix primitive_rows(const Matrix& rows) {
  Matrix out = rows;
  for (auto& r : out) make_primitive(r);
  return out;
}

template <class T>
SpanForm run_exact(const FaceForm& f, const Matrix& eq, const Matrix& ineq,
                   const std::vector<std::size_t>& order, const ConversionOptions& options,
                   ConversionStats* stats) {
  auto result = detail::double_description<T>(f.dim, to_machine<T>(eq), to_machine<T>(ineq),
                                              order, Arith<T>{}, options.max_rays);
  if (stats) stats->max_intermediate_rays = result.peak_rays;
  return detail::canonical_span(f.dim, to_exact(result.rays), to_exact(result.lines));
}

}  // namespace

SpanForm to_span_form(const FaceForm& face, const ConversionOptions& options,
                      ConversionStats* stats) {
  validate(face);
  const Matrix eq = primitive_rows(face.equalities);
  const Matrix ineq = primitive_rows(face.inequalities);
  const std::vector<std::size_t> order = insertion_order(ineq, options.order);
  ConversionStats local;
  ConversionStats& st = stats ? *stats : local;
  if (!options.gmp_only) {
    try {
      st.arithmetic = ArithmeticUsed::int64;
      return run_exact<std::int64_t>(face, eq, ineq, order, options, &st);
    } catch (const Overflow&) {
    }
    try {
      st.arithmetic = ArithmeticUsed::int128;
      return run_exact<detail::Int128>(face, eq, ineq, order, options, &st);
    } catch (const Overflow&) {
    }
  }
  st.arithmetic = ArithmeticUsed::gmp;
  return run_exact<mpz_class>(face, eq, ineq, order, options, &st);
}

FaceForm to_face_form(const SpanForm& span, const ConversionOptions& options,
                      ConversionStats* stats) {
  validate(span);
  // span{U} + lin{L} is the polar of face{U} with equalities L; the polar of its span form
  // span{W} + lin{M} is face{W} with equalities M.
  FaceForm polar{span.dim, span.rays, span.lines};
  SpanForm p = to_span_form(polar, options, stats);
  return FaceForm{p.dim, std::move(p.rays), std::move(p.lines)};
}

// ---- double precision ----------------------------------------------------------------
namespace {

std::vector<std::vector<double>> scaled(const std::vector<std::vector<double>>& rows,
                                        std::size_t dim, const Arith<double>& ar,
                                        const char* what) {
  std::vector<std::vector<double>> out = rows;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (out[i].size() != dim)
      throw InputError(std::string(what) + "[" + std::to_string(i) + "]: expected " +
                       std::to_string(dim) + " numbers");
    for (double x : out[i])
      if (!std::isfinite(x))
        throw InputError(std::string(what) + "[" + std::to_string(i) + "]: not a finite number");
    ar.normalize(out[i].data(), dim);
  }
  return out;
}

void sort_rows(std::vector<std::vector<double>>& rows) { std::sort(rows.begin(), rows.end()); }

}  // namespace

FloatSpanForm to_span_form_float(const FloatFaceForm& face, const FloatOptions& options) {
  Arith<double> ar;
  ar.eps = options.eps;
  const auto eq = scaled(face.equalities, face.dim, ar, "face form: equalities");
  const auto ineq = scaled(face.inequalities, face.dim, ar, "face form: inequalities");
  std::vector<std::size_t> order(ineq.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return ineq[b] < ineq[a]; });
  auto r = detail::double_description<double>(face.dim, eq, ineq, order, ar, options.max_rays);
  FloatSpanForm s{face.dim, std::move(r.rays), std::move(r.lines)};
  for (auto& l : s.lines) ar.normalize(l.data(), s.dim);
  sort_rows(s.rays);
  return s;
}

FloatFaceForm to_face_form_float(const FloatSpanForm& span, const FloatOptions& options) {
  FloatSpanForm p = to_span_form_float(FloatFaceForm{span.dim, span.rays, span.lines}, options);
  return FloatFaceForm{p.dim, std::move(p.rays), std::move(p.lines)};
}

}  // namespace polycone
