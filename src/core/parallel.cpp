#include "polycone/core/parallel.hpp"

#include <pthread.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "polycone/core/budget.hpp"

namespace polycone {

std::size_t workers(std::size_t items, std::size_t threads) noexcept {
  if (threads == 0) threads = std::thread::hardware_concurrency();
  return std::max<std::size_t>(1, std::min(threads, items));
}

namespace {

// One loop's shared state: the next item, the first error, and the caller's budget.
struct Loop {
  std::size_t items = 0;
  std::size_t helpers = 0;  // pool threads that may take part (workers 1..helpers)
  const std::function<void(std::size_t, std::size_t)>* body = nullptr;
  Budget* budget = nullptr;
  std::atomic<std::size_t> next{0};
  std::mutex error_lock;
  std::exception_ptr error;

  void work(std::size_t worker) {
    try {
      for (std::size_t i = next.fetch_add(1, std::memory_order_relaxed); i < items;
           i = next.fetch_add(1, std::memory_order_relaxed)) {
        (*body)(i, worker);
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(error_lock);
      if (!error) error = std::current_exception();
      next.store(items, std::memory_order_relaxed);  // the others take no further item
    }
  }
  void rethrow() const {
    if (error) std::rethrow_exception(error);
  }
};

// The persistent pool: threads started on first need and kept, so that a loop costs a wake-up,
// not a thread start (the double description runs a few loops per large step, hundreds per
// conversion). One loop at a time holds it (try_acquire); a loop that finds it held (a
// parallel_for in another thread, or nested in a body) starts threads of its own, as every
// loop did before the pool.
//
// A loop is open while the caller works on it; a helper enters it (counted in active_) only
// while it is open, and takes items as the caller does. Once the caller has run out of
// items it closes the loop and waits only for the helpers inside: a helper that has not woken
// up by then (a busy machine) costs the caller nothing. Helpers that find no loop stay awake up to
// 300 us, yielding the core after the first few (a busy machine's other threads run), then
// sleep on the condition variable: a helper asleep between two loops of a conversion would
// arrive late for the second (a wake-up takes tens of microseconds on a virtual machine).
//
// The pool is never destroyed (its threads wait until the process ends: joining them from a
// static destructor would race with other exit-time code), and a child of fork() has none of
// its threads, so there it is never used (pthread_atfork marks it).
class Pool {
 public:
  Pool() {
    pthread_atfork(nullptr, nullptr, [] { forked_child.store(true); });
  }

  bool try_acquire() {
    if (forked_child.load(std::memory_order_relaxed)) return false;
    return !busy_.exchange(true, std::memory_order_acquire);
  }
  void release() { busy_.store(false, std::memory_order_release); }

  // Runs `loop` on the caller (worker 0) and up to `helpers` pool threads (workers
  // 1..helpers). Only the holder of the pool calls it.
  void run(Loop& loop, std::size_t helpers) {
    grow(helpers);  // may throw: no loop has started then
    loop.helpers = helpers;
    if (++last_generation_ == 0) ++last_generation_;  // 0 means "closed"
    const std::uint32_t g = last_generation_;
    loop_.store(&loop, std::memory_order_relaxed);
    open_.store(g, std::memory_order_release);
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      generation_.store(g, std::memory_order_release);
    }
    wake_.notify_all();
    loop.work(0);
    // closed: no helper enters any more. A helper counts itself in active_, then reads
    // open_; the caller stores open_, then reads active_ (all sequentially consistent):
    // either the caller sees the helper, or the helper sees the loop closed.
    open_.store(0, std::memory_order_seq_cst);
    spin_while([&] { return active_.load(std::memory_order_seq_cst) != 0; }, 20);
    if (active_.load(std::memory_order_seq_cst) != 0) {
      std::unique_lock<std::mutex> lock(mutex_);
      done_.wait(lock, [&] { return active_.load(std::memory_order_seq_cst) == 0; });
    }
  }

 private:
  static inline std::atomic<bool> forked_child{false};
  // How long a helper waits awake for the next loop before it sleeps: the double
  // description's loops come tens to hundreds of microseconds apart (its serial work between
  // them), and a helper woken from sleep arrives after a short loop is over.
  static constexpr long kHelperSpinUs = 300;

