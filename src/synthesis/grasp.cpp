#include "polycone/synthesis/grasp.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <utility>

#include "polycone/analysis/forces.hpp"
#include "polycone/analysis/form_closure_test.hpp"
#include "polycone/contact/friction.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/core/parallel.hpp"
#include "polycone/synthesis/grasp_filter.hpp"

namespace polycone::synthesis {

namespace {

// Adds one walk's counts to another's (a work item's to its worker's, a share's to the
// merged report).
void add_counts(GraspSynthesis& into, const GraspSynthesis& from) {
  into.decided += from.decided;
  into.pruned_by_count += from.pruned_by_count;
  into.pruned_by_forces += from.pruned_by_forces;
  into.pruned_by_bound += from.pruned_by_bound;
  into.closed += from.closed;
  into.visited += from.visited;
  into.pruned_branches += from.pruned_branches;
  into.pruned_in_branches += from.pruned_in_branches;
  into.pruned_by_wrenches += from.pruned_by_wrenches;
  into.bound_branches += from.bound_branches;
  into.bar_raised = std::max(into.bar_raised, from.bar_raised);  // every share's own
  into.cut_by_lines += from.cut_by_lines;
  into.cut_by_learned += from.cut_by_learned;
  into.float_decisions += from.float_decisions;
  into.exact_decisions += from.exact_decisions;
  into.coulomb_exact += from.coulomb_exact;
  into.coulomb_closed += from.coulomb_closed;
  into.coulomb_undetermined += from.coulomb_undetermined;
  into.complete = into.complete && from.complete;
  if (into.stopped.empty()) into.stopped = from.stopped;
}

bool has_friction(const Scene& s) {
  return std::any_of(s.contacts.begin(), s.contacts.end(),
                     [](const Contact& c) { return c.friction && *c.friction > 0; });
}

// Better first: the larger exact epsilon^2, then the smaller indices.
bool better(const Grasp& a, const Grasp& b) {
  if (a.quality.epsilon_squared != b.quality.epsilon_squared)
    return a.quality.epsilon_squared > b.quality.epsilon_squared;
  return a.candidates < b.candidates;
}

// The rows of one choice: "all" contacts give each normal, "any" contacts one.
std::size_t rows_per_choice(const std::vector<Contact>& contacts) {
  std::size_t rows = 0;
  for (const Contact& c : contacts) rows += c.combine == Combine::any ? 1 : c.normals.size();
  return rows;
}

// The forces the contacts can apply (their friction cones' edges, the normals without
// friction, every normal of an "any" contact), as primitive integer rows; `circumscribed`
// (spatial): the circumscribed pyramids' edges, which hold the true cones.
Matrix force_rows(const Scene& s, const std::vector<Contact>& contacts, bool circumscribed) {
  Matrix rows;
  for (const Contact& c : contacts)
    for (const auto& n : c.normals) {
      if (c.friction && *c.friction > 0 && circumscribed) {
        for (const auto& e : circumscribed_friction_edges(n, *c.friction, s.edges_of(c)))
          rows.push_back(e);
      } else if (c.friction && *c.friction > 0) {
        for (const auto& e : friction_edges(s.space, n, *c.friction, s.edges_of(c)))
          rows.push_back(primitive_integer_vector(e));
      } else {
        rows.push_back(primitive_integer_vector(n));
      }
    }
  return rows;
}

// What each candidate (and the scene's own contacts, kept in every grasp) brings to a
// subset, built once (issue 29, item 1): its rows per choice, its forces and its contact
// wrenches (exact and rounded for the filter), and its unit wrenches in doubles for the
// quality's upper bound.
struct Prepared {
  std::vector<Contact> contacts;
  std::size_t rows = 0;
  Matrix forces;
  FloatRows forces_f;
  Matrix common;
  FloatRows common_f;
  FloatRows all_f;  // common_f and every alternative of the "any" contacts
  std::vector<std::vector<FloatRows>> levels_f;  // "any" contacts: one alternative per normal
  // the Coulomb model: the circumscribed pyramids' wrenches (forces and all_f are then the
  // circumscribed ones too, so the necessary conditions hold for the true cones)
  FloatRows circ_common_f;
  std::vector<std::vector<FloatRows>> circ_levels_f;
  bool any = false;
  bool soft = false;
  PointRows line;            // spatial, one point contact: its rows for line_test()
  std::vector<double> unit;  // unit wrenches [f^; (x - c) x f^ / rho], row-major
  double relative_error = 1e-11;
  // for support_up(): the largest |unit row| rounded up, and the relative error of one dot
  // product with a row (the sum's rounding, gamma_dof, and the row's own, relative_error)
  double unit_norm = 0;
  double dot_error = 0;
  // spatial, one contact: its point (x - c) / rho in doubles, for the line bound (Walk)
  bool has_point = false;
  std::array<double, 3> point{};
};

// The frame in doubles for the unit wrenches; none when the torque scale depends on the
// subset (no vertices, no scale given).
struct FloatFrame {
  bool usable = false;
  std::vector<double> centroid;
  double rho = 1;
};

FloatFrame float_frame(const QualityFrame& f, Space space) {
  FloatFrame out;
  const std::size_t k = point_dim(space);
  std::vector<Rational> c = f.centroid ? *f.centroid : std::vector<Rational>(k, Rational(0));
  if (c.size() != k) return out;
  Rational rho2 = 0;
  if (f.torque_scale) {
    rho2 = *f.torque_scale * *f.torque_scale;
  } else {
    if (f.vertices.empty()) return out;
    for (const auto& p : f.vertices) {
      if (p.size() != k) return out;
      Rational d2 = 0;
      for (std::size_t i = 0; i < k; ++i) d2 += (p[i] - c[i]) * (p[i] - c[i]);
      if (d2 > rho2) rho2 = d2;
    }
    if (rho2 == 0) rho2 = 1;
  }
  const double r2 = rho2.get_d();
  if (!std::isnormal(r2)) return out;
  out.rho = std::sqrt(r2);
  for (const Rational& x : c) out.centroid.push_back(x.get_d());
  out.usable = std::isfinite(out.rho);
  return out;
}

Prepared prepare(const Scene& base, std::vector<Contact> contacts, const FloatFrame& frame,
                 bool coulomb) {
  Prepared p;
  const std::size_t d = dof(base.space);
  p.contacts = std::move(contacts);
  p.rows = rows_per_choice(p.contacts);
  p.forces = force_rows(base, p.contacts, coulomb);
  p.forces_f = float_rows(p.forces, point_dim(base.space));
  Scene s = base;
  s.contacts = p.contacts;
  const ChoiceTree tree = contact_wrench_tree(s);
  p.common = tree.common;
  p.common_f = float_rows(p.common, d);
  for (const auto& level : tree.levels) {
    std::vector<FloatRows> alternatives;
    alternatives.reserve(level.size());
    for (const Matrix& m : level) alternatives.push_back(float_rows(m, d));
    p.levels_f.push_back(std::move(alternatives));
  }
  p.all_f = p.common_f;
  for (const auto& level : p.levels_f)
    for (const FloatRows& r : level) p.all_f.append(r);
  if (coulomb) {
    const ChoiceTree circ = contact_wrench_tree(s, FrictionPyramid::circumscribed);
    p.circ_common_f = float_rows(circ.common, d);
    for (const auto& level : circ.levels) {
      std::vector<FloatRows> alternatives;
      alternatives.reserve(level.size());
      for (const Matrix& m : level) alternatives.push_back(float_rows(m, d));
      p.circ_levels_f.push_back(std::move(alternatives));
    }
    p.all_f = p.circ_common_f;
    for (const auto& level : p.circ_levels_f)
      for (const FloatRows& r : level) p.all_f.append(r);
  }
  p.any = !p.levels_f.empty();
  for (const Contact& c : p.contacts) p.soft = p.soft || c.soft;
  if (base.space == Space::spatial && p.contacts.size() == 1 && !p.any && !p.soft)
    p.line = point_rows(p.common, p.contacts[0].point);
  if (p.any || p.soft || !frame.usable) return p;
  // the unit wrenches of epsilon_quality (quality.hpp), in doubles
  for (const Contact& c : p.contacts) {
    const Rational mu = c.friction ? *c.friction : Rational(0);
    std::vector<double> xc;
    double xlen = 0;
    for (std::size_t i = 0; i < c.point.size(); ++i) {
      xc.push_back(c.point[i].get_d() - frame.centroid[i]);
      xlen += xc.back() * xc.back();
    }
    p.relative_error = std::max(p.relative_error, 1e-11 * std::sqrt(xlen) / frame.rho);
    for (const auto& n : c.normals) {
      std::vector<double> nd;
      double nn = 0;
      for (const Rational& x : n) nd.push_back(x.get_d()), nn += nd.back() * nd.back();
      const double nlen = std::sqrt(nn);
      for (const auto& fe : friction_edges(base.space, n, mu, base.edges_of(c))) {
        std::vector<double> f;
        double fn = 0;
        for (std::size_t i = 0; i < fe.size(); ++i) {
          f.push_back(fe[i].get_d());
          fn += f.back() * nd[i];
        }
        for (double& x : f) x *= nlen / fn;
        if (base.space == Space::planar) {
          p.unit.insert(p.unit.end(), {f[0], f[1], (xc[0] * f[1] - xc[1] * f[0]) / frame.rho});
        } else {
          p.unit.insert(p.unit.end(), {f[0], f[1], f[2], (xc[1] * f[2] - xc[2] * f[1]) / frame.rho,
                                       (xc[2] * f[0] - xc[0] * f[2]) / frame.rho,
                                       (xc[0] * f[1] - xc[1] * f[0]) / frame.rho});
        }
      }
    }
  }
  for (double v : p.unit)
    if (!std::isfinite(v)) p.unit.clear();
  const std::size_t d6 = dof(base.space);
  for (std::size_t k = 0; k < p.unit.size(); k += d6) {
    double n2 = 0;
    for (std::size_t j = 0; j < d6; ++j) n2 += p.unit[k + j] * p.unit[k + j];
    p.unit_norm = std::max(p.unit_norm, std::sqrt(n2) * (1 + 1e-15 * static_cast<double>(d6 + 2)));
  }
  p.dot_error = (1e-15 * static_cast<double>(d6 + 2) + p.relative_error) * (1 + 1e-15);
  if (!p.unit.empty() && base.space == Space::spatial && p.contacts.size() == 1) {
    for (std::size_t i = 0; i < 3; ++i)
      p.point[i] = (p.contacts[0].point[i].get_d() - frame.centroid[i]) / frame.rho;
    p.has_point = std::isfinite(p.point[0] + p.point[1] + p.point[2]);
  }
  return p;
}

// The subset's candidates in the caller's numbering, ascending.
std::vector<std::size_t> original(const std::vector<std::size_t>& order,
                                  const std::vector<std::size_t>& subset) {
  std::vector<std::size_t> out;
  out.reserve(subset.size());
  for (std::size_t i : subset) out.push_back(order[i]);
  std::sort(out.begin(), out.end());
  return out;
}

struct Walk {
  Walk(const Scene& b, const Candidates& c, const GraspOptions& o, const QualityFrame& f)
      : base(b), cand(c), options(o), frame(f) {}
  const Scene& base;
  const Candidates& cand;
  const GraspOptions& options;
  const QualityFrame& frame;
  bool friction = false;
  std::size_t dof = 0;
  AnalysisOptions closure;         // the closure test's options
  Prepared kept;                   // the scene's own contacts
  std::vector<Prepared> prepared;  // by the walk's order
  std::vector<std::size_t> order;  // walk index -> candidate index
  bool float_quality = false;
  const ProgressStage* progress = nullptr;
  // Best N (issue 29's targets): a bar (the N-th best exact epsilon^2 known, rounded down),
  // first from a deterministic first pass (subsets drawn as --sample draws them), then
  // raised between the walk's blocks (fixed runs of first indices, the same for any number
  // of threads and shares) to the N-th best of every grasp found in the blocks before; and
  // each candidate's rigorous support along fixed directions. A subset is cut when its
  // bound min_u max_c h_c(u) / |u| puts it below the bar: a whole branch when, along one
  // direction none of its chosen candidates passes, no candidate still to come passes
  // either; else a leaf's last candidate is taken only from those passing every direction
  // the chosen ones fail (bitsets). The survivors also face the line bound (line_cut).
  // The bar and the directions depend on the input and the block alone, so every count is
  // the same for any number of threads and shares.
  bool barred = false;
  bool bounded = false;           // the directions are set (set_bar): the bar may rise
  double bar_eps2 = 0;            // the bar: epsilon^2 below which a subset is cut (0: none)
  std::vector<Grasp> best_known;  // the best N known (first pass, blocks done), sorted
  std::size_t directions = 0;
  std::vector<double> direction_scale;  // 1 / (a lower bound of |u|), rounded up
  std::vector<double> kept_support;     // by direction
  std::vector<double> support;          // by walk index, then direction
  // at the current bar: strong[q * words + w] has bit k when candidate k (walk index)
  // passes direction q; last_strong[q] is one past the last one; kept_weak the directions
  // the kept contacts fail
  std::size_t words = 0;
  std::vector<std::uint64_t> strong;
  std::vector<std::size_t> last_strong;
  std::vector<std::uint16_t> kept_weak;
  // the line bound's tallies are in the counts; the bound itself needs points (has_point)
  bool line_bound = false;
  std::vector<double> start_dir;  // where the leaves' local bound starts (set_bar)
  // The Coulomb model (GraspOptions::friction_model) with spatial friction.
  bool coulomb = false;

