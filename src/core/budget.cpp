#include "polycone/core/budget.hpp"

#include <chrono>
#include <cmath>
#include <sstream>
#include <string>

#include "polycone/core/errors.hpp"

namespace polycone {
namespace {

using Clock = std::chrono::steady_clock;

static_assert(std::atomic<std::int64_t>::is_always_lock_free &&
                  std::atomic<int>::is_always_lock_free,
              "request_stop must be async-signal-safe");

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch())
      .count();
}

std::int64_t deadline_after(double seconds) {
  return now_ns() + static_cast<std::int64_t>(seconds * 1e9);
}

[[noreturn]] void throw_interrupted(const char* what) {
  throw Interrupted(std::string(what) + " was interrupted before it finished; no answer");
}

[[noreturn]] void throw_past_deadline(const char* what, double seconds) {
  std::ostringstream msg;
  msg << what << " ran past the time limit of " << seconds << " s; raise it ("
      << option_key("time_limit", "SECONDS") << ") to go on";
  throw LimitError(msg.str());
}

}  // namespace

Budget::Budget() noexcept : armed_(1), is_process_(false) {}

constinit Budget Budget::process_{Process{}};

namespace detail {
constinit thread_local Budget* current_budget = nullptr;
}  // namespace detail

void Budget::rearm() noexcept {
  const bool armed = !is_process_ || deadline_ns_.load(std::memory_order_relaxed) != 0 ||
                     stop_.load(std::memory_order_relaxed) != 0;
  armed_.store(armed ? 1 : 0, std::memory_order_relaxed);
  // A stop requested (by a signal) while this ran must not be lost.
  if (stop_.load(std::memory_order_relaxed) != 0) armed_.store(1, std::memory_order_relaxed);
}

void Budget::set_time_limit(double seconds) {
  if (!(seconds > 0) || !std::isfinite(seconds) || seconds > 1e9) {
    throw InputError(option_key("time_limit") +
                     ": expected a positive number of seconds (at most 1e9)");
  }
  limit_seconds_.store(seconds, std::memory_order_relaxed);
  deadline_ns_.store(deadline_after(seconds), std::memory_order_relaxed);
  rearm();
}

void Budget::clear_time_limit() {
  limit_seconds_.store(0, std::memory_order_relaxed);
  deadline_ns_.store(0, std::memory_order_relaxed);
  rearm();
}

double Budget::time_limit_seconds() const noexcept {
  return limit_seconds_.load(std::memory_order_relaxed);
}

void Budget::request_stop(int signal) noexcept {
  stop_.store(signal != 0 ? signal : -1, std::memory_order_relaxed);
  armed_.store(1, std::memory_order_relaxed);
}

bool Budget::stop_requested() const noexcept { return stop_.load(std::memory_order_relaxed) != 0; }

int Budget::stop_signal() const noexcept {
  const int s = stop_.load(std::memory_order_relaxed);
  return s > 0 ? s : 0;
}

void Budget::clear_stop_request() noexcept {
  stop_.store(0, std::memory_order_relaxed);
  const double seconds = limit_seconds_.load(std::memory_order_relaxed);
  deadline_ns_.store(seconds > 0 ? deadline_after(seconds) : 0, std::memory_order_relaxed);
  rearm();
}

void Budget::check_armed(const char* what) const {
  const Budget& p = process();
  if (stop_.load(std::memory_order_relaxed) != 0) throw_interrupted(what);
  if (!is_process_ && p.stop_.load(std::memory_order_relaxed) != 0) throw_interrupted(what);
  const std::int64_t own = deadline_ns_.load(std::memory_order_relaxed);
  const std::int64_t theirs = is_process_ ? 0 : p.deadline_ns_.load(std::memory_order_relaxed);
  if (own == 0 && theirs == 0) return;
  const std::int64_t now = now_ns();
  if (own != 0 && now >= own) throw_past_deadline(what, time_limit_seconds());
  if (theirs != 0 && now >= theirs) throw_past_deadline(what, p.time_limit_seconds());
}

void Budget::set_limit(std::string key, std::uint64_t value) {
  for (auto& [k, v] : limits_) {
    if (k == key) {
      v = value;
      return;
    }
  }
  limits_.emplace_back(std::move(key), value);
}

std::uint64_t Budget::limit(std::string_view key, std::uint64_t fallback) const {
  for (const auto& [k, v] : limits_)
    if (k == key) return v;
  return fallback;
}

Progress Budget::progress() const noexcept {
  Progress p;
  p.stage = stage_.load(std::memory_order_relaxed);
  p.done = done_.load(std::memory_order_relaxed);
  p.expected = expected_.load(std::memory_order_relaxed);
  return p;
}

BudgetScope::BudgetScope(Budget& budget) noexcept : previous_(detail::current_budget) {
  detail::current_budget = &budget;
}

BudgetScope::BudgetScope(Budget* budget) noexcept : previous_(detail::current_budget) {
  if (budget != nullptr) detail::current_budget = budget;
}

BudgetScope::~BudgetScope() { detail::current_budget = previous_; }

ProgressStage::ProgressStage(const char* stage, std::uint64_t expected) noexcept
    : budget_(&current_budget()) {
  if (budget_->depth_.fetch_add(1, std::memory_order_relaxed) != 0) return;
  owner_ = budget_;
  owner_->done_.store(0, std::memory_order_relaxed);
  owner_->expected_.store(expected, std::memory_order_relaxed);
  owner_->stage_.store(stage, std::memory_order_relaxed);
}

ProgressStage::~ProgressStage() {
  if (owner_ != nullptr) owner_->stage_.store(nullptr, std::memory_order_relaxed);
  budget_->depth_.fetch_sub(1, std::memory_order_relaxed);
}

void set_time_limit(double seconds) { Budget::process().set_time_limit(seconds); }
void clear_time_limit() { Budget::process().clear_time_limit(); }
double time_limit_seconds() { return Budget::process().time_limit_seconds(); }
void request_stop(int signal) noexcept { Budget::process().request_stop(signal); }
bool stop_requested() noexcept { return Budget::process().stop_requested(); }
int stop_signal() noexcept { return Budget::process().stop_signal(); }
void clear_stop_request() noexcept { Budget::process().clear_stop_request(); }

}  // namespace polycone