  // Spins while `waiting()` holds, for at most about `us` microseconds. Past the first few
  // microseconds it yields the core every few spins: on a busy machine the threads that want
  // it run, on a quiet one the yield returns at once and the spinner stays awake.
  template <class F>
  static void spin_while(F&& waiting, long us) {
    const auto start = std::chrono::steady_clock::now();
    const auto until = start + std::chrono::microseconds(us);
    const auto polite = start + std::chrono::microseconds(5);
    for (int spin = 0; waiting(); ++spin) {
#if defined(__x86_64__) || defined(__i386__)
      __builtin_ia32_pause();
#else
      std::this_thread::yield();
#endif
      if (spin % 32 == 31) {
        const auto now = std::chrono::steady_clock::now();
        if (now > until) return;
        if (now > polite) std::this_thread::yield();
      }
    }
  }

  void grow(std::size_t helpers) {
    while (threads_.size() < helpers) {
      const std::size_t index = threads_.size() + 1;  // worker 0 is the caller
      threads_.emplace_back([this, index] { serve(index); });
    }
  }

  void serve(std::size_t index) {
    std::uint32_t seen = 0;
    for (;;) {
      spin_while([&] { return generation_.load(std::memory_order_acquire) == seen; },
                 kHelperSpinUs);
      if (generation_.load(std::memory_order_acquire) == seen) {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [&] { return generation_.load(std::memory_order_acquire) != seen; });
      }
      seen = generation_.load(std::memory_order_acquire);
      active_.fetch_add(1, std::memory_order_seq_cst);
      if (open_.load(std::memory_order_seq_cst) == seen) {  // the loop is still open
        Loop& loop = *loop_.load(std::memory_order_relaxed);
        if (index <= loop.helpers) {
          const BudgetScope scope(*loop.budget);
          loop.work(index);
        }
      }
      if (active_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
        const std::lock_guard<std::mutex> lock(mutex_);  // the caller may be about to wait
        done_.notify_one();
      }
    }
  }

  std::atomic<bool> busy_{false};
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::vector<std::thread> threads_;          // worker i + 1 is threads_[i]
  std::uint32_t last_generation_ = 0;         // the holder's count of loops
  std::atomic<std::uint32_t> generation_{0};  // the last loop started (helpers wait for a new one)
  std::atomic<std::uint32_t> open_{0};        // the open loop's generation, 0: none
  std::atomic<Loop*> loop_{nullptr};          // the open loop
  std::atomic<std::size_t> active_{0};        // helpers inside a loop (or checking whether open)
};

Pool& pool() {
  static Pool* const p = new Pool;  // never destroyed (see Pool)
  return *p;
}

// A loop on threads started for it alone (the pool is held by another loop).
void run_on_own_threads(Loop& loop, std::size_t count) {
  std::vector<std::thread> own;
  own.reserve(count - 1);
  try {
    for (std::size_t w = 1; w < count; ++w) {
      own.emplace_back([&loop, w] {
        const BudgetScope scope(*loop.budget);
        loop.work(w);
      });
    }
  } catch (...) {  // a thread could not start: the others finish, then the error stands
    loop.next.store(loop.items, std::memory_order_relaxed);
    for (std::thread& t : own) t.join();
    throw;
  }
  loop.work(0);
  for (std::thread& t : own) t.join();
}

}  // namespace

void parallel_for(std::size_t items, std::size_t threads,
                  const std::function<void(std::size_t item, std::size_t worker)>& body) {
  if (items == 0) return;
  const std::size_t count = workers(items, threads);
  if (count == 1) {
    for (std::size_t i = 0; i < items; ++i) body(i, 0);
    return;
  }
  Loop loop;
  loop.items = items;
  loop.body = &body;
  loop.budget = &current_budget();
  Pool& p = pool();
  if (p.try_acquire()) {
    struct Release {
      Pool& p;
      ~Release() { p.release(); }
    } release{p};
    p.run(loop, count - 1);
  } else {
    run_on_own_threads(loop, count);
  }
  loop.rethrow();
}

}  // namespace polycone
