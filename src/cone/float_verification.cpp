// The exact check of a double-precision conversion; the rule is in the header
// (polycone/cone/float_verification.hpp), whose step numbers the comments below use.
#include "polycone/cone/float_verification.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include "exact_rows.hpp"
#include "polycone/cone/cone.hpp"
#include "polycone/cone/decisions.hpp"
#include "polycone/core/errors.hpp"
#include "preprocess.hpp"

namespace polycone {
namespace {

using detail::Arith;
using detail::MachineCanonical;
using detail::Overflow;
using detail::Rows;
using detail::RowsRef;

/// The double-precision answer could not be certified: what failed.
struct NotCertified {
  std::string what;
};

// The rows in processing order (equalities first, then the inequalities as given: the
// order of prepare with RowOrder::max_index), as doubles scaled to max-abs 1, the scale
// the double path compares with its tolerance.
std::vector<double> scaled_double_rows(const RowsRef& f) {
  std::vector<double> out;
  out.reserve((f.equalities.size() + f.inequalities.size()) * f.dim);
  for (const Matrix* m : {&f.equalities, &f.inequalities})
    for (const Vector& row : *m) {
      double largest = 0;
      for (const auto& x : row) largest = std::fmax(largest, std::fabs(x.get_d()));
      for (const auto& x : row) out.push_back(largest == 0 ? 0.0 : x.get_d() / largest);
    }
  return out;
}

// Zero sets over the inequality rows, `words` 64-bit words each.
struct ZeroSets {
  std::size_t words = 1;
  std::vector<std::uint64_t> bits;
  const std::uint64_t* of(std::size_t i) const { return bits.data() + i * words; }
  bool less(std::size_t a, std::size_t b) const {
    return std::lexicographical_compare(of(a), of(a) + words, of(b), of(b) + words);
  }
  bool equal(std::size_t a, std::size_t b) const { return std::equal(of(a), of(a) + words, of(b)); }
};

long popcount(const std::uint64_t* z, std::size_t words) {
  long n = 0;
  for (std::size_t w = 0; w < words; ++w)
    for (std::uint64_t bits = z[w]; bits; bits &= bits - 1) ++n;  // portable: no builtin
  return n;
}

template <class T>
class Certifier {
 public:
  Certifier(const RowsRef& f, const FloatSpanForm& answer, double eps, const char* noun)
      : f_(f), answer_(answer), eps_(eps), noun_(noun) {}

  // The certified answer in canonical form. Throws NotCertified, or Overflow when a number
  // does not fit in T.
  SpanForm operator()() {
    const std::size_t d = f_.dim;
    rows_ = detail::prepare<T>(f_, RowOrder::max_index, true);
    const std::size_t r = rows_.dd_dim;
    const std::size_t equalities = rows_.equalities;
    // 1. the lineality space
    if (answer_.lines.size() != d - r)
      fail("the double path found " + std::to_string(answer_.lines.size()) +
           " lines, the lineality space has dimension " + std::to_string(d - r));
    const std::size_t rank_e =
        MachineCanonical<T>::row_echelon_from_right(rows_.data.data(), equalities, r).rank();
    detail::DDResult<T> result;
    result.dim = r;
    if (r == rank_e) {  // the cone is its lineality space: no extreme ray
      if (!answer_.rays.empty())
        fail("the double path found " + std::to_string(answer_.rays.size()) + " " + noun_ +
             "s of a cone that has none");
      return detail::canonical<T>(d, result, rows_);
    }
    if (answer_.rays.empty()) {
      certify_no_rays();
      return detail::canonical<T>(d, result, rows_);
    }
    simple_ = r - 1 - rank_e;
    inequalities_ = rows_.count - equalities;
    zeros_.words = std::max<std::size_t>(1, (inequalities_ + 63) / 64);
    float_rows_ = scaled_double_rows(f_);
    for (std::size_t i = 0; i < answer_.rays.size(); ++i) certify_ray(i, result);
    const std::vector<std::size_t> kept = unique_by_zero_set();
    check_complete(kept);
    detail::DDResult<T> unique;
    unique.dim = r;
    for (std::size_t i : kept)
      unique.rays.insert(unique.rays.end(),
                         result.rays.begin() + static_cast<std::ptrdiff_t>(i * r),
                         result.rays.begin() + static_cast<std::ptrdiff_t>((i + 1) * r));
    return detail::canonical<T>(d, unique, rows_);
  }

