#pragma once
// A bit-for-bit copy of CPython's `random.Random` (MT19937 seeded by init_by_array), for
// the few calls /work/shared/bench/gen.py makes. With it the random cones and contact
// wrench cones here are the very instances of the shared yardstick, so output counts can
// be checked against its reference run and timings read side by side.
#include <array>
#include <cstdint>
#include <optional>

namespace polycone::bench {

class PyRandom {
 public:
  /// random.Random(seed) for 0 <= seed < 2^32 (CPython keys init_by_array with |seed|).
  explicit PyRandom(std::uint32_t seed);

  /// random.random(): 53 random bits in [0, 1).
  double random();
  /// random.uniform(a, b) = a + (b - a) * random().
  double uniform(double a, double b);
  /// random.randint(a, b), inclusive, by rejection on bit_length(b - a + 1) bits.
  long randint(long a, long b);
  /// random.gauss(mu, sigma): Box-Muller pairs, the second kept for the next call.
  double gauss(double mu, double sigma);

 private:
  std::uint32_t next_u32();
  std::uint32_t getrandbits(int k);  // 1 <= k <= 32

  static constexpr int kN = 624;
  std::array<std::uint32_t, kN> mt_{};
  int index_ = kN;
  std::optional<double> gauss_next_;
};

}  // namespace polycone::bench