  // Whether support h along direction q leaves the bound at or above the bar.
  bool passes(double h, std::size_t q) const {
    const double x = std::max(h, 0.0) * direction_scale[q];
    return !(x * x * (1 + 1e-12) < bar_eps2);
  }

  bool below_bar(const std::vector<std::size_t>& subset) const {
    for (std::size_t q = 0; q < directions; ++q) {
      double h = kept_support.empty() ? -std::numeric_limits<double>::infinity() : kept_support[q];
      for (std::size_t i : subset) h = std::max(h, support[i * directions + q]);
      if (!passes(h, q)) return true;
    }
    return false;
  }

  // The bitsets of the bar `b` (epsilon^2, rounded down).
  void raise_bar(double b) {
    bar_eps2 = b;
    barred = b > 0;
    const std::size_t n = prepared.size();
    words = (n + 63) / 64;
    strong.assign(directions * words, 0);
    last_strong.assign(directions, 0);
    kept_weak.clear();
    for (std::size_t q = 0; q < directions; ++q) {
      for (std::size_t k = 0; k < n; ++k)
        if (passes(support[k * directions + q], q)) {
          strong[q * words + k / 64] |= std::uint64_t{1} << (k % 64);
          last_strong[q] = k + 1;
        }
      if (kept_support.empty() || !passes(kept_support[q], q))
        kept_weak.push_back(static_cast<std::uint16_t>(q));
    }
  }

