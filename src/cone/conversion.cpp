#include "polycone/cone/conversion.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "exact_rows.hpp"
#include "polycone/errors.hpp"
#include "preprocess.hpp"
#include "reverse_search.hpp"

namespace polycone {
namespace {

using detail::Arith;
using detail::canonical;
using detail::DDResult;
using detail::insertion_order;
using detail::Overflow;
using detail::prepare;
using detail::Rows;
using detail::RowsRef;
using detail::widened_rows;
using detail::Wider;

template <class T>
constexpr ArithmeticUsed arithmetic_name() {
  if constexpr (std::is_same_v<T, std::int64_t>)
    return ArithmeticUsed::int64;
  else if constexpr (std::is_same_v<T, detail::Int128>)
    return ArithmeticUsed::int128;
  else
    return ArithmeticUsed::gmp;
}

// Processes rows[from..] in T. On an Overflow the state (that before the failed row) is
// carried over to the next wider arithmetic, which goes on from that row: no work is
// repeated.
template <class T>
SpanForm run(detail::DoubleDescription<T>& dd, const Rows<T>& rows, std::size_t dim,
             std::size_t from, ConversionStats& st) {
  std::size_t i = from;
  try {
    for (; i < rows.count; ++i) dd.add_row(rows.data.data() + i * rows.dd_dim, i < rows.equalities);
  } catch (detail::RaysLimit& e) {
    e.at_last_row = i + 1 == rows.count;
    throw;
  } catch (const Overflow&) {
    if constexpr (std::is_same_v<T, mpz_class>) {
      throw;  // not thrown by GMP arithmetic
    } else {
      using W = typename Wider<T>::type;
      detail::DoubleDescription<W> wide(std::move(dd), Arith<W>{});
      return run<W>(wide, widened_rows<W>(rows), dim, i, st);
    }
  }
  st.arithmetic = arithmetic_name<T>();
  st.double_description_dim = rows.dd_dim;
  detail::DDResult<T> result = std::move(dd).result();
  st.max_intermediate_rays = result.peak_rays;
  return canonical<T>(dim, result, rows);
}

template <class T>
SpanForm run_from_start(const Rows<T>& rows, const RowsRef& f, const ConversionOptions& options,
                        ConversionStats& st) {
  if constexpr (std::is_same_v<T, std::int64_t>) {
    // Most conversions finish in 64 bits; one object per thread serves them all, so that a
    // small conversion allocates (almost) nothing but its answer.
    thread_local detail::DoubleDescription<T> dd;
    dd.reset(rows.dd_dim, rows.count, Arith<T>{}, options.max_rays, options.threads);
    struct Trim {
      detail::DoubleDescription<T>& dd;
      ~Trim() { dd.trim(std::size_t(1) << 20); }
    } trim{dd};
    return run<T>(dd, rows, f.dim, 0, st);
  } else {
    detail::DoubleDescription<T> dd(rows.dd_dim, rows.count, Arith<T>{}, options.max_rays,
                                    options.threads);
    return run<T>(dd, rows, f.dim, 0, st);
  }
}

SpanForm convert_exact(const RowsRef& face, const ConversionOptions& options, ConversionStats& st) {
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

// Reverse search in T, on the rows with the lineality space always projected out (it
// needs a pointed cone); an Overflow restarts it in the next wider arithmetic.
template <class T>
SpanForm reverse_search_in(const RowsRef& face, const ConversionOptions& options,
                           ConversionStats& st) {
  try {
    Rows<T> rows = prepare<T>(face, options.order, /*project_always=*/true);
    detail::ReverseSearchStats rs;
    DDResult<T> r = detail::reverse_search<T>(rows, options.max_rays, &rs);
    st.reverse_search = true;
    st.bases = rs.bases;
    st.arithmetic = arithmetic_name<T>();
    st.double_description_dim = rows.dd_dim;
    st.max_intermediate_rays = r.ray_count();
    return canonical<T>(face.dim, r, rows);
  } catch (const Overflow&) {
    if constexpr (std::is_same_v<T, mpz_class>)
      throw;  // not thrown by GMP arithmetic
    else
      return reverse_search_in<typename Wider<T>::type>(face, options, st);
  }
}

SpanForm convert_reverse_search(const RowsRef& face, const ConversionOptions& options,
                                ConversionStats& st) {
  if (options.gmp_only) return reverse_search_in<mpz_class>(face, options, st);
  return reverse_search_in<std::int64_t>(face, options, st);
}

// automatic's choice between the two methods: the double description, bounded by
// max_rays; if its intermediate cones outgrow that bound before the last row, reverse
// search, which holds the answer only (bench/RESULTS.md section 14 found no cheaper
// signal: on every benchmark input both finished, the double description was faster).
SpanForm exact_or_reverse_search(const RowsRef& face, const ConversionOptions& options,
                                 ConversionStats& st) {
  try {
    return convert_exact(face, options, st);
  } catch (const detail::RaysLimit& e) {
    if (e.at_last_row) throw;
  }
  const std::size_t removed = st.redundant_rows_removed;
  st = ConversionStats{};
  st.redundant_rows_removed = removed;
  st.after_rays_limit = true;
  return convert_reverse_search(face, options, st);
}

// The LP steps of preprocess.hpp where the signals say they pay, then the double
// description on what is left (or reverse search, above).
SpanForm convert_rows(const RowsRef& face, const ConversionOptions& options,
                      ConversionStats* stats) {
  ConversionStats local;
  ConversionStats& st = stats ? *stats : local;
  if (options.method == ConversionMethod::reverse_search)
    return convert_reverse_search(face, options, st);
  if (options.method == ConversionMethod::automatic) {
    detail::Preprocessor pre(face);
    if (pre.zero()) {
      st.zero_by_lp = true;
      st.double_description_dim = 0;
      return SpanForm{face.dim, {}, {}};
    }
    if (pre.removal_pays()) {
      // First the double description alone, on a short leash (2 (m + d) rays): when its
      // intermediate cones stay that small it beats the LPs (lrslib's metric80_16: 16
      // facets among 81 rows in R^16, 59 us alone, 1.1 ms with the LPs); when they grow
      // (sampleh8, Mit.ext) it stops within milliseconds.
      ConversionOptions trial = options;
      const std::size_t budget =
          options.trial_rays > 0
              ? options.trial_rays
              : 2 * (face.inequalities.size() + face.equalities.size() + face.dim);
      trial.max_rays = std::min(options.max_rays, budget);
      try {
        return convert_exact(face, trial, st);
      } catch (const detail::RaysLimit&) {
      }
      st = ConversionStats{};
      const std::vector<std::size_t> kept = pre.irredundant();
      if (kept.size() < face.inequalities.size()) {
        st.redundant_rows_removed = face.inequalities.size() - kept.size();
        Matrix rows;
        rows.reserve(kept.size());
        for (std::size_t i : kept) rows.push_back(face.inequalities[i]);
        return exact_or_reverse_search(RowsRef{face.dim, rows, face.equalities}, options, st);
      }
    }
    return exact_or_reverse_search(face, options, st);
  }
  return convert_exact(face, options, st);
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