 private:
  [[noreturn]] static void fail(std::string what) { throw NotCertified{std::move(what)}; }

  const T* row(std::size_t j) const { return rows_.data.data() + j * rows_.dd_dim; }

  // 4. for an answer with no ray: the cone modulo L, C' in R^r, must be {0}. Gordan's
  // certificate, positive multipliers y on the inequality rows and any z on the equalities
  // with sum y_i a_i + sum z_j e_j = 0, shows it: on C' every a_i . x <= 0 and their positive
  // combination is 0, so every a_i . x = 0, and the rows have rank r, so x = 0. The
  // multipliers come from an exact LP (decisions.hpp) and are checked here.
  void certify_no_rays() const {
    const std::size_t r = rows_.dd_dim;
    FaceForm reduced{r, {}, {}};
    for (std::size_t j = 0; j < rows_.count; ++j) {
      Vector v(r);
      for (std::size_t c = 0; c < r; ++c) v[c] = Arith<T>::to_integer(row(j)[c]);
      (j < rows_.equalities ? reduced.equalities : reduced.inequalities).push_back(std::move(v));
    }
    const NonzeroResult zero = is_nonzero(Cone::from_face(reduced), Method::lp);
    bool certified = !zero.nonzero && zero.rows.inequalities == reduced.inequalities &&
                     zero.rows.equalities == reduced.equalities;
    for (std::size_t c = 0; certified && c < r; ++c) {
      Integer sum = 0;
      for (std::size_t i = 0; i < reduced.inequalities.size(); ++i)
        sum += zero.inequality_multipliers[i] * reduced.inequalities[i][c];
      for (std::size_t i = 0; i < reduced.equalities.size(); ++i)
        sum += zero.equality_multipliers[i] * reduced.equalities[i][c];
      certified = sum == 0;
    }
    for (const auto& y : zero.inequality_multipliers) certified = certified && y > 0;
    if (!certified)
      fail(std::string("the double path found no ") + noun_ + "s, but the cone has some");
  }

  // 2. and 3.: the exact ray of the double ray i's tight rows, appended to result (in R^r)
  // with its zero set.
  void certify_ray(std::size_t i, detail::DDResult<T>& result) {
    const std::size_t d = f_.dim, r = rows_.dd_dim, m = rows_.count;
    const std::vector<double>& u = answer_.rays[i];
    tight_.clear();
    for (std::size_t j = 0; j < m; ++j) {
      if (j < rows_.equalities) {
        tight_.insert(tight_.end(), row(j), row(j) + r);
        continue;
      }
      double value = 0;
      for (std::size_t c = 0; c < d; ++c) value += float_rows_[j * d + c] * u[c];
      if (std::fabs(value) <= eps_) tight_.insert(tight_.end(), row(j), row(j) + r);
    }
    const auto which = [&] { return noun_ + std::string(" ") + std::to_string(i + 1); };
    const detail::RowEchelon<T> e =
        MachineCanonical<T>::row_echelon_from_right(tight_.data(), tight_.size() / r, r);
    if (e.rank() != r - 1)
      fail(which() + " of the double answer: its tight rows have rank " + std::to_string(e.rank()) +
           ", an extreme one's have rank " + std::to_string(r - 1));
    std::vector<T> x = kernel_vector(e);
    // the exact values at every row; the ray is oriented by the first nonzero one
    const Arith<T> ar{};
    values_.resize(m);
    int orientation = 0;
    for (std::size_t j = 0; j < m; ++j) {
      values_[j] = ar.dot(row(j), x.data(), r);
      if (orientation == 0 && j >= rows_.equalities) orientation = ar.sign(values_[j]);
    }
    if (orientation > 0) {
      ar.negate(x.data(), r);
      for (auto& v : values_) v = ar.neg(v);
    }
    z_.assign(zeros_.words, 0);
    std::uint64_t* z = z_.data();
    for (std::size_t j = rows_.equalities; j < m; ++j) {
      const int s = ar.sign(values_[j]);
      if (s > 0) fail(which() + " of the double answer is not in the cone");
      const std::size_t b = j - rows_.equalities;
      if (s == 0 && !is_zero_row(j)) z[b / 64] |= std::uint64_t(1) << (b % 64);
    }
    const long tight = popcount(z, zeros_.words);
    if (tight != static_cast<long>(simple_))
      fail(which() + " of the double answer is degenerate: " + std::to_string(tight) +
           " tight rows, a simple one has " + std::to_string(simple_));
    result.rays.insert(result.rays.end(), x.begin(), x.end());
    zeros_.bits.insert(zeros_.bits.end(), z, z + zeros_.words);
  }