  // The line bound (spatial, one point per candidate): two chosen contacts a, b and a unit
  // wrench u that is a pure moment about the line through them (u = (y_a x d, d), y the
  // points (x - c) / rho, d along b - a) have u . p = 0 for every wrench of a and b (a force
  // at a point of the line has no moment about it), so only the other contacts resist +-u:
  // epsilon <= min(max_k u . p_k, max_k -u . p_k) / |u| over the whole subset, rounded
  // upward for the exact points as support_values() does. true: below the bar, over
  // every pair.
  // `screened`: the pairs of the prefix (all but the last) were screened by last_finger().
  bool line_cut(const std::vector<std::size_t>& subset, bool screened = false) const {
    if (!line_bound || subset.size() < 3) return false;
    for (std::size_t i : subset)
      if (!prepared[i].has_point) return false;
    constexpr double kUnit = 1.1102230246251565e-16;
    const double nu = 8 * kUnit;
    const double g = 2 * nu / (1 - nu);  // twice Higham's gamma_8, as grasp_filter's
    for (std::size_t a = 0; a < subset.size(); ++a)
      for (std::size_t b = a + 1; b < subset.size(); ++b) {
        if (screened && b + 1 < subset.size()) continue;
        const auto& ya = prepared[subset[a]].point;
        const auto& yb = prepared[subset[b]].point;
        const double d[3] = {yb[0] - ya[0], yb[1] - ya[1], yb[2] - ya[2]};
        const double u[6] = {ya[1] * d[2] - ya[2] * d[1],
                             ya[2] * d[0] - ya[0] * d[2],
                             ya[0] * d[1] - ya[1] * d[0],
                             d[0],
                             d[1],
                             d[2]};
        double n2 = 0;
        for (double x : u) n2 += x * x;
        const double norm = std::sqrt(n2) * (1 - g);
        if (!(norm > 0) || !std::isfinite(n2)) continue;
        const double un = std::sqrt(n2) * (1 + g);
        double hp = -std::numeric_limits<double>::infinity(), hm = hp;
        const auto scan = [&](const Prepared& p) {
          const std::size_t m = p.unit.size() / 6;
          for (std::size_t k = 0; k < m; ++k) {
            const double* x = &p.unit[k * 6];
            double s = 0, mag = 0, p2 = 0;
            for (std::size_t j = 0; j < 6; ++j) {
              s += u[j] * x[j];
              mag += std::abs(u[j] * x[j]);
              p2 += x[j] * x[j];
            }
            const double err =
                g * mag + p.relative_error * std::sqrt(p2) * (1 + g) * un * (1 + g) + 1e-290;
            hp = std::max(hp, s + err);
            hm = std::max(hm, -s + err);
          }
        };
        if (!kept.unit.empty()) scan(kept);
        for (std::size_t i : subset) scan(prepared[i]);
        const double h = std::max(std::min(hp, hm), 0.0) / norm * (1 + g);
        if (h * h * (1 + 1e-12) < bar_eps2) return true;
      }
    return false;
  }

  // A direction u for the bounded walk's screens: its length rounded up, `cut` (the bar
  // times |u| rounded down: a subset whose support along u is below it is below the bar)
  // and `support` (of the contacts it was screened against so far, rounded up).
  struct Direction {
    std::array<double, 6> u{};
    double norm_up = 0;
    double cut = 0;
    double support = 0;
    bool line = false;  // a pure moment about the line through two contacts
  };
  static constexpr std::size_t kLearned = 64;

  // max_k u . p_k over a contact's unit wrenches, rounded upward for the exact ones: each
  // p_k within relative_error |p~_k| of its double, the dot product within gamma_dof
  // |u| |p~_k| (Higham; Cauchy-Schwarz bounds the sum of |u_j p_j|). -inf without rows.
  double support_up(const Prepared& p, const Direction& d) const {
    double h = -std::numeric_limits<double>::infinity();
    const double* x = p.unit.data();
    for (std::size_t k = 0; k < p.unit.size(); k += dof) {
      double s = 0;
      for (std::size_t j = 0; j < dof; ++j) s += d.u[j] * x[k + j];
      h = std::max(h, s);
    }
    if (p.unit.empty()) return h;
    return h + p.dot_error * d.norm_up * p.unit_norm * (1 + 1e-15) + 1e-300;
  }

  // `u` (dof entries) as a Direction at the current bar, its support that of the kept
  // contacts.
  Direction direction(const double* u) const {
    Direction d;
    double n2 = 0;
    for (std::size_t j = 0; j < dof; ++j) d.u[j] = u[j], n2 += u[j] * u[j];
    const double g = 1e-15 * static_cast<double>(dof + 2);
    const double len = std::sqrt(n2);
    d.norm_up = len * (1 + 4 * g);
    d.cut = std::sqrt(bar_eps2) * len * (1 - 4 * g) * (1 - 1e-12);
    d.support = support_up(kept, d);
    if (!(n2 > 0) || !std::isfinite(n2)) d.cut = -std::numeric_limits<double>::infinity();
    return d;
  }

  // One worker's findings.
  struct Share {
    GraspSynthesis result;
    std::vector<Grasp> kept;       // best N: a heap-free sorted list, at most N
    std::uint64_t unreported = 0;  // leaves not yet added to the progress
    // best N: closed subsets waiting for their exact quality, with an upper bound of epsilon
    struct Pending {
      std::vector<std::size_t> subset;
      double upper = 0;
    };
    std::vector<Pending> pending;
    // the bounded walk: the directions the local bound cut leaves along in this work item
    // (one first index), a ring of kLearned, `learned_total` ever added
    std::vector<Direction> learned;
    std::uint64_t learned_total = 0;
  };

  // A direction the local bound cut a leaf along, kept for the work item's later leaves
  // (its support then that of the kept contacts and the first index).
  void learn(Share& sh, const std::vector<double>& u, std::size_t first) const {
    Direction d = direction(u.data());
    if (!(d.cut > 0)) return;
    d.support = std::max(d.support, support_up(prepared[first], d));
    if (sh.learned.size() < kLearned) {
      sh.learned.push_back(d);
    } else {
      sh.learned[sh.learned_total % kLearned] = d;
    }
    ++sh.learned_total;
  }

  bool closed_exactly(const std::vector<std::size_t>& subset,
                      const std::vector<double>& u = {}) const {
    // no "any" contact: the wrench rows (each candidate's, built once) positively span, the
    // fast exact test; else the closure test over the choices
    bool any = kept.any;
    for (std::size_t i : subset) any = any || prepared[i].any;
    if (!any) {
      Matrix rows = kept.common;
      for (std::size_t i : subset)
        rows.insert(rows.end(), prepared[i].common.begin(), prepared[i].common.end());
      if (!u.empty()) {
        FloatRows approx = kept.common_f;
        for (std::size_t i : subset) approx.append(prepared[i].common_f);
        if (closed_halfspace_certificate(rows, approx, u)) return false;
      }
      return is_form_closed(rows, dof);
    }
    const Scene s = grasp_scene(base, cand, original(order, subset));
    if (!friction) return is_form_closed(s);
    const ForceClosure f = force_closure(s, closure);
    return f.determined && f.closed;
  }

  // The N-th best so far, when N are kept.
  const Grasp* threshold(const Share& sh) const {
    if (options.best == 0 || sh.kept.size() < options.best) return nullptr;
    return &sh.kept.back();
  }

  void keep(Share& sh, Grasp g) const {
    if (options.best == 0) {
      sh.kept.push_back(std::move(g));
      return;
    }
    const auto at = std::lower_bound(sh.kept.begin(), sh.kept.end(), g, better);
    if (at != sh.kept.end() && at->candidates == g.candidates) return;  // known (best_known)
    sh.kept.insert(at, std::move(g));
    if (sh.kept.size() > options.best) sh.kept.pop_back();
  }

  // The forces of the kept contacts and the subset positively span: the filter, else exact.
  bool forces_span(Share& sh, const std::vector<std::size_t>& subset) const {
    FloatRows rows = kept.forces_f;
    for (std::size_t i : subset) rows.append(prepared[i].forces_f);
    std::vector<double> u;
    if (options.filter) {
      const FilterVerdict v = positively_spans_filtered(rows, &u);
      if (v != FilterVerdict::unknown) {
        ++sh.result.float_decisions;
        return v == FilterVerdict::yes;
      }
    }
    ++sh.result.exact_decisions;
    Matrix exact = kept.forces;
    for (std::size_t i : subset)
      exact.insert(exact.end(), prepared[i].forces.begin(), prepared[i].forces.end());
    // on the boundary: an exact closed half-space holding every force, else the exact test
    if (!u.empty() && closed_halfspace_certificate(exact, rows, u)) return false;
    return is_form_closed(exact, point_dim(base.space));
  }

  // The line test (grasp_filter.hpp) certifies that the subset's wrenches miss a closed
  // half-space: spatial point contacts only, the kept contacts none or one.
  bool line_holds(const std::vector<std::size_t>& subset) const {
    const bool none_kept = kept.common.empty() && kept.levels_f.empty();
    if (!none_kept && !kept.line.usable) return false;
    std::vector<const PointRows*> points;
    if (!none_kept) points.push_back(&kept.line);
    for (std::size_t i : subset) {
      if (!prepared[i].line.usable) return false;
      points.push_back(&prepared[i].line);
    }
    return line_test(points) == FilterVerdict::no;
  }

