#include "polycone/cone/conversion.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <type_traits>

#include "canonical_machine.hpp"
#include "double_description.hpp"
#include "polycone/errors.hpp"

namespace polycone {
namespace {

using detail::Arith;
using detail::Overflow;

// The rows in arithmetic T, row-major, each divided by the gcd of its entries (smaller
// numbers, same cone). Throws Overflow when an entry does not fit.
template <class T>
std::vector<T> primitive_rows(const Matrix& m, std::size_t dim) {
  std::vector<T> out;
  out.reserve(m.size() * dim);
  for (const auto& row : m)
    for (const auto& x : row) out.push_back(Arith<T>::from_integer(x));
  const Arith<T> ar{};
  for (std::size_t i = 0; i < m.size(); ++i) ar.normalize(out.data() + i * dim, dim);
  return out;
}

// Row order for the double description method. lex_min is cddlib's default: its rows are
// the cdd rows c = -a, so ascending c is descending face vectors a.
template <class T>
std::vector<std::size_t> insertion_order(const std::vector<T>& rows, std::size_t dim,
                                         RowOrder order) {
  std::vector<std::size_t> idx(dim == 0 ? 0 : rows.size() / dim);
  std::iota(idx.begin(), idx.end(), 0);
  if (order == RowOrder::lex_min) {
    std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
      const T* ra = rows.data() + a * dim;
      const T* rb = rows.data() + b * dim;
      return std::lexicographical_compare(rb, rb + dim, ra, ra + dim);
    });
  }
  return idx;
}

// The next wider arithmetic, and what ConversionStats calls each.
template <class T>
struct Wider;
template <>
struct Wider<std::int64_t> {
  using type = detail::Int128;
};
template <>
struct Wider<detail::Int128> {
  using type = mpz_class;
};

template <class T>
constexpr ArithmeticUsed arithmetic_name() {
  if constexpr (std::is_same_v<T, std::int64_t>)
    return ArithmeticUsed::int64;
  else if constexpr (std::is_same_v<T, detail::Int128>)
    return ArithmeticUsed::int128;
  else
    return ArithmeticUsed::gmp;
}

/// The input rows in processing order (equalities, then the inequalities in insertion
/// order), primitive, row-major, in arithmetic T.
template <class T>
struct Rows {
  std::vector<T> data;
  std::size_t equalities = 0;
  std::size_t count = 0;
};

/// The rows of a face form, by reference: {x | a.x <= 0 for a in ineq, e.x = 0 for e in eq}
/// (a span form's rays and lines are read as such rows for its polar).
struct RowsRef {
  std::size_t dim;
  const Matrix& inequalities;
  const Matrix& equalities;
};

template <class T>
Rows<T> prepare(const RowsRef& f, RowOrder row_order) {
  const std::size_t dim = f.dim;
  Rows<T> rows;
  rows.data = primitive_rows<T>(f.equalities, dim);
  const std::vector<T> ineq = primitive_rows<T>(f.inequalities, dim);
  rows.equalities = f.equalities.size();
  rows.count = f.equalities.size() + f.inequalities.size();
  for (std::size_t i : insertion_order(ineq, dim, row_order))
    rows.data.insert(rows.data.end(), ineq.begin() + static_cast<std::ptrdiff_t>(i * dim),
                     ineq.begin() + static_cast<std::ptrdiff_t>((i + 1) * dim));
  return rows;
}

// The canonical form in T, or in the next wider arithmetic when a number does not fit.
// Without lines it needs no arithmetic but gcds; with lines, 64-bit numbers go to 128 bits
// at once (the projections multiply them by squared norms).
template <class T>
SpanForm canonical(std::size_t dim, detail::DDResult<T>& r) {
  if constexpr (std::is_same_v<T, mpz_class>) {
    return detail::MachineCanonical<T>(dim)(r);
  } else {
    thread_local detail::MachineCanonical<T> canon;  // its buffers reused, as the DD's
    using W = typename Wider<T>::type;
    if (!std::is_same_v<T, std::int64_t> || r.line_count() == 0) {
      try {
        canon.set_dim(dim);
        return canon(r);
      } catch (const Overflow&) {
      }
    }
    detail::DDResult<W> wide;
    wide.dim = r.dim;
    wide.rays = detail::widened<W>(r.rays);
    wide.lines = detail::widened<W>(r.lines);
    return canonical<W>(dim, wide);
  }
}

// Processes rows[from..] in T. On an Overflow the state (that before the failed row) is
// carried over to the next wider arithmetic, which goes on from that row: no work is
// repeated.
template <class T>
SpanForm run(detail::DoubleDescription<T>& dd, const Rows<T>& rows, std::size_t dim,
             std::size_t from, ConversionStats& st) {
  std::size_t i = from;
  try {
    for (; i < rows.count; ++i) dd.add_row(rows.data.data() + i * dim, i < rows.equalities);
  } catch (const Overflow&) {
    if constexpr (std::is_same_v<T, mpz_class>) {
      throw;  // not thrown by GMP arithmetic
    } else {
      using W = typename Wider<T>::type;
      detail::DoubleDescription<W> wide(std::move(dd), Arith<W>{});
      Rows<W> wider_rows{detail::widened<W>(rows.data), rows.equalities, rows.count};
      return run<W>(wide, wider_rows, dim, i, st);
    }
  }
  st.arithmetic = arithmetic_name<T>();
  detail::DDResult<T> result = std::move(dd).result();
  st.max_intermediate_rays = result.peak_rays;
  return canonical<T>(dim, result);
}

