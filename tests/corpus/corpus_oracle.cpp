// The corpus tests' independent sweep oracle (tests/corpus/check_corpus.py drives it):
//
//   corpus_oracle ASSEMBLY.json < queries
//
// reads the assembly as `polycone assembly` does (io::read_assembly_file), cuts every shape
// into geometry::convex_pieces, checks the pieces (their volumes add up to the shape's volume,
// exactly), and answers each query line
//
//   dx dy dz <TAB> remove names (|-separated) <TAB> from names (|-separated)
//
// with "free" when every piece of `remove`, translated by t (dx, dy, dz) for every t >= 0,
// stays out of the interior of every piece of `from`, else "hit <part> <k> <part> <k>" (the
// first pair of pieces that meets). The sweep test is the separating axis theorem of
// tests/assembly/sweep_oracle.hpp (sweep_hits: the faces of both, the cross products of their
// edges), not the library's cone of Minkowski differences; the axes are tried in a cheap
// order and the test stops as soon as the interval of t is empty, which decides the same.
// Before the queries it prints "pieces <part> <count>" per part; errors go to stderr, exit 1.
#include <algorithm>
#include <array>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "assembly/sweep_oracle.hpp"
#include "polycone/geometry/convex_pieces.hpp"
#include "polycone/io/assembly_file.hpp"

