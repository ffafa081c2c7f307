#include "polycone/synthesis/candidates.hpp"

#include <algorithm>
#include <set>
#include <variant>

#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/geometry/contacts.hpp"

namespace polycone::synthesis {

using geometry::Point;

namespace {

// ceil(sqrt(q) / s) for a squared length q and a spacing s > 0, exactly: the least m >= 1
// with (m s)^2 >= q, in integers (a double of q overflows for 1e154-sized parts). Past
// 2^40 it saturates: the candidates' limit stops such a grid long before.
long parts_for(const Rational& squared_length, const Rational& s) {
  const Rational r = squared_length / (s * s);  // the least m with m^2 >= r
  Integer m;
  mpz_fdiv_q(m.get_mpz_t(), r.get_num_mpz_t(), r.get_den_mpz_t());
  mpz_sqrt(m.get_mpz_t(), m.get_mpz_t());  // floor(sqrt(floor(r))): m^2 <= r < (m + 2)^2
  while (Rational(m * m) < r) ++m;
  if (m < 1) m = 1;
  const long most = 1L << 40;
  return m > most ? most : m.get_si();
}

Rational squared(const Point& a, const Point& b) {
  Rational q = 0;
  for (std::size_t k = 0; k < a.size(); ++k) q += (b[k] - a[k]) * (b[k] - a[k]);
  return q;
}

Point lerp(const Point& a, const Point& b, const Rational& t) {
  Point r(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) r[k] = a[k] + t * (b[k] - a[k]);
  return r;
}

void add_point(std::vector<Point>& out, std::set<Point>& seen, Point p, std::size_t max_points) {
  if (!seen.insert(p).second) return;
  out.push_back(std::move(p));
  if (out.size() > max_points)
    throw LimitError("grasp synthesis: more than " + std::to_string(max_points) +
                     " candidate points; raise the spacing");
}

std::vector<Point> spaced_points(const geometry::Shape& object, const Rational& s,
                                 std::size_t max_points) {
  std::vector<Point> out;
  std::set<Point> seen;
  if (const auto* poly = std::get_if<geometry::Polygon>(&object.body)) {
    const auto& v = poly->vertices;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Point& a = v[i];
      const Point& b = v[(i + 1) % v.size()];
      const long m = parts_for(squared(a, b), s);
      for (long k = 0; k < m; ++k) add_point(out, seen, lerp(a, b, Rational(k, m)), max_points);
    }
    return out;
  }
  const auto& p = std::get<geometry::Polyhedron>(object.body);
  for (const auto& t : p.triangles) {
    check_time_limit("the candidate points");
    // From the corner opposite the longest side, along the two others: a rectangle's two
    // triangles then give the rectangle's own grid.
    std::size_t k0 = 0;
    Rational longest = -1;
    for (std::size_t k = 0; k < 3; ++k) {
      const Rational q = squared(p.vertices[t[(k + 1) % 3]], p.vertices[t[(k + 2) % 3]]);
      if (q > longest) longest = q, k0 = k;
    }
    const Point& a = p.vertices[t[k0]];
    const Point& b = p.vertices[t[(k0 + 1) % 3]];
    const Point& c = p.vertices[t[(k0 + 2) % 3]];
    const long m = parts_for(std::max(squared(a, b), squared(a, c)), s);
    for (long i = 0; i <= m; ++i)
      for (long j = 0; i + j <= m; ++j) {
        Point q(3);
        for (std::size_t k = 0; k < 3; ++k)
          q[k] = a[k] + Rational(i, m) * (b[k] - a[k]) + Rational(j, m) * (c[k] - a[k]);
        for (Rational& x : q) x.canonicalize();
        add_point(out, seen, std::move(q), max_points);
      }
  }
  return out;
}

}  // namespace

Candidates make_candidates(Space space, const geometry::Shape& object, const CandidateSpec& spec,
                           const Rational& tolerance, std::size_t max_points) {
  if (spec.spacing && *spec.spacing <= 0) throw InputError("candidates.spacing: must be > 0");
  const std::vector<Point> pts =
      spec.spacing ? spaced_points(object, *spec.spacing, max_points) : spec.points;
  Candidates out;
  geometry::Geometry g;
  g.space = space;
  g.object = object;
  g.tolerance = tolerance;
  out.object_vertices = geometry::shape_vertices(object);
  out.centroid = geometry::shape_centroid(object);
  if (space == Space::planar) out.outline = out.object_vertices;
  // all the candidates as fingers of one derivation (the object's typed solid made once),
  // grouped back by the finger each contact names
  for (std::size_t i = 0; i < pts.size(); ++i)
    g.fingers.push_back(geometry::Finger{"candidate " + std::to_string(i), pts[i]});
  std::vector<Contact> all;
  try {
    all = geometry::derive_contacts(g);
  } catch (const InputError& e) {
    // "fingers[i] ('candidate i')...": "candidates[i]..."
    std::string what = e.what();
    const std::size_t open = what.find('[');
    const std::size_t close = what.find("')");
    if (what.rfind("fingers[", 0) == 0 && open != std::string::npos && close != std::string::npos)
      throw InputError("candidates" + what.substr(open, what.find(']') - open + 1) +
                       what.substr(close + 2));
    throw;
  }
  out.contacts.resize(pts.size());
  std::size_t at = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const std::string name = "candidate " + std::to_string(i);
    while (at < all.size() && all[at].name == name) out.contacts[i].push_back(std::move(all[at++]));
    out.points.push_back(out.contacts[i].empty() ? pts[i] : out.contacts[i][0].point);
  }
  return out;
}

}  // namespace polycone::synthesis
