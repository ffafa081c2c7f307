#include "polycone_runner.hpp"

#include <algorithm>
#include <exception>
#include <utility>

#include "polycone/cone/conversion.hpp"

namespace polycone::bench {
namespace {

const char* arithmetic_name(ArithmeticUsed a) {
  switch (a) {
    case ArithmeticUsed::int64:
      return "int64";
    case ArithmeticUsed::int128:
      return "int128";
    case ArithmeticUsed::gmp:
      return "gmp";
  }
  return "?";
}

std::vector<std::vector<double>> to_double(const Matrix& m) {
  std::vector<std::vector<double>> out(m.size());
  for (std::size_t i = 0; i < m.size(); ++i)
    for (const auto& x : m[i]) out[i].push_back(x.get_d());
  return out;
}

// Runs the warm-up and the timed batches. `convert` returns the output and its counts;
// the output of a call is destroyed after the clock stops (cddlib's driver, too, frees its
// output outside the timed region). `inspect` sees the warm-up's output, untimed.
template <class Convert, class Inspect>
ToolResult timed(Convert convert, Inspect inspect, const TimingConfig& config) {
  ToolResult r;
  try {
    decltype(convert()) last;
    auto once = [&] {
      const double t0 = now_seconds();
      auto out = convert();
      const double t1 = now_seconds();
      last = std::move(out);
      return t1 - t0;
    };
    r.first_seconds = once();
    r.counts = last.second;
    inspect(last.first, r);
    r.timing = measure(once, r.first_seconds, config);
    r.status = Status::ok;
  } catch (const std::exception& e) {
    r.status = Status::error;
    r.note = e.what();
  }
  return r;
}

template <class Out>
void ignore(const Out&, ToolResult&) {}

}  // namespace

ToolResult run_polycone(const Instance& in, const TimingConfig& config) {
  const ConversionOptions options;
  ConversionStats stats;
  ToolResult r;
  // With no lineality (no equalities) the minimal form is unique: keep it for comparison.
  if (in.direction == Direction::h_to_v) {
    r = timed(
        [&] {
          SpanForm s = to_span_form(in.face, options, &stats);
          Counts c{s.rays.size(), s.lines.size()};
          return std::make_pair(std::move(s), c);
        },
        [](const SpanForm& s, ToolResult& res) {
          if (s.lines.empty()) res.rows = s.rays;
        },
        config);
  } else {
    r = timed(
        [&] {
          FaceForm f = to_face_form(in.span, options, &stats);
          Counts c{f.inequalities.size(), f.equalities.size()};
          return std::make_pair(std::move(f), c);
        },
        [](const FaceForm& f, ToolResult& res) {
          if (f.equalities.empty()) res.rows = f.inequalities;
        },
        config);
  }
  if (r.rows) std::sort(r.rows->begin(), r.rows->end());
  r.peak_rays = stats.max_intermediate_rays;
  r.arithmetic = arithmetic_name(stats.arithmetic);
  return r;
}

ToolResult run_polycone_float(const Instance& in, const TimingConfig& config) {
  const FloatOptions options;
  if (in.direction == Direction::h_to_v) {
    const FloatFaceForm face{in.face.dim, to_double(in.face.inequalities),
                             to_double(in.face.equalities)};
    return timed(
        [&] {
          FloatSpanForm s = to_span_form_float(face, options);
          Counts c{s.rays.size(), s.lines.size()};
          return std::make_pair(std::move(s), c);
        },
        ignore<FloatSpanForm>, config);
  }
  const FloatSpanForm span{in.span.dim, to_double(in.span.rays), to_double(in.span.lines)};
  return timed(
      [&] {
        FloatFaceForm f = to_face_form_float(span, options);
        Counts c{f.inequalities.size(), f.equalities.size()};
        return std::make_pair(std::move(f), c);
      },
      ignore<FloatFaceForm>, config);
}

}  // namespace polycone::bench
