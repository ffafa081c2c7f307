// The GMP tier's signs of a.r proved in doubles (src/cone/double_description.hpp,
// classify_by_approximations) against exact answers:
// - small entries, where the machine tiers answer without the doubles: GMP alone gives the
//   same answer;
// - the same cones under unimodular maps with entries of 60 to 200 bits, where every tier
//   but GMP overflows and every a.r, however small, is a sum of products of hundreds of bits
//   that cancel (the doubles must leave nearly all of those to the exact product), and
//   under diagonal maps of as many bits (where they decide most signs): the closed-form and
//   the untransformed counts, every ray extreme;
// - a line absorbed late, when the copies are kept (the rays it changes copied again).
// The tests also check how many signs the doubles decided: some where they should, none
// where they cannot.
#include <gtest/gtest.h>

#include <random>

#include "polycone/cone/conversion.hpp"
#include "support/cone_checks.hpp"
#include "support/families.hpp"
#include "support/random_cones.hpp"

namespace polycone {
namespace {

ConversionOptions dd(bool gmp_only, RowOrder order = RowOrder::lex_min) {
  ConversionOptions o;
  o.method = ConversionMethod::double_description;
  o.gmp_only = gmp_only;
  o.order = order;
  return o;
}

// A random integer of about `bits` bits (at least 2^(bits - 32)).
Integer random_bits(std::mt19937_64& rng, unsigned bits) {
  Integer x = 1;
  for (unsigned b = 0; b < bits; b += 32)
    x = (x << 32) + Integer(static_cast<unsigned long>(rng() >> 32));
  return x;
}

// A unimodular map: upper triangular, ones on the diagonal, entries above it of about
// `bits` bits, of either sign.
Matrix unimodular(std::mt19937_64& rng, std::size_t dim, unsigned bits) {
  Matrix u(dim, Vector(dim, Integer(0)));
  for (std::size_t i = 0; i < dim; ++i) {
    u[i][i] = 1;
    for (std::size_t j = i + 1; j < dim; ++j) {
      const Integer x = random_bits(rng, bits);
      u[i][j] = rng() % 2 ? x : Integer(-x);
    }
  }
  return u;
}

// The rows a U of the face form: its cone is U^-1 of the given one (x = U y), with the same
// faces.
FaceForm mapped(const FaceForm& f, const Matrix& u) {
  FaceForm g;
  g.dim = f.dim;
  const auto map_row = [&](const Vector& a) {
    Vector b(f.dim, Integer(0));
    for (std::size_t j = 0; j < f.dim; ++j)
      for (std::size_t i = 0; i < f.dim; ++i) b[j] += a[i] * u[i][j];
    return b;
  };
  for (const auto& a : f.inequalities) g.inequalities.push_back(map_row(a));
  for (const auto& a : f.equalities) g.equalities.push_back(map_row(a));
  return g;
}

// The cone over the polyhedron {y in R^d : a_i . y <= 100} of m random rows a_i (entries
// in [-9, 9]): rows (-100, a_i) and x_0 >= 0. Its intermediate cones hold many rays, the
// late steps few new ones: the doubles' case.
FaceForm polytope_cone(std::mt19937_64& rng, std::size_t d, std::size_t m) {
  FaceForm f;
  f.dim = d + 1;
  std::uniform_int_distribution<int> u(-9, 9);
  Vector nonnegative(d + 1, Integer(0));
  nonnegative[0] = -1;
  f.inequalities.push_back(nonnegative);
  for (std::size_t i = 0; i < m; ++i) {
    Vector a(d + 1, Integer(0));
    a[0] = -100;
    for (std::size_t j = 1; j <= d; ++j) a[j] = u(rng);
    f.inequalities.push_back(a);
  }
  return f;
}

// The rows a D, D = diag(d_j) with d_j > 0 of about `bits` bits: the cone D^-1 of the given
// one, with the same faces.
FaceForm scaled(std::mt19937_64& rng, const FaceForm& f, unsigned bits) {
  Vector d(f.dim);
  for (auto& x : d) x = random_bits(rng, bits);
  FaceForm g = f;
  for (Matrix* rows : {&g.inequalities, &g.equalities})
    for (auto& a : *rows)
      for (std::size_t j = 0; j < f.dim; ++j) a[j] *= d[j];
  return g;
}

void expect_extreme_answer(const FaceForm& f, const SpanForm& s) {
  EXPECT_TRUE(testing::span_in_face(s, f));
  for (const auto& r : s.rays) EXPECT_TRUE(testing::is_extreme(f, r, s.lines.size()));
}

TEST(GmpSigns, GmpAloneAgreesWithTheMachineTiers) {
  std::mt19937_64 rng(4501);
  std::size_t from_doubles = 0;
  for (int c = 0; c < 40; ++c) {
    FaceForm f;
    if (c % 2 == 0) {
      f = polytope_cone(rng, 3 + c % 4, 15 + rng() % 25);
    } else {  // random rows: cones that grow, then shrink to few rays or {0}
      testing::RandomConeSpec spec;
      spec.dim = 5 + c % 3;
      spec.rows = 20 + rng() % 30;
      spec.max_abs = 3 + c % 5;
      spec.equalities = c % 7 == 6 ? 1 : 0;
      f = testing::random_face_form(rng, spec);
    }
    SCOPED_TRACE(::testing::Message() << "case " << c);
    ConversionStats machine, gmp;
    const SpanForm a = to_span_form(f, dd(false), &machine);
    const SpanForm b = to_span_form(f, dd(true), &gmp);
    EXPECT_EQ(machine.signs_from_doubles, 0u);
    EXPECT_EQ(gmp.arithmetic, ArithmeticUsed::gmp);
    EXPECT_EQ(a.rays, b.rays);
    EXPECT_EQ(a.lines, b.lines);
    from_doubles += gmp.signs_from_doubles;
  }
  EXPECT_GT(from_doubles, 1000u);
}

TEST(GmpSigns, HugeLinearImagesKeepTheCounts) {
  std::mt19937_64 rng(4502);
  std::size_t from_doubles = 0, cancelled = 0;
  // the cyclic polytope's facets (closed form), and random cones of many rows
  for (int c = 0; c < 12; ++c) {
    FaceForm f;
    if (c < 4) {
      const std::size_t n = 12 + 2 * c, d = 4 + 2 * (c % 2);
      const SpanForm v = families::homogenized_span(families::cyclic_v(n, d));
      // the facets as a face form: the answer of the span form's conversion
      const FaceForm h = to_face_form(v);
      ASSERT_EQ(Integer(static_cast<unsigned long>(h.inequalities.size())),
                families::cyclic_facets(n, d));
      f = h;
    } else {
      f = polytope_cone(rng, 3 + c % 3, 20 + rng() % 20);
    }
    const unsigned bits = 60 + 20 * static_cast<unsigned>(c % 8);
    SCOPED_TRACE(::testing::Message() << "case " << c << " bits " << bits);
    const SpanForm plain = to_span_form(f, dd(false));
    for (const bool diagonal : {false, true}) {
      const FaceForm g = diagonal ? scaled(rng, f, bits) : mapped(f, unimodular(rng, f.dim, bits));
      ConversionStats st;
      const SpanForm s = to_span_form(g, dd(false), &st);
      EXPECT_EQ(st.arithmetic, ArithmeticUsed::gmp);
      EXPECT_EQ(s.rays.size(), plain.rays.size());
      EXPECT_EQ(s.lines.size(), plain.lines.size());
      expect_extreme_answer(g, s);
      (diagonal ? from_doubles : cancelled) += st.signs_from_doubles;
    }
  }
  // Under the diagonal maps the doubles decide most signs. Under the unimodular ones, a.r
  // is a product of the untransformed cone (a few hundred at most) against terms of 2^120
  // and more, and they can decide almost none: what the test asserts there is the answer.
  EXPECT_GT(from_doubles, 1000u);
  EXPECT_GT(from_doubles, 10 * cancelled);
}

TEST(GmpSigns, ALineAbsorbedLateChangesTheCopiedRays) {
  // Rows in the order given: a cone in the first d coordinates first (its rays held in
  // doubles by the time it has many), then a row on the last coordinate and the first,
  // which absorbs the line e_last and changes every ray with r_1 != 0; then more rows.
  std::mt19937_64 rng(4503);
  std::size_t from_doubles = 0;
  for (int c = 0; c < 6; ++c) {
    const std::size_t d = 5;  // the base cone in R^6, the whole in R^7
    const FaceForm base = polytope_cone(rng, d - 1, 39);
    FaceForm f;
    f.dim = d + 1;
    const auto widen = [&](const Vector& a, long last) {
      Vector b = a;
      b.push_back(Integer(last));
      return b;
    };
    for (std::size_t i = 0; i < 30; ++i) f.inequalities.push_back(widen(base.inequalities[i], 0));
    Vector cut(d + 1, Integer(0));
    cut[0] = 1;
    cut[d] = 1;
    f.inequalities.push_back(cut);
    for (std::size_t i = 30; i < 40; ++i)
      f.inequalities.push_back(widen(base.inequalities[i], static_cast<long>(rng() % 5) - 2));
    const FaceForm g = mapped(f, unimodular(rng, f.dim, 90));
    SCOPED_TRACE(::testing::Message() << "case " << c);
    ConversionStats st;
    const SpanForm exact = to_span_form(f, dd(false, RowOrder::max_index));
    const SpanForm gmp = to_span_form(f, dd(true, RowOrder::max_index), &st);
    EXPECT_EQ(exact.rays, gmp.rays);
    EXPECT_EQ(exact.lines, gmp.lines);
    from_doubles += st.signs_from_doubles;
    ConversionStats st2;
    const SpanForm big = to_span_form(g, dd(false, RowOrder::max_index), &st2);
    EXPECT_EQ(big.rays.size(), exact.rays.size());
    EXPECT_EQ(big.lines.size(), exact.lines.size());
    expect_extreme_answer(g, big);
    from_doubles += st2.signs_from_doubles;
  }
  EXPECT_GT(from_doubles, 100u);
}

}  // namespace
}  // namespace polycone
