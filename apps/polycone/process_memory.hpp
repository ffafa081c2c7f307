#pragma once
// The command's memory policy, set once at the start of main(), before any GMP number or
// thread exists (process_memory.cpp).

namespace polycone::cli {

/// GMP's small blocks through the per-thread cache (polycone/numeric/gmp_memory.hpp;
/// POLYCONE_GMP_CACHE=0 leaves GMP's own functions), and glibc's malloc told to keep the
/// memory it frees: blocks below 32 MB from the heap, whose free top is returned to the
/// system only past 256 MB (unless GLIBC_TUNABLES sets malloc's own). Answers never
/// depend on it.
void set_up_process_memory();

}  // namespace polycone::cli
