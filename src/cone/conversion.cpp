#include "polycone/cone/conversion.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <type_traits>

#include "exact_rows.hpp"
#include "polycone/core/errors.hpp"
#include "preprocess.hpp"
#include "reverse_search.hpp"
#include "simplicial.hpp"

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

SpanForm convert_exact(const RowsRef& face, const ConversionOptions& options, ConversionStats& st,
                       const detail::EarlyRaysLimit& early = {},
                       const detail::RivalOrder& rival = {}) {
  // Start in the narrowest arithmetic the input fits in.
  if (!options.gmp_only) {
    try {
      return detail::run_double_description(prepare<std::int64_t>(face, options.order), face.dim,
                                            options, st, early, rival);
    } catch (const Overflow&) {  // an input number does not fit (the run itself widens)
    }
    try {
      return detail::run_double_description(prepare<detail::Int128>(face, options.order), face.dim,
                                            options, st, early, rival);
    } catch (const Overflow&) {
    }
  }
  return detail::run_double_description(prepare<mpz_class>(face, options.order), face.dim, options,
                                        st, early, rival);
}

// What the answer's rays are, for the size checks' messages, and whether they run: only
// where the answer may not fit in max_rays (ray_count_upper_bound, preprocess.hpp).
struct AnswerChecks {
  const char* what = "extreme rays";  // "facets" for a span form's conversion
  bool may_exceed = false;
  bool probe_at_once = false;  // reverse search's estimate before its search
};

// Reverse search in T, on the rows with the lineality space always projected out (it
// needs a pointed cone); an Overflow restarts it in the next wider arithmetic.
template <class T>
SpanForm reverse_search_in(const RowsRef& face, const ConversionOptions& options,
                           ConversionStats& st, const AnswerChecks& checks) {
  try {
    Rows<T> rows = prepare<T>(face, options.order, /*project_always=*/true);
    detail::ReverseSearchStats rs;
    const detail::ReverseSearchLimits limits{options.max_rays,       checks.may_exceed,
                                             checks.probe_at_once,   checks.what,
                                             options.subtree_driver, options.threads};
    if (options.subtree_driver)  // in pieces (subtree_search.hpp): no estimate
      return detail::reverse_search_in_pieces<T>(face.dim, rows, limits, st);
    DDResult<T> r = detail::reverse_search<T>(rows, limits, &rs);
    st.reverse_search = true;
    st.bases = rs.bases;
    st.probes = rs.probes;
    st.arithmetic = detail::arithmetic_name<T>();
    st.double_description_dim = rows.dd_dim;
    st.max_intermediate_rays = r.ray_count();
    return canonical<T>(face.dim, r, rows);
  } catch (const Overflow&) {
    if constexpr (std::is_same_v<T, mpz_class>)
      throw;  // not thrown by GMP arithmetic
    else
      return reverse_search_in<typename Wider<T>::type>(face, options, st, checks);
  }
}

SpanForm convert_reverse_search(const RowsRef& face, const ConversionOptions& options,
                                ConversionStats& st, const AnswerChecks& checks) {
  if (options.gmp_only) return reverse_search_in<mpz_class>(face, options, st, checks);
  return reverse_search_in<std::int64_t>(face, options, st, checks);
}

