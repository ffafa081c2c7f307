#include "polycone/assembly/blocking.hpp"

#include <algorithm>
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
  const Cone c = Cone::from_span(std::move(s));
  return c.face().inequalities;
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
  std::vector<std::vector<std::vector<Point>>> pieces(r.parts);
  r.hull_swept.assign(r.parts, false);
  for (std::size_t i = 0; i < r.parts; ++i) {
    for (const geometry::Shape& s : a.parts[i].shapes) {
      for (auto& piece : geometry::convex_pieces(s)) pieces[i].push_back(std::move(piece.vertices));
    }
  }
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
              a.parts[i].shapes[si], a.parts[j].shapes[sj], shape_label(a, i, si),
              shape_label(a, j, sj), a.parts[j].name);
          p.contacts.insert(p.contacts.end(), c.begin(), c.end());
        }
      for (std::size_t k = 0; k < p.contacts.size(); ++k)
        p.contacts[k].name = a.parts[j].name + " " + std::to_string(k + 1);
      const bool hulls = r.hull_swept[i] || r.hull_swept[j];
      for (const auto& pi : pieces[i])
        for (const auto& qj : pieces[j]) {
          Matrix rows = sweep_cone(pi, qj, dim);
          if (rows.empty() && !hulls)  // the contact derivation finds overlaps first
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
