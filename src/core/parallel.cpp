#include "polycone/core/parallel.hpp"

#include <algorithm>
#include <atomic>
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

void parallel_for(std::size_t items, std::size_t threads,
                  const std::function<void(std::size_t item, std::size_t worker)>& body) {
  if (items == 0) return;
  const std::size_t count = workers(items, threads);
  if (count == 1) {
    for (std::size_t i = 0; i < items; ++i) body(i, 0);
    return;
  }
  Budget& budget = current_budget();
  std::atomic<std::size_t> next{0};
  std::mutex error_lock;
  std::exception_ptr error;
  const auto work = [&](std::size_t worker) {
    try {
      for (std::size_t i = next.fetch_add(1, std::memory_order_relaxed); i < items;
           i = next.fetch_add(1, std::memory_order_relaxed)) {
        body(i, worker);
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(error_lock);
      if (!error) error = std::current_exception();
      next.store(items, std::memory_order_relaxed);  // the others take no further item
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(count - 1);
  try {
    for (std::size_t w = 1; w < count; ++w) {
      pool.emplace_back([&work, &budget, w] {
        const BudgetScope scope(budget);
        work(w);
      });
    }
  } catch (...) {  // a thread could not start: the others finish, then the error stands
    next.store(items, std::memory_order_relaxed);
    for (std::thread& t : pool) t.join();
    throw;
  }
  work(0);
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace polycone
