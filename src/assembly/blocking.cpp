#include "polycone/assembly/blocking.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <utility>
#include <variant>

#include "polycone/cone/cone.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/geometry/contacts.hpp"
#include "polycone/geometry/convex_pieces.hpp"
#include "polycone/geometry/polygon.hpp"
#include "polycone/geometry/polyhedron.hpp"

namespace polycone::assembly {

using geometry::Point;

namespace {

// The index of pair (i, j), i < j, among n parts.
std::size_t pair_index(std::size_t i, std::size_t j, std::size_t n) {
  return i * n - i * (i + 1) / 2 + (j - i - 1);
}

// The facet rows of the cone spanned by the rays and lines (double description).
Matrix rows_of_span(SpanForm s) { return Cone::from_span(std::move(s)).face().inequalities; }

// The facets of cone{q - p}: the open cone of directions along which hull(P) swept to
// infinity meets the interior of hull(Q). No rows: every direction (the hulls overlap).
Matrix sweep_cone(const std::vector<Point>& p, const std::vector<Point>& q, std::size_t dim) {
  SpanForm s{dim, {}, {}};
  s.rays.reserve(p.size() * q.size());
  for (const Point& x : p)
    for (const Point& y : q) {
      std::vector<Rational> d(dim);
      bool zero = true;
      for (std::size_t k = 0; k < dim; ++k) {
        d[k] = y[k] - x[k];
        zero = zero && d[k] == 0;
      }
      if (!zero) s.rays.push_back(primitive_integer_vector(d));
    }
  return rows_of_span(std::move(s));
}

Rational dotq(const Point& a, const Point& b) {
  Rational s = 0;
  for (std::size_t k = 0; k < a.size(); ++k) s += a[k] * b[k];
  return s;
}

Integer det3(const Vector& a, const Vector& b, const Vector& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
         a[2] * (b[0] * c[1] - b[1] * c[0]);
}

Vector cross_int(const Vector& a, const Vector& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Integer dot_int(const Vector& a, const Vector& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

Vector integer_vector(const Point& x) { return primitive_integer_vector(x); }

// The facets of the pointed cone spanned by `rays` (distinct primitive vectors with
// w . r > 0 for each): the edges of the convex hull of their central projection on the plane
// w . x = 1, by Andrew's monotone chain in exact integers (the orientation of three projected
// rays is the sign of a 3 x 3 determinant, as w . r > 0). Empty when the rays span less
// than space.
Matrix pointed_cone_rows(const Matrix& rays, const Vector& w) {
  Vector e1 =
      w[0] != 0 || w[1] != 0 ? Vector{w[1], -w[0], Integer(0)} : Vector{Integer(0), w[2], -w[1]};
  Vector e2 = cross_int(w, e1);
  const std::size_t n = rays.size();
  std::vector<Vector> abc(n);
  for (std::size_t i = 0; i < n; ++i)
    abc[i] = {dot_int(e1, rays[i]), dot_int(e2, rays[i]), dot_int(w, rays[i])};
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
    const Vector& u = abc[i];
    const Vector& v = abc[j];
    const int x = sgn(u[0] * v[2] - v[0] * u[2]);
    if (x != 0) return x < 0;
    return sgn(u[1] * v[2] - v[1] * u[2]) < 0;
  });
  const auto turn = [&](std::size_t i, std::size_t j, std::size_t k) {
    return sgn(det3(abc[i], abc[j], abc[k]));
  };
  std::vector<std::size_t> hull;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t base = hull.size();
    for (std::size_t t = 0; t < n; ++t) {
      const std::size_t i = pass == 0 ? order[t] : order[n - 1 - t];
      while (hull.size() >= base + 2 && turn(hull[hull.size() - 2], hull.back(), i) <= 0)
        hull.pop_back();
      hull.push_back(i);
    }
    hull.pop_back();
  }
  if (hull.size() < 3) return {};
  Matrix out;
  for (std::size_t k = 0; k < hull.size(); ++k) {
    const Vector& u = rays[hull[k]];
    const Vector& v = rays[hull[(k + 1) % hull.size()]];
    Vector f = cross_int(u, v);
    if (sgn(dot_int(f, rays[hull[(k + 2) % hull.size()]])) > 0)
      for (Integer& x : f) x = -x;
    make_primitive(f);
    out.push_back(std::move(f));
  }
  return out;
}

// The facets of the closed cone {x | n . x <= 0} of the rows, as its span.
SpanForm span_of_rows(Matrix rows) {
  return Cone::from_face(FaceForm{3, std::move(rows), {}}).span();
}

// The spatial sweep cone of convex pieces P and Q, int cone(Q - P), without the double
// description over all |P| |Q| differences where it can:
// - a facet plane of P or Q that separates them strictly: the cone is pointed, all q - p on
//   one side, and its facets are the hull edges of the differences' central projection;
// - a facet plane that separates them touching, at a point c common to both: cone(Q - P)
//   is then the tangent cone of Q - P at 0, T_Q(c) + (-T_P(c)), the tangent cones spanned
//   by the facets of each piece through c (for q - p = (q - c) + (c - p), and conversely
//   a (q - c) + b (c - p) is b (q - p) + (a - b) (q - c) when a >= b, in cone(Q - P) as
//   c lies in P; alike when b > a);
// - otherwise (an overlap, or a separation by an edge-edge plane only), the double
//   description over the differences.
using Approx = std::array<double, 3>;

Approx approx(const Point& x) { return {x[0].get_d(), x[1].get_d(), x[2].get_d()}; }

// A convex piece with its corners and facets in doubles, for the filter of side_of().
struct FilteredPiece {
  const geometry::ConvexPiece* piece = nullptr;
  std::vector<Approx> vertices, normals;
  std::vector<double> offsets;
};

FilteredPiece filtered(const geometry::ConvexPiece& p) {
  FilteredPiece f;
  f.piece = &p;
  for (const Point& x : p.vertices) f.vertices.push_back(approx(x));
  for (const Point& n : p.normals) f.normals.push_back(approx(n));
  for (const Rational& o : p.offsets) f.offsets.push_back(o.get_d());
  return f;
}

// The sign of n . x - o, in doubles where a rigorous bound decides it, else exactly. Each
// double is its rational rounded (relative error below 2^-52); the products and sums add at
// most about 8 such errors of the magnitude |n| . |x| + |o|, far below 1e-12 of it.
int side_of(const Point& n, const Approx& nd, const Rational& o, double od, const Point& x,
            const Approx& xd) {
  const double s = nd[0] * xd[0] + nd[1] * xd[1] + nd[2] * xd[2] - od;
  const double mag =
      std::abs(nd[0] * xd[0]) + std::abs(nd[1] * xd[1]) + std::abs(nd[2] * xd[2]) + std::abs(od);
  if (std::isfinite(s) && std::isfinite(mag) && mag > 1e-280) {
    const double bound = mag * 1e-12;
    if (s > bound) return 1;
    if (s < -bound) return -1;
  }
  return sgn(dotq(n, x) - o);
}

// Facet k of `a` against corner i of `b`: the sign of n_k . x_i - o_k.
int facet_side(const FilteredPiece& a, std::size_t k, const FilteredPiece& b, std::size_t i) {
  return side_of(a.piece->normals[k], a.normals[k], a.piece->offsets[k], a.offsets[k],
                 b.piece->vertices[i], b.vertices[i]);
}

Matrix spatial_sweep_cone(const FilteredPiece& fp, const FilteredPiece& fq) {
  const geometry::ConvexPiece& p = *fp.piece;
  const geometry::ConvexPiece& q = *fq.piece;
  std::optional<Point> strict;
  // The touching plane: facet k of P (Q beyond it) or of Q (P beyond it).
  std::optional<std::pair<bool, std::size_t>> touch;  // (a facet of P, its index)
  for (std::size_t k = 0; k < p.normals.size() && !strict; ++k) {
    bool above = true, on = false;
    for (std::size_t i = 0; i < q.vertices.size(); ++i) {
      const int s = facet_side(fp, k, fq, i);
      if (s < 0) {
        above = false;
        break;
      }
      on = on || s == 0;
    }
    if (above && !on) strict = p.normals[k];
    if (above && on && !touch) touch = std::make_pair(true, k);
  }
  for (std::size_t k = 0; k < q.normals.size() && !strict; ++k) {
    bool beyond = true, on = false;  // P on the far side of Q's facet
    for (std::size_t i = 0; i < p.vertices.size(); ++i) {
      const int s = facet_side(fq, k, fp, i);
      if (s < 0) {
        beyond = false;
        break;
      }
      on = on || s == 0;
    }
    if (beyond && !on) {
      Point m = q.normals[k];
      for (Rational& x : m) x = -x;
      strict = m;
    }
    if (beyond && on && !touch) touch = std::make_pair(false, k);
  }
  if (strict) {
    Matrix rays;
    rays.reserve(p.vertices.size() * q.vertices.size());
    for (const Point& x : p.vertices)
      for (const Point& y : q.vertices) {
        Point d(3);
        for (std::size_t k = 0; k < 3; ++k) d[k] = y[k] - x[k];
        rays.push_back(primitive_integer_vector(d));
      }
    std::sort(rays.begin(), rays.end());
    rays.erase(std::unique(rays.begin(), rays.end()), rays.end());
    Matrix rows = pointed_cone_rows(rays, integer_vector(*strict));
    if (!rows.empty()) return rows;
  } else if (touch) {
    const FilteredPiece& owner = touch->first ? fp : fq;
    const std::size_t plane = touch->second;
    // Is corner i of `a` on the plane and inside `b`?
    const auto common_at = [&](const FilteredPiece& a, std::size_t i, const FilteredPiece& b) {
      if (facet_side(owner, plane, a, i) != 0) return false;
      for (std::size_t k = 0; k < b.piece->normals.size(); ++k)
        if (facet_side(b, k, a, i) > 0) return false;
      return true;
    };
    const FilteredPiece* at = nullptr;
    std::size_t corner = 0;
    for (std::size_t i = 0; i < p.vertices.size() && !at; ++i)
      if (common_at(fp, i, fq)) at = &fp, corner = i;
    for (std::size_t i = 0; i < q.vertices.size() && !at; ++i)
      if (common_at(fq, i, fp)) at = &fq, corner = i;
    if (at) {
      // The facets of `piece` through the common corner: its tangent cone there.
      const auto tangent = [&](const FilteredPiece& piece) {
        Matrix rows;
        for (std::size_t k = 0; k < piece.piece->normals.size(); ++k)
          if (facet_side(piece, k, *at, corner) == 0)
            rows.push_back(integer_vector(piece.piece->normals[k]));
        return span_of_rows(std::move(rows));
      };
      const SpanForm tq = tangent(fq), tp = tangent(fp);
      SpanForm sum{3, tq.rays, tq.lines};
      for (Vector r : tp.rays) {
        for (Integer& x : r) x = -x;
        sum.rays.push_back(std::move(r));
      }
      sum.lines.insert(sum.lines.end(), tp.lines.begin(), tp.lines.end());
      return rows_of_span(std::move(sum));
    }
  }
  return sweep_cone(p.vertices, q.vertices, 3);
}

// The shape's bounding box, lo and hi per coordinate.
std::pair<Point, Point> bounds(const geometry::Shape& s) {
  const std::vector<Point>* v = nullptr;
  if (const auto* poly = std::get_if<geometry::Polygon>(&s.body))
    v = &poly->vertices;
  else
    v = &std::get<geometry::Polyhedron>(s.body).vertices;
  Point lo = v->front(), hi = v->front();
  for (const Point& p : *v)
    for (std::size_t k = 0; k < p.size(); ++k) {
      if (p[k] < lo[k]) lo[k] = p[k];
      if (p[k] > hi[k]) hi[k] = p[k];
    }
  return {lo, hi};
}

// Boxes with a gap between them along some axis: the shapes cannot touch.
bool apart(const std::pair<Point, Point>& a, const std::pair<Point, Point>& b) {
  for (std::size_t k = 0; k < a.first.size(); ++k)
    if (a.second[k] < b.first[k] || b.second[k] < a.first[k]) return true;
  return false;
}

std::string shape_label(const Assembly& a, std::size_t part, std::size_t shape) {
  if (a.parts[part].shapes.size() == 1) return part_label(a, part);
  return part_label(a, part) + ".shapes[" + std::to_string(shape) + "]";
}

}  // namespace

