#include "scene_instances.hpp"

#include <array>
#include <cstdint>
#include <cstdio>
#include <utility>

#include "py_random.hpp"

namespace polycone::bench {

const char* space_name(Space s) { return to_string(s); }

namespace {

using Point = std::vector<Rational>;

// The box's half extents: 10 x 6 (x 4).
constexpr std::array<long, 3> kHalf{10, 6, 4};

Point point(std::initializer_list<long> xs) {
  Point p;
  for (long x : xs) p.emplace_back(x);
  return p;
}

Contact single(Point x, Point n, std::string name) {
  Contact c;
  c.name = std::move(name);
  c.point = std::move(x);
  c.normals = {std::move(n)};
  return c;
}

// Face f of the box: axis f / 2, side + for even f. A random integer point strictly inside
// it, and its outward normal.
Contact on_face(PyRandom& rng, std::size_t dim, int f, std::string name) {
  const std::size_t axis = static_cast<std::size_t>(f / 2);
  const long side = f % 2 == 0 ? 1 : -1;
  Point x, n;
  for (std::size_t j = 0; j < dim; ++j) {
    if (j == axis) {
      x.emplace_back(side * kHalf[j]);
      n.emplace_back(side);
    } else {
      x.emplace_back(rng.randint(-(kHalf[j] - 1), kHalf[j] - 1));
      n.emplace_back(0);
    }
  }
  return single(std::move(x), std::move(n), std::move(name));
}

int faces(Space s) { return s == Space::planar ? 4 : 6; }
std::size_t dim_of(Space s) { return s == Space::planar ? 2 : 3; }

// Contacts on the faces of the box; `excluded` (if >= 0) gets none.
void add_random(PyRandom& rng, Scene& scene, std::size_t count, int excluded = -1) {
  for (std::size_t i = 0; i < count; ++i) {
    int f;
    do {
      f = static_cast<int>(rng.randint(0, faces(scene.space) - 1));
    } while (f == excluded);
    scene.contacts.push_back(
        on_face(rng, dim_of(scene.space), f, "c" + std::to_string(scene.contacts.size())));
  }
}

// Four planar contacts whose wrenches (-1, 0, y1), (1, 0, -y2), (0, -1, -x3), (0, 1, x4)
// positively span R^3: a positive dependency needs y1 - y2 and x4 - x3 of opposite signs.
// Points with |y| <= ymax on the sides x = -+10, |x| <= xmax on y = -+6; `top`: the fourth.
void planar_pinwheel(PyRandom& rng, Scene& scene, long ymax = 5, long xmax = 9, bool top = true) {
  long y1, y2, x3, x4;
  do {
    y1 = rng.randint(-ymax, ymax), y2 = rng.randint(-ymax, ymax);
    x3 = rng.randint(-xmax, xmax), x4 = rng.randint(-xmax, xmax);
  } while (y1 == y2 || x3 == x4);
  if ((y1 > y2) == (x4 > x3)) std::swap(x3, x4);
  scene.contacts.push_back(single(point({-10, y1}), point({-1, 0}), "left"));
  scene.contacts.push_back(single(point({10, y2}), point({1, 0}), "right"));
  scene.contacts.push_back(single(point({x3, -6}), point({0, -1}), "bottom"));
  if (top) scene.contacts.push_back(single(point({x4, 6}), point({0, 1}), "top"));
}

// Seven spatial contacts, one per face and a second on +x, with the positive dependency
// 1, 2, 1, 1, 1, 1, 1 of their wrenches [n; x cross n]: the three moment equations fix
// y6, y7 and z7 given the other coordinates (drawn until they fall inside the faces).
// `seventh` false: only the first six, one per face (never closed: 6 < 7).
void spatial_pinwheel(PyRandom& rng, Scene& scene, bool seventh = true) {
  for (;;) {
    const long y1 = rng.randint(-5, 5), z1 = rng.randint(-3, 3);
    const long y2 = rng.randint(-5, 5), z2 = rng.randint(-3, 3);
    const long x3 = rng.randint(-9, 9), z3 = rng.randint(-3, 3);
    const long x4 = rng.randint(-9, 9), z4 = rng.randint(-3, 3);
    const long x5 = rng.randint(-9, 9), y5 = rng.randint(-5, 5);
    const long x6 = rng.randint(-9, 9);
    const long y6 = y5 + z4 - z3;           // moment about x: -z3 + z4 + y5 - y6 = 0
    const long y7 = 2 * y2 - y1 + x3 - x4;  // about z: -y1 + 2 y2 - y7 + x3 - x4 = 0
    const long z7 = 2 * z2 - z1 + x5 - x6;  // about y: z1 - 2 z2 + z7 - x5 + x6 = 0
    if (z3 == z4 || y6 < -5 || y6 > 5 || y7 < -5 || y7 > 5 || z7 < -3 || z7 > 3) continue;
    if (y7 == y1 && z7 == z1) continue;  // seven distinct contacts
    scene.contacts.push_back(single(point({10, y1, z1}), point({1, 0, 0}), "px"));
    scene.contacts.push_back(single(point({-10, y2, z2}), point({-1, 0, 0}), "nx"));
    scene.contacts.push_back(single(point({x3, 6, z3}), point({0, 1, 0}), "py"));
    scene.contacts.push_back(single(point({x4, -6, z4}), point({0, -1, 0}), "ny"));
    scene.contacts.push_back(single(point({x5, y5, 4}), point({0, 0, 1}), "pz"));
    scene.contacts.push_back(single(point({x6, y6, -4}), point({0, 0, -1}), "nz"));
    if (seventh) scene.contacts.push_back(single(point({10, y7, z7}), point({1, 0, 0}), "px2"));
    return;
  }
}

template <class T>
void shuffle(PyRandom& rng, std::vector<T>& v) {
  for (std::size_t i = v.size(); i > 1; --i)
    std::swap(v[i - 1], v[static_cast<std::size_t>(rng.randint(0, static_cast<long>(i) - 1))]);
}

// The box with every corner chamfered twice: a convex 12-gon, counterclockwise.
const std::vector<std::array<long, 2>>& chamfered_box() {
  static const std::vector<std::array<long, 2>> v{{10, -3}, {10, 3},  {9, 5},   {7, 6},
                                                  {-7, 6},  {-9, 5},  {-10, 3}, {-10, -3},
                                                  {-9, -5}, {-7, -6}, {7, -6},  {9, -5}};
  return v;
}

// The outward normal of the counterclockwise edge p -> q.
Point edge_normal(const std::array<long, 2>& p, const std::array<long, 2>& q) {
  return point({q[1] - p[1], p[0] - q[0]});
}

Contact any_contact(Point x, std::vector<Point> normals, std::string name) {
  Contact c;
  c.name = std::move(name);
  c.point = std::move(x);
  c.normals = std::move(normals);
  c.combine = Combine::any;
  return c;
}

Scene any_scene(Space space, std::size_t k, int seed) {
  PyRandom rng(static_cast<std::uint32_t>(7000 + 100 * (space == Space::spatial) + 10 * k + seed));
  Scene s;
  s.space = space;
  const std::size_t d = dim_of(space);
  // "all" contacts. Seed 0: resting on the bottom face. Seed 1: one short of form closure,
  // the pinwheel without its top contact (planar), or one contact on each face (spatial).
  if (space == Space::planar && seed == 0) {  // the 12-gon's bottom: y = -6, |x| <= 7
    for (int i = 0; i < 2; ++i)
      s.contacts.push_back(single(point({rng.randint(-6, 6), -6}), point({0, -1}), "bottom"));
  } else if (space == Space::planar) {  // its sides: x = -+10, |y| <= 3
    planar_pinwheel(rng, s, 2, 6, false);
  } else if (seed == 0) {
    for (int i = 0; i < 3; ++i) s.contacts.push_back(on_face(rng, d, 5, "bottom"));
  } else {
    spatial_pinwheel(rng, s, false);
  }
  if (space == Space::planar) {
    const auto& v = chamfered_box();
    std::vector<std::size_t> corners(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) corners[i] = i;
    shuffle(rng, corners);
    for (std::size_t c = 0; c < k; ++c) {
      const std::size_t i = corners[c];
      const auto& prev = v[(i + v.size() - 1) % v.size()];
      const auto& next = v[(i + 1) % v.size()];
      s.contacts.push_back(any_contact(point({v[i][0], v[i][1]}),
                                       {edge_normal(prev, v[i]), edge_normal(v[i], next)},
                                       "corner" + std::to_string(i)));
    }
    return s;
  }
  std::vector<int> corners(8);
  for (int i = 0; i < 8; ++i) corners[static_cast<std::size_t>(i)] = i;
  shuffle(rng, corners);
  for (std::size_t c = 0; c < k && c < 8; ++c) {
    const int i = corners[c];
    const long sx = i & 1 ? 1 : -1, sy = i & 2 ? 1 : -1, sz = i & 4 ? 1 : -1;
    s.contacts.push_back(any_contact(point({sx * 10, sy * 6, sz * 4}),
                                     {point({sx, 0, 0}), point({0, sy, 0}), point({0, 0, sz})},
                                     "corner" + std::to_string(i)));
  }
  // edges: axis a, signs of the two other coordinates
  std::vector<int> edges(12);
  for (int i = 0; i < 12; ++i) edges[static_cast<std::size_t>(i)] = i;
  shuffle(rng, edges);
  for (std::size_t e = 8; e < k; ++e) {
    const int i = edges[e - 8];
    const std::size_t a = static_cast<std::size_t>(i / 4);
    const long s1 = i & 1 ? 1 : -1, s2 = i & 2 ? 1 : -1;
    Point x(3), n1(3, Rational(0)), n2(3, Rational(0));
    const std::size_t b = (a + 1) % 3, c = (a + 2) % 3;
    x[a] = rng.randint(-(kHalf[a] - 1), kHalf[a] - 1);
    x[b] = s1 * kHalf[b];
    x[c] = s2 * kHalf[c];
    n1[b] = s1;
    n2[c] = s2;
    s.contacts.push_back(any_contact(std::move(x), {n1, n2}, "edge" + std::to_string(i)));
  }
  return s;
}

}  // namespace

std::vector<ClosureSet> closure_sets(bool quick) {
  const std::vector<std::size_t> sizes =
      quick ? std::vector<std::size_t>{4, 8, 12}
            : std::vector<std::size_t>{4, 5, 6, 7, 8, 9, 10, 11, 12};
  const int cases = quick ? 3 : 6;
  std::vector<ClosureSet> out;
  for (Space space : {Space::planar, Space::spatial})
    for (std::size_t k : sizes) {
      ClosureSet set{space, k, {}};
      const std::size_t base = space == Space::planar ? 4 : 7;
      for (int i = 0; i < cases; ++i) {
        PyRandom rng(static_cast<std::uint32_t>(5000 + 1000 * (space == Space::spatial) + 50 * k +
                                                static_cast<std::size_t>(i)));
        SceneCase c;
        c.scene.space = space;
        c.size = k;
        // pinwheel, open, random in turn; pinwheel only where k reaches its base
        int kind = i % 3;
        if (kind == 0 && k < base) kind = 2;
        if (kind == 0) {
          c.kind = "pinwheel";
          if (space == Space::planar)
            planar_pinwheel(rng, c.scene);
          else
            spatial_pinwheel(rng, c.scene);
          add_random(rng, c.scene, k - base);
        } else if (kind == 1) {
          c.kind = "open";
          add_random(rng, c.scene, k, static_cast<int>(rng.randint(0, faces(space) - 1)));
        } else {
          c.kind = "random";
          add_random(rng, c.scene, k);
        }
        c.name = std::string(space_name(space)) + "_k" + std::to_string(k) + "_" + c.kind;
        c.family = std::string(space_name(space)) + "_closure";
        set.cases.push_back(std::move(c));
      }
      out.push_back(std::move(set));
    }
  return out;
}

std::vector<SceneCase> any_scenes(bool quick) {
  std::vector<SceneCase> out;
  for (Space space : {Space::planar, Space::spatial})
    for (int seed : {0, 1}) {
      if (quick && seed == 1) continue;
      for (std::size_t k = 0; k <= (quick ? 4 : 12); k += quick ? 2 : 1) {
        SceneCase c;
        c.scene = any_scene(space, k, seed);
        c.size = k;
        c.kind = seed ? "one short" : "bottom";
        char buf[64];
        std::snprintf(buf, sizeof buf, "%s_any%02zu_s%d", space_name(space), k, seed);
        c.name = buf;
        c.family = std::string(space_name(space)) + "_any_s" + std::to_string(seed);
        out.push_back(std::move(c));
      }
    }
  // k "any" vertices resting on a floor (the faults issue's shape): every piece is nonzero,
  // so the work is the union's simplification, 2^k leaves
  for (std::size_t k : {8u, 10u, 12u, 13u}) {
    if (quick && k > 8) continue;
    SceneCase c;
    c.scene.space = Space::planar;
    for (std::size_t i = 0; i < k; ++i) {
      Contact v;
      v.point = {Rational(static_cast<long>(i)), Rational(0)};
      v.normals = {{Rational(0), Rational(-1)},
                   {Rational(-1), Rational(-1 - static_cast<long>(i))}};
      v.combine = Combine::any;
      c.scene.contacts.push_back(std::move(v));
    }
    c.size = k;
    c.kind = "floor";
    c.name = "planar_floor_any" + std::to_string(k);
    c.family = "planar_floor";
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<SceneCase> cwc_scenes(bool quick) {
  std::vector<SceneCase> out;
  for (std::size_t edges : {4, 8})
    for (int seed : {0, 1}) {
      if (quick && seed == 1) continue;
      for (std::size_t k = 2; k <= 6; k += quick ? 2 : 1) {
        PyRandom rng(static_cast<std::uint32_t>(9000 + 100 * edges + 10 * k +
                                                static_cast<std::size_t>(seed)));
        SceneCase c;
        c.scene.space = Space::spatial;
        c.scene.friction_edges = edges;
        if (seed == 0) {  // standing on the bottom face: the multi-contact balance CWC
          for (std::size_t i = 0; i < k; ++i)
            c.scene.contacts.push_back(on_face(rng, 3, 5, "c" + std::to_string(i)));
        } else {
          add_random(rng, c.scene, k);
        }
        for (auto& contact : c.scene.contacts) contact.friction = Rational(1, 2);
        c.size = k;
        c.kind = seed == 0 ? "bottom" : "faces";
        char buf[64];
        std::snprintf(buf, sizeof buf, "cwc_k%zu_e%zu_s%d", k, edges, seed);
        c.name = buf;
        c.family = "cwc_e" + std::to_string(edges) + "_s" + std::to_string(seed);
        out.push_back(std::move(c));
      }
    }
  return out;
}

}  // namespace polycone::bench
