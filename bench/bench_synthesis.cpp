// bench_synthesis: grasp synthesis throughput (issue 15). Records, never fails.
//
// Candidate subsets decided per second per core, planar K = 4 and spatial K = 7, with 1 and
// 2 threads (`synthesize_grasps`, --all: every subset decided exactly, some by the pruning's
// exact necessary conditions), and the same questions through cddlib in the same run: each
// K-subset's form closure as cddlib's textbook LP (NONZERO of face{rows}: closed iff the LP
// finds no nonzero element), in GMP and in double precision, with the verdicts compared.
// The candidates lie inside edges or faces (one normal each), so every subset is one cone.
//
//   build/bench/bench_synthesis [--quick]
#include <cstdio>
#include <cstring>
#include <functional>
#include <set>

#include "cdd_questions.hpp"
#include "polycone/analysis/form_closure_test.hpp"
#include "polycone/geometry/polygon.hpp"
#include "polycone/geometry/polyhedron.hpp"
#include "polycone/synthesis/grasp.hpp"
#include "timing.hpp"

namespace {

using namespace polycone;
using namespace polycone::synthesis;
using geometry::Point;

struct Instance {
  std::string name;
  Space space;
  geometry::Shape object;
  CandidateSpec spec;
  std::size_t fingers;
};

// Points inside the edges of a regular-ish lattice polygon: `per` per edge.
Instance planar(const std::string& name, std::vector<Point> v, int per) {
  Instance in{name, Space::planar, {"object", geometry::make_polygon(v, name)}, {}, 4};
  const auto& w = std::get<geometry::Polygon>(in.object.body).vertices;
  for (std::size_t i = 0; i < w.size(); ++i)
    for (int k = 1; k <= per; ++k) {
      const Point& a = w[i];
      const Point& b = w[(i + 1) % w.size()];
      const Rational t(k, per + 1);
      in.spec.points.push_back({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])});
    }
  return in;
}

// A box's faces, a grid of per x per points inside each.
Instance spatial(const std::string& name, int per) {
  Instance in{name,
              Space::spatial,
              {"box", geometry::box_polyhedron({Rational(0), Rational(0), Rational(0)},
                                               {Rational(3), Rational(2), Rational(1)}, name)},
              {},
              7};
  const Rational size[3] = {3, 2, 1};
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side)
      for (int i = 1; i <= per; ++i)
        for (int j = 1; j <= per; ++j) {
          Point p(3);
          const int u = (axis + 1) % 3, w = (axis + 2) % 3;
          p[axis] = side ? size[axis] : Rational(0);
          p[u] = size[u] * Rational(i, per + 1);
          p[w] = size[w] * Rational(j, per + 1);
          in.spec.points.push_back(p);
        }
  return in;
}

void run(const Instance& in) {
  const Candidates c = make_candidates(in.space, in.object, in.spec);
  Scene base;
  base.space = in.space;
  GraspOptions o;
  o.fingers = in.fingers;
  o.threads = 1;
  double t = bench::now_seconds();
  const GraspSynthesis one = synthesize_grasps(base, {}, c, o);
  const double s1 = bench::now_seconds() - t;
  o.threads = 2;
  t = bench::now_seconds();
  const GraspSynthesis two = synthesize_grasps(base, {}, c, o);
  const double s2 = bench::now_seconds() - t;
  std::set<std::vector<std::size_t>> closed;
  for (const Grasp& g : one.grasps) closed.insert(g.candidates);
  // The closure verdicts alone (no quality): is_form_closed on each subset's rows.
  std::vector<std::vector<std::size_t>> subsets;
  std::vector<std::size_t> cur;
  std::function<void(std::size_t)> rec = [&](std::size_t next) {
    if (cur.size() == in.fingers) {
      subsets.push_back(cur);
      return;
    }
    for (std::size_t i = next; i < c.points.size(); ++i) {
      cur.push_back(i);
      rec(i + 1);
      cur.pop_back();
    }
  };
  rec(0);
  std::vector<FaceForm> cones;
  for (const auto& s : subsets) {
    FaceForm f{dof(in.space), {}, {}};
    for (std::size_t i : s)
      for (const Contact& k : c.contacts[i])
        f.inequalities.push_back(contact_vector(in.space, k.point, k.normals[0]));
    cones.push_back(f);
  }
  t = bench::now_seconds();
  std::size_t ours_closed = 0;
  for (const FaceForm& f : cones) ours_closed += is_form_closed(f.inequalities, f.dim) ? 1 : 0;
  const double s_test = bench::now_seconds() - t;
  double gmp = 0, flt = 0;
  std::size_t gmp_agree = 0, flt_agree = 0;
  for (std::size_t k = 0; k < cones.size(); ++k) {
    const bool want = closed.count(subsets[k]) == 1;
    const auto g =
        polycone::bench::cdd_gmp::nonzero(cones[k], polycone::bench::CddSolver::dual_simplex)
            ->answer(&gmp);
    gmp_agree += g.ok && g.yes != want ? 1 : 0;
    const auto f =
        polycone::bench::cdd_float::nonzero(cones[k], polycone::bench::CddSolver::dual_simplex)
            ->answer(&flt);
    flt_agree += f.ok && f.yes != want ? 1 : 0;
  }
  const double n = static_cast<double>(subsets.size());
  std::printf(
      "| %s | %zu | %zu | %.0f | %zu | %.0f | %.0f | %.0f | %.0f | %.0f | %zu/%zu | %zu/%zu |\n",
      in.name.c_str(), c.points.size(), in.fingers, n, one.grasps.size(), n / s1, n / s2,
      n / s_test, n / gmp, n / flt, gmp_agree, subsets.size(), flt_agree, subsets.size());
  std::fflush(stdout);
  if (two.grasps.size() != one.grasps.size() || ours_closed != closed.size())
    std::printf("  (DISAGREE: threads or the direct test)\n");
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  std::printf(
      "| instance | candidates | K | subsets | closed | synth 1 thread /s | synth 2 threads /s "
      "| is_form_closed /s | cddlib GMP LP /s | cddlib double LP /s | GMP agrees | double "
      "agrees |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  const auto q = [](long x, long y) { return Point{Rational(x), Rational(y)}; };
  run(planar("hexagon, 2 per edge", {q(4, 0), q(2, 3), q(-2, 3), q(-4, 0), q(-2, -3), q(2, -3)},
             2));
  run(planar("octagon, 3 per edge",
             {q(3, 0), q(2, 2), q(0, 3), q(-2, 2), q(-3, 0), q(-2, -2), q(0, -3), q(2, -2)}, 3));
  run(spatial("box 3x2x1, 2x2 per face", 2));
  if (!quick)
    run(planar("decagon, 4 per edge",
               {q(5, 0), q(4, 3), q(2, 5), q(-2, 5), q(-4, 3), q(-5, 0), q(-4, -3), q(-2, -5),
                q(2, -5), q(4, -3)},
               4));
  return 0;
}
