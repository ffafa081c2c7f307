// Explicit instantiations of the double description method, one per arithmetic, so the
// template is compiled once.
#include "double_description.hpp"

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

}  // namespace

// Chosen by a branch on cpu_has_popcnt(), as the kernel's other *_popcnt copies are, not
// by target_clones: an ifunc resolver runs while the dynamic loader relocates the program,
// before a sanitizer's runtime is ready, and under ThreadSanitizer it crashed every
// program at start (the tsan preset found it).
long popcount_words(const std::uint64_t* a, std::size_t words) {
  return cpu_has_popcnt() ? count_bits_popcnt(a, words) : count_bits(a, words);
}

template class DoubleDescription<std::int64_t>;
template class DoubleDescription<Int128>;
template class DoubleDescription<mpz_class>;
template class DoubleDescription<double>;

}  // namespace polycone::detail
