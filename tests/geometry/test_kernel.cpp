// The geometric kernel (geometry/kernel.hpp) and numeric's dot and cross
// (numeric/products.hpp): the predicates on hand-worked cases and against a brute-force
// determinant (Leibniz's formula) in Rationals on random exact inputs, degenerate ones
// included (collinear, coplanar, repeated points, zero vectors); the products' identities on
// random rationals.
#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <numeric>
#include <random>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "polycone/geometry/kernel.hpp"
#include "polycone/numeric/products.hpp"

namespace polycone::geometry::kernel {
namespace {

// ---- Brute force.

// det M by Leibniz's formula: the sum over permutations of sign * product.
Rational leibniz(const std::vector<std::vector<Rational>>& m) {
  const std::size_t n = m.size();
  std::vector<std::size_t> perm(n);
  std::iota(perm.begin(), perm.end(), std::size_t(0));
  Rational total = 0;
  do {
    int inversions = 0;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        if (perm[i] > perm[j]) ++inversions;
    Rational term = inversions % 2 ? -1 : 1;
    for (std::size_t i = 0; i < n; ++i) term *= m[i][perm[i]];
    total += term;
  } while (std::next_permutation(perm.begin(), perm.end()));
  return total;
}

// The homogeneous determinant |1 p0; 1 p1; ...|: orient() of the points, by definition.
template <std::size_t N>
Rational homogeneous(const std::vector<Vec<N>>& ps) {
  std::vector<std::vector<Rational>> m;
  for (const Vec<N>& p : ps) {
    std::vector<Rational> row{Rational(1)};
    for (std::size_t i = 0; i < N; ++i) row.push_back(p[i]);
    m.push_back(row);
  }
  return leibniz(m);
}

int sign(const Rational& q) { return sgn(q); }

// ---- Random exact inputs: small numerators and denominators, so that ties happen.

class Random {
 public:
  explicit Random(unsigned seed) : gen_(seed) {}
  Rational q() {
    std::uniform_int_distribution<int> num(-6, 6), den(1, 4);
    Rational r(num(gen_), den(gen_));
    r.canonicalize();
    return r;
  }
  template <std::size_t N>
  Vec<N> vec() {
    Vec<N> v;
    for (std::size_t i = 0; i < N; ++i) v[i] = q();
    return v;
  }
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(gen_); }

