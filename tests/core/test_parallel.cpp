// parallel_for (parallel.hpp): every item once, results built per item independent of the
// thread count, the caller's budget in every worker, the first exception stopping the rest
// and rethrown in the caller. Labelled "threads": the ThreadSanitizer preset runs it.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <stdexcept>
#include <thread>
#include <vector>

#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/core/parallel.hpp"

namespace polycone {
namespace {

std::vector<std::uint64_t> squares(std::size_t items, std::size_t threads) {
  std::vector<std::uint64_t> out(items, 0);
  parallel_for(items, threads, [&](std::size_t i, std::size_t) { out[i] += i * i + 1; });
  return out;
}

TEST(ParallelFor, EveryItemOnceAndTheSameAnswerForEveryThreadCount) {
  const std::vector<std::uint64_t> one = squares(1000, 1);
  for (std::uint64_t i = 0; i < one.size(); ++i) ASSERT_EQ(one[i], i * i + 1);
  for (const std::size_t t : {2u, 3u, 8u, 0u}) EXPECT_EQ(squares(1000, t), one) << t;
  EXPECT_TRUE(squares(0, 4).empty());
}

TEST(ParallelFor, WorkersAreFewerThanItemsAndIndexedBelowTheirCount) {
  EXPECT_EQ(workers(3, 8), 3u);
  EXPECT_EQ(workers(100, 4), 4u);
  EXPECT_EQ(workers(0, 4), 1u);
  EXPECT_GE(workers(100, 0), 1u);
  const std::size_t n = workers(50, 4);
  std::vector<std::atomic<int>> per_worker(n);
  parallel_for(50, 4, [&](std::size_t, std::size_t w) {
    ASSERT_LT(w, n);
    ++per_worker[w];
  });
  int total = 0;
  for (auto& c : per_worker) total += c;
  EXPECT_EQ(total, 50);
}

TEST(ParallelFor, TheCallingThreadIsWorkerZero) {
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<bool> zero_elsewhere{false};
  parallel_for(64, 4, [&](std::size_t, std::size_t w) {
    if (w == 0 && std::this_thread::get_id() != caller) zero_elsewhere = true;
  });
  EXPECT_FALSE(zero_elsewhere);
}

TEST(ParallelFor, WorkersRunWithTheCallersBudget) {
  Budget b;
  const BudgetScope scope(b);
  std::atomic<int> other{0};
  parallel_for(64, 4, [&](std::size_t, std::size_t) {
    if (&current_budget() != &b) ++other;
  });
  EXPECT_EQ(other, 0);
  // a stop request of the caller's budget stops the workers' checks
  b.request_stop();
  EXPECT_THROW(parallel_for(64, 4, [](std::size_t, std::size_t) { check_time_limit("x"); }),
               Interrupted);
}

TEST(ParallelFor, TheFirstExceptionStopsTheOthersAndIsRethrown) {
  std::atomic<std::size_t> ran{0};
  // Many items: the worker that throws at item 10 may be preempted before its catch stops
  // the loop (4 workers on 2 busy processors), and meanwhile the others take items. With
  // 100,000 they once took them all (a fresh clone's test run, 2026-12-25); 2^24 of them
  // take a second or more, past any preemption, and stopping leaves most of them untaken.
  const std::size_t items = std::size_t(1) << 24;
  try {
    parallel_for(items, 4, [&](std::size_t i, std::size_t) {
      ++ran;
      if (i == 10) throw LimitError("item 10");
    });
    FAIL() << "no exception";
  } catch (const LimitError& e) {
    EXPECT_STREQ(e.what(), "item 10");
  }
  EXPECT_LT(ran.load(), items);
  // one thread: the same
  ran = 0;
  EXPECT_THROW(parallel_for(items, 1,
                            [&](std::size_t i, std::size_t) {
                              ++ran;
                              if (i == 10) throw std::runtime_error("x");
                            }),
               std::runtime_error);
  EXPECT_EQ(ran.load(), 11u);
}

// The persistent pool (parallel.cpp): loops follow each other on the same threads.
TEST(ParallelFor, ManyShortLoopsInARowEachWhole) {
  // the double description runs loops of a few items, hundreds per conversion
  std::vector<std::uint64_t> out(8);
  for (int round = 0; round < 3000; ++round) {
    const std::size_t items = 1 + static_cast<std::size_t>(round) % 8;
    std::fill(out.begin(), out.end(), 0);
    parallel_for(items, 2 + static_cast<std::size_t>(round) % 3, [&](std::size_t i, std::size_t) {
      out[i] += i + static_cast<std::size_t>(round);
    });
    for (std::size_t i = 0; i < 8; ++i)
      ASSERT_EQ(out[i], i < items ? i + static_cast<std::size_t>(round) : 0u) << round;
  }
}

TEST(ParallelFor, NestedAndConcurrentLoopsGiveTheSerialAnswer) {
  // a loop in a body, and loops from two threads at once: one holds the pool, the others
  // start threads of their own
  const auto nested = [] {
    std::vector<std::uint64_t> sums(6, 0);
    parallel_for(6, 3, [&](std::size_t i, std::size_t) {
      std::vector<std::uint64_t> inner(50, 0);
      parallel_for(50, 2, [&](std::size_t j, std::size_t) { inner[j] = (i + 1) * j; });
      for (auto x : inner) sums[i] += x;
    });
    return sums;
  };
  std::vector<std::uint64_t> expected(6);
  for (std::size_t i = 0; i < 6; ++i) expected[i] = (i + 1) * 50 * 49 / 2;
  std::vector<std::uint64_t> a, b;
  std::thread other([&] { a = nested(); });
  b = nested();
  other.join();
  EXPECT_EQ(a, expected);
  EXPECT_EQ(b, expected);
}

TEST(ParallelFor, ALoopAfterAnExceptionRunsWhole) {
  EXPECT_THROW(parallel_for(100, 2,
                            [](std::size_t i, std::size_t) {
                              if (i == 3) throw std::runtime_error("x");
                            }),
               std::runtime_error);
  // then more workers than before, then fewer: every item once, workers below their count
  for (const std::size_t t : {5u, 2u}) {
    std::vector<std::atomic<int>> seen(200);
    std::atomic<bool> bad_worker{false};
    parallel_for(200, t, [&](std::size_t i, std::size_t w) {
      ++seen[i];
      if (w >= workers(200, t)) bad_worker = true;
    });
    for (auto& s : seen) EXPECT_EQ(s.load(), 1);
    EXPECT_FALSE(bad_worker);
  }
}

}  // namespace
}  // namespace polycone
