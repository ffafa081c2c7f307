// Explicit instantiations of the double description method, one per arithmetic, so the
// template is compiled once.
#include "double_description.hpp"

namespace polycone::detail {

#ifdef POLYCONE_X86_FAST_PATHS
__attribute__((target_clones("popcnt", "default")))
#endif
long popcount_words(const std::uint64_t* a, std::size_t words) {
  long pop = 0;
  for (std::size_t w = 0; w < words; ++w) pop += __builtin_popcountll(a[w]);
  return pop;
}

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

template class DoubleDescription<std::int64_t>;
template class DoubleDescription<Int128>;
template class DoubleDescription<mpz_class>;
template class DoubleDescription<double>;

}  // namespace polycone::detail