 private:
  std::mt19937 gen_;
};

// a, b and a third point: general (half the time), on the line of a and b, equal to a, or
// with b = a.
template <std::size_t N>
std::array<Vec<N>, 3> three(Random& r) {
  const Vec<N> a = r.vec<N>();
  Vec<N> b = r.vec<N>(), c = r.vec<N>();
  switch (r.pick(6)) {
    case 1:
      c = a + (b - a) * r.q();  // collinear
      break;
    case 2:
      c = a;  // repeated
      break;
    case 3:
      b = a;  // a zero edge
      break;
    default:
      break;
  }
  return {a, b, c};
}

// ---- Types.

template <class A, class B>
concept Subtractable = requires(A a, B b) {
  a - b;
};
template <class P>
concept Orientable3 = requires(P a) {
  orient(a, a, a, a);
};
template <class P>
concept Orientable2 = requires(P a) {
  orient(a, a, a);
};

static_assert(!std::is_convertible_v<Point2, Point3> && !std::is_convertible_v<Point3, Point2>,
              "a planar point is not a spatial one");
static_assert(Subtractable<Point3, Point3> && !Subtractable<Point2, Point3>,
              "no arithmetic across dimensions");
static_assert(Orientable2<Point2> && !Orientable2<Point3>, "plane orientation of plane points");
static_assert(Orientable3<Point3> && !Orientable3<Point2>, "space orientation of space points");
static_assert(std::is_same_v<decltype(project(Point3{}, 0)), Point2>, "a projection is planar");

// ---- Hand-worked cases.

TEST(Kernel, OrientationInThePlane) {
  const Point2 o{0, 0}, x{1, 0}, y{0, 1};
  EXPECT_EQ(orient(o, x, y), 1);
  EXPECT_EQ(orientation(o, x, y), 1);
  EXPECT_EQ(orientation(o, y, x), -1);
  EXPECT_EQ(orient(Point2{1, 1}, Point2{4, 1}, Point2{4, 5}), 12);  // a 3-4-5 triangle
  EXPECT_EQ(orientation(Point2{0, 0}, Point2{1, 1}, Point2{Rational(5, 2), Rational(5, 2)}), 0);
  EXPECT_TRUE(collinear(Point2{0, 0}, Point2{1, 1}, Point2{-3, -3}));
  EXPECT_FALSE(collinear(Point2{0, 0}, Point2{1, 1}, Point2{-3, Rational(-299, 100)}));
  EXPECT_TRUE(collinear(o, o, y));  // a repeated point is on every line through it
}

TEST(Kernel, OrientationInSpace) {
  const Point3 o{0, 0, 0}, x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
  EXPECT_EQ(orient(o, x, y, z), 1);
  EXPECT_EQ(orientation(o, x, y, -z), -1);
  EXPECT_EQ(orient(o, Point3{2, 0, 0}, Point3{0, 3, 0}, Point3{1, 1, 4}), 24);
  EXPECT_TRUE(coplanar(o, x, y, Point3{Rational(7, 3), -5, 0}));
  EXPECT_FALSE(coplanar(o, x, y, Point3{Rational(7, 3), -5, Rational(1, 1000)}));
  EXPECT_TRUE(collinear(Point3{1, 2, 3}, Point3{2, 4, 6}, Point3{-1, -2, -3}));
  EXPECT_FALSE(collinear(Point3{1, 2, 3}, Point3{2, 4, 6}, Point3{-1, -2, -2}));
}

TEST(Kernel, PlanesAndProjections) {
  const Point3 n{0, 0, 2};
  EXPECT_EQ(side_of_plane(n, 2, Point3{5, -5, 2}), 1);  // 2 z = 4 > 2
  EXPECT_EQ(side_of_plane(n, 2, Point3{5, -5, 1}), 0);
  EXPECT_EQ(side_of_plane(n, 2, Point3{5, -5, 0}), -1);
  EXPECT_EQ(drop_axis(Point3{1, -3, 2}), 1u);
  EXPECT_EQ(drop_axis(Point3{2, -2, 2}), 0u);  // the first of equals
  EXPECT_EQ(drop_axis(Point3{0, 1, -1}), 1u);
  EXPECT_EQ(project(Point3{1, 2, 3}, 0), (Point2{2, 3}));
  EXPECT_EQ(project(Point3{1, 2, 3}, 1), (Point2{1, 3}));
  EXPECT_EQ(project(Point3{1, 2, 3}, 2), (Point2{1, 2}));
  // the plane x + 2 y - 4 z = 3, seen along z: (1, 1) lifts to z = 0
  EXPECT_EQ(lift(Point2{1, 1}, 2, Point3{1, 2, -4}, 3), (Point3{1, 1, 0}));
  EXPECT_EQ(lift(Point2{3, 0}, 1, Point3{1, 2, -4}, 3), (Point3{3, 0, 0}));
}

TEST(Kernel, Segments) {
  const Point2 a{-1, 0}, b{1, 0};
  EXPECT_TRUE(on_segment(Point2{0, 0}, a, b));
  EXPECT_TRUE(on_segment(a, a, b));
  EXPECT_FALSE(on_segment(Point2{2, 0}, a, b));  // on the line, past the end
  EXPECT_FALSE(on_segment(Point2{0, Rational(1, 7)}, a, b));
  EXPECT_EQ(closest_on_segment(Point2{0, 1}, a, b), (Point2{0, 0}));
  EXPECT_EQ(squared_distance_to_segment(Point2{0, 1}, a, b), 1);
  EXPECT_EQ(closest_on_segment(Point2{4, 4}, a, b), b);
  EXPECT_EQ(squared_distance_to_segment(Point2{4, 4}, a, b), 25);
  const Point3 p{0, 0, 0}, q{2, 2, 2};
  EXPECT_TRUE(on_segment(Point3{Rational(1, 2), Rational(1, 2), Rational(1, 2)}, p, q));
  EXPECT_FALSE(on_segment(Point3{Rational(1, 2), Rational(1, 2), 0}, p, q));
  EXPECT_EQ(closest_on_segment(Point3{3, 0, 0}, p, q), (Point3{1, 1, 1}));
  EXPECT_EQ(squared_distance_to_segment(Point3{3, 0, 0}, p, q), 6);
}

TEST(Kernel, TrianglesAndNormals) {
  const Point2 a{0, 0}, b{4, 0}, c{0, 4};
  EXPECT_TRUE(in_closed_triangle(Point2{1, 1}, a, b, c));
  EXPECT_TRUE(in_closed_triangle(Point2{2, 2}, a, b, c));  // on the hypotenuse
  EXPECT_TRUE(in_closed_triangle(c, a, b, c));
  EXPECT_FALSE(in_closed_triangle(Point2{Rational(5, 2), 2}, a, b, c));
  EXPECT_EQ(outward_normal(Point2{0, 0}, Point2{6, 0}), (Point2{0, -1}));
  EXPECT_EQ(outward_normal(Point2{4, 0}, Point2{0, 4}), (Point2{1, 1}));
  EXPECT_EQ(primitive(Point2{Rational(2, 3), Rational(-4, 3)}), (Point2{1, -2}));
  EXPECT_EQ(primitive(Point3{0, 0, 0}), (Point3{0, 0, 0}));
  EXPECT_TRUE(same_direction(Point3{1, 2, 3}, Point3{Rational(1, 2), 1, Rational(3, 2)}));
  EXPECT_FALSE(same_direction(Point3{1, 2, 3}, Point3{-1, -2, -3}));
  EXPECT_TRUE(is_zero(Point3{}));
  EXPECT_FALSE(is_zero(Point2{0, Rational(1, 9)}));
  EXPECT_EQ(sign_of_dot(Point2{1, 1}, Point2{1, -1}), 0);
  EXPECT_EQ(sign_of_dot(Point3{1, 2, 3}, Point3{-3, 0, 1}), 0);
  EXPECT_EQ(sign_of_dot(Point3{1, 2, 3}, Point3{-3, 0, 2}), 1);
  EXPECT_EQ(shown(Point2{Rational(3, 2), -1}), "(3/2, -1)");
}

TEST(Kernel, Conversions) {
  const Point3 p{Rational(1, 3), -2, 7};
  EXPECT_EQ(to_point(p), (Point{Rational(1, 3), Rational(-2), Rational(7)}));
  EXPECT_EQ(to_point3(to_point(p)), p);
  EXPECT_EQ(to_point2(Point{Rational(5), Rational(-1, 2)}), (Point2{5, Rational(-1, 2)}));
  EXPECT_THROW(to_point2(to_point(p)), std::invalid_argument);
  EXPECT_THROW(to_point3(Point{Rational(1), Rational(2)}), std::invalid_argument);
  const std::vector<Point> ps{{Rational(1), Rational(2)}, {Rational(3), Rational(4)}};
  EXPECT_EQ(to_points(typed<2>(ps)), ps);
}

// ---- Against the brute-force determinant.

TEST(Kernel, OrientationIsTheHomogeneousDeterminant) {
  Random r(27);
  int zero2 = 0, zero3 = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const auto [a, b, c] = three<2>(r);
    const Rational d2 = homogeneous<2>({a, b, c});
    EXPECT_EQ(orient(a, b, c), d2);
    EXPECT_EQ(orientation(a, b, c), sign(d2));
    EXPECT_EQ(collinear(a, b, c), d2 == 0);
    zero2 += d2 == 0;
    // space: a fourth point, general, in the plane of the other three, or repeated
    const auto [p, q, s] = three<3>(r);
    Point3 t = r.vec<3>();
    if (r.pick(3) == 1) t = p + (q - p) * r.q() + (s - p) * r.q();
    if (r.pick(6) == 0) t = q;
    const Rational d3 = homogeneous<3>({p, q, s, t});
    EXPECT_EQ(orient(p, q, s, t), d3);
    EXPECT_EQ(orientation(p, q, s, t), sign(d3));
    EXPECT_EQ(coplanar(p, q, s, t), d3 == 0);
    zero3 += d3 == 0;
    // collinear in space: every 2 x 2 minor of [q - p; s - p] vanishes
    bool minors_zero = true;
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = i + 1; j < 3; ++j)
        minors_zero =
            minors_zero && leibniz({{q[i] - p[i], q[j] - p[j]}, {s[i] - p[i], s[j] - p[j]}}) == 0;
    EXPECT_EQ(collinear(p, q, s), minors_zero);
  }
  // the degenerate cases did occur, and so did the general ones
  EXPECT_GT(zero2, 100);
  EXPECT_LT(zero2, 500);
  EXPECT_GT(zero3, 100);
  EXPECT_LT(zero3, 550);
}