  bool is_zero_row(std::size_t j) const {
    return std::all_of(row(j), row(j) + rows_.dd_dim, [](const T& v) { return v == 0; });
  }

  // The kernel of r - 1 independent rows in R^r in their echelon form from the right: with
  // f the one column without a pivot, x = L e_f - sum_i (L / p_i) b_i[f] e_{P_i}, for L the
  // lcm of the pivots p_i (b_i . x = L b_i[f] - (L / p_i) b_i[f] p_i = 0).
  std::vector<T> kernel_vector(const detail::RowEchelon<T>& e) const {
    const std::size_t r = rows_.dd_dim;
    std::vector<bool> is_pivot(r, false);
    for (std::size_t c : e.pivots) is_pivot[c] = true;
    const std::size_t f = static_cast<std::size_t>(
        std::find(is_pivot.begin(), is_pivot.end(), false) - is_pivot.begin());
    using A = detail::CanonicalOps<T>;
    T lcm = 1;
    for (std::size_t i = 0; i < e.rank(); ++i) {
      const T& p = e.basis[i * r + e.pivots[i]];
      const T common = static_cast<T>(A::gcd_u(A::uabs(lcm), A::uabs(p)));
      lcm = A::mul(T(lcm / common), p);
    }
    std::vector<T> x(r, T(0));
    x[f] = lcm;
    for (std::size_t i = 0; i < e.rank(); ++i) {
      const T* b = e.basis.data() + i * r;
      if (b[f] != 0) x[e.pivots[i]] = A::neg(A::mul(T(lcm / b[e.pivots[i]]), b[f]));
    }
    A::normalize(x.data(), r);
    return x;
  }

  // The rays with distinct zero sets (an extreme ray is named by its zero set), first of
  // each, in the answer's order.
  std::vector<std::size_t> unique_by_zero_set() const {
    std::vector<std::size_t> order(answer_.rays.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return zeros_.less(a, b); });
    order.erase(std::unique(order.begin(), order.end(),
                            [&](std::size_t a, std::size_t b) { return zeros_.equal(a, b); }),
                order.end());
    std::sort(order.begin(), order.end());
    return order;
  }

  // 4.: every edge of every ray, Z(x) less one row, must be contained in another ray's
  // zero set. With every ray simple, that zero set is the edge plus one row: so each edge
  // must occur (at least) twice among the edges of all rays.
  void check_complete(const std::vector<std::size_t>& kept) const {
    const std::size_t words = zeros_.words;
    std::vector<std::uint64_t> edges;
    edges.reserve(kept.size() * simple_ * words);
    for (std::size_t i : kept) {
      const std::uint64_t* z = zeros_.of(i);
      for (std::size_t w = 0; w < words; ++w)
        for (std::uint64_t bits = z[w]; bits; bits &= bits - 1) {
          const std::size_t at = edges.size();
          edges.insert(edges.end(), z, z + words);
          edges[at + w] &= ~(bits & (~bits + 1));  // drop the lowest remaining row
        }
    }
    const std::size_t n = edges.size() / words;
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t(0));
    const auto edge = [&](std::size_t k) { return edges.data() + k * words; };
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return std::lexicographical_compare(edge(a), edge(a) + words, edge(b), edge(b) + words);
    });
    for (std::size_t k = 0; k < n;) {
      std::size_t next = k + 1;
      while (next < n && std::equal(edge(order[k]), edge(order[k]) + words, edge(order[next])))
        ++next;
      if (next - k < 2)
        fail("the double answer is incomplete: an edge from one of its " +
             std::to_string(kept.size()) + " " + noun_ + "s leads to a " + noun_ +
             " it does not have");
      k = next;
    }
  }

  const RowsRef& f_;
  const FloatSpanForm& answer_;
  double eps_;
  const char* noun_;
  Rows<T> rows_;
  std::size_t simple_ = 0, inequalities_ = 0;
  std::vector<double> float_rows_;
  ZeroSets zeros_;
  std::vector<T> tight_, values_;
  std::vector<std::uint64_t> z_;
};

