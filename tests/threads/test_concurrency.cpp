// The thread-safety promises (README "Threads"), each checked by running the same work in
// several threads at once and comparing every answer with the serial one. Under the tsan
// preset ThreadSanitizer also checks that no two threads race on memory.
//   - different inputs, converted or analysed in different threads at once;
//   - one const Scene analysed by several threads at once;
//   - one Cone shared read-only once both forms are filled (Cone::span(), Cone::face());
//   - a conversion that splits its own work (ConversionOptions::threads) run from several
//     threads at once;
//   - the process-wide time limit read by every thread while one thread sets and clears it.
#include <gtest/gtest.h>

#include <atomic>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "polycone/analysis/analyze.hpp"
#include "polycone/cone/cone.hpp"
#include "polycone/cone/conversion.hpp"
#include "polycone/cone/decisions.hpp"
#include "polycone/cone/operations.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/io/analysis_report.hpp"
#include "polycone/io/scene_json.hpp"
#include "support/families.hpp"
#include "support/random_cones.hpp"

namespace polycone {
namespace {

constexpr int kThreads = 4;

// Runs work(t) for t = 0..kThreads-1, each in its own thread, all started together.
void in_threads(const std::function<void(int)>& work) {
  std::atomic<int> ready{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      ready.fetch_add(1);
      while (ready.load() < kThreads) std::this_thread::yield();
      work(t);
    });
  }
  for (auto& th : threads) th.join();
}

std::vector<FaceForm> random_cones(std::size_t count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<FaceForm> cones;
  for (std::size_t i = 0; i < count; ++i) {
    testing::RandomConeSpec spec;
    spec.dim = 3 + i % 4;
    spec.rows = spec.dim + 3 + i % 5;
    spec.degenerate = i % 3 == 0;
    spec.in_subspace = i % 5 == 0;
    cones.push_back(testing::random_face_form(rng, spec));
  }
  return cones;
}

std::string report_of(const Scene& scene) {
  std::ostringstream out;
  io::write_analysis_json(out, scene, analyze(scene));
  return out.str();
}

TEST(Threads, DifferentConversionsAtOnceGiveTheSerialAnswers) {
  const std::vector<FaceForm> cones = random_cones(40, 11);
  std::vector<SpanForm> serial;
  for (const auto& f : cones) serial.push_back(to_span_form(f));
  std::vector<int> wrong(kThreads, 0);
  in_threads([&](int t) {
    for (std::size_t i = t; i < cones.size(); i += kThreads) {
      ConversionOptions options;
      options.method = i % 2 ? ConversionMethod::reverse_search : ConversionMethod::automatic;
      const SpanForm s = to_span_form(cones[i], options);
      if (s.rays != serial[i].rays || s.lines != serial[i].lines) ++wrong[t];
    }
  });
  for (int t = 0; t < kThreads; ++t) EXPECT_EQ(wrong[t], 0) << "thread " << t;
}

TEST(Threads, OneSceneAnalysedByEveryThreadAtOnce) {
  for (const char* name : {"fig5.json", "cube_7_contacts.json", "antipodal_friction.json"}) {
    const Scene scene =
        io::load_scene_file(std::string(POLYCONE_SOURCE_DIR) + "/examples/scenes/" + name);
    const std::string serial = report_of(scene);
    ASSERT_FALSE(serial.empty());
    std::vector<std::string> got(kThreads);
    in_threads([&](int t) { got[t] = report_of(scene); });
    for (int t = 0; t < kThreads; ++t) EXPECT_EQ(got[t], serial) << name << ", thread " << t;
  }
}

TEST(Threads, AFilledConeIsSharedReadOnly) {
  const std::vector<FaceForm> cones = random_cones(12, 5);
  for (const FaceForm& f : cones) {
    const Cone shared = Cone::from_face(f);
    shared.span();  // both forms filled: from here on every const member only reads
    shared.face();
    const Cone other = Cone::from_face(random_cones(1, f.inequalities.size())[0]);
    if (other.ambient_dim() != shared.ambient_dim()) continue;
    const bool sub = is_subset(shared, other).subset;
    const bool sup = is_subset(other, shared).subset;
    const bool nonzero = is_nonzero(shared).nonzero;
    const SpanForm polar_span = shared.polar().span();
    std::vector<int> wrong(kThreads, 0);
    in_threads([&](int t) {
      for (int k = 0; k < 5; ++k) {
        wrong[t] += is_subset(shared, other).subset != sub;
        wrong[t] += is_subset(other, shared).subset != sup;
        wrong[t] += is_nonzero(shared).nonzero != nonzero;
        const SpanForm p = shared.polar().span();
        wrong[t] += p.rays != polar_span.rays || p.lines != polar_span.lines;
        for (const Vector& r : shared.span().rays) wrong[t] += !contains(shared, r).contains;
      }
    });
    for (int t = 0; t < kThreads; ++t) EXPECT_EQ(wrong[t], 0) << "thread " << t;
  }
}

TEST(Threads, SplitConversionsRunFromSeveralThreads) {
  // the cyclic polytope C(12, 5): its facets to vertices splits its adjacency tests
  const SpanForm cyclic = families::homogenized_span(families::cyclic_v(12, 5));
  const FaceForm facets = to_face_form(cyclic);
  const SpanForm serial = to_span_form(facets);
  ASSERT_EQ(serial.rays.size(), 12u);
  std::vector<int> wrong(kThreads, 0);
  in_threads([&](int t) {
    ConversionOptions options;
    options.threads = 2;
    options.method = ConversionMethod::double_description;
    const SpanForm s = to_span_form(facets, options);
    wrong[t] = s.rays != serial.rays || s.lines != serial.lines;
  });
  for (int t = 0; t < kThreads; ++t) EXPECT_EQ(wrong[t], 0) << "thread " << t;
}

TEST(Threads, TheTimeLimitIsReadWhileItChanges) {
  const std::vector<FaceForm> cones = random_cones(16, 3);
  std::vector<SpanForm> serial;
  for (const auto& f : cones) serial.push_back(to_span_form(f));
  std::atomic<bool> done{false};
  std::thread setter([&] {
    while (!done.load()) {
      set_time_limit(1000);
      clear_time_limit();
    }
  });
  std::vector<int> wrong(kThreads, 0);
  in_threads([&](int t) {
    for (std::size_t i = 0; i < cones.size(); ++i) {
      try {
        const SpanForm s = to_span_form(cones[i]);
        wrong[t] += s.rays != serial[i].rays || s.lines != serial[i].lines;
      } catch (const LimitError&) {
        ++wrong[t];  // a limit of 1000 s is never reached here
      }
    }
  });
  done = true;
  setter.join();
  clear_time_limit();
  for (int t = 0; t < kThreads; ++t) EXPECT_EQ(wrong[t], 0) << "thread " << t;
}

}  // namespace
}  // namespace polycone