  // Closure: every choice of the "any" contacts' normals positively spans (filtered, up to
  // 256 choices), else the exact test.
  // `edges` (the Coulomb model): the pyramid edges of each contact that closed it, when the
  // inscribed pyramids did not (left empty otherwise).
  bool closed(Share& sh, const std::vector<std::size_t>& subset,
              std::vector<std::size_t>* edges = nullptr) const {
    std::vector<double> u;  // without "any" contacts: the filter's direction when unknown
    if (options.filter && line_holds(subset)) {
      if (coulomb) return refined(sh, subset, edges);
      ++sh.result.float_decisions;
      return false;
    }
    if (options.filter) {
      FloatRows common = kept.common_f;
      std::vector<const std::vector<FloatRows>*> levels;
      for (const auto& l : kept.levels_f) levels.push_back(&l);
      for (std::size_t i : subset) {
        common.append(prepared[i].common_f);
        for (const auto& l : prepared[i].levels_f) levels.push_back(&l);
      }
      std::vector<std::size_t> choice(levels.size(), 0);
      bool known = true;
      for (std::size_t tried = 0; tried < 256; ++tried) {
        FloatRows rows = common;
        for (std::size_t k = 0; k < levels.size(); ++k) rows.append((*levels[k])[choice[k]]);
        const FilterVerdict v = positively_spans_filtered(rows, levels.empty() ? &u : nullptr);
        if (v == FilterVerdict::no) {
          if (coulomb) return refined(sh, subset, edges);
          ++sh.result.float_decisions;
          return false;
        }
        if (v == FilterVerdict::unknown) known = false;
        std::size_t k = 0;
        while (k < levels.size() && ++choice[k] == levels[k]->size()) choice[k++] = 0;
        if (k == levels.size()) {
          if (known) {
            ++sh.result.float_decisions;
            return true;
          }
          break;
        }
      }
    }
    if (coulomb) return refined(sh, subset, edges);
    ++sh.result.exact_decisions;
    return closed_exactly(subset, u);
  }

  // The Coulomb model, for a subset the inscribed pyramids' filter did not close: the
  // circumscribed pyramids in the filter (a rigorous "no" there is a "no" for the true
  // cones, which they hold), else the exact Coulomb test (which tries the inscribed
  // pyramids exactly first). Undetermined: counted, not closed.
  bool refined(Share& sh, const std::vector<std::size_t>& subset,
               std::vector<std::size_t>* edges) const {
    if (options.filter) {
      FloatRows common = kept.circ_common_f;
      std::vector<const std::vector<FloatRows>*> levels;
      for (const auto& l : kept.circ_levels_f) levels.push_back(&l);
      for (std::size_t i : subset) {
        common.append(prepared[i].circ_common_f);
        for (const auto& l : prepared[i].circ_levels_f) levels.push_back(&l);
      }
      std::vector<std::size_t> choice(levels.size(), 0);
      for (std::size_t tried = 0; tried < 256; ++tried) {
        FloatRows rows = common;
        for (std::size_t k = 0; k < levels.size(); ++k) rows.append((*levels[k])[choice[k]]);
        if (positively_spans_filtered(rows) == FilterVerdict::no) {
          ++sh.result.float_decisions;
          return false;
        }
        std::size_t k = 0;
        while (k < levels.size() && ++choice[k] == levels[k]->size()) choice[k++] = 0;
        if (k == levels.size()) break;
      }
    }
    ++sh.result.exact_decisions;
    ++sh.result.coulomb_exact;
    AnalysisOptions o = closure;
    o.friction_model = AnalysisOptions::FrictionModel::coulomb;
    const ForceClosure f = force_closure(grasp_scene(base, cand, original(order, subset)), o);
    if (!f.determined) {
      ++sh.result.coulomb_undetermined;
      return false;
    }
    if (f.closed && f.rounds > 1) {
      ++sh.result.coulomb_closed;
      if (edges) *edges = f.contact_edges;
    }
    return f.closed;
  }

  void count_leaf(Share& sh) const {
    ++sh.result.visited;
    if (++sh.unreported == 256) {
      if (progress) progress->add(sh.unreported);
      sh.unreported = 0;
    }
  }

  // `screened`: the walk's bitsets already applied the bar's directions.
  void leaf(Share& sh, const std::vector<std::size_t>& subset, bool screened = false) const {
    count_leaf(sh);
    if (!friction) {
      std::size_t rows = kept.rows;
      for (std::size_t i : subset) rows += prepared[i].rows;
      if (rows < dof + 1) {
        ++sh.result.pruned_by_count;
        return;
      }
    }
    if (barred && ((!screened && below_bar(subset)) || line_cut(subset, screened))) {
      ++sh.result.pruned_by_bound;
      return;
    }
    // the bar's float bounds before any decision (fixed directions and a local search from
    // the first pass's N-th best's weakest direction: the same in every share)
    std::vector<double> points;
    double error = 0;
    double upper = std::numeric_limits<double>::infinity();
    if (barred) {
      unit_points(subset, points, error);
      // (the screened leaves passed these directions in the walk's bitsets already)
      const double quick = screened ? std::numeric_limits<double>::infinity()
                                    : epsilon_directions_bound(points, dof, error, start_dir);
      if (quick * quick * (1 + 1e-12) < bar_eps2) {
        ++sh.result.pruned_by_bound;
        return;
      }
      std::vector<double> dir;
      upper = epsilon_local_bound(points, dof, error, start_dir, &dir);
      if (upper * upper * (1 + 1e-12) < bar_eps2) {
        if (screened && dir.size() == dof) learn(sh, dir, subset[0]);
        ++sh.result.pruned_by_bound;
        return;
      }
    }
    if (!forces_span(sh, subset)) {
      ++sh.result.pruned_by_forces;
      return;
    }
    ++sh.result.decided;
    std::vector<std::size_t> edges;
    if (!closed(sh, subset, &edges)) return;
    ++sh.result.closed;
    // a grasp the Coulomb refinement closed is measured on its own pyramids (the float
    // bounds below are of the inscribed ones)
    if (options.best == 0 || !float_quality || !options.filter || !edges.empty()) {
      measure(sh, subset, edges);
      return;
    }
    // best N: the quality's rigorous upper bounds first (fixed directions, then a local
    // search on the polar); what passes waits in a batch, measured best bound first, so the
    // N-th best rises early and the rest is cut without an exact hull
    if (!barred) unit_points(subset, points, error);
    if (const Grasp* t = threshold(sh)) {
      const double b = cut_below(*t);
      if (upper * upper * (1 + 1e-12) < b) return;
      if (!barred || b > bar_eps2) {
        const double quick = epsilon_directions_bound(points, dof, error, start_of(*t));
        if (quick * quick * (1 + 1e-12) < b) return;
        upper = std::min(upper, epsilon_local_bound(points, dof, error, start_of(*t)));
        if (upper * upper * (1 + 1e-12) < b) return;
      }
    } else if (!barred) {
      upper = epsilon_local_bound(points, dof, error, std::vector<double>(dof, 1));
    }
    sh.pending.push_back({subset, upper});
    // a large batch, measured best bound first: few exact hulls before the N-th best is
    // high (what waits at the time limit is left out, so not unbounded)
    if (sh.pending.size() >= 4096) flush(sh);
  }

  // The N-th best's weakest direction, where a bound starts (ones when it has none: another
  // process's, passed without it).
  std::vector<double> start_of(const Grasp& t) const {
    if (t.quality.weakest_direction.size() == dof) return t.quality.weakest_direction;
    return std::vector<double>(dof, 1);
  }

  // epsilon^2 of the N-th best, rounded down a little: a bound below it cuts.
  static double cut_below(const Grasp& t) {
    return t.quality.epsilon_squared.get_d() * (1 - 1e-14);
  }

