#include "polycone/synthesis/grasp.hpp"

#include <algorithm>

#include "polycone/analysis/forces.hpp"
#include "polycone/analysis/form_closure_test.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/core/parallel.hpp"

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
std::size_t rows_per_choice(const Scene& s) {
  std::size_t rows = 0;
  for (const Contact& c : s.contacts) rows += c.combine == Combine::any ? 1 : c.normals.size();
  return rows;
}

// The forces the contacts can apply positively span R^2 or R^3: the friction cones' edges
// (the normals without friction), every normal of an "any" contact.
bool forces_span(const Scene& s) {
  const std::size_t d = point_dim(s.space);
  Matrix rows;
  for (const Contact& c : s.contacts)
    for (const auto& n : c.normals) {
      if (c.friction && *c.friction > 0) {
        for (const auto& e : friction_edges(s.space, n, *c.friction, s.edges_of(c)))
          rows.push_back(primitive_integer_vector(e));
      } else {
        rows.push_back(primitive_integer_vector(n));
      }
    }
  return is_form_closed(rows, d);
}

struct Walk {
  const Scene& base;
  const Candidates& cand;
  const GraspOptions& options;
  const QualityFrame& frame;
  bool friction = false;
  std::size_t dof = 0;
  AnalysisOptions closure;  // the closure test's options

  // One worker's findings.
  struct Share {
    GraspSynthesis result;
    std::vector<Grasp> kept;  // best N: a heap-free sorted list, at most N
  };

  bool closed(const Scene& s) const {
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
    sh.kept.insert(at, std::move(g));
    if (sh.kept.size() > options.best) sh.kept.pop_back();
  }

  void leaf(Share& sh, const std::vector<std::size_t>& subset) const {
    const Scene s = grasp_scene(base, cand, subset);
    if (!friction && rows_per_choice(s) < dof + 1) {
      ++sh.result.pruned_by_count;
      return;
    }
    if (!forces_span(s)) {
      ++sh.result.pruned_by_forces;
      return;
    }
    ++sh.result.decided;
    if (!closed(s)) return;
    ++sh.result.closed;
    QualityOptions q;
    q.frame = frame;
    q.analysis = options.analysis;
    q.analysis.friction_model = AnalysisOptions::FrictionModel::pyramid;
    keep(sh, Grasp{subset, epsilon_quality(s, q)});
  }

  // Adds one work item's counts and grasps to a worker's.
  void absorb(Share& into, Share&& item) const {
    add_counts(into.result, item.result);
    for (Grasp& g : item.kept) keep(into, std::move(g));
  }

  // The number of K-subsets below a node with `chosen` picked and candidates from `next` on.
  std::uint64_t below(std::size_t chosen, std::size_t next) const {
    const std::size_t left = cand.points.size() - next, need = options.fingers - chosen;
    if (need > left) return 0;
    Integer b;
    mpz_bin_uiui(b.get_mpz_t(), left, need);
    return b.get_ui();
  }

  // An upper bound of epsilon over every K-subset below the node: epsilon of all the
  // candidates it may still take, "any" contacts pressing all their normals.
  bool bound_below(const Share& sh, std::vector<std::size_t>& subset, std::size_t next) const {
    const Grasp* t = threshold(sh);
    if (!t || below(subset.size(), next) < 16) return false;  // not worth a hull
    std::vector<std::size_t> all = subset;
    for (std::size_t i = next; i < cand.points.size(); ++i) all.push_back(i);
    if (all.size() > 24) return false;  // the hull would cost more than the branch
    Scene s = grasp_scene(base, cand, all);
    for (Contact& c : s.contacts) c.combine = Combine::all;
    QualityOptions q;
    q.frame = frame;
    q.analysis = options.analysis;
    q.analysis.friction_model = AnalysisOptions::FrictionModel::pyramid;
    try {
      const GraspQuality g = epsilon_quality(s, q);
      return g.epsilon_squared < t->quality.epsilon_squared;
    } catch (const LimitError&) {
      check_time_limit("grasp synthesis");
      return false;
    }
  }

  void dfs(Share& sh, std::vector<std::size_t>& subset, std::size_t next) const {
    check_time_limit("grasp synthesis");
    if (subset.size() == options.fingers) {
      leaf(sh, subset);
      return;
    }
    if (!subset.empty() && bound_below(sh, subset, next)) {
      sh.result.pruned_by_bound += below(subset.size(), next);
      return;
    }
    const std::size_t n = cand.points.size();
    for (std::size_t i = next; i + (options.fingers - subset.size()) <= n; ++i) {
      subset.push_back(i);
      dfs(sh, subset, i + 1);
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
  return f;
}

GraspSynthesis merge_shares(std::vector<GraspSynthesis> shares, std::size_t best) {
  GraspSynthesis out;
  if (shares.empty()) return out;
  out.friction = shares[0].friction;
  out.fingers = shares[0].fingers;
  out.candidates = shares[0].candidates;
  out.subsets = shares[0].subsets;
  for (GraspSynthesis& s : shares) {
    add_counts(out, s);
    for (Grasp& g : s.grasps) out.grasps.push_back(std::move(g));
  }
  std::sort(out.grasps.begin(), out.grasps.end(), better);
  if (best > 0 && out.grasps.size() > best) out.grasps.resize(best);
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
  if (total > max_subsets)
    throw LimitError("grasp synthesis: C(" + std::to_string(n) + ", " +
                     std::to_string(options.fingers) + ") = " + total.get_str() +
                     " subsets, more than " + std::to_string(max_subsets) + " (" +
                     option_key("max_subsets") + "); raise it, or use fewer candidates");
  const QualityFrame grasps_frame = grasp_frame(frame, c);
  Walk walk{base, c, options, grasps_frame, false, 0, {}};
  walk.dof = dof(base.space);
  Scene all = grasp_scene(base, c, {});
  for (const auto& k : c.contacts)
    for (const Contact& x : k) all.contacts.push_back(x);
  walk.friction = has_friction(all);
  walk.closure = options.analysis;
  walk.closure.friction_model = AnalysisOptions::FrictionModel::pyramid;
  // Work items: the first index, in the caller's share.
  std::vector<std::size_t> firsts;
  for (std::size_t i = options.part; i + options.fingers <= n; i += options.parts)
    firsts.push_back(i);
  std::vector<Walk::Share> shares(workers(firsts.size(), options.threads));
  const ProgressStage progress("grasp synthesis", firsts.size());
  // Each work item is walked with a share of its own, so that its quality bound is built
  // from its own grasps only: what it prunes, and so every count of the report, is the same
  // whichever thread or rank walks it, and after it whichever items (FORMATS.md 11).
  parallel_for(firsts.size(), options.threads, [&](std::size_t k, std::size_t worker) {
    Walk::Share item;
    std::vector<std::size_t> subset{firsts[k]};
    walk.dfs(item, subset, firsts[k] + 1);
    walk.absorb(shares[worker], std::move(item));
    progress.add();
  });
  std::vector<GraspSynthesis> results;
  for (Walk::Share& s : shares) {
    s.result.grasps = std::move(s.kept);
    results.push_back(std::move(s.result));
  }
  GraspSynthesis out = merge_shares(std::move(results), options.best);
  out.friction = walk.friction;
  out.fingers = options.fingers;
  out.candidates = n;
  out.subsets = total;
  return out;
}

}  // namespace polycone::synthesis
