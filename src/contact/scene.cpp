#include "polycone/contact/scene.hpp"

#include <cmath>
#include <iterator>
#include <string>

#include "normal_doubles.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "validation_count.hpp"

namespace polycone {

std::size_t dof(Space space) { return space == Space::planar ? 3 : 6; }
std::size_t point_dim(Space space) { return space == Space::planar ? 2 : 3; }

namespace {

std::string where(std::size_t i, const std::string& key) {
  return "contacts[" + std::to_string(i) + "]." + key;
}

bool is_zero(const std::vector<Rational>& v) {
  for (const auto& x : v)
    if (x != 0) return false;
  return true;
}

constexpr const char* kKindNames[] = {"face",         "convex-vertex", "concave-vertex",
                                      "convex-edge",  "concave-edge",  "vertex-face",
                                      "patch-corner", "edge-edge",     "vertex-vertex"};
static_assert(std::size(kKindNames) == std::size(kContactKinds));

}  // namespace

const char* to_string(ContactKind kind) { return kKindNames[static_cast<std::size_t>(kind)]; }

std::optional<ContactKind> parse_contact_kind(std::string_view text) {
  for (const ContactKind kind : kContactKinds)
    if (text == to_string(kind)) return kind;
  return std::nullopt;
}

namespace detail {

std::size_t& scene_validations() {
  thread_local std::size_t count = 0;
  return count;
}

}  // namespace detail

void apply_defaults(Contact& contact, const ContactDefaults& defaults, OwnContactKeys own) {
  if (!own.friction) contact.friction = defaults.friction;
  if (!own.soft) contact.soft = defaults.soft;
  if (!own.torsion) contact.torsion = contact.soft ? defaults.torsion : std::nullopt;
}

void validate(const Scene& scene) {
  ++detail::scene_validations();
  const std::size_t k = point_dim(scene.space);
  for (std::size_t i = 0; i < scene.contacts.size(); ++i) {
    const Contact& c = scene.contacts[i];
    if (c.point.size() != k)
      throw InputError(where(i, "point") + ": expected " + std::to_string(k) + " numbers for a " +
                       to_string(scene.space) + " scene, got " + std::to_string(c.point.size()));
    if (c.normals.empty()) throw InputError(where(i, "normal") + ": a contact needs a normal");
    for (std::size_t j = 0; j < c.normals.size(); ++j) {
      const std::string key =
          c.normals.size() == 1 ? "normal" : "normals[" + std::to_string(j) + "]";
      if (c.normals[j].size() != k)
        throw InputError(where(i, key) + ": expected " + std::to_string(k) + " numbers for a " +
                         to_string(scene.space) + " scene, got " +
                         std::to_string(c.normals[j].size()));
      if (is_zero(c.normals[j])) throw InputError(where(i, key) + ": the normal is zero");
    }
    if (c.friction && *c.friction < 0)
      throw InputError(where(i, "friction") + ": must be >= 0, got " + c.friction->get_str());
    if (c.friction_edges && (*c.friction_edges < 3 || *c.friction_edges > 1000))
      throw InputError(where(i, "friction_edges") + ": expected an integer from 3 to 1000");
    if (c.soft && scene.space == Space::planar)
      throw InputError(where(i, "soft") +
                       ": soft-finger contacts are spatial only (a planar contact has no "
                       "moment about its normal)");
    if (c.soft && !c.torsion)
      throw InputError(where(i, "torsion") +
                       ": a soft contact needs its torsion coefficient (\"torsion\": gamma >= 0)");
    if (c.torsion && *c.torsion < 0)
      throw InputError(where(i, "torsion") + ": must be >= 0, got " + c.torsion->get_str());
  }
  if (scene.space == Space::spatial && scene.friction_edges < 3)
    throw InputError("friction_edges: a spatial friction pyramid needs at least 3 edges");
}

Vector wrench_direction(Space space, const std::vector<Rational>& x,
                        const std::vector<Rational>& f) {
  std::vector<Rational> d(f);
  if (space == Space::planar) {
    d.push_back(cross2(x, f));
  } else {
    const auto m = cross(x, f);
    d.insert(d.end(), m.begin(), m.end());
  }
  return primitive_integer_vector(d);
}

Vector contact_vector(Space space, const std::vector<Rational>& point,
                      const std::vector<Rational>& normal) {
  return wrench_direction(space, point, normal);
}

namespace {

// Best rational approximation with denominator <= max_den (continued fractions).
Rational approximate(double x, long max_den) {
  Rational r = rational_from_double(x);
  if (r.get_den() <= max_den) return r;
  Integer p0 = 0, q0 = 1, p1 = 1, q1 = 0;
  Rational v = r;
  for (int iter = 0; iter < 64; ++iter) {
    Integer a = v.get_num() / v.get_den();
    if (v.get_num() < 0 && a * v.get_den() != v.get_num()) a -= 1;  // floor
    Integer p2 = a * p1 + p0, q2 = a * q1 + q0;
    if (q2 > max_den) break;
    p0 = p1;
    q0 = q1;
    p1 = p2;
    q1 = q2;
    Rational frac = v - Rational(a);
    if (frac == 0) break;
    v = 1 / frac;
  }
  Rational out(p1, q1);
  out.canonicalize();
  return out;
}

}  // namespace

std::vector<std::vector<Rational>> friction_edges(Space space, const std::vector<Rational>& n,
                                                  const Rational& mu, std::size_t edges) {
  if (mu == 0) return {n};
  if (space == Space::planar) {
    const std::vector<Rational> perp{-n[1], n[0]};  // |perp| = |n|: the cone is exact
    return {{n[0] + mu * perp[0], n[1] + mu * perp[1]}, {n[0] - mu * perp[0], n[1] - mu * perp[1]}};
  }
  // Tangent basis u, v of the plane orthogonal to n, with |u| = |v| = |n| in doubles: of n
  // scaled by a power of two when it is tiny (the edges' grid of 1e-6 needs |n| near 1 or
  // more) or huge (squares overflow); the edges' cone is the same, and so is the test below.
  const std::vector<Rational> d = detail::sized_for_doubles(n, -10, 400);
  const double nx = d[0].get_d(), ny = d[1].get_d(), nz = d[2].get_d();
  const double nn = std::sqrt(nx * nx + ny * ny + nz * nz);
  // the coordinate axis least aligned with n, crossed with n, gives a tangent u
  const double abs_n[3] = {std::fabs(nx), std::fabs(ny), std::fabs(nz)};
  const int k = abs_n[0] <= abs_n[1] && abs_n[0] <= abs_n[2] ? 0 : (abs_n[1] <= abs_n[2] ? 1 : 2);
  const double ax = k == 0, ay = k == 1, az = k == 2;
  double ux = ny * az - nz * ay, uy = nz * ax - nx * az, uz = nx * ay - ny * ax;
  const double un = std::sqrt(ux * ux + uy * uy + uz * uz);
  ux *= nn / un;
  uy *= nn / un;
  uz *= nn / un;
  const double vx = (ny * uz - nz * uy) / nn, vy = (nz * ux - nx * uz) / nn,
               vz = (nx * uy - ny * ux) / nn;
  const double m = mu.get_d();
  const Rational n2 = dot(n, n);
  std::vector<std::vector<Rational>> out;
  for (std::size_t e = 0; e < edges; ++e) {
    const double th = 2 * M_PI * static_cast<double>(e) / static_cast<double>(edges);
    const double c = std::cos(th), s = std::sin(th);
    double shrink = 1.0;
    for (;;) {
      const double t = m * shrink;
      std::vector<Rational> f{approximate(nx + t * (c * ux + s * vx), 1000000),
                              approximate(ny + t * (c * uy + s * vy), 1000000),
                              approximate(nz + t * (c * uz + s * vz), 1000000)};
      // exactly inside {|f_t|^2 <= mu^2 f_n^2 / |n|^2 ... }: with f_n = f.n / |n| and
      // |f_t|^2 = |f|^2 - f_n^2, the test |f|^2 |n|^2 - (f.n)^2 <= mu^2 (f.n)^2, f.n > 0
      const Rational fn = dot(f, n);
      if (fn > 0 && dot(f, f) * n2 - fn * fn <= mu * mu * fn * fn) {
        out.push_back(std::move(f));
        break;
      }
      shrink *= 0.999999;
      check_time_limit("the friction edges");
    }
  }
  return out;
}

}  // namespace polycone
