// Closed-form face counts: cubes, cross-polytopes, simplices, cyclic polytopes (Upper
// Bound Theorem) and products of simplices, as polytopes through cddlib's homogenization
// and as cones.
#include <gtest/gtest.h>

#include <algorithm>

#include "polycone/cone/conversion.hpp"
#include "polycone/io/cdd_cone.hpp"
#include "support/cone_checks.hpp"
#include "support/families.hpp"

namespace polycone {
namespace {

using namespace families;

std::size_t points(const io::CddMatrix& v) {
  return static_cast<std::size_t>(
      std::count_if(v.rows.begin(), v.rows.end(), [](const auto& r) { return r[0] == 1; }));
}

// Both directions, as a polytope and as its homogenized cone: the expected counts.
void expect_counts(const io::CddMatrix& h, const io::CddMatrix& v, std::size_t vertices,
                   std::size_t facets) {
  const io::CddMatrix v_out = convert(h);
  EXPECT_EQ(v_out.representation, io::Representation::V);
  EXPECT_EQ(v_out.rows.size(), vertices);
  EXPECT_EQ(points(v_out), vertices);
  EXPECT_TRUE(v_out.linearity.empty());
  const io::CddMatrix h_out = convert(v);
  EXPECT_EQ(h_out.representation, io::Representation::H);
  EXPECT_EQ(h_out.rows.size(), facets);
  EXPECT_TRUE(h_out.linearity.empty());

  const SpanForm s = to_span_form(homogenized_face(h));
  EXPECT_EQ(s.rays.size(), vertices);
  EXPECT_TRUE(s.lines.empty());
  const FaceForm f = to_face_form(homogenized_span(v));
  EXPECT_EQ(f.inequalities.size(), facets);
  EXPECT_TRUE(f.equalities.empty());
}

TEST(Families, CubeVerticesAreAllSignVectors) {
  for (std::size_t d = 1; d <= 8; ++d) {
    SCOPED_TRACE(d);
    expect_counts(cube_h(d), cube_v(d), std::size_t(1) << d, 2 * d);
    const io::CddMatrix v = convert(cube_h(d));
    for (const auto& r : v.rows)
      for (std::size_t j = 1; j <= d; ++j) EXPECT_EQ(abs(r[j]), 1);
  }
}

TEST(Families, CrossPolytopeBothWays) {
  for (std::size_t d = 1; d <= 8; ++d) {
    SCOPED_TRACE(d);
    expect_counts(cross_h(d), cross_v(d), 2 * d, std::size_t(1) << d);
  }
}

TEST(Families, Simplex) {
  for (std::size_t d = 1; d <= 10; ++d) {
    SCOPED_TRACE(d);
    expect_counts(simplex_h(d), simplex_v(d), d + 1, d + 1);
  }
}

TEST(Families, CyclicPolytopeFacetsFromUpperBoundTheorem) {
  for (std::size_t d = 2; d <= 6; ++d) {
    for (std::size_t n = d + 1; n <= d + 8; ++n) {
      SCOPED_TRACE(::testing::Message() << "C(" << n << "," << d << ")");
      const io::CddMatrix v = cyclic_v(n, d);
      const io::CddMatrix h = convert(v);
      EXPECT_EQ(Integer(static_cast<unsigned long>(h.rows.size())), cyclic_facets(n, d));
      // and back: the facets give exactly the n moment points
      const io::CddMatrix back = convert(h);
      EXPECT_EQ(back.rows.size(), n);
      expect_counts(h, v, n, h.rows.size());
    }
  }
}

TEST(Families, ProductOfSimplices) {
  for (std::size_t a = 1; a <= 5; ++a)
    for (std::size_t b = 1; b <= 5; ++b) {
      SCOPED_TRACE(::testing::Message() << a << "x" << b);
      expect_counts(product_of_simplices_h(a, b), product_of_simplices_v(a, b), (a + 1) * (b + 1),
                    a + b + 2);
    }
}

TEST(Families, ConeResultsAreCanonicalAndPrimitive) {
  const SpanForm s = to_span_form(homogenized_face(cube_h(4)));
  EXPECT_TRUE(std::is_sorted(s.rays.begin(), s.rays.end()));
  for (const auto& r : s.rays) {
    Vector p = r;
    make_primitive(p);
    EXPECT_EQ(p, r);
  }
}

}  // namespace
}  // namespace polycone