TEST(Kernel, PlaneSideAndProjectionAgainstCoordinates) {
  Random r(28);
  for (int trial = 0; trial < 300; ++trial) {
    Point3 n = r.vec<3>();
    if (is_zero(n)) n[r.pick(3)] = 1;
    const Rational c = r.q();
    const Point3 x = r.vec<3>();
    Rational s = -c;
    for (std::size_t i = 0; i < 3; ++i) s += n[i] * x[i];
    EXPECT_EQ(side_of_plane(n, c, x), sign(s));
    // dropping the axis of the largest |n_k| and lifting back onto the plane is the identity
    // on the plane; the projection keeps the orientation seen from the side n points to
    // when n_k > 0 and k is 0 or 2 (the axes after k in cyclic order), and flips it otherwise
    const std::size_t k = drop_axis(n);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_GE(abs(n[k]), abs(n[i]));
    ASSERT_NE(n[k], 0);
    const Point3 on = lift(project(x, k), k, n, c);
    EXPECT_EQ(side_of_plane(n, c, on), 0);
    EXPECT_EQ(project(on, k), project(x, k));
    const Point3 a = lift(r.vec<2>(), k, n, c), b = lift(r.vec<2>(), k, n, c),
                 d = lift(r.vec<2>(), k, n, c);
    const int seen = orientation(project(a, k), project(b, k), project(d, k));
    EXPECT_EQ(seen * sgn(n[k]) * (k == 1 ? -1 : 1), sign_of_dot(cross(b - a, d - a), n));
  }
}