  void unit_points(const std::vector<std::size_t>& subset, std::vector<double>& points,
                   double& error) const {
    points = kept.unit;
    error = kept.relative_error;
    for (std::size_t i : subset) {
      points.insert(points.end(), prepared[i].unit.begin(), prepared[i].unit.end());
      error = std::max(error, prepared[i].relative_error);
    }
  }

  // The exact quality of a closed subset, kept if it is among the N best.
  void measure(Share& sh, const std::vector<std::size_t>& subset,
               const std::vector<std::size_t>& edges = {}) const {
    const std::vector<std::size_t> indices = original(order, subset);
    QualityOptions q;
    q.frame = frame;
    q.analysis = options.analysis;
    q.analysis.friction_model = AnalysisOptions::FrictionModel::pyramid;
    q.edges = edges;
    keep(sh, Grasp{indices, epsilon_quality(grasp_scene(base, cand, indices), q)});
  }

  // The batch, best upper bound first: each still above the N-th best is bounded by the
  // float hull, then measured exactly.
  void flush(Share& sh) const {
    std::vector<Share::Pending> batch = std::move(sh.pending);
    sh.pending.clear();
    std::stable_sort(batch.begin(), batch.end(),
                     [](const auto& a, const auto& b) { return a.upper > b.upper; });
    for (const Share::Pending& p : batch) {
      if (const Grasp* t = threshold(sh)) {
        const double bar = cut_below(*t);
        if (p.upper * p.upper * (1 + 1e-12) < bar) break;  // and every later one
        std::vector<double> points;
        double error = 0;
        unit_points(p.subset, points, error);
        const double local = epsilon_local_bound(points, dof, error, start_of(*t));
        if (local * local * (1 + 1e-12) < bar) continue;
        const EpsilonBound b = epsilon_upper_bound(points, dof, error);
        if (b.upper * b.upper * (1 + 1e-12) < bar) continue;
      }
      measure(sh, p.subset);
    }
  }

  // The bar and the directions (see `barred`): up to `draws` subsets drawn by
  // sample_subsets() from the options' seed, the closed ones bounded by the float hull and
  // measured exactly best bound first until the N-th best is above every bound left.
  void set_bar(const std::vector<std::vector<std::size_t>>& drawn) {
    // the Coulomb model: no bar (its supports are the inscribed pyramids', no bound of a
    // grasp the refinement closes)
    if (options.best == 0 || !float_quality || !options.filter || !options.prune || coulomb) return;
    Share scratch;
    std::vector<Share::Pending> closed_ones;
    for (const auto& subset : drawn) {
      check_time_limit("grasp synthesis");
      if (!forces_span(scratch, subset) || !closed(scratch, subset)) continue;
      std::vector<double> points;
      double error = 0;
      unit_points(subset, points, error);
      closed_ones.push_back({subset, epsilon_upper_bound(points, dof, error).upper});
    }
    std::stable_sort(closed_ones.begin(), closed_ones.end(),
                     [](const auto& a, const auto& b) { return a.upper > b.upper; });
    for (const Share::Pending& p : closed_ones) {
      if (const Grasp* t = threshold(scratch))
        if (p.upper * p.upper * (1 + 1e-12) < cut_below(*t)) break;
      measure(scratch, p.subset);
    }
    // the directions: the axes both ways, force-only and moment-only diagonals, the first
    // pass's weakest directions, and fixed pseudo-random ones (a 64-bit Mersenne twister,
    // raw outputs: the same everywhere)
    std::vector<double> dirs;
    const auto add = [&](std::vector<double> u) {
      double n2 = 0;
      for (double x : u) n2 += x * x;
      if (!(n2 > 0) || !std::isfinite(n2)) return;
      dirs.insert(dirs.end(), u.begin(), u.end());
    };
    for (std::size_t j = 0; j < dof; ++j)
      for (double sign : {1.0, -1.0}) {
        std::vector<double> u(dof, 0);
        u[j] = sign;
        add(u);
      }
    const std::size_t half = dof / 2;
    if (dof == 6)
      for (std::size_t block = 0; block < 2; ++block)
        for (int signs = 0; signs < 8; ++signs) {
          std::vector<double> u(dof, 0);
          for (std::size_t j = 0; j < half; ++j)
            u[block * half + j] = (signs >> j) & 1 ? -1.0 : 1.0;
          add(u);
        }
    for (const Grasp& g : scratch.kept)
      if (g.quality.weakest_direction.size() == dof) add(g.quality.weakest_direction);
    std::mt19937_64 rng(0x29);
    while (dirs.size() < 160 * dof) {
      std::vector<double> u(dof);
      for (double& x : u) x = static_cast<double>(rng() >> 11) * 0x1p-52 - 1.0;
      add(u);
    }
    directions = dirs.size() / dof;
    const double g = 1e-15 * static_cast<double>(dof + 2);
    for (std::size_t q = 0; q < directions; ++q) {
      double n2 = 0;
      for (std::size_t j = 0; j < dof; ++j) n2 += dirs[q * dof + j] * dirs[q * dof + j];
      direction_scale.push_back((1 + 4 * g) / (std::sqrt(n2) * (1 - 4 * g)));
    }
    if (!kept.unit.empty())
      kept_support = support_values(kept.unit, dof, kept.relative_error, dirs);
    for (const Prepared& p : prepared) {
      const std::vector<double> h = support_values(p.unit, dof, p.relative_error, dirs);
      support.insert(support.end(), h.begin(), h.end());
    }
    line_bound = dof == 6;
    bounded = true;
    start_dir = std::vector<double>(dof, 1);
    if (const Grasp* w = threshold(scratch)) start_dir = start_of(*w);
    best_known = scratch.kept;
    const Grasp* t = threshold(scratch);
    raise_bar(t ? cut_below(*t) : 0.0);
  }

  // The number of K-subsets below a node with `chosen` picked and candidates from `next` on.
  std::uint64_t below(std::size_t chosen, std::size_t next) const {
    const std::size_t left = prepared.size() - next, need = options.fingers - chosen;
    if (need > left) return 0;
    Integer b;
    mpz_bin_uiui(b.get_mpz_t(), left, need);
    return b.get_ui();
  }

  // Branch pruning (issue 29, item 3): the forces (or the wrenches, every "any" normal's
  // included) of the kept contacts, the chosen ones and every candidate still to come lie in
  // one open half-space (the filter's separation, rigorous), so no subset below positively
  // spans them.
  bool misses_below(const std::vector<std::size_t>& subset, std::size_t next,
                    FloatRows Prepared::*what, std::size_t most) const {
    if (!options.filter || !options.prune) return false;
    const std::size_t n = prepared.size();
    std::size_t count = (kept.*what).rows();
    for (std::size_t i : subset) count += (prepared[i].*what).rows();
    for (std::size_t i = next; i < n; ++i) count += (prepared[i].*what).rows();
    if (count > most) return false;  // the LP would cost more than it saves
    FloatRows rows = kept.*what;
    for (std::size_t i : subset) rows.append(prepared[i].*what);
    for (std::size_t i = next; i < n; ++i) rows.append(prepared[i].*what);
    return positively_spans_filtered(rows) == FilterVerdict::no;
  }

