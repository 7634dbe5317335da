// Polygon helpers: shoelace area, Newell normal, area and centroid.
#include "mesh/polygon.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace urbanray::mesh {
namespace {

TEST(SignedArea, CounterClockwiseIsPositiveClockwiseNegative) {
  const std::vector<Vec2> square{{0, 0}, {2, 0}, {2, 3}, {0, 3}};
  EXPECT_DOUBLE_EQ(signed_area(square), 6.0);
  const std::vector<Vec2> reversed{{0, 3}, {2, 3}, {2, 0}, {0, 0}};
  EXPECT_DOUBLE_EQ(signed_area(reversed), -6.0);
}

TEST(SignedArea, KeepsPrecisionFarFromTheOrigin) {
  const double x = 3.0e6;
  const double y = -4.0e6;
  // Offsets of 1/8 are exact at this magnitude, so the exact area is 1/64.
  const std::vector<Vec2> square{{x, y}, {x + 0.125, y}, {x + 0.125, y + 0.125}, {x, y + 0.125}};
  EXPECT_NEAR(signed_area(square), 0.015625, 1e-15);
}

TEST(NewellNormal, PointsToTheCounterClockwiseSideWithTwiceTheArea) {
  // A 4 m x (3 * sqrt 2) m rectangle tilted 45 degrees, facing south and up.
  const std::vector<Vec3> tilted{{0, 0, 0}, {4, 0, 0}, {4, 3, 3}, {0, 3, 3}};
  const Vec3 n = newell_normal(tilted);
  const double area = 4.0 * 3.0 * std::sqrt(2.0);
  EXPECT_NEAR(length(n), 2.0 * area, 1e-12);
  const Vec3 unit = normalize(n);
  EXPECT_NEAR(unit.x, 0.0, 1e-15);
  EXPECT_NEAR(unit.y, -std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(unit.z, std::sqrt(0.5), 1e-15);
}

TEST(AreaAndCentroid, TriangleCentroidIsTheVertexMean) {
  const std::vector<Vec2> triangle{{1, 1}, {4, 1}, {1, 7}};
  const auto result = area_and_centroid(triangle, {1, 1});
  EXPECT_DOUBLE_EQ(result.area_m2, 9.0);
  EXPECT_NEAR(result.centroid.x, 2.0, 1e-14);
  EXPECT_NEAR(result.centroid.y, 3.0, 1e-14);
}

TEST(AreaAndCentroid, DoesNotDependOnTheReferencePoint) {
  const std::vector<Vec2> pentagon{{0, 0}, {3, 0}, {4, 2}, {1.5, 4}, {-1, 2}};
  const auto a = area_and_centroid(pentagon, {0, 0});
  const auto b = area_and_centroid(pentagon, {10, -7});
  EXPECT_NEAR(a.area_m2, b.area_m2, 1e-12);
  EXPECT_NEAR(a.centroid.x, b.centroid.x, 1e-12);
  EXPECT_NEAR(a.centroid.y, b.centroid.y, 1e-12);
}

}  // namespace
}  // namespace urbanray::mesh
