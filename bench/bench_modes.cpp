// bench_modes: contact modes per second against the number of contacts (4 to 16, planar and
// spatial), polycone's face lattice (analysis/modes.hpp) against the brute force a cddlib user
// would write: one exact LP (dd_LPSolve, GMP rationals, dual simplex) per subset S of the
// contacts, maximize s subject to d_i . dq = 0 (i in S), d_j . dq + s <= 0 (j not in S),
// s <= 1; S is a mode iff the optimum is > 0. Both count the same modes on the same seeded
// scenes (tests/support/random_contact_scenes.hpp), checked in the run. polycone's sticking/
// sliding modes (--friction) are timed beside them (no cddlib column: 3^k sign vectors per
// subset). Records; never fails on time.
//
//   bench_modes [--scenes N] [--seed S] [--max-brute K]   (no cddlib column past K contacts)
//
// Compiled with GMPRATIONAL (cddlib's mpq_t API); cddlib is linked here only, never into the
// library.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

#include "polycone/analysis/modes.hpp"
#include "polycone/core/errors.hpp"
#include "support/random_contact_scenes.hpp"

extern "C" {
#include <setoper.h>

// after setoper.h, whose set_type it uses
#include <cdd.h>
}

namespace polycone::bench {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The number of subsets of the contacts that are modes, one cddlib LP each.
std::size_t cdd_brute_force_modes(const Scene& scene) {
  const std::size_t m = scene.contacts.size(), d = dof(scene.space);
  Matrix rows;
  for (const Contact& c : scene.contacts)
    rows.push_back(contact_vector(scene.space, c.point, c.normals[0]));
  std::size_t modes = 0;
  for (std::size_t mask = 0; mask < (std::size_t(1) << m); ++mask) {
    // cddlib's H rows [b, -a] mean a . x <= b, over x = (dq, s)
    dd_MatrixPtr h =
        dd_CreateMatrix(static_cast<dd_rowrange>(m + 1), static_cast<dd_colrange>(d + 2));
    for (std::size_t i = 0; i < m; ++i) {
      const bool tight = (mask >> i) & 1;
      for (std::size_t j = 0; j < d; ++j) {
        const Integer minus = -rows[i][j];
        mpq_set_z(h->matrix[i][j + 1], minus.get_mpz_t());
      }
      dd_set_si(h->matrix[i][d + 1], tight ? 0 : -1);
      if (tight) set_addelem(h->linset, static_cast<long>(i) + 1);
    }
    dd_set_si(h->matrix[m][0], 1);  // s <= 1
    dd_set_si(h->matrix[m][d + 1], -1);
    h->representation = dd_Inequality;
    h->objective = dd_LPmax;
    dd_set_si(h->rowvec[d + 1], 1);  // maximize s
    dd_ErrorType err = dd_NoError;
    dd_LPPtr lp = dd_Matrix2LP(h, &err);
    if (err == dd_NoError) dd_LPSolve(lp, dd_DualSimplex, &err);
    if (err != dd_NoError) {
      std::fprintf(stderr, "bench_modes: cddlib error %d\n", static_cast<int>(err));
      std::exit(1);
    }
    if (lp->LPS == dd_Optimal && mpq_sgn(lp->optvalue) > 0) ++modes;
    dd_FreeLPData(lp);
    dd_FreeMatrix(h);
  }
  return modes;
}

}  // namespace
}  // namespace polycone::bench

int main(int argc, char** argv) {
  using namespace polycone;
  using namespace polycone::bench;
  int scenes = 3;
  unsigned long seed = 2026;
  std::size_t max_brute = 16;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--scenes") == 0)
      scenes = std::atoi(argv[i + 1]);
    else if (std::strcmp(argv[i], "--seed") == 0)
      seed = std::strtoul(argv[i + 1], nullptr, 10);
    else if (std::strcmp(argv[i], "--max-brute") == 0)
      max_brute = std::strtoul(argv[i + 1], nullptr, 10);
    else {
      std::fprintf(stderr, "usage: bench_modes [--scenes N] [--seed S] [--max-brute K]\n");
      return 2;
    }
  }
  dd_set_global_constants();
  std::printf(
      "| space | contacts | scenes | modes (mean) | polycone modes/s | cddlib brute-force "
      "modes/s | ratio | sticking/sliding modes (mean) | polycone friction modes/s |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (Space space : {Space::planar, Space::spatial}) {
    for (std::size_t k = 4; k <= 16; k += 2) {
      std::mt19937_64 rng(seed + k + (space == Space::spatial ? 1000 : 0));
      double t_poly = 0, t_cdd = 0, t_friction = 0;
      std::size_t modes = 0, cells = 0, friction_scenes = 0;
      for (int n = 0; n < scenes; ++n) {
        const Scene s = testing::random_contact_scene(rng, space, k);
        auto t0 = Clock::now();
        const ContactModes m = contact_modes(s);
        t_poly += since(t0);
        modes += m.contacting_modes;
        if (k <= max_brute) {
          t0 = Clock::now();
          const std::size_t brute = cdd_brute_force_modes(s);
          t_cdd += since(t0);
          if (brute != m.contacting_modes) {
            std::fprintf(stderr, "bench_modes: polycone %zu modes, cddlib %zu\n",
                         m.contacting_modes, brute);
            return 1;
          }
        }
        ModesOptions f;
        f.friction = true;
        f.max_modes = 200000;
        try {
          t0 = Clock::now();
          const ContactModes fm = contact_modes(s, f);
          t_friction += since(t0);
          cells += fm.modes.size();
          ++friction_scenes;
        } catch (const LimitError&) {
        }
      }
      const double per_poly = static_cast<double>(modes) / t_poly;
      std::printf("| %s | %zu | %d | %.1f | %.0f | ", to_string(space), k, scenes,
                  static_cast<double>(modes) / scenes, per_poly);
      if (k <= max_brute) {
        const double per_cdd = static_cast<double>(modes) / t_cdd;
        std::printf("%.0f | %.1f | ", per_cdd, per_poly / per_cdd);
      } else {
        std::printf("- | - | ");
      }
      if (friction_scenes > 0)
        std::printf("%.1f (%zu scenes) | %.0f |\n", static_cast<double>(cells) / friction_scenes,
                    friction_scenes, static_cast<double>(cells) / t_friction);
      else
        std::printf("past the limit | - |\n");
      std::fflush(stdout);
    }
  }
  return 0;
}
