// The cells that the boundaries of unions of open convex cones make on the sphere of
// directions (directions.hpp: boundary_cells), built from those boundaries only.
//
// The boundary of a union U of open cones C_i is (U_i dC_i) \ U: a point of a cone's
// boundary lies in the closure of U, so it is on U's boundary exactly when no cone of U holds
// it. On the sphere the cones' boundaries are arcs of great circles (their facets), so dU is,
// on each great circle h . v = 0 that carries a facet, the facets' closed arcs minus the open
// arcs that the cones of U cut out of the circle: closed arcs and isolated points. Every
// circle is worked in exact integer coordinates of its plane, (x, y) for x e1 + y e2 with e1,
// e2 an orthogonal integer basis of it, where arcs are compared by exact angles.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <utility>

#include "polycone/assembly/directions.hpp"
#include "polycone/cone/cone.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"

namespace polycone::assembly {

namespace {

Integer dot3(const Vector& a, const Vector& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Vector cross3(const Vector& a, const Vector& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

bool is_zero(const Vector& v) {
  return std::all_of(v.begin(), v.end(), [](const Integer& x) { return x == 0; });
}

Vector negated(Vector v) {
  for (Integer& x : v) x = -x;
  return v;
}

// The plane's key: primitive, its first nonzero entry positive.
Vector plane_key(Vector h) {
  make_primitive(h);
  const auto first = std::find_if(h.begin(), h.end(), [](const Integer& x) { return x != 0; });
  if (first != h.end() && *first < 0) h = negated(std::move(h));
  return h;
}

// A direction in a circle's plane, in its coordinates (x, y): primitive.
struct Vec2 {
  Integer x, y;
  bool operator<(const Vec2& o) const { return x != o.x ? x < o.x : y < o.y; }
  bool operator==(const Vec2& o) const { return x == o.x && y == o.y; }
};

Vec2 primitive2(Integer x, Integer y) {
  Integer g = gcd(x, y);
  if (g > 1) {
    x /= g;
    y /= g;
  }
  return {std::move(x), std::move(y)};
}

Integer cross2(const Vec2& a, const Vec2& b) { return a.x * b.y - a.y * b.x; }
Integer dot2(const Vec2& a, const Vec2& b) { return a.x * b.x + a.y * b.y; }
Vec2 neg2(const Vec2& a) { return {-a.x, -a.y}; }
Vec2 rot90(const Vec2& a) { return {-a.y, a.x}; }
bool same_dir(const Vec2& a, const Vec2& b) {
  return sgn(cross2(a, b)) == 0 && sgn(dot2(a, b)) > 0;
}

// 0 when the counter-clockwise angle from a to u is in [0, pi), else 1.
int rel_half(const Vec2& a, const Vec2& u) {
  const int c = sgn(cross2(a, u));
  return c > 0 || (c == 0 && sgn(dot2(a, u)) > 0) ? 0 : 1;
}

// Is the counter-clockwise angle from a to u smaller than from a to w (both in [0, 2 pi))?
bool before(const Vec2& a, const Vec2& u, const Vec2& w) {
  const int hu = rel_half(a, u), hw = rel_half(a, w);
  if (hu != hw) return hu < hw;
  return sgn(cross2(u, w)) > 0;
}

const Vec2& east() {
  static const Vec2 e{Integer(1), Integer(0)};
  return e;
}

// An arc of a circle, counter-clockwise from a to b: closed [a, b] or open (a, b) as its use
// says; a == b is a single point (closed arcs only); `full`, the whole circle.
struct Arc {
  bool full = false;
  Vec2 a, b;
};

bool in_closed(const Arc& arc, const Vec2& u) {
  return arc.full || same_dir(u, arc.a) || !before(arc.a, arc.b, u);
}

// A point strictly inside the counter-clockwise gap from a to b (b == a: the circle less a).
Vec2 inside_gap(const Vec2& a, const Vec2& b) {
  if (!same_dir(a, b) && sgn(cross2(a, b)) > 0) return primitive2(a.x + b.x, a.y + b.y);
  return rot90(a);  // the gap is at least a half circle: a quarter turn is inside it
}

// A great circle {h . v = 0}: its orthogonal integer basis e1, e2 and their squared lengths.
struct Circle {
  Vector h, e1, e2;
  Integer n1, n2;
  explicit Circle(Vector key) : h(std::move(key)) {
    e1 = h[0] != 0 || h[1] != 0 ? Vector{h[1], -h[0], Integer(0)} : Vector{Integer(0), h[2], -h[1]};
    make_primitive(e1);
    e2 = cross3(h, e1);
    make_primitive(e2);
    n1 = dot3(e1, e1);
    n2 = dot3(e2, e2);
  }
  // A direction of the plane in its coordinates (v = x e1 + y e2, scaled).
  Vec2 to2(const Vector& v) const { return primitive2(dot3(e1, v) * n2, dot3(e2, v) * n1); }
  Vector to3(const Vec2& u) const {
    Vector v{u.x * e1[0] + u.y * e2[0], u.x * e1[1] + u.y * e2[1], u.x * e1[2] + u.y * e2[2]};
    make_primitive(v);
    return v;
  }
  // The row g restricted to the plane: g . (x e1 + y e2) = c . (x, y).
  Vec2 restrict(const Vector& g) const { return {dot3(g, e1), dot3(g, e2)}; }
};

// The closed arc {u | c_k . u <= 0 for every k} (a 2-dimensional cone of the plane), as the
// intersection of closed half circles one at a time; nullopt when it has no interior (a
// ray, a line, {0}). A zero c_k holds everywhere.
class ArcBuilder {
 public:
  void add(const Vec2& c) {
    if (!arc_) return;
    if (sgn(c.x) == 0 && sgn(c.y) == 0) return;
    const Vec2 s = primitive2(-c.y, c.x);  // {c . u <= 0} is [s, -s]
    const Vec2 t = neg2(s);
    if (arc_->full) {
      arc_ = Arc{false, s, t};
      return;
    }
    const auto in_h = [&](const Vec2& u) { return sgn(dot2(c, u)) <= 0; };
    std::vector<Vec2> cand;
    const Vec2 ends[4] = {arc_->a, arc_->b, s, t};
    for (const Vec2* u = ends; u != ends + 4; ++u) {
      if (!in_closed(*arc_, *u) || !in_h(*u)) continue;
      if (std::none_of(cand.begin(), cand.end(), [&](const Vec2& w) { return same_dir(w, *u); }))
        cand.push_back(*u);
    }
    if (cand.size() != 2) {
      if (cand.size() > 2) throw std::logic_error("boundary_cells: an arc with three ends");
      arc_.reset();
      return;
    }
    const Vec2 p = cand[0], q = cand[1];
    const int c2 = sgn(cross2(p, q));
    if (c2 > 0) {
      arc_ = Arc{false, p, q};
    } else if (c2 < 0) {
      arc_ = Arc{false, q, p};
    } else {  // opposite: a half circle or only its two ends
      const Vec2 m = rot90(p);
      if (in_closed(*arc_, m) && in_h(m))
        arc_ = Arc{false, p, q};
      else if (in_closed(*arc_, neg2(m)) && in_h(neg2(m)))
        arc_ = Arc{false, q, p};
      else
        arc_.reset();
    }
  }
  const std::optional<Arc>& arc() const { return arc_; }

 private:
  std::optional<Arc> arc_ = Arc{true, {}, {}};
};

// A full-dimensional open cone {v | f . v < 0}: its facets (minimal rows) and the span of
// its closure.
struct OpenCone {
  Matrix rows;
  Matrix rays;
  Matrix lines;
  std::vector<std::array<double, 3>> approx;  ///< the rows in doubles, for contains()
};

// Is v strictly inside the open cone? Each row's sign in doubles where a rigorous bound
// decides it (the rounding of each entry and of the 3-term sum, far below 1e-12 of the
// magnitude), else exactly.
bool contains(const OpenCone& c, const Vector& v, const std::array<double, 3>& vd) {
  for (std::size_t k = 0; k < c.rows.size(); ++k) {
    const auto& f = c.approx[k];
    const double s = f[0] * vd[0] + f[1] * vd[1] + f[2] * vd[2];
    const double mag = std::abs(f[0] * vd[0]) + std::abs(f[1] * vd[1]) + std::abs(f[2] * vd[2]);
    if (std::isfinite(s) && std::isfinite(mag) && mag > 1e-280) {
      if (s < -1e-12 * mag) continue;
      if (s > 1e-12 * mag) return false;
    }
    if (sgn(dot3(c.rows[k], v)) >= 0) return false;
  }
  return true;
}

std::array<double, 3> approx3(const Vector& v) {
  return {v[0].get_d(), v[1].get_d(), v[2].get_d()};
}

// Does the open cone meet the circle {h . v = 0}? Exactly when its closure has rays on both
// strict sides of the plane or a line across it.
bool meets(const OpenCone& c, const Vector& h) {
  for (const Vector& l : c.lines)
    if (sgn(dot3(h, l)) != 0) return true;
  bool pos = false, neg = false;
  for (const Vector& r : c.rays) {
    const int s = sgn(dot3(h, r));
    pos = pos || s > 0;
    neg = neg || s < 0;
    if (pos && neg) return true;
  }
  return false;
}

// The closed arc of the circle that the closure of the cone cuts out (its facet on h when h
// is a facet's plane), or the open arc of the cone itself (`open`): nullopt when empty.
std::optional<Arc> cone_arc(const OpenCone& c, const Circle& k, bool open) {
  ArcBuilder b;
  for (const Vector& g : c.rows) {
    const Vec2 r = k.restrict(g);
    if (open && sgn(r.x) == 0 && sgn(r.y) == 0) return std::nullopt;  // g . v = 0 < 0 fails
    b.add(r);
    if (!b.arc()) return std::nullopt;
  }
  return b.arc();
}

// The boundary of one union on one circle: the closed facet arcs minus the open arcs, as
// closed arcs (points included), by a sweep over the arcs' ends sorted by angle.
std::vector<Arc> subtract(const std::vector<Arc>& closed, const std::vector<Arc>& open) {
  std::vector<Vec2> ends;
  for (const auto* list : {&closed, &open})
    for (const Arc& a : *list)
      if (!a.full) {
        ends.push_back(a.a);
        ends.push_back(a.b);
      }
  const auto angle_less = [](const Vec2& u, const Vec2& w) { return before(east(), u, w); };
  std::sort(ends.begin(), ends.end(), angle_less);
  ends.erase(std::unique(ends.begin(), ends.end(),
                         [](const Vec2& u, const Vec2& w) { return same_dir(u, w); }),
             ends.end());
  if (ends.empty()) {  // every arc is the whole circle
    const bool covered = !open.empty();
    if (closed.empty() || covered) return {};
    return {Arc{true, {}, {}}};
  }
  // Elementary pieces: 2 i the point ends[i], 2 i + 1 the gap after it; counts of the closed
  // and open arcs over each, by differences along the cycle.
  const std::size_t n = ends.size(), m = 2 * n;
  std::map<Vec2, std::size_t> index;
  for (std::size_t i = 0; i < n; ++i) index.emplace(ends[i], i);
  std::vector<long> dc(m + 1, 0), dopen(m + 1, 0);
  const auto add_range = [m](std::vector<long>& d, std::size_t from, std::size_t to) {
    // pieces from..to, cyclic, inclusive
    if (from <= to) {
      ++d[from];
      --d[to + 1];
    } else {
      ++d[from];
      --d[m];
      ++d[0];
      --d[to + 1];
    }
  };
  for (const Arc& a : closed) {
    if (a.full) {
      add_range(dc, 0, m - 1);
      continue;
    }
    add_range(dc, 2 * index.at(a.a), 2 * index.at(a.b));
  }
  for (const Arc& a : open) {
    if (a.full) {
      add_range(dopen, 0, m - 1);
      continue;
    }
    const std::size_t i = index.at(a.a), j = index.at(a.b);
    add_range(dopen, 2 * i + 1, (2 * j + m - 1) % m);
  }
  std::vector<bool> in(m);
  long cc = 0, co = 0;
  for (std::size_t p = 0; p < m; ++p) {
    cc += dc[p];
    co += dopen[p];
    in[p] = cc > 0 && co == 0;
  }
  if (std::all_of(in.begin(), in.end(), [](bool b) { return b; })) return {Arc{true, {}, {}}};
  // Runs of pieces inside, from a piece after one outside; a run starts and ends at a point
  // (the set is closed).
  std::size_t start = 0;
  while (in[start]) ++start;
  std::vector<Arc> out;
  bool running = false;
  std::size_t first = 0;
  for (std::size_t s = 1; s <= m; ++s) {  // s = m is `start` again, outside
    const std::size_t p = (start + s) % m;
    if (in[p] && !running) {
      running = true;
      first = p;
    } else if (!in[p] && running) {
      running = false;
      out.push_back(Arc{false, ends[first / 2], ends[((p + m - 1) % m) / 2]});
    }
  }
  return out;
}

// A circle of the arrangement: the boundary's closed arcs and points on it, of every union.
struct BoundaryCircle {
  Circle circle;
  std::vector<Arc> pieces;
  bool holds(const Vec2& u) const {
    return std::any_of(pieces.begin(), pieces.end(), [&](const Arc& a) { return in_closed(a, u); });
  }
};

}  // namespace

std::vector<DirectionCell> boundary_cells(const std::vector<std::vector<Matrix>>& unions,
                                          const Matrix& plain, const CellOptions& options) {
  for (const auto& u : unions)
    for (const Matrix& c : u) validate_rows(c, 3, "boundary_cells: cone row");
  validate_rows(plain, 3, "boundary_cells: plain direction");
  std::map<Vector, std::vector<Arc>> by_circle;  // the boundary pieces, of every union
  std::map<Vector, Circle> circles;
  const auto circle_of = [&](const Vector& key) -> const Circle& {
    auto it = circles.find(key);
    if (it == circles.end()) it = circles.emplace(key, Circle(key)).first;
    return it->second;
  };
  // progress (budget.hpp): the unions' boundaries
  const ProgressStage progress("assembly: boundaries of the blocking cones", unions.size());
  for (const auto& u : unions) {
    progress.add();
    check_time_limit("the boundaries of the blocking cones");
    // The cones, each once, full-dimensional ones only (an empty open cone adds nothing).
    std::vector<OpenCone> cones;
    {
      std::set<Matrix> seen;
      bool everything = false;
      for (Matrix rows : u) {
        check_time_limit("the boundaries of the blocking cones");
        for (Vector& r : rows) make_primitive(r);
        std::sort(rows.begin(), rows.end());
        rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
        if (rows.empty()) everything = true;
        if (everything) break;
        if (!seen.insert(rows).second) continue;
        const Cone k = Cone::from_face(FaceForm{3, rows, {}});
        if (!k.face().equalities.empty()) continue;
        cones.push_back({k.face().inequalities, k.span().rays, k.span().lines, {}});
        for (const Vector& f : cones.back().rows) cones.back().approx.push_back(approx3(f));
      }
      if (everything) continue;  // the union is every direction: no boundary
    }
    std::vector<std::size_t> by_width(cones.size());
    for (std::size_t i = 0; i < cones.size(); ++i) by_width[i] = i;
    std::stable_sort(by_width.begin(), by_width.end(), [&](std::size_t i, std::size_t j) {
      return cones[i].rows.size() < cones[j].rows.size();
    });
    std::map<Vector, std::vector<std::size_t>> facets;  // circle -> cones with a facet on it
    for (std::size_t i = 0; i < cones.size(); ++i)
      for (const Vector& f : cones[i].rows) facets[plane_key(f)].push_back(i);
    for (const auto& [key, owners] : facets) {
      check_time_limit("the boundaries of the blocking cones");
      const Circle& k = circle_of(key);
      std::vector<Arc> closed;
      for (std::size_t i : owners)
        if (auto a = cone_arc(cones[i], k, false)) closed.push_back(*a);
      // The closed arcs less the cones' open arcs. First, while a point of what is left lies
      // in some cone, that cone's arc goes (a few cones cover most facets); a point in no
      // cone is on the boundary, and then every cone meeting the circle is subtracted, a
      // batch at a time, the widest (fewest facets) first.
      std::vector<Arc> s = subtract(closed, {}), open;
      std::vector<bool> used(cones.size(), false);
      bool uncovered = false;
      while (!s.empty() && !uncovered) {
        check_time_limit("the boundaries of the blocking cones");
        const Arc& first = s.front();
        const Vec2 u2 = first.full                   ? east()
                        : same_dir(first.a, first.b) ? first.a
                        : !same_dir(first.a, neg2(first.b)) && sgn(cross2(first.a, first.b)) > 0
                            ? primitive2(first.a.x + first.b.x, first.a.y + first.b.y)
                            : rot90(first.a);
        const Vector sample = k.to3(u2);
        const std::array<double, 3> ud = approx3(sample);
        uncovered = true;
        for (std::size_t t = 0; t < cones.size(); ++t) {
          const std::size_t ci = by_width[t];
          if (used[ci] || !contains(cones[ci], sample, ud)) continue;
          used[ci] = true;
          uncovered = false;
          if (auto a = cone_arc(cones[ci], k, true)) s = subtract(s, {*a});
          break;
        }
      }
      for (std::size_t t = 0; t < cones.size() && !s.empty(); ++t) {
        if ((t & 255) == 255) check_time_limit("the boundaries of the blocking cones");
        if (used[by_width[t]]) continue;
        const OpenCone& c = cones[by_width[t]];
        const bool points = std::all_of(s.begin(), s.end(),
                                        [](const Arc& a) { return !a.full && same_dir(a.a, a.b); });
        if (points && open.empty()) {
          s.erase(std::remove_if(s.begin(), s.end(),
                                 [&](const Arc& a) {
                                   const Vector v = k.to3(a.a);
                                   return contains(c, v, approx3(v));
                                 }),
                  s.end());
          continue;
        }
        if (meets(c, key))
          if (auto a = cone_arc(c, k, true)) open.push_back(*a);
        if (open.size() >= 32) {
          s = subtract(s, open);
          open.clear();
        }
      }
      if (!open.empty()) s = subtract(s, open);
      if (s.empty()) continue;
      std::vector<Arc>& here = by_circle[key];
      for (const Arc& a : s) {
        here.push_back(a);  // the union's boundary, and the opposite union's
        here.push_back(a.full ? a : Arc{false, neg2(a.a), neg2(a.b)});
      }
    }
  }
  // The circles that carry arcs; the isolated points (of any circle) apart: a point is a
  // vertex by itself, and only the arcs' circles need crossing.
  std::vector<BoundaryCircle> bc;
  std::set<Vector> vertices, isolated;
  for (auto& [key, pieces] : by_circle) {
    const Circle& k = circles.at(key);
    bool arcs = false;
    for (const Arc& a : pieces) {
      if (!a.full) vertices.insert(k.to3(a.a)), vertices.insert(k.to3(a.b));
      if (!a.full && same_dir(a.a, a.b))
        isolated.insert(k.to3(a.a));
      else
        arcs = true;
    }
    if (arcs) bc.push_back({k, std::move(pieces)});
  }
  const std::size_t nc = bc.size();
  // Per arcs' circle: its vertices (the pieces' ends, the crossings inside both circles'
  // pieces, the isolated points in its pieces) and every crossing with another arcs' circle.
  std::vector<std::vector<std::pair<Vec2, bool>>> points(nc);  // (point, is a vertex)
  for (std::size_t i = 0; i < nc; ++i) {
    for (const Arc& a : bc[i].pieces)
      if (!a.full) {
        points[i].push_back({a.a, true});
        points[i].push_back({a.b, true});
      }
    for (const Vector& p : isolated)
      if (dot3(bc[i].circle.h, p) == 0) {
        const Vec2 u = bc[i].circle.to2(p);
        points[i].push_back({u, bc[i].holds(u)});
      }
  }
  {
    const ProgressStage crossings("assembly: crossings of the boundaries", nc);
    for (std::size_t i = 0; i < nc; ++i) {
      crossings.add();
      for (std::size_t j = i + 1; j < nc; ++j) {
        check_time_limit("the arrangement of the blocking cones' boundaries");
        Vector w = cross3(bc[i].circle.h, bc[j].circle.h);
        make_primitive(w);
        for (int side = 0; side < 2; ++side) {
          const Vec2 ui = bc[i].circle.to2(w), uj = bc[j].circle.to2(w);
          const bool vertex = bc[i].holds(ui) && bc[j].holds(uj);
          points[i].push_back({ui, vertex});
          points[j].push_back({uj, vertex});
          if (vertex) vertices.insert(w);
          w = negated(std::move(w));
        }
      }
    }
  }
  std::vector<DirectionCell> out;
  out.reserve(vertices.size());
  for (const Vector& v : vertices) out.push_back({v, 1});
  bool any_arc = false;
  for (std::size_t i = 0; i < nc; ++i) {
    check_time_limit("the arrangement of the blocking cones' boundaries");
    const BoundaryCircle& b = bc[i];
    auto& pts = points[i];
    std::sort(pts.begin(), pts.end(), [](const auto& p, const auto& q) {
      if (same_dir(p.first, q.first)) return p.second > q.second;  // a vertex first
      return before(east(), p.first, q.first);
    });
    pts.erase(std::unique(pts.begin(), pts.end(),
                          [](const auto& p, const auto& q) { return same_dir(p.first, q.first); }),
              pts.end());
    const bool has_vertex =
        std::any_of(pts.begin(), pts.end(), [](const auto& p) { return p.second; });
    // One representative per edge: the first gap after each vertex (or the circle's first
    // gap when it has no vertex) that lies in the boundary.
    std::vector<Vec2> reps;
    if (pts.empty()) {
      if (b.holds(east())) reps.push_back(east());
    } else {
      for (std::size_t p = 0; p < pts.size(); ++p) {
        if (has_vertex ? !pts[p].second : p != 0) continue;
        const Vec2 m = inside_gap(pts[p].first, pts[(p + 1) % pts.size()].first);
        if (b.holds(m)) reps.push_back(m);
      }
    }
    for (const Vec2& m2 : reps) {
      any_arc = true;
      const Vector m = b.circle.to3(m2);
      out.push_back({m, 2});
      // Just off the edge on either side: m + t h for 0 < t <= eps meets no other circle.
      std::optional<Rational> eps;
      // The isolated points on the great circle through m and h: m + t h reaches p = a m +
      // b h (a = p . m / |m|^2, b = p . h / |h|^2) at t = b / a when a > 0.
      for (const Vector& p : isolated) {
        if (sgn(dot3(cross3(m, b.circle.h), p)) != 0) continue;
        Rational alpha(dot3(p, m), dot3(m, m));
        Rational beta(dot3(p, b.circle.h), dot3(b.circle.h, b.circle.h));
        alpha.canonicalize();  // the denominators are positive; GMP wants lowest terms
        beta.canonicalize();
        if (sgn(alpha) <= 0 || sgn(beta) == 0) continue;
        const Rational t = abs(Rational(beta / alpha));
        if (!eps || t < *eps) eps = t;
      }
      for (std::size_t j = 0; j < nc; ++j) {
        if (j == i) continue;
        const Integer gh = dot3(bc[j].circle.h, b.circle.h);
        if (gh == 0) continue;
        Rational t(dot3(bc[j].circle.h, m), gh);
        t.canonicalize();
        t = abs(t);
        if (!eps || t < *eps) eps = t;
      }
      Rational e = eps ? *eps / 2 : Rational(1);
      e.canonicalize();
      for (int side : {1, -1}) {
        Vector v(3);
        for (std::size_t c = 0; c < 3; ++c)
          v[c] = m[c] * e.get_den() + side * b.circle.h[c] * e.get_num();
        make_primitive(v);
        out.push_back({v, 3});
      }
    }
    if (out.size() > options.max_cells)
      throw LimitError("the arrangement of directions has more than " +
                       std::to_string(options.max_cells) + " cells (" + option_key("max_cells") +
                       "); raise it");
  }
  // The plain directions, in the cell they lie in; with no arcs, a direction of the one
  // region (the sphere less the isolated points) among them.
  Matrix extra = plain;
  if (!any_arc)
    for (int x = -1; x <= 1; ++x)
      for (int y = -1; y <= 1; ++y)
        for (int z = -1; z <= 1; ++z)
          if (x != 0 || y != 0 || z != 0) extra.push_back({Integer(x), Integer(y), Integer(z)});
  bool region = any_arc;
  for (Vector v : extra) {
    check_time_limit("the arrangement of the blocking cones' boundaries");
    if (is_zero(v)) continue;
    make_primitive(v);
    std::size_t dim = 3;
    if (vertices.count(v) != 0) {
      dim = 1;
    } else {
      for (const BoundaryCircle& b : bc)
        if (dot3(b.circle.h, v) == 0 && b.holds(b.circle.to2(v))) {
          dim = 2;
          break;
        }
    }
    region = region || dim == 3;
    out.push_back({v, dim});
  }
  if (!region) throw std::logic_error("boundary_cells: no direction off the isolated points");
  return out;
}

}  // namespace polycone::assembly
