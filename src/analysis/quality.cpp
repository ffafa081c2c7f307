#include "polycone/analysis/quality.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "choice_walk.hpp"
#include "polycone/analysis/forces.hpp"
#include "polycone/analysis/form_closure_test.hpp"
#include "polycone/cone/conversion.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/numeric/sqrt.hpp"

namespace polycone {
namespace {

using Q = std::vector<Rational>;

// Bits of the rounding of an irrational |n|: relative error below 2^-40 (about 1e-12).
constexpr unsigned long kLengthBits = 40;

// |n| exactly when |n|^2 is the square of a rational (exact = true), else rounded down to a
// multiple of 2^-40 / den(|n|^2) (exact = false): a relative error below 2^-40, and far
// smaller for normals with long decimals.
Rational rational_length(const Q& n, bool& exact) {
  const Rational q = dot(n, n);
  const Integer& num = q.get_num();
  const Integer& den = q.get_den();
  if (Rational root; rational_sqrt(q, root)) {
    exact = true;
    return root;
  }
  exact = false;
  Integer scaled = num * den;
  mpz_mul_2exp(scaled.get_mpz_t(), scaled.get_mpz_t(), 2 * kLengthBits);
  Integer root;
  mpz_sqrt(root.get_mpz_t(), scaled.get_mpz_t());
  Integer denominator = den;
  mpz_mul_2exp(denominator.get_mpz_t(), denominator.get_mpz_t(), kLengthBits);
  Rational s(root, denominator);
  s.canonicalize();
  return s;
}

// The unit wrenches of a scene as a tree over the "any" contacts (as ChoiceTree, rows exact).
struct UnitWrenches {
  std::size_t dof = 0;
  std::vector<Q> common;
  std::vector<std::vector<std::vector<Q>>> levels;
};

struct Frame {
  Q centroid;
  Rational rho2;     // the torque scale squared
  Rational rho = 1;  // the torque scale, or near it (rho2 is what the hulls use)
  double shown = 1;  // the torque scale reported
};

// The unit wrenches of one normal n of contact c: r = [f^; (x - c) x f^ (+ torsion)] for
// each friction edge f, f^ = f s / (f . n). Adds to `bound` the distance each moved by the
// rounding of |n| (in the normalized space, moments / rho).
std::vector<Q> normal_wrenches(const Scene& scene, const Contact& c, const Q& n, std::size_t edges,
                               const Frame& frame, bool& exact, double& bound) {
  const Rational mu = c.friction ? *c.friction : Rational(0);
  const Rational gamma = c.torsion_of();
  bool exact_length = true;
  const Rational s = rational_length(n, exact_length);
  exact = exact && exact_length;
  // |n| / s - 1 = (|n| - s) / s <= (|n|^2 - s^2) / (2 s^2), exactly (s <= |n|)
  const double drift = exact_length ? 0 : Rational((dot(n, n) - s * s) / (2 * s * s)).get_d();
  Q xc(c.point);
  for (std::size_t i = 0; i < xc.size(); ++i) xc[i] -= frame.centroid[i];
  std::vector<Q> out;
  for (Q f : friction_edges(scene.space, n, mu, edges)) {
    const Rational scale = s / dot(f, n);
    for (auto& x : f) x *= scale;
    if (scene.space == Space::planar) {
      out.push_back({f[0], f[1], xc[0] * f[1] - xc[1] * f[0]});
    } else if (gamma > 0) {
      out.push_back(soft_wrench(xc, f, n, gamma));
      out.push_back(soft_wrench(xc, f, n, -gamma));
    } else {
      out.push_back(soft_wrench(xc, f, n, 0));
    }
  }
  if (drift > 0) {
    const std::size_t t = scene.space == Space::planar ? 2 : 3;
    for (const Q& r : out) {
      double norm2 = 0;
      for (std::size_t i = 0; i < r.size(); ++i) {
        const double v = i < t ? r[i].get_d() : Rational(r[i] / frame.rho).get_d();
        norm2 += v * v;
      }
      bound = std::max(bound, drift * std::sqrt(norm2));
    }
  }
  return out;
}

Frame frame_of(const Scene& scene, const QualityFrame& given) {
  const std::size_t k = point_dim(scene.space);
  if (given.centroid && given.centroid->size() != k)
    throw InputError("centroid: expected " + std::to_string(k) + " numbers, got " +
                     std::to_string(given.centroid->size()));
  if (given.torque_scale && *given.torque_scale <= 0)
    throw InputError("torque_scale: must be > 0, got " + given.torque_scale->get_str());
  Frame f;
  f.centroid = given.centroid ? *given.centroid : Q(k, Rational(0));
  if (given.torque_scale) {
    f.rho2 = *given.torque_scale * *given.torque_scale;
    f.rho = *given.torque_scale;
    f.shown = f.rho.get_d();
    return f;
  }
  std::vector<Q> points = given.vertices;
  if (points.empty())
    for (const auto& c : scene.contacts) points.push_back(c.point);
  f.rho2 = 0;
  for (const auto& p : points) {
    Rational d2 = 0;
    for (std::size_t i = 0; i < k; ++i) d2 += (p[i] - f.centroid[i]) * (p[i] - f.centroid[i]);
    if (d2 > f.rho2) f.rho2 = d2;
  }
  if (f.rho2 == 0) f.rho2 = 1;
  f.rho = approximate_sqrt(f.rho2);  // no double of rho2: it overflows for 1e154-sized parts
  const double d2 = f.rho2.get_d();
  f.shown = std::isnormal(d2) ? std::sqrt(d2) : f.rho.get_d();
  return f;
}

// One choice's hull: closed, and if so the largest |a|_D^2 = |a_f|^2 + rho^2 |a_m|^2 over
// its facets a (epsilon^2 is its inverse), with that facet and the number of facets.
struct Hull {
  bool closed = false;
  Rational largest = 0;
  Q facet;
  std::size_t facets = 0;
};

Hull hull_of(const std::vector<Q>& points, std::size_t dof, const Frame& frame) {
  const std::size_t t = dof == 3 ? 2 : 3;
  Hull h;
  // The origin is inside the hull exactly when the points positively span R^dof (their
  // lengths do not matter): the fast exact test first, so an open grasp costs no hull.
  Matrix directions;
  for (const Q& r : points) directions.push_back(primitive_integer_vector(r));
  if (!is_form_closed(directions, dof)) return h;
  FaceForm face{dof + 1, {}, {}};
  for (const Q& r : points) {
    Q row(r);
    row.emplace_back(-1);  // r . a - t <= 0: a = v / t in {a | r . a <= 1}
    face.inequalities.push_back(primitive_integer_vector(row));
  }
  Vector bottom(dof + 1, Integer(0));
  bottom[dof] = -1;  // t >= 0
  face.inequalities.push_back(std::move(bottom));
  const SpanForm span = to_span_form(face);
  // Closed, the polar polytope is bounded: no line, and every ray has t > 0 (a ray with
  // t = 0 would be a recession direction, a wrench no point reaches along). Two exact
  // answers that must agree: say so loudly if they ever do not.
  bool bounded = span.lines.empty() && !span.rays.empty();
  for (const Vector& ray : span.rays) bounded = bounded && sgn(ray[dof]) > 0;
  if (!bounded)
    throw std::logic_error(
        "epsilon_quality: the hull's polar is unbounded for wrenches that positively span");
  h.closed = true;
  h.facets = span.rays.size();
  for (const Vector& ray : span.rays) {
    Integer force = 0, moment = 0;
    for (std::size_t i = 0; i < dof; ++i) (i < t ? force : moment) += ray[i] * ray[i];
    Rational value =
        (Rational(force) + frame.rho2 * Rational(moment)) / Rational(ray[dof] * ray[dof]);
    if (value > h.largest || h.facet.empty()) {
      h.largest = value;
      h.facet.clear();
      for (std::size_t i = 0; i < dof; ++i) h.facet.emplace_back(ray[i], ray[dof]);
      for (auto& x : h.facet) x.canonicalize();
    }
  }
  return h;
}

}  // namespace

GraspQuality epsilon_quality(const Scene& scene, const QualityOptions& options) {
  validate(scene);
  if (!options.edges.empty() && options.edges.size() != scene.contacts.size())
    throw InputError("epsilon_quality: " + std::to_string(options.edges.size()) +
                     " edge counts for " + std::to_string(scene.contacts.size()) + " contacts");
  const std::size_t n = dof(scene.space);
  const Frame frame = frame_of(scene, options.frame);
  GraspQuality q;
  q.centroid = frame.centroid;
  q.torque_scale = frame.shown;
  q.torque_scale_squared = frame.rho2;

  UnitWrenches tree;
  tree.dof = n;
  for (std::size_t i = 0; i < scene.contacts.size(); ++i) {
    const Contact& c = scene.contacts[i];
    const std::size_t edges = options.edges.empty() ? scene.edges_of(c) : options.edges[i];
    std::vector<std::vector<Q>> per_normal;
    for (const auto& normal : c.normals)
      per_normal.push_back(normal_wrenches(scene, c, normal, edges, frame, q.exact, q.error_bound));
    if (c.combine == Combine::all || per_normal.size() == 1) {
      for (auto& w : per_normal) tree.common.insert(tree.common.end(), w.begin(), w.end());
    } else {
      tree.levels.push_back(std::move(per_normal));
    }
  }

  // every choice's hull; epsilon is the least over them (the largest |a|_D^2)
  bool open = false;
  Hull weakest;
  q.choices = detail::for_each_choice(
      tree.levels, tree.common, options.analysis.max_pieces, "the grasp quality",
      [&](const std::vector<std::size_t>& choice, const std::vector<Q>& points) {
        q.wrenches = points.size();
        Hull h = hull_of(points, n, frame);
        if (!h.closed) {
          open = true;
          q.weakest_choice = choice;
          return false;
        }
        if (weakest.facet.empty() || h.largest > weakest.largest) {
          weakest = std::move(h);
          q.weakest_choice = choice;
        }
        return true;
      });
  if (open || weakest.facet.empty()) {
    q.error_bound = 0;
    return q;
  }
  q.closed = true;
  q.epsilon_squared = 1 / weakest.largest;
  q.epsilon = std::sqrt(q.epsilon_squared.get_d());
  q.facets = weakest.facets;
  q.weakest_facet = weakest.facet;
  // u = [a_f; rho a_m] / |[a_f; rho a_m]|
  const std::size_t t = n == 3 ? 2 : 3;
  // exactly, then divided by its largest entry, so that no double overflows at any scale
  std::vector<Rational> u(n);
  Rational largest = 0;
  for (std::size_t i = 0; i < n; ++i) {
    u[i] = i < t ? Rational(weakest.facet[i]) : Rational(weakest.facet[i]) * frame.rho;
    largest = std::max(largest, Rational(abs(u[i])));
  }
  double norm2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double v = largest == 0 ? 0 : Rational(u[i] / largest).get_d();
    q.weakest_direction.push_back(v);
    norm2 += v * v;
  }
  for (auto& v : q.weakest_direction) v /= std::sqrt(norm2);
  return q;
}

}  // namespace polycone
