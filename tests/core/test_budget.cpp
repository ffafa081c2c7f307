// The Budget (budget.hpp): its deadline, its stop request, limits by option key, the
// thread's current budget, and progress, nested stages and a known conversion's counts.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "polycone/cone/conversion.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "support/families.hpp"

namespace polycone {
namespace {

using namespace std::chrono_literals;

TEST(Budget, ANewBudgetPassesItsCheck) {
  Budget b;
  EXPECT_NO_THROW(b.check("x"));
  EXPECT_EQ(b.time_limit_seconds(), 0);
  EXPECT_FALSE(b.stop_requested());
}

TEST(Budget, PastItsDeadlineItsCheckThrowsALimitErrorKeyedTimeLimit) {
  Budget b;
  b.set_time_limit(0.02);
  EXPECT_NO_THROW(b.check("x"));
  std::this_thread::sleep_for(40ms);
  try {
    b.check("the job");
    FAIL() << "no LimitError past the deadline";
  } catch (const LimitError& e) {
    EXPECT_EQ(e.option_keys(), std::vector<std::string>{"time_limit"});
    EXPECT_EQ(std::string(e.what()),
              "the job ran past the time limit of 0.02 s; raise it (time_limit=SECONDS) to go on");
  }
  // the process budget has no deadline: another thread's check passes
  std::thread([] { EXPECT_NO_THROW(check_time_limit("x")); }).join();
  b.clear_time_limit();
  EXPECT_NO_THROW(b.check("x"));
}

TEST(Budget, ABadTimeLimitIsAnInputErrorKeyedTimeLimit) {
  Budget b;
  for (const double bad : {0.0, -1.0, 2e9}) {
    try {
      b.set_time_limit(bad);
      FAIL() << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(e.option_keys(), std::vector<std::string>{"time_limit"});
      EXPECT_EQ(std::string(e.what()),
                "time_limit: expected a positive number of seconds (at most 1e9)");
    }
  }
}

TEST(Budget, AStopRequestThrowsInterruptedUntilCleared) {
  Budget b;
  b.request_stop(15);
  EXPECT_TRUE(b.stop_requested());
  EXPECT_EQ(b.stop_signal(), 15);
  EXPECT_THROW(b.check("x"), Interrupted);
  b.clear_stop_request();
  EXPECT_NO_THROW(b.check("x"));
  b.request_stop();
  EXPECT_EQ(b.stop_signal(), 0);  // a request without a signal
  EXPECT_THROW(b.check("x"), Interrupted);
}

TEST(Budget, AnotherBudgetObeysTheProcessStopRequestAndDeadline) {
  Budget b;
  request_stop();
  EXPECT_THROW(b.check("x"), Interrupted);
  clear_stop_request();
  EXPECT_NO_THROW(b.check("x"));
  set_time_limit(0.01);
  std::this_thread::sleep_for(30ms);
  EXPECT_THROW(b.check("x"), LimitError);
  clear_time_limit();
  EXPECT_NO_THROW(b.check("x"));
}

TEST(Budget, AScopeInstallsTheBudgetForTheThreadAndRestoresThePrevious) {
  Budget a, b;
  EXPECT_EQ(&current_budget(), &Budget::process());
  {
    const BudgetScope sa(a);
    EXPECT_EQ(&current_budget(), &a);
    {
      const BudgetScope sb(b);
      EXPECT_EQ(&current_budget(), &b);
      const BudgetScope none(static_cast<Budget*>(nullptr));  // keeps b
      EXPECT_EQ(&current_budget(), &b);
      b.request_stop();
      EXPECT_THROW(check_time_limit("x"), Interrupted);
      // another thread does not see this thread's budget
      std::thread([] { EXPECT_EQ(&current_budget(), &Budget::process()); }).join();
    }
    EXPECT_EQ(&current_budget(), &a);
    EXPECT_NO_THROW(check_time_limit("x"));
  }
  EXPECT_EQ(&current_budget(), &Budget::process());
}

TEST(Budget, LimitsByOptionKeyOverrideTheFallback) {
  Budget b;
  EXPECT_EQ(b.limit("max_rays", 7), 7u);
  b.set_limit("max_rays", 3);
  b.set_limit("max_modes", 5);
  b.set_limit("max_rays", 4);  // replaces
  EXPECT_EQ(b.limit("max_rays", 7), 4u);
  EXPECT_EQ(b.limit("max_modes", 7), 5u);
  EXPECT_EQ(b.limit("max_cells", 9), 9u);
}

TEST(Budget, OnlyTheOutermostStageReports) {
  Budget b;
  const BudgetScope scope(b);
  EXPECT_EQ(b.progress().stage, nullptr);
  {
    const ProgressStage outer("outer", 10);
    EXPECT_TRUE(outer.reports());
    outer.set_done(3);
    {
      const ProgressStage inner("inner", 100);
      EXPECT_FALSE(inner.reports());
      inner.set_done(50);
      inner.add(2);
      EXPECT_STREQ(b.progress().stage, "outer");
      EXPECT_EQ(b.progress().done, 3u);
      EXPECT_EQ(b.progress().expected, 10u);
    }
    outer.add(2);
    EXPECT_EQ(b.progress().done, 5u);
  }
  EXPECT_EQ(b.progress().stage, nullptr);
  EXPECT_EQ(b.progress().done, 5u);  // the counts stay after the stage
  const ProgressStage next("next");
  EXPECT_TRUE(next.reports());
  EXPECT_STREQ(b.progress().stage, "next");
  EXPECT_EQ(b.progress().done, 0u);
}

// A conversion's progress: its rows done, read by another thread while it runs, never
// decrease, and reach the rows expected when it ends.
TEST(Budget, AConversionsProgressIsMonotoneAndReachesItsRows) {
  const SpanForm span = families::homogenized_span(families::cyclic_v(28, 6));
  ConversionOptions o;
  o.method = ConversionMethod::double_description;
  Budget b;
  std::atomic<bool> done{false};
  FaceForm face;
  std::thread run([&] {
    const BudgetScope scope(b);
    face = to_face_form(span, o);
    done = true;
  });
  std::vector<Progress> seen;
  while (!done) {
    const Progress p = b.progress();
    if (p.stage != nullptr) seen.push_back(p);
    std::this_thread::yield();
  }
  run.join();
  ASSERT_FALSE(face.inequalities.empty());
  const Progress last = b.progress();
  EXPECT_EQ(last.stage, nullptr);
  EXPECT_GT(last.expected, 0u);
  EXPECT_LE(last.expected, span.rays.size() + span.lines.size() + 1);
  EXPECT_EQ(last.done, last.expected);
  ASSERT_FALSE(seen.empty());
  for (std::size_t i = 0; i < seen.size(); ++i) {
    EXPECT_STREQ(seen[i].stage, "conversion");
    EXPECT_LE(seen[i].done, seen[i].expected);
    if (i > 0) {
      EXPECT_LE(seen[i - 1].done, seen[i].done) << i;
    }
  }
}

}  // namespace
}  // namespace polycone
