// bench_fixture: planar modular fixture synthesis time against the part's edge count (issue
// 15). Records, never fails.
//
// `synthesize_fixtures` (three round locators on a square lattice and one sliding clamp,
// after Brost and Goldberg; every pose decided exactly) on star-shaped polygons of 4 to 60
// edges, all of about the same size: vertices at 2.4 to 3.0 lattice pitches from the origin,
// coordinates multiples of 1/8, drawn from a fixed-seed std::mt19937 (its raw output, which
// the standard fixes). Pitch 1, locator radius 0, and radius 1/4 for the smaller parts.
// Then the same questions through cddlib in the same run: the form closure of each design's
// 4 contacts (`fixture_scene`, the first 2000 designs of each part in the result's order,
// best quality first), decided by polycone's `is_form_closed(scene)` (and, to split its
// cost, on the scene's contact rows) and by cddlib's textbook NONZERO LP on face{rows}
// (closed iff the LP finds no nonzero element), in GMP and in double precision (dual
// simplex; the float rows scaled to max-abs 1), with the verdicts compared.
//
//   build/bench/bench_fixture [--quick]
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "cdd_questions.hpp"
#include "polycone/analysis/form_closure_test.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/geometry/polygon.hpp"
#include "polycone/synthesis/fixture.hpp"
#include "timing.hpp"

