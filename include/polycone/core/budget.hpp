#pragma once
// What a long computation may spend, and how far it is: the Budget.
//
// One Budget holds
//  - the deadline (the CLI's `--time-limit SECONDS`) and the stop request (Ctrl-C, SIGINT
//    and SIGTERM; request_stop() only stores lock-free atomics, so a signal handler may call
//    it);
//  - limits by option key: a limit's key is the name of the C++ options field that holds it
//    (`max_modes`, `max_rays`, ...); limit() lets a budget override an options field, and the
//    LimitError thrown for a limit carries its key (errors.hpp: option_key()), which each
//    front end spells (`--max-modes`, `max_modes=`);
//  - progress: a stage name ("conversion", "grasp synthesis", ...), the items done and the
//    items expected (0: unknown), in relaxed atomics that any thread may read while the
//    computation runs (the CLI's progress line, Python's progress callback).
//
// How a computation finds its budget: each thread has a *current* budget, the process budget
// (Budget::process()) unless a BudgetScope has installed another for the scope's lifetime.
// The deep loops call check_time_limit() (or current_budget().check()) and report progress
// through a ProgressStage, so no internal signature carries the budget; parallel_for
// (parallel.hpp) installs the caller's budget in its workers. A caller that passes none gets
// the process budget, whose deadline and stop request are the CLI's global `--time-limit` and
// Ctrl-C, and Python's set_time_limit()/request_stop(). A budget other than the process's also
// obeys the process's deadline and stop request (a Ctrl-C stops every computation).
//
// The cost of a check on the common path (the process budget, no deadline, no stop) is one
// relaxed atomic load; with a deadline it also reads the steady clock (tens of nanoseconds),
// so a tight loop checks every few hundred iterations, and updates its progress as seldom.
//
// Progress stages nest: the outermost stage of a budget owns the progress (a grasp synthesis
// runs thousands of small conversions; its progress stays "subsets"), and an inner
// ProgressStage reports nothing. A budget is meant for one computation at a time; several
// threads may share one for its deadline and stop request (their progress then mixes).
#include <atomic>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace polycone {

/// A snapshot of a budget's progress.
struct Progress {
  const char* stage = nullptr;  ///< a string literal, or nullptr when no stage runs
  std::uint64_t done = 0;       ///< items done in the stage
  std::uint64_t expected = 0;   ///< items the stage expects (0: unknown)
};

class Budget {
 public:
  /// A budget of its own: no deadline, no stop request, no limits, no progress; it also obeys
  /// the process budget's deadline and stop request.
  Budget() noexcept;
  Budget(const Budget&) = delete;
  Budget& operator=(const Budget&) = delete;

  /// The process-wide budget: the default of every thread.
  static Budget& process() noexcept { return process_; }

  // --- the deadline ---------------------------------------------------------------------
  /// Sets the deadline `seconds` from now (seconds > 0), replacing any earlier one.
  /// @throws InputError (key `time_limit`) unless 0 < seconds <= 1e9.
  void set_time_limit(double seconds);
  /// Removes the deadline.
  void clear_time_limit();
  /// The limit given to set_time_limit, in seconds (0: none).
  double time_limit_seconds() const noexcept;

  // --- the stop request -----------------------------------------------------------------
  /// Asks the computation to stop at its next check with Interrupted. Async-signal-safe.
  /// `signal` is kept for the message (0: a request without a signal).
  void request_stop(int signal = 0) noexcept;
  bool stop_requested() const noexcept;
  /// The signal given to request_stop (0: none, or a request without one).
  int stop_signal() const noexcept;
  /// Forgets request_stop(). A time limit set before it starts again from now.
  void clear_stop_request() noexcept;

  // --- the check ------------------------------------------------------------------------
  /// @throws LimitError (key `time_limit`) naming `what` ("the conversion", ...) once the
  /// deadline has passed; Interrupted once a stop was requested.
  void check(const char* what = "the computation") const {
    if (armed_.load(std::memory_order_relaxed) == 0) return;  // the common path
    check_armed(what);
  }

  // --- limits by option key -------------------------------------------------------------
  /// Overrides the limit of option `key` (an options field's name, e.g. "max_modes") for the
  /// computations run with this budget. Set it before the computation starts.
  void set_limit(std::string key, std::uint64_t value);
  /// The limit of `key`: this budget's, else `fallback` (the options field's value).
  std::uint64_t limit(std::string_view key, std::uint64_t fallback) const;

