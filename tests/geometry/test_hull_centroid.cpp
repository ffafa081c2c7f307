// The exact convex hull and area centroid of polygon.hpp, on answers worked by hand.
#include <gtest/gtest.h>

#include <vector>

#include "polycone/core/errors.hpp"
#include "polycone/geometry/polygon.hpp"

namespace polycone::geometry {
namespace {

Point p(Rational x, Rational y) { return {x, y}; }

TEST(ConvexHull, SquareWithInteriorEdgeAndRepeatedPoints) {
  // The square [0, 2]^2 given out of order, with its centre, the middles of two edges and a
  // corner repeated: the corners alone remain, counter-clockwise from (0, 0).
  const std::vector<Point> pts = {p(1, 1), p(2, 2), p(0, 2), p(1, 0), p(2, 0),
                                  p(0, 0), p(2, 1), p(2, 2), p(0, 1)};
  EXPECT_EQ(convex_hull(pts), (std::vector<Point>{p(0, 0), p(2, 0), p(2, 2), p(0, 2)}));
  // (2, 2) is given twice, at 1 and 7: the first is kept
  EXPECT_EQ(convex_hull_corners(pts), (std::vector<std::size_t>{5, 4, 1, 2}));
}

TEST(ConvexHull, ClockwiseTriangleComesOutCounterClockwise) {
  const std::vector<Point> pts = {p(0, 0), p(0, 3), p(3, 0)};
  EXPECT_EQ(convex_hull(pts), (std::vector<Point>{p(0, 0), p(3, 0), p(0, 3)}));
}

TEST(ConvexHull, RationalPointsAndAPointJustInside) {
  // (1/2, 1/2 - 1/1000) is just below the edge from (0, 0) to (1, 1): a corner; the middle
  // of that edge, (1/2, 1/2), is not.
  const Rational eps(1, 1000);
  const std::vector<Point> pts = {p(0, 0), p(1, 1), p(0, 1), p(Rational(1, 2), Rational(1, 2)),
                                  p(Rational(1, 2), Rational(1, 2) - eps)};
  EXPECT_EQ(convex_hull(pts), (std::vector<Point>{p(0, 0), p(Rational(1, 2), Rational(1, 2) - eps),
                                                  p(1, 1), p(0, 1)}));
}

TEST(ConvexHull, CollinearPointsGiveTheTwoEnds) {
  const std::vector<Point> pts = {p(2, 2), p(0, 0), p(3, 3), p(1, 1)};
  EXPECT_EQ(convex_hull(pts), (std::vector<Point>{p(0, 0), p(3, 3)}));
  EXPECT_EQ(convex_hull_corners(pts), (std::vector<std::size_t>{1, 2}));
}

TEST(ConvexHull, FewPoints) {
  EXPECT_TRUE(convex_hull({}).empty());
  EXPECT_EQ(convex_hull({p(1, -1)}), (std::vector<Point>{p(1, -1)}));
  EXPECT_EQ(convex_hull({p(1, -1), p(1, -1)}), (std::vector<Point>{p(1, -1)}));
  EXPECT_EQ(convex_hull({p(4, 0), p(1, 5)}), (std::vector<Point>{p(1, 5), p(4, 0)}));
}

TEST(ConvexHull, RejectsSpatialPoints) {
  EXPECT_THROW(convex_hull({p(0, 0), {Rational(1), Rational(2), Rational(3)}}), InputError);
}

TEST(AreaCentroid, Triangles) {
  // the centroid of a triangle is the mean of its corners, in either orientation
  EXPECT_EQ(area_centroid({p(0, 0), p(3, 0), p(0, 3)}), p(1, 1));
  EXPECT_EQ(area_centroid({p(0, 0), p(0, 3), p(3, 0)}), p(1, 1));
  EXPECT_EQ(area_centroid({p(0, 0), p(4, 0), p(0, 2)}), p(Rational(4, 3), Rational(2, 3)));
}

TEST(AreaCentroid, LShapeIsNotTheMeanOfItsVertices) {
  // [0, 2] x [0, 1] (area 2, centroid (1, 1/2)) and [0, 1] x [1, 2] (area 1, centroid
  // (1/2, 3/2)): (2 (1, 1/2) + (1/2, 3/2)) / 3 = (5/6, 5/6). The vertices' mean is (1, 1).
  const std::vector<Point> l = {p(0, 0), p(2, 0), p(2, 1), p(1, 1), p(1, 2), p(0, 2)};
  EXPECT_EQ(area_centroid(l), p(Rational(5, 6), Rational(5, 6)));
}

TEST(AreaCentroid, SquareAwayFromTheOrigin) {
  EXPECT_EQ(area_centroid({p(10, -4), p(12, -4), p(12, -2), p(10, -2)}), p(11, -3));
}

TEST(AreaCentroid, NoAreaGivesTheMeanOfTheVertices) {
  EXPECT_EQ(area_centroid({}), p(0, 0));
  EXPECT_EQ(area_centroid({p(3, 7)}), p(3, 7));
  EXPECT_EQ(area_centroid({p(0, 0), p(2, 4)}), p(1, 2));
  // a bow tie, (0, 0) (1, 1) (1, 0) (0, 1): its two loops' signed areas cancel
  EXPECT_EQ(area_centroid({p(0, 0), p(1, 1), p(1, 0), p(0, 1)}), p(Rational(1, 2), Rational(1, 2)));
}

TEST(AreaCentroid, RejectsSpatialVertices) {
  EXPECT_THROW(area_centroid({p(0, 0), p(1, 0), {Rational(0), Rational(1), Rational(0)}}),
               InputError);
}

}  // namespace
}  // namespace polycone::geometry
