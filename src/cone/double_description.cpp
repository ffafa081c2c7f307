// The double description method compiled once, here: the exact conversion's run through the
// arithmetic tiers (run_double_description, exact_rows.hpp) and the double-precision run
// (double_description<double>), explicitly instantiated, are the only code that calls the
// method's members, which are instantiated here for them. The header declares the class
// extern template to every other unit, so that none compiles it again (a call from another
// unit would fail to link; tests/cone: dd_compiled_once reads the objects with nm). This
// unit does not see those declarations: members instantiated implicitly, for their one
// caller, are inlined as the compiler sees fit; an explicit instantiation of the whole class
// costs 1-3.5% more instructions on the callgrind guard.
#define POLYCONE_DD_INSTANTIATION
#include "double_description.hpp"

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <optional>
#include <type_traits>

#include "exact_rows.hpp"
#include "polycone/core/budget.hpp"

namespace polycone::detail {

bool cpu_has_popcnt() {
#ifdef POLYCONE_X86_FAST_PATHS
  static const bool has = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("popcnt") != 0;
  }();
  return has;
#else
  return true;  // the *_popcnt copies are the same code, without a target attribute
#endif
}

namespace {

long count_bits(const std::uint64_t* a, std::size_t words) {
  long pop = 0;
  for (std::size_t w = 0; w < words; ++w) pop += __builtin_popcountll(a[w]);
  return pop;
}

POLYCONE_POPCNT_TARGET long count_bits_popcnt(const std::uint64_t* a, std::size_t words) {
  long pop = 0;
  for (std::size_t w = 0; w < words; ++w) pop += __builtin_popcountll(a[w]);
  return pop;
}

// The count, or once it reaches `cap` (checked every 64 words) some count >= cap (inlined
// into the copy with the POPCNT instruction and the one without).
[[gnu::always_inline]] inline long count_bits_capped_body(const std::uint64_t* a, std::size_t words,
                                                          long cap) {
  long pop = 0;
  for (std::size_t w = 0; w < words && pop < cap; w += 64) {
    const std::size_t end = std::min(words, w + 64);
    for (std::size_t i = w; i < end; ++i) pop += __builtin_popcountll(a[i]);
  }
  return pop;
}
POLYCONE_POPCNT_TARGET long count_bits_capped_popcnt(const std::uint64_t* a, std::size_t words,
                                                     long cap) {
  return count_bits_capped_body(a, words, cap);
}

}  // namespace

// Chosen by a branch on cpu_has_popcnt(), as the kernel's other *_popcnt copies are, not
// by target_clones: an ifunc resolver runs while the dynamic loader relocates the program,
// before a sanitizer's runtime is ready, and under ThreadSanitizer it crashed every
// program at start (the tsan preset found it).
long popcount_words(const std::uint64_t* a, std::size_t words) {
  return cpu_has_popcnt() ? count_bits_popcnt(a, words) : count_bits(a, words);
}

bool popcount_below(const std::uint64_t* a, std::size_t words, double bound) {
  if (!(bound > 0)) return false;
  const long cap = bound >= 9e18 ? LONG_MAX : static_cast<long>(std::ceil(bound));
  const long pop = cpu_has_popcnt() ? count_bits_capped_popcnt(a, words, cap)
                                    : count_bits_capped_body(a, words, cap);
  return pop < cap;
}