  // The bounded walk's last finger: candidates from `next` on that pass every fixed
  // direction in `weak`, then every direction the prefix (the kept contacts and the chosen
  // ones) fails of two kinds: the pure moments about the line through two of its contacts
  // (line_cut(); the prefix's support there is about 0, so the last candidate alone must
  // reach the bar), and the directions the local bound cut this work item's earlier leaves
  // along (learned: the leaves of one first index have nearby weak directions). Each only
  // cuts a subset whose support along it is below the bar, rigorously; the work item's own
  // leaves alone decide what it learns, so the counts do not depend on the threads.
  void last_finger(Share& sh, std::vector<std::size_t>& subset, std::size_t next,
                   const std::vector<std::uint16_t>& weak) const {
    const std::size_t n = prepared.size();
    std::vector<std::uint64_t> ok(words, ~std::uint64_t{0});
    for (std::uint16_t q : weak)
      for (std::size_t w = next / 64; w < words; ++w) ok[w] &= strong[q * words + w];
    std::vector<Direction> screens;
    const auto prefix_support = [&](Direction& d, std::size_t from) {
      for (std::size_t k = from; k < subset.size(); ++k)
        d.support = std::max(d.support, support_up(prepared[subset[k]], d));
      if (d.support < d.cut) screens.push_back(d);
    };
    if (line_bound)
      for (std::size_t a = 0; a < subset.size(); ++a)
        for (std::size_t b = a + 1; b < subset.size(); ++b) {
          const Prepared& pa = prepared[subset[a]];
          const Prepared& pb = prepared[subset[b]];
          if (!pa.has_point || !pb.has_point) continue;
          const auto& ya = pa.point;
          const double d[3] = {pb.point[0] - ya[0], pb.point[1] - ya[1], pb.point[2] - ya[2]};
          for (double sign : {1.0, -1.0}) {
            const double u[6] = {sign * (ya[1] * d[2] - ya[2] * d[1]),
                                 sign * (ya[2] * d[0] - ya[0] * d[2]),
                                 sign * (ya[0] * d[1] - ya[1] * d[0]),
                                 sign * d[0],
                                 sign * d[1],
                                 sign * d[2]};
            Direction x = direction(u);
            x.line = true;
            prefix_support(x, 0);
          }
        }
    std::uint64_t synced = 0;
    const auto sync = [&]() {
      if (synced == sh.learned_total) return;
      // the directions learned since (the ring holds the newest kLearned)
      const std::uint64_t from = std::max<std::uint64_t>(
          synced, sh.learned_total > kLearned ? sh.learned_total - kLearned : 0);
      for (std::uint64_t t = from; t < sh.learned_total; ++t) {
        Direction x = sh.learned[t % kLearned];
        prefix_support(x, 1);
      }
      synced = sh.learned_total;
    };
    std::uint64_t taken = 0;
    for (std::size_t w = next / 64; w < words; ++w) {
      std::uint64_t bits = ok[w];
      if (w == next / 64) bits &= ~std::uint64_t{0} << (next % 64);
      while (bits != 0) {
        const std::size_t i = w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits));
        bits &= bits - 1;
        if (i >= n) break;
        sync();
        bool cut = false;
        for (std::size_t k = 0; k < screens.size(); ++k)
          if (support_up(prepared[i], screens[k]) < screens[k].cut) {
            ++(screens[k].line ? sh.result.cut_by_lines : sh.result.cut_by_learned);
            // what cut one candidate often cuts the next: tried first
            std::swap(screens[k], screens[0]);
            cut = true;
            break;
          }
        if (cut) continue;
        ++taken;
        subset.push_back(i);
        check_time_limit("grasp synthesis");
        leaf(sh, subset, true);
        subset.pop_back();
      }
    }
    const std::uint64_t cut = (n - next) - taken;
    sh.result.pruned_by_bound += cut;
    sh.result.pruned_in_branches += cut;
    if (cut == n - next) ++sh.result.bound_branches;
    if (progress) progress->add(cut);
  }

  // `weak`: the bar's directions that neither the kept contacts nor the chosen ones pass
  // (when barred).
  void dfs(Share& sh, std::vector<std::size_t>& subset, std::size_t next,
           const std::vector<std::uint16_t>& weak) const {
    check_time_limit("grasp synthesis");
    if (subset.size() == 1) sh.learned.clear(), sh.learned_total = 0;
    if (subset.size() == options.fingers) {
      leaf(sh, subset);
      return;
    }
    if (!subset.empty() && below(subset.size(), next) > 1) {
      const bool forces = misses_below(subset, next, &Prepared::forces_f, 512);
      if (forces || misses_below(subset, next, &Prepared::all_f, 128)) {
        const std::uint64_t cut = below(subset.size(), next);
        (forces ? sh.result.pruned_by_forces : sh.result.pruned_by_wrenches) += cut;
        sh.result.pruned_in_branches += cut;
        ++sh.result.pruned_branches;
        if (progress) progress->add(cut);
        return;
      }
    }
    const std::size_t n = prepared.size();
    const std::size_t need = options.fingers - subset.size();
    if (!barred) {
      for (std::size_t i = next; i + need <= n; ++i) {
        subset.push_back(i);
        dfs(sh, subset, i + 1, weak);
        subset.pop_back();
      }
      return;
    }
    // the bound on the whole branch: along a weak direction, some candidate still to come
    // must pass
    for (std::uint16_t q : weak)
      if (last_strong[q] <= next) {
        const std::uint64_t cut = below(subset.size(), next);
        sh.result.pruned_by_bound += cut;
        sh.result.pruned_in_branches += cut;
        ++sh.result.bound_branches;
        if (progress) progress->add(cut);
        return;
      }
    if (need == 1) {
      last_finger(sh, subset, next, weak);
      return;
    }
    std::vector<std::uint16_t> still;
    for (std::size_t i = next; i + need <= n; ++i) {
      still.clear();
      for (std::uint16_t q : weak)
        if (!((strong[q * words + i / 64] >> (i % 64)) & 1)) still.push_back(q);
      subset.push_back(i);
      dfs(sh, subset, i + 1, still);
      subset.pop_back();
    }
  }
};

}  // namespace

Scene grasp_scene(const Scene& base, const Candidates& c, const std::vector<std::size_t>& subset) {
  Scene s = base;
  for (std::size_t i : subset)
    for (const Contact& k : c.contacts.at(i)) s.contacts.push_back(k);
  return s;
}

QualityFrame grasp_frame(const QualityFrame& base, const Candidates& c) {
  QualityFrame f = base;
  if (!f.centroid && !c.centroid.empty()) f.centroid = c.centroid;
  if (f.vertices.empty()) f.vertices = c.object_vertices;
  if (f.torque_scale || f.vertices.size() < 2) return f;
  // only a vertex farthest from the centroid: it alone sets the torque scale (the same
  // scale, exactly, for every grasp measured, without a pass over the object's vertices)
  const std::size_t k = f.vertices[0].size();
  if (f.centroid && f.centroid->size() != k) return f;
  Rational far = -1;
  std::size_t at = 0;
  for (std::size_t v = 0; v < f.vertices.size(); ++v) {
    if (f.vertices[v].size() != k) return f;
    Rational d2 = 0;
    for (std::size_t i = 0; i < k; ++i) {
      const Rational x = f.centroid ? f.vertices[v][i] - (*f.centroid)[i] : f.vertices[v][i];
      d2 += x * x;
    }
    if (d2 > far) far = d2, at = v;
  }
  f.vertices = {f.vertices[at]};
  return f;
}

std::vector<Grasp> merge_best(std::vector<Grasp> grasps, std::size_t best) {
  std::sort(grasps.begin(), grasps.end(), better);
  grasps.erase(
      std::unique(grasps.begin(), grasps.end(),
                  [](const Grasp& a, const Grasp& b) { return a.candidates == b.candidates; }),
      grasps.end());
  if (best > 0 && grasps.size() > best) grasps.resize(best);
  return grasps;
}

GraspSynthesis merge_shares(std::vector<GraspSynthesis> shares, std::size_t best) {
  GraspSynthesis out;
  if (shares.empty()) return out;
  out.friction = shares[0].friction;
  out.fingers = shares[0].fingers;
  out.candidates = shares[0].candidates;
  out.subsets = shares[0].subsets;
  out.exhaustive = shares[0].exhaustive;
  out.sampled = shares[0].sampled;
  out.coulomb = shares[0].coulomb;
  for (GraspSynthesis& s : shares) {
    add_counts(out, s);
    for (Grasp& g : s.grasps) out.grasps.push_back(std::move(g));
  }
  out.grasps = merge_best(std::move(out.grasps), best);
  return out;
}