const PairRelation& Relations::pair(std::size_t i, std::size_t j) const {
  if (i > j) std::swap(i, j);
  if (i == j || j >= parts) throw InputError("Relations::pair: no pair of those parts");
  return pairs[pair_index(i, j, parts)];
}

Matrix Relations::contact_normals() const {
  Matrix out;
  for (const PairRelation& p : pairs)
    for (const Contact& c : p.contacts)
      for (const auto& n : c.normals) out.push_back(primitive_integer_vector(n));
  return out;
}

Matrix Relations::sweep_planes() const {
  Matrix out;
  for (const PairRelation& p : pairs)
    for (const Matrix& m : p.sweeps) out.insert(out.end(), m.begin(), m.end());
  return out;
}

Relations pair_relations(const Assembly& a) {
  validate(a);
  Relations r;
  r.space = a.space;
  r.parts = a.parts.size();
  for (const Part& part : a.parts) r.names.push_back(part.name);
  const std::size_t dim = point_dim(a.space);
  // The pieces by part and shape (for the contacts' overlap test), and by part.
  std::vector<std::vector<std::vector<geometry::ConvexPiece>>> shape_pieces(r.parts);
  std::vector<std::vector<geometry::ConvexPiece>> pieces(r.parts);
  for (std::size_t i = 0; i < r.parts; ++i)
    for (const geometry::Shape& s : a.parts[i].shapes) {
      shape_pieces[i].push_back(geometry::convex_pieces(s));
      pieces[i].insert(pieces[i].end(), shape_pieces[i].back().begin(),
                       shape_pieces[i].back().end());
    }
  std::vector<std::vector<FilteredPiece>> approximate(r.parts);
  if (dim == 3)
    for (std::size_t i = 0; i < r.parts; ++i)
      for (const geometry::ConvexPiece& piece : pieces[i])
        approximate[i].push_back(filtered(piece));
  std::vector<std::vector<std::pair<Point, Point>>> boxes(r.parts);
  for (std::size_t i = 0; i < r.parts; ++i)
    for (const geometry::Shape& s : a.parts[i].shapes) boxes[i].push_back(bounds(s));
  // progress (budget.hpp): the pairs of parts
  const ProgressStage progress("assembly: pairs of parts", r.parts * (r.parts - 1) / 2);
  for (std::size_t i = 0; i < r.parts; ++i)
    for (std::size_t j = i + 1; j < r.parts; ++j) {
      check_time_limit("the assembly's blocking relations");
      progress.add();
      PairRelation p;
      p.a = i;
      p.b = j;
      // The union of the pieces does not meet b exactly when no piece does, so the
      // contacts of the pieces together constrain the part (to first order) as its union.
      for (std::size_t si = 0; si < a.parts[i].shapes.size(); ++si)
        for (std::size_t sj = 0; sj < a.parts[j].shapes.size(); ++sj) {
          if (apart(boxes[i][si], boxes[j][sj])) continue;  // no contact, no overlap
          std::vector<Contact> c = geometry::contacts_between(
              a.parts[i].shapes[si], a.parts[j].shapes[sj], shape_pieces[i][si],
              shape_pieces[j][sj], shape_label(a, i, si), shape_label(a, j, sj), a.parts[j].name);
          p.contacts.insert(p.contacts.end(), c.begin(), c.end());
        }
      for (std::size_t k = 0; k < p.contacts.size(); ++k)
        p.contacts[k].name = a.parts[j].name + " " + std::to_string(k + 1);
      for (std::size_t pi = 0; pi < pieces[i].size(); ++pi)
        for (std::size_t qj = 0; qj < pieces[j].size(); ++qj) {
          check_time_limit("the assembly's sweep cones");
          Matrix rows = dim == 3 ? spatial_sweep_cone(approximate[i][pi], approximate[j][qj])
                                 : sweep_cone(pieces[i][pi].vertices, pieces[j][qj].vertices, dim);
          if (rows.empty())  // the contact derivation finds overlaps first
            throw InputError(part_label(a, i) + " and " + part_label(a, j) +
                             " overlap: their interiors meet");
          p.sweeps.push_back(std::move(rows));
        }
      r.pairs.push_back(std::move(p));
    }
  return r;
}