template <class T>
SpanForm run_from_start(const Rows<T>& rows, const RowsRef& f, const ConversionOptions& options,
                        ConversionStats& st) {
  if constexpr (std::is_same_v<T, std::int64_t>) {
    // Most conversions finish in 64 bits; one object per thread serves them all, so that a
    // small conversion allocates (almost) nothing but its answer.
    thread_local detail::DoubleDescription<T> dd;
    dd.reset(f.dim, rows.count, Arith<T>{}, options.max_rays);
    struct Trim {
      detail::DoubleDescription<T>& dd;
      ~Trim() { dd.trim(std::size_t(1) << 20); }
    } trim{dd};
    return run<T>(dd, rows, f.dim, 0, st);
  } else {
    detail::DoubleDescription<T> dd(f.dim, rows.count, Arith<T>{}, options.max_rays);
    return run<T>(dd, rows, f.dim, 0, st);
  }
}

SpanForm convert_rows(const RowsRef& face, const ConversionOptions& options,
                      ConversionStats* stats) {
  ConversionStats local;
  ConversionStats& st = stats ? *stats : local;
  // Start in the narrowest arithmetic the input fits in.
  if (!options.gmp_only) {
    try {
      return run_from_start(prepare<std::int64_t>(face, options.order), face, options, st);
    } catch (const Overflow&) {  // an input number does not fit (the run itself widens)
    }
    try {
      return run_from_start(prepare<detail::Int128>(face, options.order), face, options, st);
    } catch (const Overflow&) {
    }
  }
  return run_from_start(prepare<mpz_class>(face, options.order), face, options, st);
}

}  // namespace

SpanForm to_span_form(const FaceForm& face, const ConversionOptions& options,
                      ConversionStats* stats) {
  validate(face);
  return convert_rows(RowsRef{face.dim, face.inequalities, face.equalities}, options, stats);
}

FaceForm to_face_form(const SpanForm& span, const ConversionOptions& options,
                      ConversionStats* stats) {
  validate(span);
  // span{U} + lin{L} is the polar of face{U} with equalities L; the polar of its span form
  // span{W} + lin{M} is face{W} with equalities M. (The rows are read in place.)
  SpanForm p = convert_rows(RowsRef{span.dim, span.rays, span.lines}, options, stats);
  return FaceForm{p.dim, std::move(p.rays), std::move(p.lines)};
}

// ---- double precision ----------------------------------------------------------------
namespace {

// The rows, row-major, each scaled to max-abs 1.
std::vector<double> scaled(const std::vector<std::vector<double>>& rows, std::size_t dim,
                           const Arith<double>& ar, const char* what) {
  std::vector<double> out;
  out.reserve(rows.size() * dim);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].size() != dim)
      throw InputError(std::string(what) + "[" + std::to_string(i) + "]: expected " +
                       std::to_string(dim) + " numbers");
    for (double x : rows[i])
      if (!std::isfinite(x))
        throw InputError(std::string(what) + "[" + std::to_string(i) + "]: not a finite number");
    out.insert(out.end(), rows[i].begin(), rows[i].end());
    ar.normalize(out.data() + i * dim, dim);
  }
  return out;
}

std::vector<std::vector<double>> unflatten(const std::vector<double>& m, std::size_t dim) {
  std::vector<std::vector<double>> out;
  if (dim == 0) return out;
  for (std::size_t i = 0; i < m.size() / dim; ++i)
    out.emplace_back(m.begin() + static_cast<std::ptrdiff_t>(i * dim),
                     m.begin() + static_cast<std::ptrdiff_t>((i + 1) * dim));
  return out;
}

}  // namespace

FloatSpanForm to_span_form_float(const FloatFaceForm& face, const FloatOptions& options) {
  Arith<double> ar;
  ar.eps = options.eps;
  const std::size_t dim = face.dim;
  const auto eq = scaled(face.equalities, dim, ar, "face form: equalities");
  const auto ineq = scaled(face.inequalities, dim, ar, "face form: inequalities");
  const std::vector<std::size_t> order = insertion_order(ineq, dim, RowOrder::lex_min);
  auto r = detail::double_description<double>(dim, eq, ineq, order, ar, options.max_rays);
  FloatSpanForm s{dim, unflatten(r.rays, dim), unflatten(r.lines, dim)};
  for (auto& l : s.lines) ar.normalize(l.data(), s.dim);
  std::sort(s.rays.begin(), s.rays.end());
  return s;
}

FloatFaceForm to_face_form_float(const FloatSpanForm& span, const FloatOptions& options) {
  FloatSpanForm p = to_span_form_float(FloatFaceForm{span.dim, span.rays, span.lines}, options);
  return FloatFaceForm{p.dim, std::move(p.rays), std::move(p.lines)};
}

}  // namespace polycone