// automatic's double description: in lex_min order, but where its intermediate cones grow
// past 4 (m + d) rays (m rows in R^d) before three fifths of the rows, again from the start
// with the rows by norm (RowOrder::min_norm). Measured on 252 benchmark inputs (bench/
// RESULTS.md sections 22, 23): neither order is faster on all; where lex_min is much faster
// its cones stay below that (lrslib's kkd38_6.ine, trunc10.ine, cp6.ext) or grow late, as the
// answer does (cyclic polytopes); where they grow early the norm order wins by far (lrslib's
// Mit.ext: 4862 facets, 40,000 rays in lex_min order after 88 of 729 rows, at most 10,000 by
// norm; cddlib's sampleh8.ine, lrslib's cp6.ine and mp5.ext). The limit was 16 (m + d)
// before three quarters of the rows: lrslib's mp5.ext (32 rows in R^11) passed it only at
// row 21, after 90% of its time, and cyclic_d4_n100.ext lost 20% to its late restart; the
// grid of limits (3-16) x (1/2-3/4) on the 252 inputs put 4 and 3/5 best (section 23).
// Either order runs beside the rows as given (RowOrder::max_index) once it has taken 0.1 s,
// the rival kept to half its pace and taking over where it gets as far in that time
// (RivalOrder, exact_rows.hpp): cddlib's prodst62.ext (3,461 points in R^25, 168 facets)
// grows slowly in lex_min order, never reaching the limit, and took 640 s; as given, 4 s
// (bench/RESULTS.md section 25). The answer is the same.
SpanForm exact_two_orders(const RowsRef& face, const ConversionOptions& options,
                          ConversionStats& st) {
  const std::size_t rows = face.inequalities.size() + face.equalities.size();
  const detail::EarlyRaysLimit early{4 * (rows + face.dim), 3 * rows / 5};
  if (options.order != RowOrder::lex_min || early.rays >= options.max_rays || early.rows == 0)
    return convert_exact(face, options, st);
  detail::RivalOrder rival{&face, RowOrder::max_index, 1'000'000, 0.1, 0.5};
  try {
    return convert_exact(face, options, st, early, rival);
  } catch (const detail::RaysLimit& e) {
    if (e.at_last_row) throw;  // max_rays at the last row: the answer itself is that large
  }
  const std::size_t removed = st.redundant_rows_removed;
  st = ConversionStats{};
  st.redundant_rows_removed = removed;
  st.norm_order = true;
  ConversionOptions by_norm = options;
  by_norm.order = RowOrder::min_norm;
  return convert_exact(face, by_norm, st, {}, rival);
}

// automatic's choice between the two methods: the double description (above), bounded by
// max_rays; if its intermediate cones outgrow that bound before the last row, reverse
// search, which holds the answer only (bench/RESULTS.md section 14 found no cheaper
// signal: on every benchmark input both finished, the double description was faster).
SpanForm exact_or_reverse_search(const RowsRef& face, const ConversionOptions& options,
                                 ConversionStats& st, const AnswerChecks& checks) {
  try {
    return exact_two_orders(face, options, st);
  } catch (const detail::RaysLimit& e) {
    if (e.at_last_row) throw;
  }
  const std::size_t removed = st.redundant_rows_removed;
  st = ConversionStats{};
  st.redundant_rows_removed = removed;
  st.after_rays_limit = true;
  AnswerChecks after_dd = checks;
  after_dd.probe_at_once = true;
  return convert_reverse_search(face, options, st, after_dd);
}

SpanForm convert_rows(const RowsRef& face, const ConversionOptions& options, ConversionStats* stats,
                      const char* what);

// "8.03e59" for a count of more than 15 digits (its leading digits, truncated: a lower
// bound stays one), else the count.
std::string count_text(const Integer& n) {
  std::string s = n.get_str();
  if (s.size() <= 15) return s;
  return s.substr(0, 1) + "." + s.substr(1, 2) + "e" + std::to_string(s.size() - 1);
}