bool blocks_infinitesimally(const Relations& r, std::size_t blocker, std::size_t mover,
                            const Vector& v) {
  const PairRelation& p = r.pair(blocker, mover);
  // The contacts are on p.a; moving p.b along v is moving p.a along -v.
  const int s = mover == p.a ? 1 : -1;
  for (const Contact& c : p.contacts) {
    bool all_push = true, some_push = false;
    for (const auto& n : c.normals) {
      Rational d = 0;
      for (std::size_t k = 0; k < n.size(); ++k) d += n[k] * v[k];
      const bool push = s * sgn(d) > 0;
      all_push = all_push && push;
      some_push = some_push || push;
    }
    if (c.combine == Combine::any ? all_push : some_push) return true;
  }
  return false;
}

bool blocks_extended(const Relations& r, std::size_t blocker, std::size_t mover, const Vector& v) {
  const PairRelation& p = r.pair(blocker, mover);
  const int s = mover == p.a ? 1 : -1;
  for (const Matrix& rows : p.sweeps) {
    bool inside = true;
    for (const Vector& f : rows)
      if (s * sign_of_dot(f, v) >= 0) {
        inside = false;
        break;
      }
    if (inside) return true;
  }
  return false;
}

std::vector<Contact> contacts_of(const Relations& r, const PartSet& moving, const PartSet& rest) {
  std::vector<Contact> out;
  for (const PairRelation& p : r.pairs) {
    const bool a_moves = std::binary_search(moving.begin(), moving.end(), p.a);
    const bool b_moves = std::binary_search(moving.begin(), moving.end(), p.b);
    const bool a_rest = std::binary_search(rest.begin(), rest.end(), p.a);
    const bool b_rest = std::binary_search(rest.begin(), rest.end(), p.b);
    if (a_moves && b_rest) {
      out.insert(out.end(), p.contacts.begin(), p.contacts.end());
    } else if (b_moves && a_rest) {
      // The same contacts seen from b: the same points, the normals reversed.
      for (Contact c : p.contacts) {
        c.with = r.names[p.a];
        for (auto& n : c.normals)
          for (Rational& x : n) x = -x;
        out.push_back(std::move(c));
      }
    }
  }
  return out;
}

}  // namespace polycone::assembly