namespace {

using namespace polycone;
using namespace polycone::synthesis;
using geometry::Point;

// A uniform double in [0, 1) from the generator's raw 32-bit output.
double uniform(std::mt19937& g) { return static_cast<double>(g()) / 4294967296.0; }

// x / 8 in lowest terms.
Rational eighths(double x) {
  Rational q(static_cast<long>(std::lround(8 * x)), 8);
  q.canonicalize();
  return q;
}

// A star-shaped polygon of n edges around the origin: vertex k at angle 2 pi (k + u) / n,
// u in [0.2, 0.8), and a radius drawn in [2.4, 3.0], rounded to eighths; a vertex whose
// rounded radius leaves [2.4, 3.0] is drawn again, and a polygon that make_polygon refuses
// or shortens (a straight vertex dropped) is drawn again from the same generator.
geometry::Polygon star(std::size_t n, std::mt19937& g) {
  const Rational lo = Rational(12, 5) * Rational(12, 5), hi = 9;
  const std::string name = "star " + std::to_string(n);
  for (;;) {
    std::vector<Point> v;
    for (std::size_t k = 0; k < n; ++k)
      for (;;) {
        const double a =
            2 * M_PI * (static_cast<double>(k) + 0.2 + 0.6 * uniform(g)) / static_cast<double>(n);
        const double r = 2.4 + 0.6 * uniform(g);
        const Point p{eighths(r * std::cos(a)), eighths(r * std::sin(a))};
        const Rational r2 = p[0] * p[0] + p[1] * p[1];
        if (r2 < lo || r2 > hi) continue;
        v.push_back(p);
        break;
      }
    try {
      geometry::Polygon p = geometry::make_polygon(v, name);
      if (p.vertices.size() == n) return p;
    } catch (const InputError&) {
    }
  }
}

struct Peer {
  std::size_t edges = 0;
  std::string radius;
  std::size_t designs = 0, rational = 0, ours_closed = 0, rows_disagree = 0;
  std::size_t gmp_disagree = 0, flt_disagree = 0;
  double ours = 0, rows = 0, gmp = 0, flt = 0;
};

// The first `cap` designs' form closure, polycone's scene test against cddlib's LPs.
Peer peer(const geometry::Polygon& part, const FixtureSynthesis& s, std::size_t cap) {
  Peer out;
  out.edges = part.vertices.size();
  out.radius = s.radius.get_str();
  std::vector<Scene> scenes;
  std::vector<FaceForm> cones;
  for (std::size_t k = 0; k < s.fixtures.size() && k < cap; ++k) {
    out.rational += s.fixtures[k].rational ? 1 : 0;
    scenes.push_back(fixture_scene(s.fixtures[k]));
    FaceForm f{3, {}, {}};
    for (const Contact& c : scenes.back().contacts)
      f.inequalities.push_back(contact_vector(Space::planar, c.point, c.normals[0]));
    cones.push_back(f);
  }
  out.designs = scenes.size();
  std::vector<bool> ours(scenes.size()), direct(scenes.size());
  double t = bench::now_seconds();
  for (std::size_t k = 0; k < scenes.size(); ++k) ours[k] = is_form_closed(scenes[k]);
  out.ours = bench::now_seconds() - t;
  // The same test on the contact rows alone (no scene validation, no contact vectors).
  t = bench::now_seconds();
  for (std::size_t k = 0; k < cones.size(); ++k)
    direct[k] = is_form_closed(cones[k].inequalities, 3);
  out.rows = bench::now_seconds() - t;
  for (std::size_t k = 0; k < cones.size(); ++k) {
    out.ours_closed += ours[k] ? 1 : 0;
    out.rows_disagree += direct[k] != ours[k] ? 1 : 0;
    const auto g =
        polycone::bench::cdd_gmp::nonzero(cones[k], polycone::bench::CddSolver::dual_simplex)
            ->answer(&out.gmp);
    out.gmp_disagree += !g.ok || !g.yes != ours[k] ? 1 : 0;
    const auto f =
        polycone::bench::cdd_float::nonzero(cones[k], polycone::bench::CddSolver::dual_simplex)
            ->answer(&out.flt);
    out.flt_disagree += !f.ok || !f.yes != ours[k] ? 1 : 0;
  }
  return out;
}

void run(std::size_t n, const Rational& radius, std::vector<Peer>& peers) {
  std::mt19937 g(static_cast<std::mt19937::result_type>(20261217 + n));
  const geometry::Polygon part = star(n, g);
  FixtureOptions o;
  o.pitch = 1;
  o.radius = radius;
  o.max_fixtures = std::numeric_limits<std::size_t>::max();
  o.max_triples = std::numeric_limits<std::uint64_t>::max();
  const double t = bench::now_seconds();
  FixtureSynthesis s;
  try {
    s = synthesize_fixtures(part, o);
  } catch (const std::exception& e) {
    std::printf("| %zu | %s | (%s) |\n", n, radius.get_str().c_str(), e.what());
    std::fflush(stdout);
    return;
  }
  const double secs = bench::now_seconds() - t;
  std::printf("| %zu | %s | %llu | %llu | %llu | %llu | %zu | %.2f | %.1f |\n", n,
              radius.get_str().c_str(), static_cast<unsigned long long>(s.edge_triples),
              static_cast<unsigned long long>(s.locator_triples),
              static_cast<unsigned long long>(s.poses), static_cast<unsigned long long>(s.located),
              s.fixtures.size(), secs,
              s.located ? 1e6 * secs / static_cast<double>(s.located) : 0.0);
  std::fflush(stdout);
  peers.push_back(peer(part, s, 2000));
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  std::printf(
      "| edges | R | edge triples | locator triples | poses solved exactly | located poses | "
      "fixtures | seconds | us per located pose |\n|---|---|---|---|---|---|---|---|---|\n");
  std::vector<Peer> peers;
  const std::vector<std::size_t> sizes =
      quick ? std::vector<std::size_t>{4, 8, 16} : std::vector<std::size_t>{4, 8, 16, 30, 45, 60};
  for (const std::size_t n : sizes) run(n, 0, peers);
  for (const std::size_t n : sizes)
    if (n <= 30) run(n, Rational(1, 4), peers);
  std::printf(
      "\n| edges | R | designs checked | rational poses | polycone closed | "
      "is_form_closed(scene) us | is_form_closed(rows) us | cddlib GMP LP us | cddlib double LP "
      "us | GMP / polycone | double / polycone | GMP disagrees | double disagrees "
      "|\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Peer& p : peers) {
    const double d = p.designs ? static_cast<double>(p.designs) : 1.0;
    std::printf(
        "| %zu | %s | %zu | %zu | %zu | %.2f | %.2f | %.2f | %.2f | %.1f | %.1f | %zu | %zu |\n",
        p.edges, p.radius.c_str(), p.designs, p.rational, p.ours_closed, 1e6 * p.ours / d,
        1e6 * p.rows / d, 1e6 * p.gmp / d, 1e6 * p.flt / d, p.ours > 0 ? p.gmp / p.ours : 0.0,
        p.ours > 0 ? p.flt / p.ours : 0.0, p.gmp_disagree, p.flt_disagree);
    if (p.rows_disagree)
      std::printf("  (DISAGREE: is_form_closed on the scene and on its rows, %zu designs)\n",
                  p.rows_disagree);
  }
  return 0;
}