// The product bound, certain (ProductSplit, preprocess.hpp): when the cone is a product of
// cones sharing one coordinate t, its rays with t > 0 (t < 0) are the tuples of theirs, so
// the answer has at least the product of the factors' counts. Past max_rays no method can
// finish (each holds the whole answer at its end): LimitError at once, at the cost of the
// factors' conversions. A factor that cannot be converted within the limits, or that is not
// pointed, gives no bound, and the conversion goes on as before.
void check_product_bound(const RowsRef& face, const ConversionOptions& options, const char* what) {
  const std::optional<detail::ProductSplit> split = detail::product_split(face);
  if (!split) return;
  Integer positive = split->positive_side ? 1 : 0, negative = split->negative_side ? 1 : 0;
  for (const FaceForm& factor : split->factors) {
    SpanForm s;
    try {
      s = convert_rows(RowsRef{factor.dim, factor.inequalities, factor.equalities}, options,
                       nullptr, what);
    } catch (const LimitError&) {
      return;
    }
    if (!s.lines.empty()) return;
    unsigned long plus = 0, minus = 0;
    for (const Vector& r : s.rays) {
      plus += sgn(r[0]) > 0;
      minus += sgn(r[0]) < 0;
    }
    positive *= plus;
    negative *= minus;
  }
  const Integer bound = positive + negative;
  if (bound <= static_cast<unsigned long>(options.max_rays)) return;
  throw LimitError("conversion: the answer has at least " + count_text(bound) + " " + what +
                   ", more than " + std::to_string(options.max_rays) + " (certain: the cone is " +
                   "the product of " + std::to_string(split->factors.size()) +
                   " cones sharing one coordinate, whose answers' sizes multiply); raise the " +
                   "limit (" + option_key("max_rays") + ") if memory allows");
}

// The LP steps of preprocess.hpp where the signals say they pay, then the double description
// on what is left (or reverse search).
SpanForm convert_with_lp_steps(const RowsRef& face, const ConversionOptions& options,
                               ConversionStats& st, const AnswerChecks& checks,
                               detail::Preprocessor& pre) {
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
        options.trial_rays > 0 ? options.trial_rays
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
      return exact_or_reverse_search(RowsRef{face.dim, rows, face.equalities}, options, st, checks);
    }
  }
  return exact_or_reverse_search(face, options, st, checks);
}

// The closed form, the LP steps and the double description (or reverse search, above).
//
// First, where the answer may not fit in max_rays (ray_count_upper_bound: never for small
// inputs), the certain product bound, and reverse search's estimate (reverse_search.hpp).
SpanForm convert_rows(const RowsRef& face, const ConversionOptions& options, ConversionStats* stats,
                      const char* what) {
  ConversionStats local;
  ConversionStats& st = stats ? *stats : local;
  AnswerChecks checks{what, false};
  checks.may_exceed = detail::ray_count_upper_bound(face) > static_cast<double>(options.max_rays);
  if (checks.may_exceed) check_product_bound(face, options, what);
  if (options.method == ConversionMethod::reverse_search)
    return convert_reverse_search(face, options, st, checks);
  if (options.method == ConversionMethod::automatic) {
    // independent rows: the closed form (simplicial.hpp), the same answer
    if (std::optional<SpanForm> s = detail::simplicial(face, options.gmp_only)) {
      st.simplicial = true;
      st.double_description_dim = 0;
      st.max_intermediate_rays = s->rays.size();
      return std::move(*s);
    }
    detail::Preprocessor pre(face);
    SpanForm s = convert_with_lp_steps(face, options, st, checks, pre);
    st.lps_spared = pre.lps_spared();
    return s;
  }
  return convert_exact(face, options, st);
}

}  // namespace

void detail::check_answer_size(const RowsRef& f, const ConversionOptions& options,
                               const char* what) {
  if (detail::ray_count_upper_bound(f) > static_cast<double>(options.max_rays))
    check_product_bound(f, options, what);
}

SpanForm to_span_form(const FaceForm& face, const ConversionOptions& options,
                      ConversionStats* stats) {
  validate(face);
  return convert_rows(RowsRef{face.dim, face.inequalities, face.equalities}, options, stats,
                      "extreme rays");
}

FaceForm to_face_form(const SpanForm& span, const ConversionOptions& options,
                      ConversionStats* stats) {
  validate(span);
  // span{U} + lin{L} is the polar of face{U} with equalities L; the polar of its span form
  // span{W} + lin{M} is face{W} with equalities M. (The rows are read in place.)
  SpanForm p = convert_rows(RowsRef{span.dim, span.rays, span.lines}, options, stats, "facets");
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