// Dex-Net's way (Mahler et al. 2017): a first finger uniformly at random; on every other draw
// (every draw for 2 fingers) the second where the line from the first along its force (its
// first normal) leaves the object within the friction cone of both (antipodal: among the
// candidates whose direction from the first is within atan(mu) of both forces, one at
// random; none: the best aligned); every further finger at random among the candidates
// whose force opposes the sum of the forces chosen (normal-cone sampling), else any. Repeats are
// drawn once. A 64-bit Mersenne twister from `seed`, its raw outputs reduced modulo, so the
// same seed draws the same subsets everywhere.
std::vector<std::vector<std::size_t>> sample_subsets(const Candidates& c, const GraspOptions& o) {
  const std::size_t n = c.points.size();
  std::vector<std::array<double, 3>> x(n), f(n);
  double mu = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < c.points[i].size() && k < 3; ++k) x[i][k] = c.points[i][k].get_d();
    f[i] = {0, 0, 0};
    if (!c.contacts[i].empty()) {
      const Contact& k0 = c.contacts[i][0];
      double len = 0;
      for (std::size_t k = 0; k < k0.normals[0].size() && k < 3; ++k) {
        f[i][k] = k0.normals[0][k].get_d();
        len += f[i][k] * f[i][k];
      }
      if (len > 0)
        for (double& v : f[i]) v /= std::sqrt(len);
      if (k0.friction) mu = std::max(mu, k0.friction->get_d());
    }
  }
  const double cosine = std::cos(std::atan(mu > 0 ? mu : 0.5));
  const auto along = [&](std::size_t a, std::size_t b) {  // cos of (x_b - x_a, f_a)
    double d[3], len = 0, dot = 0;
    for (int k = 0; k < 3; ++k) d[k] = x[b][k] - x[a][k], len += d[k] * d[k];
    if (!(len > 0)) return -1.0;
    for (int k = 0; k < 3; ++k) dot += d[k] * f[a][k];
    return dot / std::sqrt(len);
  };
  // The antipodal partners of a first finger depend on it alone: found once per first
  // finger (the same draws, n times fewer pairs tried).
  struct Partners {
    bool found = false;
    std::vector<std::size_t> good;
    std::size_t best = 0;
  };
  std::vector<Partners> partners(n);
  const auto partners_of = [&](std::size_t a) -> const Partners& {
    Partners& p = partners[a];
    if (p.found) return p;
    p.found = true;
    p.best = n;
    double best_cos = -2;
    for (std::size_t b = 0; b < n; ++b) {
      if (b == a) continue;
      const double ca = along(a, b), cb = along(b, a);
      if (ca >= cosine && cb >= cosine) p.good.push_back(b);
      if (std::min(ca, cb) > best_cos) best_cos = std::min(ca, cb), p.best = b;
    }
    return p;
  };
  std::mt19937_64 rng(o.seed);
  std::set<std::vector<std::size_t>> seen;
  std::vector<std::vector<std::size_t>> out;
  std::vector<char> used(n, 0);
  std::vector<std::size_t> pick, good;
  for (std::uint64_t s = 0; s < o.sample; ++s) {
    if (s % 256 == 0) check_time_limit("grasp sampling");
    for (std::size_t i : pick) used[i] = 0;
    pick.assign(1, static_cast<std::size_t>(rng() % n));
    used[pick[0]] = 1;
    if (o.fingers >= 2 && (o.fingers == 2 || s % 2 == 0)) {
      const Partners& p = partners_of(pick[0]);
      const std::size_t b = p.good.empty() ? p.best : p.good[rng() % p.good.size()];
      if (b == n) continue;
      pick.push_back(b);
      used[b] = 1;
    }
    while (pick.size() < o.fingers) {
      double m[3] = {0, 0, 0};
      for (std::size_t i : pick)
        for (int k = 0; k < 3; ++k) m[k] += f[i][k];
      // branch-free over the candidates (the same sums in the same order as one by one)
      good.resize(n);
      std::size_t count = 0;
      for (std::size_t b = 0; b < n; ++b) {
        const double dot = f[b][0] * m[0] + f[b][1] * m[1] + f[b][2] * m[2];
        good[count] = b;
        count += dot < 0 && !used[b] ? 1 : 0;
      }
      good.resize(count);
      std::size_t b = n;
      if (!good.empty()) {
        b = good[rng() % good.size()];
      } else {
        for (std::size_t i = 0; i < n; ++i)
          if (!used[i]) good.push_back(i);
        if (good.empty()) break;
        b = good[rng() % good.size()];
      }
      pick.push_back(b);
      used[b] = 1;
    }
    if (pick.size() != o.fingers) continue;
    std::vector<std::size_t> sorted = pick;
    std::sort(sorted.begin(), sorted.end());
    if (seen.insert(sorted).second) out.push_back(std::move(sorted));
  }
  return out;
}

// The first indices in [lo, hi) of one share: by their subsets below, largest first, each to
// the least loaded part.
std::vector<std::size_t> share_of(std::size_t n, std::size_t fingers, std::size_t part,
                                  std::size_t parts, std::size_t lo = 0,
                                  std::size_t hi = std::numeric_limits<std::size_t>::max()) {
  std::vector<std::pair<Integer, std::size_t>> items;
  for (std::size_t i = lo; i < hi && i + fingers <= n; ++i) {
    Integer b;
    mpz_bin_uiui(b.get_mpz_t(), n - i - 1, fingers - 1);
    items.emplace_back(b, i);
  }
  std::stable_sort(items.begin(), items.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<Integer> load(parts, Integer(0));
  std::vector<std::size_t> mine;
  for (const auto& [weight, first] : items) {
    std::size_t at = 0;
    for (std::size_t p = 1; p < parts; ++p)
      if (load[p] < load[at]) at = p;
    load[at] += weight;
    if (at == part) mine.push_back(first);
  }
  std::sort(mine.begin(), mine.end());
  return mine;
}

// The blocks of the exhaustive walk with best N: runs of first indices [lo, hi), each of at
// least 1/64 of the subsets (but the last), between which the bar rises. They depend on n
// and K alone, not on the threads or the shares.
std::vector<std::pair<std::size_t, std::size_t>> walk_blocks(std::size_t n, std::size_t fingers) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  if (fingers > n) return out;
  Integer total, acc = 0;
  mpz_bin_uiui(total.get_mpz_t(), n, fingers);
  std::size_t lo = 0;
  for (std::size_t i = 0; i + fingers <= n; ++i) {
    Integer b;
    mpz_bin_uiui(b.get_mpz_t(), n - i - 1, fingers - 1);
    acc += b;
    if (acc * 64 >= total || i + fingers == n) {
      out.emplace_back(lo, i + 1);
      lo = i + 1;
      acc = 0;
    }
  }
  return out;
}

