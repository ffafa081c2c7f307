#pragma once
// The tests' independent answers for contact modes: the gap rates and tangential velocities
// computed from the point velocity v + omega x x (not from contact_vector), and a brute force
// over every subset of contacts (and every sign vector of the tangential velocities) with one
// exact LP each, in a formulation of its own.
#include <map>
#include <optional>
#include <set>
#include <tuple>
#include <vector>

#include "polycone/analysis/modes.hpp"
#include "polycone/lp/simplex.hpp"

namespace polycone::testing {

using RVec = std::vector<Rational>;

/// The velocity of the body's material point at x under dq: planar (vx - w y, vy + w x),
/// spatial v + omega cross x.
inline RVec point_velocity(Space space, const RVec& x, const RVec& dq) {
  if (space == Space::planar) return {dq[0] - dq[2] * x[1], dq[1] + dq[2] * x[0]};
  return {dq[0] + dq[4] * x[2] - dq[5] * x[1], dq[1] + dq[5] * x[0] - dq[3] * x[2],
          dq[2] + dq[3] * x[1] - dq[4] * x[0]};
}

inline Rational dot_r(const RVec& a, const RVec& b) {
  Rational s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

inline RVec to_r(const Vector& v) { return RVec(v.begin(), v.end()); }

/// n . v_p for each normal of the contact.
inline std::vector<Rational> normal_rates(Space space, const Contact& c, const RVec& dq) {
  const RVec v = point_velocity(space, c.point, dq);
  std::vector<Rational> out;
  for (const auto& n : c.normals) out.push_back(dot_r(n, v));
  return out;
}

/// The gap rate g_i: max over the normals ("all") or min ("any").
inline Rational gap_rate(Space space, const Contact& c, const RVec& dq) {
  const auto r = normal_rates(space, c, dq);
  Rational g = r[0];
  for (const auto& x : r) g = c.combine == Combine::any ? std::min(g, x) : std::max(g, x);
  return g;
}

/// The documented tangent directions at a normal (modes.hpp).
inline std::vector<RVec> tangents(Space space, const RVec& n) {
  if (space == Space::planar) return {{-n[1], n[0]}};
  RVec t1 = (n[0] == 0 && n[1] == 0) ? RVec{1, 0, 0} : RVec{-n[1], n[0], 0};
  RVec t2 = {n[1] * t1[2] - n[2] * t1[1], n[2] * t1[0] - n[0] * t1[2], n[0] * t1[1] - n[1] * t1[0]};
  return {t1, t2};
}

/// The rows of "n . v_p" and "t . v_p" as linear forms in dq: row(f)[j] = f(e_j).
inline RVec linear_row(Space space, const RVec& x, const RVec& direction) {
  const std::size_t d = space == Space::planar ? 3 : 6;
  RVec row(d);
  for (std::size_t j = 0; j < d; ++j) {
    RVec e(d, Rational(0));
    e[j] = 1;
    row[j] = dot_r(direction, point_velocity(space, x, e));
  }
  return row;
}

/// Is there dq with zero rows = 0, negative rows < 0, nonnegative rows >= 0? Returns one.
/// Feasibility LP over (dq, s): maximize s, s <= 1.
inline std::optional<RVec> brute_point(std::size_t dof, const std::vector<RVec>& zero,
                                       const std::vector<RVec>& negative,
                                       const std::vector<RVec>& positive,
                                       const std::vector<RVec>& nonnegative = {}) {
  lp::Problem p;
  p.num_vars = dof + 1;
  auto push = [&](RVec row, Rational s, bool eq, Rational b = 0) {
    row.push_back(s);
    p.A.push_back(row);
    p.b.push_back(b);
    p.equality.push_back(eq);
  };
  for (const auto& r : zero) push(r, 0, true);
  for (const auto& r : negative) push(r, 1, false);
  for (auto r : positive) {
    for (auto& x : r) x = -x;
    push(r, 1, false);
  }
  for (auto r : nonnegative) {
    for (auto& x : r) x = -x;
    push(r, 0, false);
  }
  push(RVec(dof, Rational(0)), 1, false, 1);
  p.c = RVec(dof + 1, Rational(0));
  p.c.back() = 1;
  const lp::Solution s = lp::solve(p);
  if (s.status != lp::Status::optimal || s.value <= 0) return std::nullopt;
  return RVec(s.x.begin(), s.x.end() - 1);
}

/// The contacting sets of a scene by brute force over subsets of contacts, and over the
/// normal each contact is tight at (in the set) or separates at ("any", out of the set).
inline std::set<std::vector<std::size_t>> brute_contacting_sets(const Scene& scene) {
  const std::size_t m = scene.contacts.size(), dof = scene.space == Space::planar ? 3 : 6;
  std::set<std::vector<std::size_t>> out;
  for (std::size_t mask = 0; mask < (std::size_t(1) << m); ++mask) {
    // each contact picks a normal: for one in the set, the normal at 0 (the others >= 0 if
    // "any"); for one not in the set, a normal < 0 (all of them if "all")
    std::vector<std::size_t> pick(m, 0);
    bool found = false;
    while (!found) {
      std::vector<RVec> zero, negative, nonnegative;
      for (std::size_t i = 0; i < m; ++i) {
        const Contact& c = scene.contacts[i];
        const bool in = (mask >> i) & 1;
        for (std::size_t k = 0; k < c.normals.size(); ++k) {
          RVec row = linear_row(scene.space, c.point, c.normals[k]);
          if (!in && c.combine == Combine::all) {
            negative.push_back(row);  // every normal separates
          } else if (k == pick[i]) {
            (in ? zero : negative).push_back(row);
          } else if (in) {  // "any": the others >= 0; "all": the others <= 0
            if (c.combine == Combine::all)
              for (auto& x : row) x = -x;
            nonnegative.push_back(row);
          }
        }
      }
      if (brute_point(dof, zero, negative, {}, nonnegative)) found = true;
      std::size_t i = 0;  // next pick
      for (; i < m; ++i) {
        const std::size_t choices = scene.contacts[i].normals.size();
        if (++pick[i] < choices) break;
        pick[i] = 0;
      }
      if (i == m) break;
    }
    if (!found) continue;
    std::vector<std::size_t> set;
    for (std::size_t i = 0; i < m; ++i)
      if ((mask >> i) & 1) set.push_back(i);
    out.insert(set);
  }
  return out;
}

/// A knife edge: an "any" contact with two opposite normals n and -n. Its gap rate is
/// -|d . dq|: in contact where d . dq = 0, separated on either side.
inline bool is_knife(const Contact& c) {
  return c.combine == Combine::any && c.normals.size() == 2 &&
         c.normals[0][0] == -c.normals[1][0] && c.normals[0][1] == -c.normals[1][1];
}

/// The planar sticking/sliding cells by brute force over subsets of contacts and the signs
/// of their tangential velocities (along normal 0's tangent): each contact has one normal,
/// or is a knife edge (is_knife).
inline std::set<std::pair<std::vector<std::size_t>, std::vector<int>>> brute_planar_slidings(
    const Scene& scene) {
  const std::size_t m = scene.contacts.size();
  std::set<std::pair<std::vector<std::size_t>, std::vector<int>>> out;
  for (std::size_t mask = 0; mask < (std::size_t(1) << m); ++mask) {
    std::vector<std::size_t> set;
    std::vector<RVec> zero, negative, tangent, knives;  // knives: separated knife edges' rows
    for (std::size_t i = 0; i < m; ++i) {
      const Contact& c = scene.contacts[i];
      const RVec row = linear_row(scene.space, c.point, c.normals[0]);
      if ((mask >> i) & 1) {
        set.push_back(i);
        zero.push_back(row);
        tangent.push_back(linear_row(scene.space, c.point, tangents(scene.space, c.normals[0])[0]));
      } else {
        (is_knife(c) ? knives : negative).push_back(row);
      }
    }
    std::size_t cells = 1;
    for (std::size_t i = 0; i < set.size(); ++i) cells *= 3;
    for (std::size_t code = 0; code < cells; ++code) {
      std::vector<int> signs;
      std::vector<RVec> z = zero, neg = negative, pos;
      std::size_t c = code;
      for (std::size_t a = 0; a < set.size(); ++a, c /= 3) {
        const int s = static_cast<int>(c % 3) - 1;
        signs.push_back(s);
        (s == 0 ? z : s > 0 ? pos : neg).push_back(tangent[a]);
      }
      bool found = false;
      for (std::size_t sides = 0; sides < (std::size_t(1) << knives.size()) && !found; ++sides) {
        std::vector<RVec> n2 = neg, p2 = pos;
        for (std::size_t b = 0; b < knives.size(); ++b)
          ((sides >> b) & 1 ? p2 : n2).push_back(knives[b]);
        found = brute_point(3, z, n2, p2).has_value();
      }
      if (found) out.insert({set, signs});
    }
  }
  return out;
}

}  // namespace polycone::testing