namespace {

using polycone::Integer;
using polycone::Rational;
using polycone::geometry::ConvexPiece;
using polycone::geometry::Point;
namespace ta = polycone::testing_assembly;

// A piece for the sweep test: its corners as integers over one common denominator (so that
// the projections, most of the work, are integer dot products), its face normals and edge
// directions as primitive integer vectors, its bounding box.
using I3 = std::array<Integer, 3>;

struct Piece {
  ta::Convex convex;
  std::vector<I3> corners;  // scale * vertices
  Integer scale;
  std::vector<I3> faces, edges;
  std::vector<Rational> lo, hi;
};

I3 integer_axis(const Point& v) {
  const polycone::Vector w = polycone::primitive_integer_vector(v);
  return {w[0], w[1], w[2]};
}

Integer idot(const I3& a, const I3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

I3 icross(const I3& a, const I3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// The edge directions of a convex polyhedron from its corners and facets: two facets that
// share two corners meet in an edge, along the cross product of their normals.
std::vector<Point> edge_directions(const ConvexPiece& c) {
  std::map<std::pair<std::size_t, std::size_t>, int> shared;
  for (const Point& v : c.vertices) {
    std::vector<std::size_t> tight;
    for (std::size_t k = 0; k < c.normals.size(); ++k)
      if (ta::dotq(c.normals[k], v) == c.offsets[k]) tight.push_back(k);
    if (tight.size() < 3) throw std::runtime_error("a corner on fewer than three facets");
    for (std::size_t a = 0; a < tight.size(); ++a)
      for (std::size_t b = a + 1; b < tight.size(); ++b) ++shared[{tight[a], tight[b]}];
  }
  std::vector<Point> out;
  std::vector<polycone::Vector> keys;
  for (const auto& [pair, count] : shared) {
    if (count < 2) continue;
    const Point d = ta::crossq(c.normals[pair.first], c.normals[pair.second]);
    if (d[0] == 0 && d[1] == 0 && d[2] == 0) continue;
    ta::add_axis(out, keys, d);
  }
  return out;
}

// The volume of a convex polyhedron: each facet's corners in order around its normal, fanned
// from the first, as tetrahedra with the piece's first corner.
Rational piece_volume(const ConvexPiece& c) {
  Rational vol = 0;
  const Point& o = c.vertices[0];
  for (std::size_t k = 0; k < c.normals.size(); ++k) {
    std::vector<Point> f;
    for (const Point& v : c.vertices)
      if (ta::dotq(c.normals[k], v) == c.offsets[k]) f.push_back(v);
    if (f.size() < 3) throw std::runtime_error("a facet with fewer than three corners");
    const Point& n = c.normals[k];
    const Point u = ta::minus(f[1], f[0]);
    const Point w = ta::crossq(n, u);
    // the angle of d = x - f[0] about f[0] in the basis (u, w), exactly: half-plane first
    auto half = [&](const Point& d) {
      const Rational s = ta::dotq(w, d);
      return s < 0 || (s == 0 && ta::dotq(u, d) < 0);
    };
    // f[0] is a corner of a convex polygon: the others lie within a half-turn seen from it,
    // at angles in (-pi, pi) from u, the negative ones (half) first
    std::vector<Point> rest(f.begin() + 1, f.end());
    std::sort(rest.begin(), rest.end(), [&](const Point& a, const Point& b) {
      const Point da = ta::minus(a, f[0]), db = ta::minus(b, f[0]);
      if (half(da) != half(db)) return half(da);
      return ta::dotq(ta::crossq(da, db), n) > 0;
    });
    for (std::size_t i = 0; i + 1 < rest.size(); ++i) {
      const Point a = ta::minus(f[0], o), b = ta::minus(rest[i], o), d = ta::minus(rest[i + 1], o);
      vol += ta::dotq(a, ta::crossq(b, d));
    }
  }
  return vol / 6;
}

Rational mesh_volume(const polycone::geometry::Polyhedron& p) {
  Rational vol = 0;
  for (const auto& t : p.triangles)
    vol += ta::dotq(p.vertices[t[0]], ta::crossq(p.vertices[t[1]], p.vertices[t[2]]));
  return vol / 6;
}

Piece make_piece(const ConvexPiece& c) {
  Piece p;
  p.convex.vertices = c.vertices;
  p.convex.faces = c.normals;
  p.convex.edges = edge_directions(c);
  p.scale = 1;
  for (const Point& v : c.vertices)
    for (const Rational& x : v) p.scale = lcm(p.scale, Integer(x.get_den()));
  for (const Point& v : c.vertices) {
    I3 w;
    for (std::size_t i = 0; i < 3; ++i) w[i] = Integer(v[i] * p.scale);
    p.corners.push_back(w);
  }
  for (const Point& n : p.convex.faces) p.faces.push_back(integer_axis(n));
  for (const Point& e : p.convex.edges) p.edges.push_back(integer_axis(e));
  p.lo = p.hi = c.vertices[0];
  for (const Point& v : c.vertices)
    for (std::size_t i = 0; i < 3; ++i) {
      p.lo[i] = std::min(p.lo[i], v[i]);
      p.hi[i] = std::max(p.hi[i], v[i]);
    }
  return p;
}

// sweep_hits(p, q, v) of sweep_oracle.hpp, with the same intervals of t, the axes taken q's
// faces, p's faces, then the edge pairs, stopping once the interval is empty. First the
// bounding boxes: P's box swept along v must meet Q's box's interior.
bool hits(const Piece& p, const Piece& q, const Point& v) {
  for (std::size_t i = 0; i < 3; ++i) {
    // the swept box spans [lo + t v, hi + t v], t >= 0, along axis i
    const bool below = v[i] <= 0 && p.hi[i] <= q.lo[i];
    const bool above = v[i] >= 0 && p.lo[i] >= q.hi[i];
    if (below || above) return false;
  }
  Rational lo = 0;
  std::optional<Rational> hi;
  auto range = [](const Piece& x, const I3& n, Rational& lo_out, Rational& hi_out) {
    Integer a = idot(n, x.corners[0]), b = a;
    for (const I3& c : x.corners) {
      const Integer d = idot(n, c);
      if (d < a) a = d;
      if (d > b) b = d;
    }
    lo_out = Rational(a, x.scale);
    hi_out = Rational(b, x.scale);
    lo_out.canonicalize();
    hi_out.canonicalize();
  };
  auto axis = [&](const I3& n) {  // false: this axis separates for every t >= 0
    Rational pmin, pmax, qmin, qmax;
    range(p, n, pmin, pmax);
    range(q, n, qmin, qmax);
    const Rational s = n[0] * v[0] + n[1] * v[1] + n[2] * v[2];
    if (s == 0) return pmax > qmin && pmin < qmax;
    Rational a = (qmin - pmax) / s, b = (qmax - pmin) / s;
    if (s < 0) std::swap(a, b);
    if (a > lo) lo = a;
    if (!hi || b < *hi) hi = b;
    return !hi || lo < *hi;
  };
  for (const I3& n : q.faces)
    if (!axis(n)) return false;
  for (const I3& n : p.faces)
    if (!axis(n)) return false;
  for (const I3& e : p.edges)
    for (const I3& f : q.edges) {
      const I3 n = icross(e, f);
      if (n[0] == 0 && n[1] == 0 && n[2] == 0) continue;
      if (!axis(n)) return false;
    }
  return true;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) out.push_back(cur);
  return out;
}

int run(const std::string& file) {
  const polycone::assembly::Assembly a = polycone::io::read_assembly_file(file);
  if (a.space != polycone::Space::spatial) throw std::runtime_error("a spatial assembly only");
  std::map<std::string, std::vector<Piece>> pieces;
  std::map<std::string, std::size_t> small;  // pieces small enough to check against sweep_hits
  for (const auto& part : a.parts) {
    std::vector<Piece>& out = pieces[part.name];
    for (const auto& shape : part.shapes) {
      const auto& poly = std::get<polycone::geometry::Polyhedron>(shape.body);
      const std::vector<ConvexPiece> cut = polycone::geometry::convex_pieces(shape);
      Rational total = 0;
      for (const ConvexPiece& c : cut) {
        total += piece_volume(c);
        out.push_back(make_piece(c));
      }
      const Rational want = mesh_volume(poly);
      if (total != want) {
        std::ostringstream msg;
        msg << part.name << ": the pieces' volumes add up to " << total << ", the mesh's is "
            << want;
        throw std::runtime_error(msg.str());
      }
    }
    std::printf("pieces %s\t%zu\n", part.name.c_str(), out.size());
  }
  std::fflush(stdout);
  std::string line;
  while (std::getline(std::cin, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> f = split(line, '\t');
    if (f.size() != 3) throw std::runtime_error("bad query: " + line);
    std::istringstream d(f[0]);
    Point v(3);
    for (Rational& x : v) {
      std::string t;
      d >> t;
      x = Rational(t);
      x.canonicalize();
    }
    std::string answer = "free";
    for (const std::string& r : split(f[1], '|')) {
      if (!pieces.count(r)) throw std::runtime_error("no part " + r);
      for (const std::string& s : split(f[2], '|')) {
        if (!pieces.count(s)) throw std::runtime_error("no part " + s);
        const std::vector<Piece>& ps = pieces[r];
        const std::vector<Piece>& qs = pieces[s];
        for (std::size_t i = 0; i < ps.size() && answer == "free"; ++i)
          for (std::size_t j = 0; j < qs.size(); ++j) {
            const bool h = hits(ps[i], qs[j], v);
            // the shortcut against the header's plain sweep_hits, where that is cheap
            if (ps[i].convex.edges.size() * qs[j].convex.edges.size() <= 64 &&
                h != ta::sweep_hits(ps[i].convex, qs[j].convex, v))
              throw std::runtime_error("the early-exit sweep test disagrees with sweep_hits");
            if (h) {
              answer = "hit " + r + "\t" + std::to_string(i) + "\t" + s + "\t" + std::to_string(j);
              break;
            }
          }
      }
    }
    std::printf("%s\n", answer.c_str());
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: corpus_oracle ASSEMBLY.json < queries\n");
    return 1;
  }
  try {
    return run(argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "corpus_oracle: %s\n", e.what());
    return 1;
  }
}
