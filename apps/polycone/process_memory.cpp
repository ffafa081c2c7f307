#include "process_memory.hpp"

#include <cstdlib>
#include <cstring>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "polycone/numeric/gmp_memory.hpp"

namespace polycone::cli {

namespace {

// A conversion's arrays grow and shrink from step to step, and its answer is freed at the
// end: with glibc's defaults, every block of 128 kB or more past the first few is mapped
// afresh, and a free top of the heap past 128 kB goes back to the system, so the next step
// (or the next repetition of --benchmark) takes the same pages again, one fault each. On
// this project's virtual machines a fault costs microseconds: lrslib's kq20_11.ine 2.9 ->
// 1.4 ms, cyclic25_13.ext 76 -> 30 ms (bench/RESULTS.md section 28). The memory kept is
// reused by the next allocation, so the peak does not grow; the process gives it back when
// it ends.
void keep_freed_memory() {
#if defined(__GLIBC__)
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (tunables != nullptr && std::strstr(tunables, "glibc.malloc.") != nullptr) return;
  constexpr int kMapAbove = 32 << 20;  // glibc's largest mmap threshold
  constexpr int kTrimAbove = 256 << 20;
  mallopt(M_MMAP_THRESHOLD, kMapAbove);
  mallopt(M_TRIM_THRESHOLD, kTrimAbove);
#endif
}

}  // namespace

void set_up_process_memory() {
  use_gmp_block_cache();
  keep_freed_memory();
}

}  // namespace polycone::cli
