#include "polycone/analysis/resists.hpp"

#include <string>
#include <utility>

#include "choice_walk.hpp"
#include "polycone/analysis/forces.hpp"
#include "polycone/contact/friction.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/lp/verified.hpp"

namespace polycone {
namespace {

using Q = std::vector<Rational>;

struct Generator {
  std::size_t contact = 0, normal = 0, edge = 0;
  Q force, wrench;
};

// The generators of one normal of a contact (moments about the origin).
std::vector<Generator> generators(const Scene& scene, std::size_t i, std::size_t j,
                                  std::size_t edges, FrictionPyramid pyramid) {
  const Contact& c = scene.contacts[i];
  const Rational mu = c.friction ? *c.friction : Rational(0);
  const Rational gamma = c.torsion_of();
  std::vector<Q> forces;
  if (pyramid == FrictionPyramid::circumscribed && scene.space == Space::spatial && mu > 0) {
    for (const Vector& f : circumscribed_friction_edges(c.normals[j], mu, edges))
      forces.emplace_back(f.begin(), f.end());
  } else {
    forces = friction_edges(scene.space, c.normals[j], mu, edges);
  }
  std::vector<Generator> out;
  std::size_t e = 0;
  for (const Q& f : forces) {
    if (scene.space == Space::planar) {
      out.push_back({i, j, e++, f, {f[0], f[1], c.point[0] * f[1] - c.point[1] * f[0]}});
    } else if (gamma > 0) {
      out.push_back({i, j, e++, f, soft_wrench(c.point, f, c.normals[j], gamma)});
      out.push_back({i, j, e++, f, soft_wrench(c.point, f, c.normals[j], -gamma)});
    } else {
      out.push_back({i, j, e++, f, soft_wrench(c.point, f, c.normals[j], 0)});
    }
  }
  return out;
}

// Does {f | u . d(f) <= 0} hold the contact's whole Coulomb cone (with its torsion interval)
// about n? u . [f; x cross f + tau n^] = g . f + tau u_m . n^ with g = u_f + u_m x x, and
// |tau| <= gamma f . n^, so the worst tau adds (gamma |u_m . n| / |n|^2) n . f.
bool separates(const Contact& c, const Q& n, const Q& u) {
  const Q uf{u[0], u[1], u[2]};
  const Q um{u[3], u[4], u[5]};
  const Q& x = c.point;
  Q g{um[1] * x[2] - um[2] * x[1] + uf[0], um[2] * x[0] - um[0] * x[2] + uf[1],
      um[0] * x[1] - um[1] * x[0] + uf[2]};
  const Rational gamma = c.torsion_of();
  if (gamma > 0) {
    const Rational um_n = um[0] * n[0] + um[1] * n[1] + um[2] * n[2];
    const Rational nn = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    const Rational lift = gamma * abs(um_n) / nn;
    for (std::size_t k = 0; k < 3; ++k) g[k] += lift * n[k];
  }
  const Rational mu = c.friction ? *c.friction : Rational(0);
  return halfspace_holds_coulomb_cone(g, n, mu);
}

struct Round {
  bool resists = true;
  std::vector<ResistingChoice> balances;
  Q twist;
  std::vector<std::size_t> failing_choice;
  std::vector<std::pair<std::size_t, std::size_t>> failing_normals;  // (contact, normal)
  std::size_t choices = 0;
};

// One round: every choice's LP, on the pyramids of `edges`.
Round solve_round(const Scene& scene, const Q& w, const std::vector<std::size_t>& edges,
                  const AnalysisOptions& options, FrictionPyramid pyramid) {
  const std::size_t n = dof(scene.space);
  std::vector<Generator> common;
  std::vector<std::vector<std::vector<Generator>>> levels;
  for (std::size_t i = 0; i < scene.contacts.size(); ++i) {
    const Contact& c = scene.contacts[i];
    if (c.combine == Combine::any && c.normals.size() > 1) {
      std::vector<std::vector<Generator>> alts;
      for (std::size_t j = 0; j < c.normals.size(); ++j)
        alts.push_back(generators(scene, i, j, edges[i], pyramid));
      levels.push_back(std::move(alts));
    } else {
      for (std::size_t j = 0; j < c.normals.size(); ++j) {
        auto g = generators(scene, i, j, edges[i], pyramid);
        common.insert(common.end(), g.begin(), g.end());
      }
    }
  }
  Round r;
  r.choices = detail::for_each_choice(
      levels, common, options.max_pieces, "the resistance test",
      [&](const std::vector<std::size_t>& choice, const std::vector<Generator>& in_play) {
        lp::StandardProblem p;
        p.M.assign(n, Q(in_play.size()));
        for (std::size_t k = 0; k < in_play.size(); ++k)
          for (std::size_t row = 0; row < n; ++row) p.M[row][k] = in_play[k].wrench[row];
        p.c = w;
        const lp::StandardSolution s = lp::solve_verified(p);
        if (s.status == lp::Status::optimal) {
          ResistingChoice b{choice, {}};
          for (std::size_t k = 0; k < in_play.size(); ++k)
            if (sgn(s.y[k]) > 0)
              b.forces.push_back({in_play[k].contact, in_play[k].normal, in_play[k].edge,
                                  in_play[k].force, in_play[k].wrench, s.y[k]});
          r.balances.push_back(std::move(b));
          return true;
        }
        // Farkas: x . M_k <= 0 for every column and w . x > 0
        r.resists = false;
        r.twist = s.x;
        r.failing_choice = choice;
        for (const auto& g : in_play) {
          if (r.failing_normals.empty() ||
              r.failing_normals.back() != std::pair{g.contact, g.normal})
            r.failing_normals.emplace_back(g.contact, g.normal);
        }
        return false;
      });
  return r;
}

}  // namespace

Resistance resists(const Scene& scene, const std::vector<Rational>& wrench,
                   const AnalysisOptions& options) {
  validate(scene);
  const std::size_t n = dof(scene.space);
  if (wrench.size() != n)
    throw InputError("the wrench has " + std::to_string(wrench.size()) + " numbers, expected " +
                     std::to_string(n) + " for a " + to_string(scene.space) + " scene (f, m)");
  bool friction = false;
  for (const auto& c : scene.contacts) friction = friction || (c.friction && *c.friction > 0);
  const bool spatial_friction = friction && scene.space == Space::spatial;
  Resistance out;
  out.decided_by = !friction                      ? "frictionless"
                   : scene.space == Space::planar ? "planar friction cones (exact)"
                                                  : "inscribed pyramids";
  std::vector<std::size_t> edges;
  for (const auto& c : scene.contacts) edges.push_back(scene.edges_of(c));
  for (;;) {
    Round r = solve_round(scene, wrench, edges, options, FrictionPyramid::inscribed);
    out.choices = r.choices;
    out.contact_edges = edges;
    if (r.resists) {
      out.resists = true;
      out.balances = std::move(r.balances);
      return out;
    }
    out.resists = false;
    out.twist = std::move(r.twist);
    out.failing_choice = std::move(r.failing_choice);
    if (!spatial_friction) return out;
    // is the twist also a "no" for the true Coulomb cones?
    bool all = true;
    for (const auto& [i, j] : r.failing_normals)
      all = all && separates(scene.contacts[i], scene.contacts[i].normals[j], out.twist);
    out.coulomb = all;
    if (all) {
      out.decided_by = "the Coulomb cones (exact separating twist)";
      return out;
    }
    if (options.friction_model == AnalysisOptions::FrictionModel::pyramid) return out;
    // the circumscribed pyramids hold the true cones: if they do not resist, neither do those
    Round outer = solve_round(scene, wrench, edges, options, FrictionPyramid::circumscribed);
    if (!outer.resists) {
      out.twist = std::move(outer.twist);
      out.failing_choice = std::move(outer.failing_choice);
      out.coulomb = true;
      out.decided_by = "circumscribed pyramids";
      return out;
    }
    bool refined = false;
    for (std::size_t i = 0; i < edges.size(); ++i) {
      const Contact& c = scene.contacts[i];
      if (c.friction && *c.friction > 0 && edges[i] * 2 <= options.max_friction_edges) {
        edges[i] *= 2;
        refined = true;
      }
    }
    if (!refined) {
      out.decided_by = "undetermined (inscribed pyramids: no; circumscribed: yes)";
      return out;
    }
  }
}

}  // namespace polycone
