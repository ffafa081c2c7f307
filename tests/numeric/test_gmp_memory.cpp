// The GMP block cache (gmp_memory.hpp), installed by this binary's own main() before any
// GMP number exists, as the command-line tool does: numbers of every size keep their
// values through the cache's paths (a class's block reused, moved to a larger or a
// smaller class, handed to GMP's previous functions), blocks freed on one thread are
// reused there, the lists stay bounded, and conversions give their closed-form answers.
#include <gtest/gtest.h>

#include <cstdlib>
#include <thread>
#include <vector>

#include "polycone/cone/conversion.hpp"
#include "polycone/cone/forms.hpp"
#include "polycone/numeric/gmp_memory.hpp"
#include "polycone/numeric/integer.hpp"

namespace polycone {
namespace {

bool installed_at_start = false;

// The sanitizer builds (and POLYCONE_GMP_CACHE=0) keep GMP's own functions: there the
// tests below still check the values, and skip what only the cache can show.
bool cache_expected() {
#if defined(__SANITIZE_ADDRESS__)
  return false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  return false;
#endif
#endif
  const char* setting = std::getenv("POLYCONE_GMP_CACHE");
  return setting == nullptr || std::string(setting) != "0";
}

Integer power(unsigned long base, unsigned long k) {
  Integer p;
  mpz_ui_pow_ui(p.get_mpz_t(), base, k);
  return p;
}

TEST(GmpBlockCache, InstalledOnceBeforeAnyNumber) {
  EXPECT_EQ(installed_at_start, cache_expected());
  EXPECT_EQ(gmp_block_cache_installed(), cache_expected());
  EXPECT_FALSE(use_gmp_block_cache());  // a second call changes nothing
}

// 3^k grows one limb at a time through every cached class and past them (realloc from a
// small block to a large one), then shrinks back by exact division (GMP keeps the block:
// the value must survive); each step against GMP's power, formed afresh.
TEST(GmpBlockCache, NumbersGrowingAndShrinkingKeepTheirValues) {
  Integer x = 1;
  for (unsigned long k = 1; k <= 400; ++k) {
    x *= 3;
    ASSERT_EQ(x, power(3, k)) << "3^" << k;
  }
  EXPECT_EQ(x.get_str().size(), 191u);  // 3^400 has 191 decimal digits
  for (unsigned long k = 400; k-- > 0;) {
    x /= 3;
    ASSERT_EQ(x, power(3, k)) << "3^" << k;
  }
  EXPECT_EQ(x, 1);
  // a number copied into a smaller block (assignment shrinks nothing, a fresh copy does)
  const Integer big = power(7, 200);
  Integer copy = big;
  copy = 5;
  EXPECT_EQ(copy, 5);
  Integer again(big);
  again += 1;
  EXPECT_EQ(again - 1, big);
  Rational q(power(2, 90), power(3, 40));
  q.canonicalize();
  EXPECT_EQ(q * Rational(power(3, 40)), Rational(power(2, 90)));
}

TEST(GmpBlockCache, FreedBlocksAreHandedOutAgain) {
  if (!cache_expected()) GTEST_SKIP() << "GMP's own memory functions in this build";
  {
    std::vector<Integer> warm(1000);
    for (std::size_t i = 0; i < warm.size(); ++i) warm[i] = static_cast<long>(i) + 1;
  }
  const GmpBlockCacheCounts before = gmp_block_cache_counts();
  EXPECT_GE(before.cached, 1000u);
  std::vector<Integer> v(1000);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<long>(i) * 7 + 1;
  const GmpBlockCacheCounts after = gmp_block_cache_counts();
  EXPECT_GE(after.reused - before.reused, 1000u);
  EXPECT_EQ(after.fresh, before.fresh);  // no block from malloc: the lists had them
  for (std::size_t i = 0; i < v.size(); ++i) ASSERT_EQ(v[i], static_cast<long>(i) * 7 + 1);
}

TEST(GmpBlockCache, ListsStayBounded) {
  if (!cache_expected()) GTEST_SKIP() << "GMP's own memory functions in this build";
  {
    std::vector<Integer> many(3 * gmp_cached_blocks_per_class(1));  // one limb each
    for (std::size_t i = 0; i < many.size(); ++i) many[i] = static_cast<long>(i) + 1;
  }
  const GmpBlockCacheCounts counts = gmp_block_cache_counts();
  std::size_t bound = 0;  // every list full
  for (std::size_t limbs = 1; limbs * 8 <= kGmpCachedBytes; ++limbs)
    bound += gmp_cached_blocks_per_class(limbs);
  EXPECT_GE(counts.cached, gmp_cached_blocks_per_class(1));  // the one-limb list full
  EXPECT_LE(counts.cached, bound);                           // and no list past its bound
}

// Numbers made on two threads and freed on the other one: each block joins the freeing
// thread's lists; every value is checked on both sides.
TEST(GmpBlockCache, NumbersMadeOnOneThreadFreedOnAnother) {
  constexpr std::size_t kCount = 20000;
  const auto make = [](std::size_t seed) {
    std::vector<Integer> v(kCount);
    for (std::size_t i = 0; i < kCount; ++i)
      v[i] = power(3, (i + seed) % 40) * static_cast<long>(i + 1);  // 1 to 2 limbs
    return v;
  };
  const auto check = [](const std::vector<Integer>& v, std::size_t seed) {
    for (std::size_t i = 0; i < kCount; ++i)
      if (v[i] != power(3, (i + seed) % 40) * static_cast<long>(i + 1)) return false;
    return true;
  };
  for (int round = 0; round < 3; ++round) {
    std::vector<Integer> from_a, from_b;
    bool a_saw_b = false, b_saw_a = false;
    std::thread a([&] { from_a = make(1); });
    std::thread b([&] { from_b = make(2); });
    a.join();
    b.join();
    std::thread c([&] {
      b_saw_a = check(from_a, 1);
      from_a.clear();  // a's blocks freed on c
    });
    a_saw_b = check(from_b, 2);
    from_b.clear();  // b's blocks freed here
    c.join();
    EXPECT_TRUE(a_saw_b);
    EXPECT_TRUE(b_saw_a);
  }
}

// The 8-cube {x : -x_0 <= x_i <= x_0} has the 256 rays (1, +-1, ..., +-1); its polar, the
// cross-polytope's cone spanned by (1, +-e_i), has those 256 facets.
TEST(GmpBlockCache, ConversionsGiveTheClosedFormAnswers) {
  constexpr std::size_t d = 8;
  FaceForm cube{d + 1, {}, {}};
  SpanForm cross{d + 1, {}, {}};
  for (std::size_t i = 1; i <= d; ++i) {
    for (const long s : {1L, -1L}) {
      Vector row(d + 1, 0);
      row[0] = -1;
      row[i] = s;
      cube.inequalities.push_back(row);
      Vector ray(d + 1, 0);
      ray[0] = 1;
      ray[i] = s;
      cross.rays.push_back(ray);
    }
  }
  for (int round = 0; round < 3; ++round) {
    const SpanForm s = to_span_form(cube);
    ASSERT_EQ(s.rays.size(), 256u);
    EXPECT_TRUE(s.lines.empty());
    for (const Vector& r : s.rays) {
      ASSERT_EQ(r[0], 1);
      for (std::size_t i = 1; i <= d; ++i) ASSERT_EQ(abs(r[i]), 1);
    }
    const FaceForm f = to_face_form(cross);
    ASSERT_EQ(f.inequalities.size(), 256u);
    for (const Vector& a : f.inequalities) {
      ASSERT_EQ(a[0], -1);
      for (std::size_t i = 1; i <= d; ++i) ASSERT_EQ(abs(a[i]), 1);
    }
  }
  if (cache_expected()) {
    EXPECT_GT(gmp_block_cache_counts().reused, std::size_t{512} * d);
  }
}

}  // namespace
}  // namespace polycone

int main(int argc, char** argv) {
  polycone::installed_at_start = polycone::use_gmp_block_cache();  // before any number
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
