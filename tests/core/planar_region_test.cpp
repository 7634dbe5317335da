// Planar regions (GEOS): areas of unions, intersections and differences of squares, known
// exactly, and the repair of a self-crossing ring.
#include <gtest/gtest.h>

#include "core/planar_region.h"

namespace urbanray {
namespace {

PolygonWithHoles square(double x0, double y0, double side) {
  return {{{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}}, {}};
}

TEST(PlanarRegion, UnionOfEdgeSharingSquaresIsOnePolygonWithoutTheSharedEdge) {
  const PlanarRegion merged = region_union({square(0, 0, 1), square(1, 0, 1)});
  ASSERT_EQ(merged.size(), 1u);
  EXPECT_DOUBLE_EQ(region_area_m2(merged), 2.0);
  EXPECT_TRUE(merged[0].holes.empty());
  // The collinear points where the squares met are kept or dropped by GEOS; the outline is a
  // rectangle either way, counter-clockwise.
  EXPECT_GE(merged[0].outer.size(), 4u);
}

TEST(PlanarRegion, DifferenceMakesAHoleAndIntersectionTheOverlap) {
  const PlanarRegion outer{square(0, 0, 10)};
  const PlanarRegion inner{square(3, 3, 4)};
  const PlanarRegion ring = region_difference(outer, inner);
  ASSERT_EQ(ring.size(), 1u);
  ASSERT_EQ(ring[0].holes.size(), 1u);
  EXPECT_DOUBLE_EQ(region_area_m2(ring), 100.0 - 16.0);
  EXPECT_DOUBLE_EQ(region_area_m2(region_intersection(outer, {square(8, 8, 4)})), 4.0);
  EXPECT_TRUE(region_intersection(outer, {square(20, 20, 1)}).empty());
}

TEST(PlanarRegion, ABowTieIsInvalidAndRepairedIntoItsTwoTriangles) {
  const PolygonWithHoles bow_tie{{{0, 0}, {2, 2}, {2, 0}, {0, 2}}, {}};
  EXPECT_FALSE(is_valid_polygon(bow_tie));
  EXPECT_TRUE(is_valid_polygon(square(0, 0, 1)));
  const PlanarRegion repaired = made_valid(bow_tie);
  EXPECT_EQ(repaired.size(), 2u);
  EXPECT_DOUBLE_EQ(region_area_m2(repaired), 2.0);  // two triangles of base 2, height 1
}

}  // namespace
}  // namespace urbanray
