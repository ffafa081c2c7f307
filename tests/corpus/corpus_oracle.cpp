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
#include <chrono>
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

Rational mesh_volume(const polycone::geometry::Polyhedron& p) {
  Rational vol = 0;
  for (const auto& t : p.triangles)
    vol += ta::dotq(p.vertices[t[0]], ta::crossq(p.vertices[t[1]], p.vertices[t[2]]));
  return vol / 6;
}

// A piece prepared for the sweep test, and its volume: the corners in integers over their
// common denominator; which corners lie on which facet (exactly); the edge directions (two
// facets sharing two corners meet in an edge, along the cross product of their normals); the
// volume from each facet's corners in order around its normal, fanned, as tetrahedra with the
// first corner.
Piece make_piece(const ConvexPiece& c, Rational& volume) {
  Piece p;
  p.convex.vertices = c.vertices;
  p.convex.faces = c.normals;
  p.scale = 1;
  for (const Point& v : c.vertices)
    for (const Rational& x : v) p.scale = lcm(p.scale, Integer(x.get_den()));
  for (const Point& v : c.vertices) {
    I3 w;
    for (std::size_t i = 0; i < 3; ++i) w[i] = Integer(v[i] * p.scale);
    p.corners.push_back(w);
  }
  for (const Point& n : c.normals) p.faces.push_back(integer_axis(n));
  std::vector<std::vector<std::size_t>> on(c.normals.size());  // corners on each facet
  std::vector<std::vector<std::size_t>> tight(c.vertices.size());
  for (std::size_t k = 0; k < c.normals.size(); ++k) {
    // normals[k] is primitive integer: offsets[k] * scale is the corners' n . X on it
    I3 n;
    for (std::size_t i = 0; i < 3; ++i) n[i] = Integer(c.normals[k][i]);
    const Rational level = c.offsets[k] * p.scale;
    for (std::size_t j = 0; j < p.corners.size(); ++j)
      if (Rational(idot(n, p.corners[j])) == level) {
        on[k].push_back(j);
        tight[j].push_back(k);
      }
    if (on[k].size() < 3) throw std::runtime_error("a facet with fewer than three corners");
  }
  std::map<std::pair<std::size_t, std::size_t>, int> shared;
  for (const auto& t : tight) {
    if (t.size() < 3) throw std::runtime_error("a corner on fewer than three facets");
    for (std::size_t a = 0; a < t.size(); ++a)
      for (std::size_t b = a + 1; b < t.size(); ++b) ++shared[{t[a], t[b]}];
  }
  std::vector<polycone::Vector> keys;
  for (const auto& [pair, count] : shared) {
    if (count < 2) continue;
    const Point d = ta::crossq(c.normals[pair.first], c.normals[pair.second]);
    if (d[0] == 0 && d[1] == 0 && d[2] == 0) continue;
    const std::size_t before = p.convex.edges.size();
    ta::add_axis(p.convex.edges, keys, d);
    if (p.convex.edges.size() > before) p.edges.push_back(integer_axis(d));
  }
  // The volume, times 6 scale^3.
  Integer vol = 0;
  const I3& o = p.corners[0];
  auto sub = [](const I3& a, const I3& b) -> I3 { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; };
  for (std::size_t k = 0; k < on.size(); ++k) {
    const I3& n = p.faces[k];
    const I3& f0 = p.corners[on[k][0]];
    const I3 u = sub(p.corners[on[k][1]], f0);
    const I3 w = icross(n, u);
    // the angle of d = x - f0 in the basis (u, w), exactly: f0 is a corner of a convex
    // polygon, so the others lie within a half-turn seen from it, at angles in (-pi, pi)
    // from u; the negative ones (half) first
    auto half = [&](const I3& d) {
      const Integer s = idot(w, d);
      return s < 0 || (s == 0 && idot(u, d) < 0);
    };
    std::vector<I3> rest;
    for (std::size_t i = 1; i < on[k].size(); ++i) rest.push_back(sub(p.corners[on[k][i]], f0));
    std::sort(rest.begin(), rest.end(), [&](const I3& a, const I3& b) {
      if (half(a) != half(b)) return half(a);
      return idot(icross(a, b), n) > 0;
    });
    const I3 a = sub(f0, o);
    for (std::size_t i = 0; i + 1 < rest.size(); ++i) {
      // (f0 - o) . ((f0 + r_i - o) x (f0 + r_i+1 - o)), with f0 + r = the corner
      const I3 b = {a[0] + rest[i][0], a[1] + rest[i][1], a[2] + rest[i][2]};
      const I3 d = {a[0] + rest[i + 1][0], a[1] + rest[i + 1][1], a[2] + rest[i + 1][2]};
      vol += idot(a, icross(b, d));
    }
  }
  volume = Rational(vol, 6 * p.scale * p.scale * p.scale);
  volume.canonicalize();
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
      const auto t0 = std::chrono::steady_clock::now();
      const std::vector<ConvexPiece> cut = polycone::geometry::convex_pieces(shape);
      const auto t1 = std::chrono::steady_clock::now();
      Rational total = 0;
      for (const ConvexPiece& c : cut) {
        Rational vol;
        out.push_back(make_piece(c, vol));
        if (vol <= 0) throw std::runtime_error(part.name + ": a piece of volume <= 0");
        total += vol;
      }
      const auto t2 = std::chrono::steady_clock::now();
      std::fprintf(stderr, "%s: convex_pieces %.2f s, the oracle's checks %.2f s\n",
                   part.name.c_str(), std::chrono::duration<double>(t1 - t0).count(),
                   std::chrono::duration<double>(t2 - t1).count());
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
              std::ostringstream hit;
              hit << "hit " << r << '\t' << i << '\t' << s << '\t' << j;
              answer = hit.str();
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
