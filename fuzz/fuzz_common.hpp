#pragma once
// What the fuzz targets share: a check that aborts (so that libFuzzer, and the replay
// driver under CTest, report the input), and the bounds that keep one input's work small.
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "polycone/numeric/integer.hpp"

namespace polycone::fuzz {

/// Aborts with a message when `ok` is false: a wrong answer is a crash to the fuzzer.
inline void check(bool ok, const char* what, const std::string& detail = {}) {
  if (ok) return;
  std::fprintf(stderr, "fuzz check failed: %s\n%s\n", what, detail.c_str());
  std::abort();
}

/// Whether every number of the rows is small enough (bits of numerator and denominator)
/// for an exact conversion to finish in a fuzzer's time per input.
template <class Rows>
bool small_numbers(const Rows& rows, std::size_t max_bits) {
  for (const auto& row : rows) {
    for (const Rational& x : row) {
      if (mpz_sizeinbase(x.get_num_mpz_t(), 2) > max_bits) return false;
      if (mpz_sizeinbase(x.get_den_mpz_t(), 2) > max_bits) return false;
    }
  }
  return true;
}

}  // namespace polycone::fuzz
