// bench_friction: spatial force closure with the true Coulomb cones against the inscribed
// pyramid model, and against cddlib deciding the same pyramid question, on seeded random
// grasps of spheres and boxes by 3 and 4 frictional fingers (points rounded to 3 decimals,
// mu from 0.1 to 0.8), in one run. It reports how often the Coulomb model must refine (the
// 8-edge inscribed and circumscribed tests disagree), how often the 8-edge pyramid model's
// verdict is wrong for the true cones, and the cost per decision. Records; never fails on
// time.
//
//   bench_friction [--grasps N] [--seed S] [--spheres3]   (--spheres3: 3 fingers on spheres only)
//
// cddlib's column: dd_DDMatrix2Poly (GMP) on face{W} of the 8-edge inscribed pyramids'
// wrenches W, the conversion that tells whether W positively spans R^6 (what a pyramid tool
// does); polycone's columns answer the same grasp with certificates.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <random>
#include <string>

#include "cdd_runner.hpp"
#include "polycone/analysis/forces.hpp"
#include "support/random_grasps.hpp"

namespace polycone::bench {
namespace {

template <class F>
double seconds_per_call(F f) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  f();
  const double first = std::chrono::duration<double>(Clock::now() - t0).count();
  const int reps = first > 0.05 ? 1 : static_cast<int>(0.05 / std::max(first, 1e-7)) + 1;
  const auto t1 = Clock::now();
  for (int i = 0; i < reps; ++i) f();
  return std::chrono::duration<double>(Clock::now() - t1).count() / reps;
}

}  // namespace
}  // namespace polycone::bench

int main(int argc, char** argv) {
  using namespace polycone;
  using namespace polycone::bench;
  int grasps = 200;
  unsigned long seed = 2026;
  bool spheres3 = false;
  for (int i = 1; i < argc; i += 2) {
    if (std::strcmp(argv[i], "--spheres3") == 0) {
      spheres3 = true;
      --i;
    } else if (i + 1 >= argc) {
      std::fprintf(stderr, "usage: bench_friction [--grasps N] [--seed S] [--spheres3]\n");
      return 2;
    } else if (std::strcmp(argv[i], "--grasps") == 0)
      grasps = std::atoi(argv[i + 1]);
    else if (std::strcmp(argv[i], "--seed") == 0)
      seed = std::strtoul(argv[i + 1], nullptr, 10);
    else {
      std::fprintf(stderr, "usage: bench_friction [--grasps N] [--seed S] [--spheres3]\n");
      return 2;
    }
  }
  std::mt19937_64 rng(seed);
  TimingConfig cdd_config = TimingConfig::from_environment();
  cdd_config.target_seconds = 0.05;
  int yes = 0, no = 0, undetermined = 0, refined = 0, pyramid_wrong = 0;
  double t_coulomb = 0, t_pyramid = 0, t_cdd = 0, t_coulomb_refined = 0;
  std::map<std::string, int> decided_by;
  AnalysisOptions pyramid;
  pyramid.friction_model = AnalysisOptions::FrictionModel::pyramid;
  for (int t = 0; t < grasps; ++t) {
    const Scene s =
        spheres3 ? testing::random_grasp(rng, false, 3)
                 : testing::random_grasp(rng, t % 2 == 1, 3 + static_cast<std::size_t>(t % 4 >= 2));
    const ForceClosure fc = force_closure(s);
    const ForceClosure fp = force_closure(s, pyramid);
    if (!fc.determined)
      ++undetermined;
    else
      (fc.closed ? yes : no)++;
    decided_by[fc.decided_by]++;
    if (fc.rounds > 1) ++refined;
    if (fc.determined && fp.closed != fc.closed) ++pyramid_wrong;
    const double tc = seconds_per_call([&] { (void)force_closure(s); });
    t_coulomb += tc;
    if (fc.rounds > 1) t_coulomb_refined += tc;
    t_pyramid += seconds_per_call([&] { (void)force_closure(s, pyramid); });
    Instance in;
    in.direction = Direction::h_to_v;
    in.face = FaceForm{6, contact_wrenches(s), {}};
    const ToolResult cdd = run_cdd_gmp(in, cdd_config);
    t_cdd += cdd.timing.median_seconds;
  }
  const double n = grasps;
  std::printf("grasps %d (seed %lu): yes %d, no %d, undetermined %d\n", grasps, seed, yes, no,
              undetermined);
  std::printf("refined (the 8-edge tests disagree): %d (%.1f%%)\n", refined, 100.0 * refined / n);
  std::printf("8-edge pyramid model wrong for the true cones: %d (%.1f%%)\n", pyramid_wrong,
              100.0 * pyramid_wrong / n);
  for (const auto& [k, v] : decided_by) std::printf("  decided by %s: %d\n", k.c_str(), v);
  std::printf(
      "per decision: coulomb %.1f us, pyramid %.1f us, cddlib GMP (8-edge pyramid, no certificate) "
      "%.1f us\n",
      1e6 * t_coulomb / n, 1e6 * t_pyramid / n, 1e6 * t_cdd / n);
  std::printf("ratios: cdd_gmp / coulomb %.2f, cdd_gmp / pyramid %.2f\n", t_cdd / t_coulomb,
              t_cdd / t_pyramid);
  if (refined)
    std::printf("coulomb on the refined grasps only: %.1f us each\n",
                1e6 * t_coulomb_refined / refined);
  return 0;
}
