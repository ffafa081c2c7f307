#include "instances.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>
#include <utility>

#include "polycone/cone/conversion.hpp"
#include "py_random.hpp"
#include "support/families.hpp"

namespace polycone::bench {

const char* direction_name(Direction d) { return d == Direction::h_to_v ? "HtoV" : "VtoH"; }

std::size_t Instance::input_rows() const {
  return direction == Direction::h_to_v ? face.inequalities.size() + face.equalities.size()
                                        : span.rays.size() + span.lines.size();
}

namespace {

Instance from_face(FaceForm f) {
  Instance in;
  in.direction = Direction::h_to_v;
  in.face = std::move(f);
  return in;
}

Instance from_span(SpanForm s) {
  Instance in;
  in.direction = Direction::v_to_h;
  in.span = std::move(s);
  return in;
}

Vector primitive_of(const std::vector<long>& xs) {
  Vector v;
  for (long x : xs) v.emplace_back(x);
  make_primitive(v);
  return v;
}

std::string format_name(const char* fmt, long a, long b = 0) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

// ---- cyclic polytopes, as gen.py builds them ----------------------------------------
// Centred parameters t = i - n/2 keep the moment coordinates t^k small (gen.py does the
// same; families::cyclic_v uses t = 1..n, whose entries reach n^d).

std::vector<long> cyclic_parameters(long n) {
  std::vector<long> ts;
  for (long i = 0; i < n; ++i) ts.push_back(i - n / 2);
  return ts;
}

SpanForm cyclic_span(long d, long n) {
  SpanForm s;
  s.dim = static_cast<std::size_t>(d + 1);
  for (long t : cyclic_parameters(n)) {
    Vector r;
    Integer p = 1;
    for (long k = 0; k <= d; ++k) {
      r.push_back(p);
      p *= t;
    }
    s.rays.push_back(std::move(r));
  }
  return s;
}

// The facets of C(n, d) are the d-subsets satisfying Gale's evenness condition: every
// maximal block of consecutive indices touching neither 0 nor n-1 has even length.
void gale_subsets(long n, long d, long start, std::vector<long>& cur,
                  std::vector<std::vector<long>>& out) {
  const long k = d - static_cast<long>(cur.size());
  if (k == 0) {
    out.push_back(cur);
    return;
  }
  for (long s = start; s < n; ++s)
    for (long len = 1; len <= k; ++len) {
      const long e = s + len - 1;
      if (e > n - 1) break;
      if (s != 0 && e != n - 1 && len % 2 == 1) continue;
      for (long j = s; j <= e; ++j) cur.push_back(j);
      gale_subsets(n, d, e + 2, cur, out);
      cur.resize(cur.size() - static_cast<std::size_t>(len));
    }
}

// The facet through the moment points of the roots S is the polynomial prod (t - r),
// oriented to be >= 0 on the other vertices; as a face vector it is minus that.
FaceForm cyclic_face(long d, long n) {
  const std::vector<long> ts = cyclic_parameters(n);
  std::vector<std::vector<long>> subsets;
  std::vector<long> cur;
  gale_subsets(n, d, 0, cur, subsets);
  FaceForm f;
  f.dim = static_cast<std::size_t>(d + 1);
  for (const auto& sub : subsets) {
    Vector c{Integer(1)};  // coefficients c_0..c_k of the polynomial
    for (long j : sub) {
      Vector nc(c.size() + 1, Integer(0));
      for (std::size_t k = 0; k < c.size(); ++k) {
        nc[k + 1] += c[k];
        nc[k] -= ts[static_cast<std::size_t>(j)] * c[k];
      }
      c = std::move(nc);
    }
    long other = 0;
    std::set<long> in_sub(sub.begin(), sub.end());
    while (in_sub.count(other)) ++other;
    Integer value = 0, power = 1;
    for (const auto& ck : c) {
      value += ck * power;
      power *= ts[static_cast<std::size_t>(other)];
    }
    if (value > 0)
      for (auto& x : c) x = -x;  // face vector a with a.x <= 0 on the cone
    make_primitive(c);
    f.inequalities.push_back(std::move(c));
  }
  return f;
}

// ---- random face-form cones, gen.py's rand_face(kind='sph' / 'hs') ---------------------

double python_round(double x) { return std::nearbyint(x); }  // round half to even

std::vector<double> unit_sphere(PyRandom& rng, long d) {
  while (true) {
    std::vector<double> v;
    for (long i = 0; i < d; ++i) v.push_back(rng.gauss(0, 1));
    double s = 0;
    for (double x : v) s += x * x;  // Python 3.11's sum(): plain left-to-right addition
    const double n = std::sqrt(s);
    if (n > 1e-9) {
      for (auto& x : v) x /= n;
      return v;
    }
  }
}

enum class RandomKind { sph, hs };

// m distinct primitive vectors a with a.e_d < 0, interior direction e_d.
// sph, d = 3: exactly on x^2 + y^2 = z^2 (Pythagorean parametrisation, q = 300), so all
// are extreme; sph, d > 3: (round(100 w), -100) with w uniform on S^{d-2}, near that cone,
// so almost all are. hs: u uniform on S^{d-1} with |u_d| >= 0.05, flipped to u_d < 0,
// rounded to 1000 (d = 3) / 100 (d > 3): typical random rows, many of them redundant.
Matrix random_rows(long d, long m, RandomKind kind, std::uint32_t seed) {
  PyRandom rng(seed);
  Matrix out;
  std::set<Vector> seen;
  while (static_cast<long>(out.size()) < m) {
    std::vector<long> a;
    if (kind == RandomKind::sph && d == 3) {
      const long q = 300;
      double th = rng.uniform(-std::numbers::pi, std::numbers::pi);
      long sx = 1;
      if (std::abs(th) > std::numbers::pi / 2) {
        th = std::copysign(std::numbers::pi, th) - th;
        sx = -1;
      }
      const long p = static_cast<long>(python_round(q * std::tan(th / 2)));
      a = {sx * (q * q - p * p), 2 * p * q, -(q * q + p * p)};
    } else if (kind == RandomKind::sph) {
      for (double x : unit_sphere(rng, d - 1))
        a.push_back(static_cast<long>(python_round(100 * x)));
      a.push_back(-100);
    } else {
      std::vector<double> u = unit_sphere(rng, d);
      if (std::abs(u.back()) < 0.05) continue;
      if (u.back() > 0)
        for (auto& x : u) x = -x;
      const double sc = d == 3 ? 1000 : 100;
      for (double x : u) a.push_back(static_cast<long>(python_round(sc * x)));
      if (a.back() >= 0) continue;
    }
    Vector v = primitive_of(a);
    if (!seen.insert(v).second) continue;
    out.push_back(std::move(v));
  }
  return out;
}

// gen.py's seed for rand<kind>_d<d>_m<m>: + 1 for sph, + 2 for hs. The rays of the randray
// instances use the sph seed + 2 (+ 3 in all), which gen.py does not use, so that they are
// not the polar of a yardstick instance.
std::uint32_t random_seed(long d, long m, RandomKind kind = RandomKind::sph) {
  return static_cast<std::uint32_t>(1000003 * d + 1009 * m + (kind == RandomKind::sph ? 1 : 2));
}

FaceForm random_face(long d, long m, RandomKind kind) {
  return FaceForm{
      static_cast<std::size_t>(d), random_rows(d, m, kind, random_seed(d, m, kind)), {}};
}

SpanForm random_span(long d, long m) {
  Matrix rays = random_rows(d, m, RandomKind::sph, random_seed(d, m) + 2);
  for (auto& r : rays)
    for (auto& x : r) x = -x;  // rays around +e_d
  return SpanForm{static_cast<std::size_t>(d), std::move(rays), {}};
}

// The yardstick's "back direction" of a cone without a closed form: gen.py converts its
// file with scdd_gmp and benchmarks the result in the other direction. Here polycone's
// exact conversion derives it, before timing: the same cone and the same primitive rows,
// in another order (sorted here, so the instance does not depend on the converter's
// order).
//
// With a lineality space (or implicit equalities) the rows are not unique. polycone
// reduces the other rows orthogonally modulo it, which gives entries of 14 digits on
// randsph_d6_m004; scdd_gmp's rows instead are zero on the last coordinates, where its
// basis of the lines has its pivots. reduce_on_last_coordinates does the same: the basis
// becomes one primitive row per pivot column, chosen from the last column down, with a
// positive pivot and zeros on the other pivot columns; every other row gets zeros on the
// pivot columns by adding multiples of the basis (which keeps the cone), then is made
// primitive. On the yardstick's two instances with lines (randsph_d6_m004,
// randhs_d6_m004) this gives scdd_gmp's very rows.
void reduce_on_last_coordinates(Matrix& basis, Matrix& rows) {
  if (basis.empty()) return;
  const std::size_t n = basis.front().size();
  // eliminate col from v with the pivot row p (p[col] > 0), keeping v's direction
  const auto eliminate = [](Vector& v, const Vector& p, std::size_t col) {
    if (v[col] == 0) return;
    const Integer f = v[col];
    for (std::size_t j = 0; j < v.size(); ++j) v[j] = p[col] * v[j] - f * p[j];
    make_primitive(v);
  };
  std::vector<std::pair<std::size_t, Vector>> pivots;  // (column, row)
  Matrix rest = basis;
  for (std::size_t col = n; col-- > 0 && !rest.empty();) {
    auto it = std::find_if(rest.begin(), rest.end(), [&](const Vector& v) { return v[col] != 0; });
    if (it == rest.end()) continue;
    Vector p = std::move(*it);
    rest.erase(it);
    if (p[col] < 0)
      for (auto& x : p) x = -x;  // a line's sign is free
    make_primitive(p);
    for (auto& v : rest) eliminate(v, p, col);
    for (auto& [c, q] : pivots) eliminate(q, p, col);
    pivots.emplace_back(col, std::move(p));
  }
  for (auto& v : rows)
    for (const auto& [c, q] : pivots) eliminate(v, q, c);
  std::sort(pivots.begin(), pivots.end(),
            [](const auto& x, const auto& y) { return x.first < y.first; });
  basis.clear();
  for (auto& [c, q] : pivots) basis.push_back(std::move(q));
}

Instance derived_span(const FaceForm& f) {
  SpanForm s = to_span_form(f);
  reduce_on_last_coordinates(s.lines, s.rays);
  std::sort(s.rays.begin(), s.rays.end());
  return from_span(std::move(s));
}

Instance derived_face(const SpanForm& s) {
  FaceForm f = to_face_form(s);
  reduce_on_last_coordinates(f.equalities, f.inequalities);
  std::sort(f.inequalities.begin(), f.inequalities.end());
  return from_face(std::move(f));
}

// ---- contact wrench cones, gen.py's cwc_box + cwc_rays ---------------------------------

struct Contact {
  std::array<long, 3> p, n, t1, t2;  // point, inner normal, tangents
};

// k contacts at distinct random integer points on three mutually orthogonal faces of the
// box [-10,10]x[-6,6]x[-4,4]: bottom (normal +z), x = -10 (+x), y = -6 (+y), in turn.
std::vector<Contact> box_contacts(long k, std::uint32_t seed) {
  constexpr long kX = 10, kY = 6, kZ = 4;
  PyRandom rng(seed);
  std::vector<Contact> cs;
  std::set<std::array<long, 3>> seen;
  for (long i = 0; static_cast<long>(cs.size()) < k;) {
    Contact c;
    switch (i % 3) {
      case 0: {
        const long x = rng.randint(-kX, kX), y = rng.randint(-kY, kY);
        c = {{x, y, -kZ}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}};
        break;
      }
      case 1: {
        const long y = rng.randint(-kY, kY), z = rng.randint(-kZ, kZ);
        c = {{-kX, y, z}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
        break;
      }
      default: {
        const long x = rng.randint(-kX, kX), z = rng.randint(-kZ, kZ);
        c = {{x, -kY, z}, {0, 1, 0}, {0, 0, 1}, {1, 0, 0}};
        break;
      }
    }
    if (!seen.insert(c.p).second) continue;  // gen.py retries the same face
    cs.push_back(c);
    ++i;
  }
  return cs;
}

// gen.py's cwc_foot: a rectangular foot, 4 corner contacts on z = 0, normal +z (Caron
// 2015); cwc_2feet: two such feet, coplanar, centred at +-(25, 12).
std::vector<Contact> feet_contacts(bool two) {
  std::vector<Contact> cs;
  const std::vector<std::array<long, 2>> centres =
      two ? std::vector<std::array<long, 2>>{{25, 12}, {-25, -12}}
          : std::vector<std::array<long, 2>>{{0, 0}};
  for (const auto& [cx, cy] : centres)
    for (long sx : {1L, -1L})
      for (long sy : {1L, -1L})
        cs.push_back({{cx + sx * 10, cy + sy * 6, 0}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}});
  return cs;
}

// gen.py's cwc_rays: one wrench generator (f, p x f) per pyramid edge
// f = ns*n + ts*(a t1 + b t2).
// 4 edges: (a, b) = (+-1, +-1): mu = ts/ns along each tangent.
// 8 edges: an octagon of integer points on the circle of radius 29, ts = 1: mu = 29/ns.
SpanForm wrench_cone(const std::vector<Contact>& contacts, int edges, long ns, long ts) {
  static const long kEdges4[4][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
  static const long kEdges8[8][2] = {{29, 0},  {20, 21},   {0, 29},  {-21, 20},
                                     {-29, 0}, {-20, -21}, {0, -29}, {21, -20}};
  if (edges != 4) ts = 1;
  SpanForm s;
  s.dim = 6;
  for (const Contact& c : contacts) {
    for (int e = 0; e < edges; ++e) {
      const long a = edges == 4 ? kEdges4[e][0] : kEdges8[e][0];
      const long b = edges == 4 ? kEdges4[e][1] : kEdges8[e][1];
      std::array<long, 3> f;
      for (int j = 0; j < 3; ++j) f[j] = ns * c.n[j] + ts * (a * c.t1[j] + b * c.t2[j]);
      const auto& p = c.p;
      s.rays.push_back(primitive_of({f[0], f[1], f[2], p[1] * f[2] - p[2] * f[1],
                                     p[2] * f[0] - p[0] * f[2], p[0] * f[1] - p[1] * f[0]}));
    }
  }
  return s;
}

// k contacts on the box, seed 77 + k. 4 edges: ns = 5, ts = 2, mu = 2/5; 8 edges: ns = 73,
// mu = 29/73. gen.py picks these mu so that every edge has f.(1,1,1) > 0 and the cone is
// pointed (with mu = 1/2 square pyramids it degenerates to a half-space for k >= 12).
SpanForm box_wrench_cone(long k, int edges) {
  return wrench_cone(box_contacts(k, static_cast<std::uint32_t>(77 + k)), edges,
                     edges == 4 ? 5 : 73, 2);
}

// One or two feet, mu = 1/2: 4 edges ns = 2, ts = 1; 8 edges ns = 58.
SpanForm feet_wrench_cone(bool two, int edges) {
  return wrench_cone(feet_contacts(two), edges, edges == 4 ? 2 : 58, 1);
}

// ---- the list ------------------------------------------------------------------------

struct Sizes {
  std::vector<long> cube_h, cube_v, cross_h, cross_v, simplex;
  std::vector<std::pair<long, long>> cyclic_h, cyclic_v, prodsimp;  // (d, n), (a, b)
  std::vector<long> random_m, cwc_k;
};

// gen.py's other instances of the families without a closed form.
struct MoreSizes {
  std::vector<std::pair<long, long>> randhs;        // (d, m): HtoV of randhs_d<d>_m<m>
  std::vector<std::pair<long, long>> randsph_back;  // (d, m): VtoH of randsph's rays
  std::vector<std::pair<long, long>> randhs_back;   // (d, m): VtoH of randhs's rays
  std::vector<std::pair<bool, int>> feet;           // (two feet, edges): VtoH cwc_feet
  std::vector<std::pair<bool, int>> feet_back;      // (two feet, edges): HtoV of its facets
  std::vector<std::pair<long, int>> box_back;       // (k, edges): HtoV of cwc_box's facets
};

// ---- cones with a large lineality space (issue 10): m random rows in R^d, m << d ------
// Entries random.Random(1000 d + m).randint(-9, 9), row by row: face{rows} has a
// lineality space of dimension d - m and m extreme rays modulo it; span{rows} has m facets
// and d - m implicit equalities.

Matrix lineality_rows(long d, long m) {
  PyRandom rng(static_cast<std::uint32_t>(1000 * d + m));
  Matrix rows;
  for (long i = 0; i < m; ++i) {
    Vector r;
    for (long j = 0; j < d; ++j) r.emplace_back(rng.randint(-9, 9));
    rows.push_back(std::move(r));
  }
  return rows;
}

// Full sizes reach about 10 s of cddlib GMP at the top of each family (the shared
// BASELINE.md gives the times); quick ones stay in milliseconds.
Sizes sizes(bool quick) {
  if (quick)
    return Sizes{
        {3, 6},           {3, 6},      {3, 6}, {3, 6}, {3, 6}, {{4, 8}, {6, 10}}, {{4, 8}, {6, 10}},
        {{2, 2}, {3, 3}}, {4, 16, 64}, {3, 6}};
  return Sizes{
      {3, 4, 6, 8, 10, 12, 14, 16},
      {3, 4, 6, 8, 10, 12},
      {3, 4, 6, 8, 10, 12},
      {3, 4, 6, 8, 10, 12, 14, 16},
      {3, 6, 12, 24, 48},
      {{4, 8}, {4, 16}, {4, 32}, {4, 48}, {6, 10}, {6, 14}, {6, 16}, {8, 10}, {8, 12}, {8, 14}},
      {{4, 8},
       {4, 16},
       {4, 32},
       {4, 64},
       {4, 100},
       {4, 150},
       {4, 200},
       {6, 10},
       {6, 16},
       {6, 24},
       {6, 32},
       {6, 40},
       {6, 48},
       {8, 12},
       {8, 16},
       {8, 20},
       {8, 24},
       {8, 28}},
      {{2, 2}, {3, 3}, {4, 4}, {6, 6}, {3, 12}, {8, 8}, {10, 10}, {15, 15}, {20, 20}},
      {4, 8, 16, 32, 64, 128, 200},
      {3, 6, 12, 24, 48}};
}

// Full: as gen.py, on the sizes of Sizes; quick: one small instance of each kind.
MoreSizes more_sizes(bool quick, const Sizes& base) {
  MoreSizes s;
  if (quick) {
    s.randhs = {{6, 16}};
    s.randsph_back = {{6, 4}};  // with lines
    s.randhs_back = {{6, 16}};
    s.feet = {{false, 4}};
    s.box_back = {{3, 4}};
    return s;
  }
  for (long d : {3L, 6L})
    for (long m : base.random_m) {
      s.randhs.emplace_back(d, m);
      s.randhs_back.emplace_back(d, m);
      // gen.py's rand_back_max_m_sph_d6: in R^6 m = 64 already has 1100 rays
      if (d == 3 || m <= 32) s.randsph_back.emplace_back(d, m);
    }
  for (int e : {4, 8}) {
    for (bool two : {false, true}) s.feet.emplace_back(two, e);
    for (long k : base.cwc_k) s.box_back.emplace_back(k, e);
  }
  s.feet_back = s.feet;
  return s;
}

std::size_t to_size(const Integer& x) { return static_cast<std::size_t>(x.get_ui()); }

}  // namespace

std::vector<InstanceSpec> all_instances(bool quick) {
  namespace fam = polycone::families;
  const Sizes s = sizes(quick);
  const MoreSizes more = more_sizes(quick, s);
  std::vector<InstanceSpec> out;
  auto add = [&](std::string name, std::string family, Direction dir,
                 std::optional<std::size_t> expected, std::function<Instance()> build) {
    out.push_back(
        InstanceSpec{std::move(name), std::move(family), dir, expected, std::move(build)});
  };
  const auto h = Direction::h_to_v, v = Direction::v_to_h;
  const auto pow2 = [](long d) { return std::size_t(1) << d; };
  const auto ud = [](long d) { return static_cast<std::size_t>(d); };

  for (long d : s.cube_h)
    add(format_name("cube_d%02ld", d), "cube", h, pow2(d),
        [=] { return from_face(fam::homogenized_face(fam::cube_h(ud(d)))); });
  for (long d : s.cube_v)
    add(format_name("cube_d%02ld", d), "cube", v, 2 * ud(d),
        [=] { return from_span(fam::homogenized_span(fam::cube_v(ud(d)))); });
  for (long d : s.cross_h)
    add(format_name("cross_d%02ld", d), "cross", h, 2 * ud(d),
        [=] { return from_face(fam::homogenized_face(fam::cross_h(ud(d)))); });
  for (long d : s.cross_v)
    add(format_name("cross_d%02ld", d), "cross", v, pow2(d),
        [=] { return from_span(fam::homogenized_span(fam::cross_v(ud(d)))); });
  for (auto [d, n] : s.cyclic_h)
    add(format_name("cyclic_d%ld_n%03ld", d, n), format_name("cyclic_d%ld", d), h, ud(n),
        [=] { return from_face(cyclic_face(d, n)); });
  for (auto [d, n] : s.cyclic_v)
    add(format_name("cyclic_d%ld_n%03ld", d, n), format_name("cyclic_d%ld", d), v,
        to_size(fam::cyclic_facets(ud(n), ud(d))), [=] { return from_span(cyclic_span(d, n)); });
  for (auto [a, b] : s.prodsimp) {
    const std::string name = format_name("prodsimp_%ldx%ld", a, b);
    add(name, "prodsimp", h, ud((a + 1) * (b + 1)), [=] {
      return from_face(fam::homogenized_face(fam::product_of_simplices_h(ud(a), ud(b))));
    });
    add(name, "prodsimp", v, ud(a + b + 2), [=] {
      return from_span(fam::homogenized_span(fam::product_of_simplices_v(ud(a), ud(b))));
    });
  }
  for (long d : s.simplex) {
    add(format_name("simplex_d%02ld", d), "simplex", h, ud(d + 1),
        [=] { return from_face(fam::homogenized_face(fam::simplex_h(ud(d)))); });
    add(format_name("simplex_d%02ld", d), "simplex", v, ud(d + 1),
        [=] { return from_span(fam::homogenized_span(fam::simplex_v(ud(d)))); });
  }
  // On the circular cone in R^3 every row is a facet and every ray extreme: m out.
  for (long d : {3L, 6L})
    for (long m : s.random_m) {
      const auto exp = d == 3 ? std::optional<std::size_t>(ud(m)) : std::nullopt;
      add(format_name("randsph_d%ld_m%03ld", d, m), format_name("randsph_d%ld", d), h, exp,
          [=] { return from_face(random_face(d, m, RandomKind::sph)); });
    }
  for (auto [d, m] : more.randhs)
    add(format_name("randhs_d%ld_m%03ld", d, m), format_name("randhs_d%ld", d), h, std::nullopt,
        [=] { return from_face(random_face(d, m, RandomKind::hs)); });
  for (long d : {3L, 6L})
    for (long m : s.random_m) {
      const auto exp = d == 3 ? std::optional<std::size_t>(ud(m)) : std::nullopt;
      add(format_name("randray_d%ld_m%03ld", d, m), format_name("randray_d%ld", d), v, exp,
          [=] { return from_span(random_span(d, m)); });
    }
  // gen.py's back direction: VtoH of the rays of the HtoV instance, which gives back its
  // irredundant rows (all m of them for randsph in R^3).
  for (auto [d, m] : more.randsph_back) {
    const auto exp = d == 3 ? std::optional<std::size_t>(ud(m)) : std::nullopt;
    add(format_name("randsph_d%ld_m%03ld", d, m), format_name("randsph_d%ld", d), v, exp,
        [=] { return derived_span(random_face(d, m, RandomKind::sph)); });
  }
  for (auto [d, m] : more.randhs_back)
    add(format_name("randhs_d%ld_m%03ld", d, m), format_name("randhs_d%ld", d), v, std::nullopt,
        [=] { return derived_span(random_face(d, m, RandomKind::hs)); });
  // Contact wrench cones, VtoH. A rectangular foot with square pyramids has 16 facets
  // (Caron et al. 2015).
  const auto feet_name = [](bool two, int e) {
    return format_name(two ? "cwc_2feet_e%ld" : "cwc_foot_e%ld", e);
  };
  for (int e : {4, 8}) {
    for (auto [two, edges] : more.feet)
      if (edges == e)
        add(feet_name(two, e), "cwc_feet", v,
            !two && e == 4 ? std::optional<std::size_t>(16) : std::nullopt,
            [=] { return from_span(feet_wrench_cone(two, e)); });
    for (long k : s.cwc_k)
      add(format_name("cwc_box_k%02ld_e%ld", k, e), format_name("cwc_box_e%ld", e), v, std::nullopt,
          [=] { return from_span(box_wrench_cone(k, e)); });
  }
  // Their back direction: HtoV of their facets.
  for (int e : {4, 8}) {
    for (auto [two, edges] : more.feet_back)
      if (edges == e)
        add(feet_name(two, e), "cwc_feet", h, std::nullopt,
            [=] { return derived_face(feet_wrench_cone(two, e)); });
    for (auto [k, edges] : more.box_back)
      if (edges == e)
        add(format_name("cwc_box_k%02ld_e%ld", k, e), format_name("cwc_box_e%ld", e), h,
            std::nullopt, [=] { return derived_face(box_wrench_cone(k, e)); });
  }
  // Large lineality spaces: HtoV of m rows in R^d (m extreme rays modulo d - m lines),
  // VtoH of m rays (m facets, d - m equalities), and VtoH of the span form of one
  // half-space in R^1999 (one ray and 1998 lines: `polycone info` converts it back).
  const std::vector<std::pair<long, long>> lineality_h =
      quick ? std::vector<std::pair<long, long>>{{100, 5}}
            : std::vector<std::pair<long, long>>{
                  {100, 5}, {200, 10}, {500, 20}, {1000, 10}, {1999, 1}};
  for (auto [d, m] : lineality_h)
    add(format_name("lin_d%04ld_m%03ld", d, m), "lineality", h, ud(m), [=] {
      return from_face(FaceForm{ud(d), lineality_rows(d, m), {}});
    });
  const std::vector<std::pair<long, long>> lineality_v =
      quick ? std::vector<std::pair<long, long>>{{100, 5}}
            : std::vector<std::pair<long, long>>{{100, 5}, {200, 10}, {500, 20}};
  for (auto [d, m] : lineality_v)
    add(format_name("lin_d%04ld_m%03ld", d, m), "lineality", v, ud(m), [=] {
      return from_span(SpanForm{ud(d), lineality_rows(d, m), {}});
    });
  if (!quick)
    add("halfspace_d1999", "lineality", v, 1, [=] {
      return from_span(to_span_form(FaceForm{1999, lineality_rows(1999, 1), {}}));
    });
  return out;
}

}  // namespace polycone::bench
