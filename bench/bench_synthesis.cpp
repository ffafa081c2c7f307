// bench_synthesis: grasp synthesis throughput (issue 15). Records, never fails.
//
// Candidate subsets decided per second per core, planar K = 4 and spatial K = 7, with 1 and
// 2 threads (`synthesize_grasps`, --all: every subset decided exactly, some by the pruning's
// exact necessary conditions), and the same questions through cddlib in the same run: each
// K-subset's form closure as cddlib's textbook LP (NONZERO of face{rows}: closed iff the LP
// finds no nonzero element), in GMP and in double precision, with the verdicts compared.
// The candidates lie inside edges or faces (one normal each), so every subset is one cone.
//
// Issue 29, "spheres": an icosphere of 80 triangles with float coordinates (the doubles of
// its points, as an OFF file of doubles gives them, bench/synthesis_objects.py), friction
// 1/2, 3 fingers at face centres, --best 3: subsets per second of the new path (per-candidate
// rows once, the float filter, branch pruning, the quality's bound) and of the old one
// (GraspOptions::filter and prune off: every subset decided and measured exactly, in index
// order, stopped after a time budget when it would take longer) in the same run, with the
// same best grasps; then the closure decisions alone on every 3-subset (the filter with its
// exact fallback, is_form_closed alone, cddlib's GMP and double LPs), verdicts compared.
//
// Issue 29's targets (--targets DIR, DIR written by scripts/make-grasp-objects.py DIR): the
// 40-candidate icosphere, the 10^4-triangle mug with 2,000 candidates and --sample 100000,
// the 320-triangle icosphere with 500 candidates exhaustive, each --best 10 on one thread;
// then the decisions alone on 3-subsets of the icosphere's and the mug's candidates drawn
// as --sample draws them, against cddlib's GMP and double LPs in the same run.
//
//   build/bench/bench_synthesis [--quick] [--spheres] [--targets DIR [--decisions-only]]
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <set>
#include <string>

#include "cdd_questions.hpp"
#include "polycone/analysis/forces.hpp"
#include "polycone/analysis/form_closure_test.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/geometry/polygon.hpp"
#include "polycone/geometry/polyhedron.hpp"
#include "polycone/io/synthesis_scene_file.hpp"
#include "polycone/synthesis/grasp.hpp"
#include "polycone/synthesis/grasp_filter.hpp"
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