// The certified answer, in the narrowest arithmetic that holds the check's numbers.
SpanForm certify(const RowsRef& f, const FloatSpanForm& answer, double eps, const char* noun) {
  try {
    return Certifier<std::int64_t>(f, answer, eps, noun)();
  } catch (const Overflow&) {
  }
  try {
    return Certifier<detail::Int128>(f, answer, eps, noun)();
  } catch (const Overflow&) {
  }
  return Certifier<mpz_class>(f, answer, eps, noun)();
}

std::vector<std::vector<double>> to_double(const Matrix& m) {
  std::vector<std::vector<double>> out(m.size());
  for (std::size_t i = 0; i < m.size(); ++i)
    for (const auto& x : m[i]) out[i].push_back(x.get_d());
  return out;
}

void check_lengths(const FloatSpanForm& answer, std::size_t dim) {
  for (const auto* m : {&answer.rays, &answer.lines})
    for (const auto& v : *m)
      if (v.size() != dim)
        throw InputError("double-precision answer: a vector has " + std::to_string(v.size()) +
                         " entries, expected " + std::to_string(dim));
}

// The certified answer, or nullopt with report.failure set.
std::optional<SpanForm> verify(const RowsRef& f, const FloatSpanForm& answer, double eps,
                               const char* noun, FloatVerification& report) {
  check_lengths(answer, f.dim);
  report = {};
  try {
    SpanForm s = certify(f, answer, eps, noun);
    report.certified = true;
    return s;
  } catch (const NotCertified& e) {
    report.failure = e.what;
  }
  return std::nullopt;
}

// The span form of face{f}: the double path's, certified, or else the exact one.
SpanForm verified(const RowsRef& f, const FloatOptions& options, const char* noun,
                  FloatVerification& report, const auto& exact_conversion) {
  try {
    const FloatSpanForm answer = to_span_form_float(
        FloatFaceForm{f.dim, to_double(f.inequalities), to_double(f.equalities)}, options);
    if (std::optional<SpanForm> s = verify(f, answer, options.eps, noun, report))
      return *std::move(s);
  } catch (const LimitError& e) {
    report = {false, std::string("the double path stopped: ") + e.what()};
  } catch (const InputError& e) {  // a number too large for a double
    report = {false, std::string("the double path cannot take the input: ") + e.what()};
  }
  return exact_conversion();
}

}  // namespace

SpanForm to_span_form_verified_float(const FaceForm& face, const FloatOptions& options,
                                     const ConversionOptions& exact, FloatVerification* report) {
  validate(face);
  FloatVerification local;
  const RowsRef rows{face.dim, face.inequalities, face.equalities};
  detail::check_answer_size(rows, exact, "extreme rays");  // before the double path's time
  return verified(rows, options, "ray", report ? *report : local,
                  [&] { return to_span_form(face, exact); });
}

FaceForm to_face_form_verified_float(const SpanForm& span, const FloatOptions& options,
                                     const ConversionOptions& exact, FloatVerification* report) {
  validate(span);
  FloatVerification local;
  // the polar: the generators are the rows, the lines its equalities (as to_face_form)
  const RowsRef rows{span.dim, span.rays, span.lines};
  detail::check_answer_size(rows, exact, "facets");
  SpanForm polar = verified(rows, options, "facet", report ? *report : local, [&] {
    FaceForm f = to_face_form(span, exact);
    return SpanForm{f.dim, std::move(f.inequalities), std::move(f.equalities)};
  });
  return FaceForm{polar.dim, std::move(polar.rays), std::move(polar.lines)};
}

std::optional<SpanForm> verify_float_span_form(const FaceForm& face, const FloatSpanForm& answer,
                                               double eps, FloatVerification* report) {
  validate(face);
  FloatVerification local;
  return verify(RowsRef{face.dim, face.inequalities, face.equalities}, answer, eps, "ray",
                report ? *report : local);
}

}  // namespace polycone