  // --- progress -------------------------------------------------------------------------
  /// The stage running now and its counts (any thread may call it while the computation runs).
  Progress progress() const noexcept;

 private:
  friend class ProgressStage;
  struct Process {};
  constexpr explicit Budget(Process) noexcept : armed_(0), is_process_(true) {}
  static Budget process_;
  [[gnu::cold]] void check_armed(const char* what) const;
  void rearm() noexcept;

  // 0 for the process budget with neither deadline nor stop: check() returns at once; else
  // the deadline in steady-clock nanoseconds (INT64_MAX: no deadline, but another budget
  // whose check must look at the process's, or 1: a stop was requested).
  std::atomic<std::int64_t> armed_;
  std::atomic<std::int64_t> deadline_ns_{0};  // 0: none
  std::atomic<double> limit_seconds_{0};
  std::atomic<int> stop_{0};  // 0: none; the signal, or -1 for a request without one
  bool is_process_;
  std::vector<std::pair<std::string, std::uint64_t>> limits_;
  std::atomic<const char*> stage_{nullptr};
  std::atomic<std::uint64_t> done_{0};
  std::atomic<std::uint64_t> expected_{0};
  std::atomic<int> depth_{0};
};

namespace detail {
/// The thread's current budget, null for the process's (BudgetScope sets it).
extern constinit thread_local Budget* current_budget;
}  // namespace detail

/// The running thread's budget: the innermost BudgetScope's, else Budget::process().
inline Budget& current_budget() noexcept {
  Budget* b = detail::current_budget;
  return b != nullptr ? *b : Budget::process();
}

/// Installs `budget` as the thread's current budget until the scope ends (scopes nest).
class BudgetScope {
 public:
  explicit BudgetScope(Budget& budget) noexcept;
  /// Keeps the current budget when `budget` is null (an options field left empty).
  explicit BudgetScope(Budget* budget) noexcept;
  ~BudgetScope();
  BudgetScope(const BudgetScope&) = delete;
  BudgetScope& operator=(const BudgetScope&) = delete;

 private:
  Budget* previous_;
};

/// A stage of the current budget's progress, for the scope's lifetime: `stage` (a string
/// literal) expecting `expected` items (0: unknown). Only the outermost stage of a budget
/// reports; the calls of an inner one do nothing. set_done() and add() are relaxed atomic
/// stores, cheap, but a tight loop calls them every few hundred items.
class ProgressStage {
 public:
  explicit ProgressStage(const char* stage, std::uint64_t expected = 0) noexcept;
  ~ProgressStage();
  ProgressStage(const ProgressStage&) = delete;
  ProgressStage& operator=(const ProgressStage&) = delete;

  /// Whether this stage reports (it is its budget's outermost).
  bool reports() const noexcept { return owner_ != nullptr; }
  void set_expected(std::uint64_t expected) const noexcept {
    if (owner_) owner_->expected_.store(expected, std::memory_order_relaxed);
  }
  void set_done(std::uint64_t done) const noexcept {
    if (owner_) owner_->done_.store(done, std::memory_order_relaxed);
  }
  /// Adds `n` to the items done (threads may add at once).
  void add(std::uint64_t n = 1) const noexcept {
    if (owner_) owner_->done_.fetch_add(n, std::memory_order_relaxed);
  }

 private:
  Budget* budget_;
  Budget* owner_ = nullptr;  // budget_ when this stage reports
};

// The process budget's deadline and stop request as free functions (the API before the
// Budget; the CLI, Python's set_time_limit and every long loop call them).

/// Budget::process().set_time_limit(seconds).
void set_time_limit(double seconds);
/// Budget::process().clear_time_limit().
void clear_time_limit();
/// Budget::process().time_limit_seconds().
double time_limit_seconds();
/// current_budget().check(what): the check every long loop makes (inline: on the common
/// path a thread-local load and one relaxed atomic load).
inline void check_time_limit(const char* what = "the computation") { current_budget().check(what); }
/// Budget::process().request_stop(signal): async-signal-safe.
void request_stop(int signal = 0) noexcept;
bool stop_requested() noexcept;
int stop_signal() noexcept;
void clear_stop_request() noexcept;

}  // namespace polycone