namespace {

// The answer of a finished run, and its figures into st.
template <class T>
SpanForm finish(DoubleDescription<T>& dd, const Rows<T>& rows, std::size_t dim,
                ConversionStats& st) {
  st.arithmetic = arithmetic_name<T>();
  st.double_description_dim = rows.dd_dim;
  st.parallel_loops = dd.parallel_loops();
  st.signs_from_doubles = dd.signs_from_doubles();
  DDResult<T> result = std::move(dd).result();
  st.max_intermediate_rays = result.peak_rays;
  return canonical<T>(dim, result, rows);
}

using Clock = std::chrono::steady_clock;

template <class T>
SpanForm run(DoubleDescription<T>& dd, const Rows<T>& rows, std::size_t dim, std::size_t from,
             ConversionStats& st, const ProgressStage& progress, const RivalOrder& rival,
             const ConversionOptions& options);

// The rival order of a run in T (RivalOrder, exact_rows.hpp): its own rows and method,
// advanced in trials while it keeps at least 1 / share times the first run's pace. Gone
// (alive() false) after an overflow or a ray limit of its own, or when its rows do not fit
// in T.
template <class T>
class RivalRun {
 public:
  RivalRun(const RivalOrder& rival, const ConversionOptions& options) : share_(rival.share) {
    try {
      rows_ = prepare<T>(*rival.face, rival.order);
    } catch (const Overflow&) {
      return;
    }
    dd_.reset(rows_.dd_dim, rows_.count, Arith<T>{}, options.max_rays, options.threads);
    dd_.set_parallel_grain(options.parallel_grain);
    alive_ = true;
  }

  bool alive() const { return alive_; }
  double seconds() const { return seconds_; }

  // A trial: adds rows while the rival's time stays within share times the first run's
  // for as many rows (first_seconds[k - 1]: the first run's time for its first k rows),
  // up to the first run's count; true when it got there within that pace, so that it is
  // at least 1 / share times faster on these rows.
  bool keep_pace(const std::vector<double>& first_seconds, std::size_t first_rows) {
    try {
      while (alive_ && next_ < first_rows && next_ + 1 < rows_.count) {
        if (seconds_ > share_ * first_seconds[next_]) return false;  // behind: wait
        const auto start = Clock::now();
        dd_.add_row(rows_.data.data() + next_ * rows_.dd_dim, next_ < rows_.equalities);
        seconds_ += std::chrono::duration<double>(Clock::now() - start).count();
        ++next_;
      }
    } catch (const Overflow&) {
      alive_ = false;
    } catch (const RaysLimit&) {
      alive_ = false;
    }
    return alive_ && next_ == first_rows && seconds_ <= share_ * first_seconds[next_ - 1];
  }

  // The rival alone from here (the first run given up), through the wider arithmetics.
  SpanForm finish_alone(std::size_t dim, ConversionStats& st, const ProgressStage& progress,
                        const ConversionOptions& options) {
    st.rival_order = true;
    st.norm_order = false;  // the rows as given, not the first order's
    return run<T>(dd_, rows_, dim, next_, st, progress, RivalOrder{}, options);
  }

 private:
  double share_;
  Rows<T> rows_;
  DoubleDescription<T> dd_;
  std::size_t next_ = 0;
  double seconds_ = 0;
  bool alive_ = false;
};

// The first run's side (RivalOrder): its clock, its time after each row, and the rival's
// trials, after each row once its time passes after_seconds.
template <class T>
struct Race {
  const RivalOrder& rival;
  const ConversionOptions& options;
  std::size_t rows = 0;
  std::optional<Clock::time_point> start{};
  // the first run's time after each row (rows before the work passed clock_after: the
  // time where it did, an upper bound; -1: not yet)
  std::vector<double> seconds{};
  std::optional<RivalRun<T>> racer{};