GraspSynthesis synthesize_grasps(const Scene& base, const QualityFrame& frame, const Candidates& c,
                                 const GraspOptions& options) {
  const std::size_t n = c.points.size();
  if (options.fingers < 1) throw InputError(option_key("fingers") + ": expected at least 1 finger");
  if (options.fingers > n)
    throw InputError(option_key("fingers", std::to_string(options.fingers)) + ": only " +
                     std::to_string(n) + " candidates");
  if (options.parts == 0 || options.part >= options.parts)
    throw InputError("grasp synthesis: share " + std::to_string(options.part) + " of " +
                     std::to_string(options.parts));
  Integer total;
  mpz_bin_uiui(total.get_mpz_t(), n, options.fingers);
  // the budget may override the options' limit (budget.hpp: limits by option key)
  const std::uint64_t max_subsets = current_budget().limit("max_subsets", options.max_subsets);
  if (options.sample == 0 && total > max_subsets)
    throw LimitError("grasp synthesis: C(" + std::to_string(n) + ", " +
                     std::to_string(options.fingers) + ") = " + total.get_str() +
                     " subsets, more than " + std::to_string(max_subsets) + " (" +
                     option_key("max_subsets") + "); raise it, or use fewer candidates");
  const QualityFrame grasps_frame = grasp_frame(frame, c);
  Walk walk(base, c, options, grasps_frame);
  walk.dof = dof(base.space);
  Scene all = grasp_scene(base, c, {});
  for (const auto& k : c.contacts)
    for (const Contact& x : k) all.contacts.push_back(x);
  validate(all);
  walk.friction = has_friction(all);
  walk.closure = options.analysis;
  walk.closure.friction_model = AnalysisOptions::FrictionModel::pyramid;
  walk.coulomb = walk.friction && base.space == Space::spatial &&
                 options.friction_model == AnalysisOptions::FrictionModel::coulomb;
  // Per-candidate work once (issue 29, item 1), in the walk's order: by the first normal's
  // height along a fixed direction, so that the candidates still to come face one way and
  // whole branches miss a half-space.
  const FloatFrame ff = float_frame(grasps_frame, base.space);
  walk.kept = prepare(base, base.contacts, ff, walk.coulomb);
  std::vector<Prepared> by_index;
  std::vector<double> height(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    check_time_limit("grasp synthesis");
    by_index.push_back(prepare(base, c.contacts[i], ff, walk.coulomb));
    const std::vector<double> g = {0.8017837257372732, 0.5345224838248488, 0.2672612419124244};
    if (!c.contacts[i].empty()) {
      const auto& nv = c.contacts[i][0].normals[0];
      double len = 0, h = 0;
      for (std::size_t k = 0; k < nv.size(); ++k) {
        len += nv[k].get_d() * nv[k].get_d();
        h += nv[k].get_d() * g[k];
      }
      height[i] = len > 0 ? h / std::sqrt(len) : 0;
    }
  }
  walk.order.resize(n);
  for (std::size_t i = 0; i < n; ++i) walk.order[i] = i;
  if (options.prune)
    std::stable_sort(walk.order.begin(), walk.order.end(),
                     [&](std::size_t a, std::size_t b) { return height[a] > height[b]; });
  for (std::size_t i : walk.order) walk.prepared.push_back(std::move(by_index[i]));
  walk.float_quality = !walk.kept.any && !walk.kept.soft &&
                       (base.contacts.empty() || !walk.kept.unit.empty()) && ff.usable;
  for (const Prepared& p : walk.prepared)
    walk.float_quality = walk.float_quality && !p.unit.empty();
  // Work items: the first index, in the caller's share (a balanced split, issue 29 item 8);
  // or, sampling, the subsets drawn
  std::vector<std::size_t> firsts;
  std::vector<std::vector<std::size_t>> drawn;
  std::uint64_t mine = 0;
  std::vector<std::size_t> at(n);  // candidate index -> walk index
  for (std::size_t i = 0; i < n; ++i) at[walk.order[i]] = i;
  const auto in_walk_order = [&at](const std::vector<std::size_t>& subset) {
    std::vector<std::size_t> w;
    w.reserve(subset.size());
    for (std::size_t i : subset) w.push_back(at[i]);
    std::sort(w.begin(), w.end());
    return w;
  };
  if (options.sample > 0) {
    const std::vector<std::vector<std::size_t>> sampled = sample_subsets(c, options);
    for (std::size_t k = options.part; k < sampled.size(); k += options.parts)
      drawn.push_back(in_walk_order(sampled[k]));
    mine = drawn.size();
  } else {
    firsts = share_of(n, options.fingers, options.part, options.parts);
    for (std::size_t i : firsts) mine += walk.below(1, i + 1);
  }
  // the first pass's draws (walk indices), for the bar of best N
  std::vector<std::vector<std::size_t>> first_draws;
  if (options.best > 0 && walk.float_quality && options.filter && options.prune && !walk.coulomb) {
    GraspOptions first = options;
    // at most a tenth of the subsets: on small searches the pass would cost more than it cuts
    // (40 candidates, 9,880 subsets: 4,000 draws made --best 3 half as slow again)
    first.sample = std::min<std::uint64_t>(4000, total.fits_ulong_p() ? total.get_ui() / 10 : 4000);
    if (first.sample > 0)
      for (const auto& d : sample_subsets(c, first)) first_draws.push_back(in_walk_order(d));
  }
  std::vector<Walk::Share> shares(
      workers(options.sample > 0 ? drawn.size() : firsts.size(), options.threads));
  const ProgressStage progress("grasp synthesis", mine);
  walk.progress = &progress;
  // Every count is a function of the subset or the branch and the block's bar alone, so the
  // same for any number of threads and shares; the quality's threshold within a block is a
  // worker's own, but it only skips grasps below an exact N-th best, so the best N are the
  // same too.
  bool stopped = false;
  std::string why;
  const auto timed_out = [] {
    try {
      current_budget().check("grasp synthesis");
    } catch (const LimitError&) {
      return true;
    }
    return false;
  };
  // the time limit: the best grasps so far (each decided and measured exactly), marked
  // incomplete; any other limit is an error
  try {
    walk.set_bar(first_draws);
  } catch (const LimitError&) {
    if (!timed_out()) throw;
    stopped = true;
  }
  const auto first_weak = [&walk](std::size_t i) {
    std::vector<std::uint16_t> weak;
    if (walk.barred)
      for (std::uint16_t q : walk.kept_weak)
        if (!((walk.strong[q * walk.words + i / 64] >> (i % 64)) & 1)) weak.push_back(q);
    return weak;
  };
  bool blocked = false;  // the bounded walk: the results are walk.best_known
  std::uint64_t raised = 0;
  if (options.sample == 0 && walk.bounded) {
    // the bounded walk: block by block, the bar raised between blocks to the N-th best of
    // all found so far (every share's, by options.exchange)
    blocked = true;
    for (const auto& [lo, hi] : walk_blocks(n, options.fingers)) {
      const std::vector<std::size_t> items =
          share_of(n, options.fingers, options.part, options.parts, lo, hi);
      if (!stopped) try {
          parallel_for(items.size(), options.threads, [&](std::size_t k, std::size_t worker) {
            std::vector<std::size_t> subset{items[k]};
            walk.dfs(shares[worker], subset, items[k] + 1, first_weak(items[k]));
          });
          parallel_for(shares.size(), options.threads,
                       [&](std::size_t k, std::size_t) { walk.flush(shares[k]); });
        } catch (const LimitError&) {
          if (!timed_out()) throw;
          stopped = true;
        }
      std::vector<Grasp> best = walk.best_known;
      for (const Walk::Share& sh : shares) best.insert(best.end(), sh.kept.begin(), sh.kept.end());
      best = merge_best(std::move(best), options.best);
      bool any_stopped = stopped;
      if (options.exchange) any_stopped = options.exchange(best, stopped);
      walk.best_known = best;
      for (Walk::Share& sh : shares) {
        sh.kept = best;
        sh.pending.clear();
      }
      if (best.size() == options.best) {
        const double b = Walk::cut_below(best.back());
        if (b > walk.bar_eps2) {
          walk.raise_bar(b);
          ++raised;
        }
      }
      if (any_stopped) {
        stopped = true;
        break;
      }
    }
  } else if (!stopped) {
    try {
      if (options.sample > 0) {
        parallel_for(drawn.size(), options.threads, [&](std::size_t k, std::size_t worker) {
          check_time_limit("grasp synthesis");
          walk.leaf(shares[worker], drawn[k]);
        });
      } else {
        parallel_for(firsts.size(), options.threads, [&](std::size_t k, std::size_t worker) {
          std::vector<std::size_t> subset{firsts[k]};
          walk.dfs(shares[worker], subset, firsts[k] + 1, first_weak(firsts[k]));
        });
      }
      parallel_for(shares.size(), options.threads,
                   [&](std::size_t k, std::size_t) { walk.flush(shares[k]); });
    } catch (const LimitError&) {
      if (!timed_out()) throw;
      stopped = true;
    }
  }
  if (stopped) why = "stopped at the time limit";
  std::vector<GraspSynthesis> results;
  for (Walk::Share& s : shares) {
    s.result.grasps = blocked ? std::vector<Grasp>{} : std::move(s.kept);
    results.push_back(std::move(s.result));
  }
  if (blocked) {
    GraspSynthesis known;
    known.grasps = walk.best_known;
    known.bar_raised = raised;
    results.push_back(std::move(known));
  }
  GraspSynthesis out = merge_shares(std::move(results), options.best);
  out.friction = walk.friction;
  out.coulomb = walk.coulomb;
  out.fingers = options.fingers;
  out.candidates = n;
  out.subsets = total;
  if (stopped) {
    out.complete = false;
    out.stopped = why;
  }
  if (options.sample > 0) {
    out.exhaustive = false;
    out.sampled = options.sample;
  }
  return out;
}

}  // namespace polycone::synthesis
