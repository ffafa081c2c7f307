#include "polycone/linalg/elimination.hpp"

#include <gtest/gtest.h>

namespace polycone {
namespace {

TEST(Elimination, RankAndNullspace) {
  const Matrix a{{1, 2, 3}, {2, 4, 6}, {0, 1, 1}};
  EXPECT_EQ(rank(a, 3), 2u);
  const Matrix k = nullspace(a, 3);
  ASSERT_EQ(k.size(), 1u);
  for (const auto& r : a) EXPECT_EQ(dot(r, k[0]), 0);
  EXPECT_EQ(nullspace({}, 2).size(), 2u);
  EXPECT_EQ(rank({}, 4), 0u);
}

TEST(Elimination, CanonicalBasisNamesTheSubspace) {
  // two different bases of the same plane give the same canonical basis
  const Matrix b1{{1, 1, 0}, {0, 1, 1}};
  const Matrix b2{{1, 2, 1}, {-1, 0, 1}, {0, 2, 2}};
  EXPECT_EQ(canonical_basis(b1, 3), canonical_basis(b2, 3));
  EXPECT_EQ(canonical_basis(b1, 3), (Matrix{{1, 0, -1}, {0, 1, 1}}));
}

TEST(Elimination, OrthogonalReduction) {
  const Matrix lines{{1, -1, 0}};
  EXPECT_EQ(reduce_orthogonal(Vector{-1, 0, 0}, lines), (Vector{-1, -1, 0}));
  EXPECT_EQ(reduce_orthogonal(Vector{2, 4, 6}, {}), (Vector{1, 2, 3}));
}

TEST(Elimination, OrthogonalReductionOnSeveralLines) {
  // the projection off a plane in R^4: orthogonal to both basis rows, and v minus a
  // positive multiple of it lies in the plane
  const Matrix basis{{1, 0, 2, -1}, {0, 1, 1, 3}};
  const Vector v{3, -2, 5, 7};
  const Vector r = reduce_orthogonal(v, basis);
  for (const auto& b : basis) EXPECT_EQ(dot(r, b), 0);
  Matrix with_v = basis;
  with_v.push_back(v);
  with_v.push_back(r);
  EXPECT_EQ(rank(with_v, 4), 3u);
  // by hand: G = [[6,-1],[-1,11]], Bv = [6, 24], c = G^-1 Bv = [18, 30]/13,
  // v - B^T c = [21, -56, -1, 19]/13
  EXPECT_EQ(r, (Vector{21, -56, -1, 19}));
}

}  // namespace
}  // namespace polycone
