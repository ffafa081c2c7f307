// Whether this machine's first two processors can run two threads at full speed each: the
// ceiling of any two-thread speedup. One kernel bound by the execution units' throughput
// (popcounts and adds over 16 KB, in L1) and one bound by latency (a chain of dependent
// multiplies), each run alone and then in two threads at once. Two independent cores give
// both kernels the same time in two threads as in one; two hardware threads of one core
// (SMT siblings) slow the throughput kernel to about half and leave the latency kernel
// alone; a processor time-sliced between the two slows both. Each kernel also runs alone on
// processor 1: a virtual machine's two processors need not be equally fast (on 2026-12-25
// processor 1 ran polycone 1.3-1.6 times slower than processor 0, alone), and two threads
// split evenly then wait for the slower one.
//
//   c++ -O2 -pthread bench/threads/core_probe.cpp -o /tmp/core_probe && /tmp/core_probe
// (bench/threads/measure.sh runs it before and after the two-thread table)
#include <pthread.h>
#include <sched.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <thread>
#include <vector>

namespace {

std::uint64_t throughput_kernel(std::uint64_t seed) {
  std::vector<std::uint64_t> a(2048);
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = (i + seed) * 0x9E3779B97F4A7C15ULL;
  std::uint64_t s = 0;
  for (int r = 0; r < 60000; ++r)
    for (std::size_t i = 0; i + 3 < a.size(); i += 4)
      s += static_cast<std::uint64_t>(
          __builtin_popcountll(a[i] & a[(i + r) & 2047]) + __builtin_popcountll(a[i + 1] ^ s) +
          __builtin_popcountll(a[i + 2] | r) + __builtin_popcountll(a[i + 3]));
  return s;
}

std::uint64_t latency_kernel(std::uint64_t seed) {
  std::uint64_t x = seed | 1;
  for (long i = 0; i < 300000000L; ++i) x = x * 6364136223846793005ULL + 1442695040888963407ULL;
  return x;
}

void pin(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  pthread_setaffinity_np(pthread_self(), sizeof set, &set);
}

// seconds for `threads` copies of the kernel at once (threads on processors first, first + 1)
template <class K>
double run(K kernel, int threads, int first = 0) {
  std::vector<std::thread> pool;
  std::vector<std::uint64_t> out(threads);
  const auto t0 = std::chrono::steady_clock::now();
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      pin(first + t);
      out[t] = kernel(static_cast<std::uint64_t>(t) + 1);
    });
  for (auto& th : pool) th.join();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (out[0] == 42) std::puts("");  // keep the work
  return s;
}

}  // namespace

int main() {
  if (std::thread::hardware_concurrency() < 2) {
    std::puts("one processor: no two-thread speedup is possible");
    return 0;
  }
  double best1t = 1e9, best2t = 1e9, best1l = 1e9, best2l = 1e9, other1t = 1e9, other1l = 1e9;
  for (int round = 0; round < 3; ++round) {
    best1t = std::min(best1t, run(throughput_kernel, 1));
    other1t = std::min(other1t, run(throughput_kernel, 1, 1));
    best2t = std::min(best2t, run(throughput_kernel, 2));
    best1l = std::min(best1l, run(latency_kernel, 1));
    other1l = std::min(other1l, run(latency_kernel, 1, 1));
    best2l = std::min(best2l, run(latency_kernel, 2));
  }
  const double tp = 2 * best1t / best2t, lat = 2 * best1l / best2l;
  std::printf("processor 1 alone: %.2f (throughput), %.2f (latency) of processor 0's speed\n",
              best1t / other1t, best1l / other1l);
  std::printf("throughput kernel: one thread %.3f s, two at once %.3f s: speedup %.2f\n", best1t,
              best2t, tp);
  std::printf("latency kernel:    one thread %.3f s, two at once %.3f s: speedup %.2f\n", best1l,
              best2l, lat);
  const char* verdict = best1t / other1t < 0.85 || best1l / other1l < 0.85
                            ? "processor 1 slower than processor 0 alone: an even split of two "
                              "threads waits for it"
                        : tp >= 1.8  ? "independent cores: two threads can approach 2"
                        : lat >= 1.8 ? "two hardware threads of one core (SMT siblings): "
                                       "integer work like the double description's gains little"
                                     : "processors shared with other work: no speedup to expect";
  std::printf("verdict: %s\n", verdict);
  return 0;
}