// The icosphere of 20 * 4^k triangles with double coordinates, and candidates at the centres
// of `count` faces spread over it (every (faces / count)-th), as bench/synthesis_objects.py.
Instance icosphere(int subdivisions, std::size_t count) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<std::array<double, 3>> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                          {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                          {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<std::size_t, 3>> f = {
      {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  const auto unit = [](std::array<double, 3> p) {
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for (double& x : p) x /= r;
    return p;
  };
  for (auto& p : v) p = unit(p);
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> mids;
    const auto mid = [&](std::size_t a, std::size_t b) {
      const auto key = std::minmax(a, b);
      const auto it = mids.find(key);
      if (it != mids.end()) return it->second;
      v.push_back(
          unit({(v[a][0] + v[b][0]) / 2, (v[a][1] + v[b][1]) / 2, (v[a][2] + v[b][2]) / 2}));
      return mids[key] = v.size() - 1;
    };
    std::vector<std::array<std::size_t, 3>> g;
    for (const auto& [a, b, c] : f) {
      const std::size_t ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      g.insert(g.end(), {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}});
    }
    f = g;
  }
  std::vector<Point> pts;
  for (const auto& p : v) pts.push_back({Rational(p[0]), Rational(p[1]), Rational(p[2])});
  std::vector<std::vector<std::size_t>> faces;
  for (const auto& [a, b, c] : f) faces.push_back({a, b, c});
  Instance in{
      "icosphere " + std::to_string(f.size()) + ", " + std::to_string(count) + " face centres",
      Space::spatial,
      {"ball", geometry::make_polyhedron(pts, faces, "ball")},
      {},
      3};
  for (std::size_t k = 0; k < count; ++k) {
    const auto& tri = f[k * f.size() / count];
    Point c(3);
    for (std::size_t i = 0; i < 3; ++i)
      c[i] = (pts[tri[0]][i] + pts[tri[1]][i] + pts[tri[2]][i]) / 3;
    in.spec.points.push_back(c);
  }
  return in;
}

Candidates rough(Candidates c) {
  for (auto& cs : c.contacts)
    for (Contact& k : cs) k.friction = Rational(1, 2);
  return c;
}

// The new path and the old one on --best 3; the old one stopped after `old_budget` seconds
// (its rate from the subsets it reached).
void run_sphere(const Instance& in, double old_budget) {
  const Candidates c = rough(make_candidates(in.space, in.object, in.spec));
  Scene base;
  base.space = in.space;
  GraspOptions o;
  o.fingers = in.fingers;
  o.best = 3;
  o.threads = 1;
  double t = bench::now_seconds();
  const GraspSynthesis fast = synthesize_grasps(base, {}, c, o);
  const double s_new = bench::now_seconds() - t;
  GraspOptions old = o;
  old.filter = false;
  old.prune = false;
  GraspSynthesis slow;
  {
    Budget budget;
    budget.set_time_limit(old_budget);
    const BudgetScope scope(budget);
    t = bench::now_seconds();
    slow = synthesize_grasps(base, {}, c, old);
  }
  const double s_old = bench::now_seconds() - t;
  const double n = fast.subsets.get_d();
  bool same = slow.complete && slow.grasps.size() == fast.grasps.size();
  for (std::size_t i = 0; same && i < fast.grasps.size(); ++i)
    same = slow.grasps[i].candidates == fast.grasps[i].candidates &&
           slow.grasps[i].quality.epsilon_squared == fast.grasps[i].quality.epsilon_squared;
  std::printf(
      "| %s | %zu | %.0f | %.3f s | %.0f | %s%.1f s | %.0f | %.1f | %llu + %llu cut | %s |\n",
      in.name.c_str(), c.points.size(), n, s_new, n / s_new, slow.complete ? "" : "> ", s_old,
      static_cast<double>(slow.visited) / s_old,
      (n / s_new) / (static_cast<double>(slow.visited) / s_old),
      static_cast<unsigned long long>(fast.visited),
      static_cast<unsigned long long>(fast.pruned_in_branches),
      slow.complete ? (same ? "yes" : "NO") : "(old path stopped)");
  std::fflush(stdout);
}

// The closure decisions alone on every 3-subset's wrench rows (the inscribed pyramids, 24
// rows in R^6): the filter with its exact fallback, is_form_closed alone, cddlib's LPs (on
// the first `cdd_count` subsets for GMP).
void run_decisions(const Instance& in, std::size_t gmp_count) {
  const Candidates c = rough(make_candidates(in.space, in.object, in.spec));
  std::vector<Matrix> rows;
  std::vector<FloatRows> frows;
  for (const auto& cs : c.contacts) {
    Scene s;
    s.space = in.space;
    s.contacts = cs;
    rows.push_back(contact_wrench_tree(s).common);
    frows.push_back(float_rows(rows.back(), 6));
  }
  std::vector<Matrix> sets;
  std::vector<FloatRows> fsets;
  const std::size_t n = rows.size();
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      for (std::size_t d = b + 1; d < n; ++d) {
        Matrix m = rows[a];
        m.insert(m.end(), rows[b].begin(), rows[b].end());
        m.insert(m.end(), rows[d].begin(), rows[d].end());
        sets.push_back(std::move(m));
        FloatRows f = frows[a];
        f.append(frows[b]);
        f.append(frows[d]);
        fsets.push_back(std::move(f));
      }
  double t = bench::now_seconds();
  std::vector<bool> ours;
  std::size_t fallbacks = 0;
  for (std::size_t k = 0; k < sets.size(); ++k) {
    const FilterVerdict v = positively_spans_filtered(fsets[k]);
    if (v == FilterVerdict::unknown) ++fallbacks;
    ours.push_back(v == FilterVerdict::unknown ? is_form_closed(sets[k], 6)
                                               : v == FilterVerdict::yes);
  }
  const double s_ours = bench::now_seconds() - t;
  const std::size_t exact_count = std::min(sets.size(), gmp_count);
  t = bench::now_seconds();
  std::size_t exact_disagree = 0;
  for (std::size_t k = 0; k < exact_count; ++k)
    exact_disagree += is_form_closed(sets[k], 6) != ours[k] ? 1 : 0;
  const double s_exact = bench::now_seconds() - t;
  double gmp = 0, flt = 0;
  std::size_t gmp_disagree = 0, flt_disagree = 0;
  for (std::size_t k = 0; k < sets.size(); ++k) {
    const FaceForm f{6, sets[k], {}};
    if (k < exact_count) {
      const auto g = polycone::bench::cdd_gmp::nonzero(f, polycone::bench::CddSolver::dual_simplex)
                         ->answer(&gmp);
      gmp_disagree += !g.ok || g.yes == ours[k] ? 1 : 0;  // nonzero: not closed
    }
    const auto fl = polycone::bench::cdd_float::nonzero(f, polycone::bench::CddSolver::dual_simplex)
                        ->answer(&flt);
    flt_disagree += !fl.ok || fl.yes == ours[k] ? 1 : 0;
  }
  const double m = static_cast<double>(sets.size()), e = static_cast<double>(exact_count);
  std::printf(
      "| %s | %zu | %.0f | %zu | %.0f | %.0f | %.0f | %.1f | %zu/%zu | %zu/%zu | %zu/%zu |\n",
      in.name.c_str(), sets.size(), m / s_ours, fallbacks, e / s_exact, e / gmp, m / flt,
      (m / s_ours) / (m / flt), exact_disagree, exact_count, gmp_disagree, exact_count,
      flt_disagree, sets.size());
  std::fflush(stdout);
}

// Issue 29's targets on the objects of scripts/make-grasp-objects.py (its benchmark set in
// `dir`): one scene, K = 3, --best 10, one thread, exhaustive or sampled; the time to read
// the scene (the mesh and the candidates' contacts) and the synthesis's.
void run_target(const std::string& dir, const std::string& scene, std::uint64_t sample) {
  double t = bench::now_seconds();
  const io::SynthesisScene s = io::read_synthesis_scene_file(dir + "/" + scene);
  const double s_read = bench::now_seconds() - t;
  GraspOptions o;
  o.fingers = 3;
  o.best = 10;
  o.threads = 1;
  o.sample = sample;
  Budget budget;
  budget.set_time_limit(600);
  const BudgetScope scope(budget);
  t = bench::now_seconds();
  const GraspSynthesis g = synthesize_grasps(s.base, s.frame, s.candidates, o);
  const double s_synth = bench::now_seconds() - t;
  std::printf(
      "| %s | %zu | %s | %.2f s | %.2f s | %llu visited, %llu cut in branches, %llu by the "
      "bound | %llu + %llu | %zu, best epsilon %.6f |%s\n",
      scene.c_str(), s.candidates.points.size(),
      sample > 0 ? ("--sample " + std::to_string(sample)).c_str() : "exhaustive", s_read, s_synth,
      static_cast<unsigned long long>(g.visited),
      static_cast<unsigned long long>(g.pruned_in_branches),
      static_cast<unsigned long long>(g.pruned_by_bound),
      static_cast<unsigned long long>(g.float_decisions),
      static_cast<unsigned long long>(g.exact_decisions), g.grasps.size(),
      g.grasps.empty() ? 0.0 : std::sqrt(g.grasps[0].quality.epsilon_squared.get_d()),
      g.complete ? "" : " (stopped)");
  std::fflush(stdout);
}

// The decisions alone on `count` 3-subsets of a scene's candidates drawn as --sample draws
// them (seed 1): the filter with its exact fallback against cddlib's GMP and double LPs
// (the GMP one on the first `gmp_count`), verdicts compared, as run_decisions.
void run_scene_decisions(const std::string& dir, const std::string& scene, std::uint64_t count,
                         std::size_t gmp_count) {
  const io::SynthesisScene s = io::read_synthesis_scene_file(dir + "/" + scene);
  const Candidates& c = s.candidates;
  std::vector<Matrix> rows;
  std::vector<FloatRows> frows;
  std::vector<PointRows> lines;
  for (const auto& cs : c.contacts) {
    Scene one = s.base;
    one.contacts = cs;
    rows.push_back(contact_wrench_tree(one).common);
    frows.push_back(float_rows(rows.back(), 6));
    // as synth grasp: the line test for one point contact
    lines.push_back(cs.size() == 1 ? point_rows(rows.back(), cs[0].point) : PointRows{});
  }
  GraspOptions o;
  o.fingers = 3;
  o.sample = count;
  std::vector<Matrix> sets;
  std::vector<FloatRows> fsets;
  std::vector<std::vector<const PointRows*>> lsets;
  for (const auto& sub : sample_subsets(c, o)) {
    Matrix m;
    FloatRows f;
    f.dim = 6;
    lsets.emplace_back();
    for (std::size_t i : sub) {
      m.insert(m.end(), rows[i].begin(), rows[i].end());
      f.append(frows[i]);
      lsets.back().push_back(&lines[i]);
    }
    sets.push_back(std::move(m));
    fsets.push_back(std::move(f));
  }
  // Both peers decide every subset in `passes` passes, taken in turn (ours, cddlib's double
  // LP, ours, ...), so a change of the machine's load falls on both; each side's rate is its
  // median pass. The GMP LP decides the first `gmp_count` subsets once.
  constexpr int passes = 5;
  std::vector<bool> ours;
  std::size_t fallbacks = 0, by_line = 0, flt_disagree = 0;
  std::vector<double> s_ours, s_flt;
  for (int pass = 0; pass < passes; ++pass) {
    ours.clear();
    fallbacks = by_line = 0;
    const double t = bench::now_seconds();
    for (std::size_t k = 0; k < sets.size(); ++k) {
      if (line_test(lsets[k]) == FilterVerdict::no) {
        ours.push_back(false);
        ++by_line;
        continue;
      }
      std::vector<double> u;
      const FilterVerdict v = positively_spans_filtered(fsets[k], &u);
      if (v != FilterVerdict::unknown) {
        ours.push_back(v == FilterVerdict::yes);
        continue;
      }
      ++fallbacks;
      ours.push_back(!(!u.empty() && closed_halfspace_certificate(sets[k], fsets[k], u)) &&
                     is_form_closed(sets[k], 6));
    }
    s_ours.push_back(bench::now_seconds() - t);
    double flt = 0;
    flt_disagree = 0;
    for (std::size_t k = 0; k < sets.size(); ++k) {
      const FaceForm f{6, sets[k], {}};
      const auto fl =
          polycone::bench::cdd_float::nonzero(f, polycone::bench::CddSolver::dual_simplex)
              ->answer(&flt);
      flt_disagree += !fl.ok || fl.yes == ours[k] ? 1 : 0;
    }
    s_flt.push_back(flt);
  }
  std::sort(s_ours.begin(), s_ours.end());
  std::sort(s_flt.begin(), s_flt.end());
  double gmp = 0;
  std::size_t gmp_disagree = 0, closed = 0;
  const std::size_t exact_count = std::min(sets.size(), gmp_count);
  for (std::size_t k = 0; k < sets.size(); ++k) {
    closed += ours[k] ? 1 : 0;
    if (k < exact_count) {
      const FaceForm f{6, sets[k], {}};
      const auto g = polycone::bench::cdd_gmp::nonzero(f, polycone::bench::CddSolver::dual_simplex)
                         ->answer(&gmp);
      gmp_disagree += !g.ok || g.yes == ours[k] ? 1 : 0;
    }
  }
  const double m = static_cast<double>(sets.size()), e = static_cast<double>(exact_count);
  const double ours_rate = m / s_ours[passes / 2], flt_rate = m / s_flt[passes / 2];
  // --decisions-only runs no GMP LP: its rate is "-", not 0/0.
  const std::string gmp_rate = exact_count == 0 ? "-" : std::to_string(std::lround(e / gmp));
  std::printf(
      "| %s | %zu (%zu closed, %zu open by the line test) | %.0f | %zu | %s | %.0f | %.1f | "
      "%zu/%zu | %zu/%zu |\n",
      scene.c_str(), sets.size(), closed, by_line, ours_rate, fallbacks, gmp_rate.c_str(), flt_rate,
      ours_rate / flt_rate, gmp_disagree, exact_count, flt_disagree, sets.size());
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false, spheres = false, decisions_only = false;
  std::string targets;
  for (int i = 1; i < argc; ++i) {
    quick = quick || std::strcmp(argv[i], "--quick") == 0;
    spheres = spheres || std::strcmp(argv[i], "--spheres") == 0;
    decisions_only = decisions_only || std::strcmp(argv[i], "--decisions-only") == 0;
    if (std::strcmp(argv[i], "--targets") == 0 && i + 1 < argc) targets = argv[++i];
  }
  if (!targets.empty()) {
    if (!decisions_only) {
      std::printf(
          "| scene (friction 1/2, K = 3, --best 10, 1 thread) | candidates | mode | read | "
          "synthesis | subsets | decisions float + exact | grasps |\n"
          "|---|---|---|---|---|---|---|---|\n");
      run_target(targets, "icosphere80_faces40.json", 0);
      run_target(targets, "mug_faces2000.json", 100000);
      if (!quick) run_target(targets, "icosphere320_faces500.json", 0);
    }
    std::printf(
        "\n| decisions (3-subsets drawn as --sample, 24 wrench rows in R^6) | subsets | filter + "
        "exact /s | exact fallbacks | cddlib GMP LP /s | cddlib double LP /s | filter / cdd "
        "double | GMP disagrees | double disagrees |\n"
        "|---|---|---|---|---|---|---|---|---|\n");
    const std::size_t gmp_count = decisions_only ? 0 : 300;
    run_scene_decisions(targets, "icosphere320_faces500.json", quick ? 2000 : 20000, gmp_count);
    run_scene_decisions(targets, "mug_faces2000.json", quick ? 2000 : 20000, gmp_count);
    return 0;
  }
  if (spheres) {
    std::printf(
        "| instance (friction 1/2, K = 3, --best 3) | candidates | subsets | new | new subsets/s "
        "| old | old subsets/s | ratio | visited + cut | same best 3 |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n");
    run_sphere(icosphere(1, 16), 60);
    if (!quick) run_sphere(icosphere(1, 40), 30);
    std::printf(
        "\n| decisions (3-subsets, 24 wrench rows in R^6) | subsets | filter + exact /s | exact "
        "fallbacks | is_form_closed /s | cddlib GMP LP /s | cddlib double LP /s | filter / cdd "
        "double | exact disagrees | GMP disagrees | double disagrees |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|\n");
    run_decisions(icosphere(1, quick ? 16 : 40), quick ? 100 : 300);
    return 0;
  }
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