  // After the first run's row i (not the last): true when the rival has shown itself
  // faster, and is to finish alone.
  bool step(std::size_t i, std::uint64_t work) {
    if (rival.face == nullptr) return false;
    if (!start) start = Clock::now();  // from the first row; read again past clock_after
    if (work <= rival.clock_after) return false;
    if (seconds.empty()) seconds.assign(rows, -1.0);
    const double own = std::chrono::duration<double>(Clock::now() - *start).count() -
                       (racer ? racer->seconds() : 0.0);
    // the rows before the clock was read: at most this time
    for (std::size_t k = i + 1; k-- > 0 && seconds[k] < 0;) seconds[k] = own;
    if (own <= rival.after_seconds) return false;
    if (!racer) racer.emplace(rival, options);
    return racer->alive() && racer->keep_pace(seconds, i + 1);
  }
};

// Processes rows[from..] in T. On an Overflow the state (that before the failed row) is
// carried over to the next wider arithmetic, which goes on from that row: no work is
// repeated (a rival run in T, if one had started, starts again in the wider one).
template <class T>
SpanForm run(DoubleDescription<T>& dd, const Rows<T>& rows, std::size_t dim, std::size_t from,
             ConversionStats& st, const ProgressStage& progress, const RivalOrder& rival,
             const ConversionOptions& options) {
  std::size_t i = from;
  Race<T> race{rival, options, rows.count};
  try {
    for (; i < rows.count; ++i) {
      dd.add_row(rows.data.data() + i * rows.dd_dim, i < rows.equalities);
      progress.set_done(i + 1);
      if (i + 1 < rows.count && race.step(i, dd.work()))
        return race.racer->finish_alone(dim, st, progress, options);
    }
  } catch (RaysLimit& e) {
    e.at_last_row = i + 1 == rows.count;
    throw;
  } catch (const Overflow&) {
    if constexpr (std::is_same_v<T, mpz_class>) {
      throw;  // not thrown by GMP arithmetic
    } else {
      using W = typename Wider<T>::type;
      race.racer.reset();
      DoubleDescription<W> wide(std::move(dd), Arith<W>{});
      return run<W>(wide, widened_rows<W>(rows), dim, i, st, progress, rival, options);
    }
  }
  return finish<T>(dd, rows, dim, st);
}

}  // namespace

template <class T>
SpanForm run_double_description(const Rows<T>& rows, std::size_t dim,
                                const ConversionOptions& options, ConversionStats& st,
                                const EarlyRaysLimit& early, const RivalOrder& rival) {
  // progress (budget.hpp): the rows added; a conversion inside a longer stage reports nothing
  const ProgressStage progress("conversion", rows.count);
  if constexpr (std::is_same_v<T, std::int64_t>) {
    // Most conversions finish in 64 bits; one object per thread serves them all, so that a
    // small conversion allocates (almost) nothing but its answer.
    thread_local DoubleDescription<T> dd;
    dd.reset(rows.dd_dim, rows.count, Arith<T>{}, options.max_rays, options.threads);
    dd.set_parallel_grain(options.parallel_grain);
    dd.set_early_limit(early);
    struct Trim {
      DoubleDescription<T>& dd;
      ~Trim() { dd.trim(std::size_t(1) << 20); }
    } trim{dd};
    return run<T>(dd, rows, dim, 0, st, progress, rival, options);
  } else {
    DoubleDescription<T> dd(rows.dd_dim, rows.count, Arith<T>{}, options.max_rays, options.threads);
    dd.set_parallel_grain(options.parallel_grain);
    dd.set_early_limit(early);
    return run<T>(dd, rows, dim, 0, st, progress, rival, options);
  }
}

template SpanForm run_double_description<std::int64_t>(const Rows<std::int64_t>&, std::size_t,
                                                       const ConversionOptions&, ConversionStats&,
                                                       const EarlyRaysLimit&, const RivalOrder&);
template SpanForm run_double_description<Int128>(const Rows<Int128>&, std::size_t,
                                                 const ConversionOptions&, ConversionStats&,
                                                 const EarlyRaysLimit&, const RivalOrder&);
template SpanForm run_double_description<mpz_class>(const Rows<mpz_class>&, std::size_t,
                                                    const ConversionOptions&, ConversionStats&,
                                                    const EarlyRaysLimit&, const RivalOrder&);
template DDResult<double> double_description<double>(std::size_t, const std::vector<double>&,
                                                     const std::vector<double>&,
                                                     const std::vector<std::size_t>&,
                                                     const Arith<double>&, std::size_t);

}  // namespace polycone::detail
