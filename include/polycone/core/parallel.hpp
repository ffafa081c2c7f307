#pragma once
// One parallel loop for the library, the CLI and Python: parallel_for.
//
// parallel_for(items, threads, body) calls body(item, worker) once for each item in
// [0, items), on up to `threads` threads (0: one per core; never more than there are items).
// The calling thread is worker 0 and takes part; each worker takes the next item not yet
// taken, so body may keep per-worker state in a vector indexed by `worker` (< workers(...)).
// An answer that must not depend on the thread count is built per item (an item's own
// output slot, joined in item order afterwards), never per worker.
//
// The workers run with the caller's budget (budget.hpp: its deadline, stop request and
// progress). The first exception thrown by a body stops the loop: no worker takes another
// item, the bodies running finish their item (their budget checks do not see it), and the
// exception is rethrown in the caller once every worker has returned.
#include <cstddef>
#include <functional>

namespace polycone {

/// The number of workers parallel_for(items, threads, ...) uses: min(threads or the cores,
/// items), at least 1.
std::size_t workers(std::size_t items, std::size_t threads) noexcept;

/// Calls body(item, worker) for every item in [0, items) on workers(items, threads) threads.
/// @throws the first exception a body threw.
void parallel_for(std::size_t items, std::size_t threads,
                  const std::function<void(std::size_t item, std::size_t worker)>& body);

}  // namespace polycone