// ---- The products.

TEST(Products, Identities) {
  Random r(29);
  for (int trial = 0; trial < 300; ++trial) {
    Point3 a = r.vec<3>(), b = r.vec<3>();
    if (r.pick(5) == 0) b = a * r.q();  // parallel, or zero
    if (r.pick(7) == 0) a = Point3{};
    const Point3 axb = cross(a, b);
    EXPECT_EQ(dot(a, axb), 0);
    EXPECT_EQ(dot(b, axb), 0);
    EXPECT_EQ(cross(b, a), -axb);
    // Lagrange's identity
    EXPECT_EQ(dot(axb, axb), dot(a, a) * dot(b, b) - dot(a, b) * dot(a, b));
    // the triple product is the determinant
    const Point3 c = r.vec<3>();
    EXPECT_EQ(dot(a, cross(b, c)),
              leibniz({{a[0], a[1], a[2]}, {b[0], b[1], b[2]}, {c[0], c[1], c[2]}}));
    // every vector type gives the same numbers
    EXPECT_EQ(cross(to_point(a), to_point(b)), to_point(axb));
    EXPECT_EQ(dot(to_point(a), to_point(b)), dot(a, b));
    const Point2 u = r.vec<2>(), w = r.vec<2>();
    EXPECT_EQ(cross2(u, w), leibniz({{u[0], u[1]}, {w[0], w[1]}}));
    EXPECT_EQ(cross2(u, w), cross(Point3{u[0], u[1], 0}, Point3{w[0], w[1], 0})[2]);
  }
}

TEST(Products, IntegerVectorsAndDoubles) {
  const Vector a{Integer(3), Integer(-4), Integer(5)}, b{Integer(2), Integer(7), Integer(-1)};
  EXPECT_EQ(dot(a, b), 6 - 28 - 5);
  EXPECT_EQ(cross(a, b), (Vector{Integer(4 - 35), Integer(10 + 3), Integer(21 + 8)}));
  EXPECT_EQ(dot(Vector{}, Vector{}), 0);
  EXPECT_EQ(dot(std::vector<Rational>{}, std::vector<Rational>{}), 0);
  // doubles: the same bits as the formula written out, from the left
  const std::array<double, 3> x{0.1, 0.2, 0.3}, y{0.7, -0.3, 0.11};
  EXPECT_EQ(dot(x, y), 0.1 * 0.7 + 0.2 * -0.3 + 0.3 * 0.11);
  EXPECT_EQ(cross2(x, y), 0.1 * -0.3 - 0.2 * 0.7);
  EXPECT_EQ(cross(x, y)[0], 0.2 * 0.11 - 0.3 * -0.3);
}

// A field passed in: here the max-plus semiring (add = max, mul = +), so that a dot product
// through the field differs from the operators' and shows the field was used.
struct MaxPlus {
  int add(int a, int b) const { return a > b ? a : b; }
  int sub(int a, int b) const { return a - b; }
  int mul(int a, int b) const { return a + b; }
};

TEST(Products, ThroughAField) {
  const std::array<int, 3> a{1, 5, -2}, b{4, -1, 9};
  EXPECT_EQ(dot(a, b), 4 - 5 - 18);
  EXPECT_EQ(dot(a, b, MaxPlus{}), 7);  // max(1 + 4, 5 - 1, -2 + 9)
  EXPECT_EQ(dot(a, b, Operators{}), dot(a, b));
  // cross through the field: (a1 + b2) - (a2 + b1), ...
  EXPECT_EQ(cross(a, b, MaxPlus{}),
            (std::array<int, 3>{(5 + 9) - (-2 - 1), (-2 + 4) - (1 + 9), (1 - 1) - (5 + 4)}));
  EXPECT_EQ(cross2(a, b, MaxPlus{}), (1 - 1) - (5 + 4));
}

}  // namespace
}  // namespace polycone::geometry::kernel
