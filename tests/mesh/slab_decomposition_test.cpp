// The vertical-slab decomposition: areas of regions with holes, overlapping and touching
// excluded rings, rings sticking out, concave rings, and the merging of slab intervals.
#include "mesh/slab_decomposition.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "mesh/mesh_test_scenes.h"
#include "mesh/polygon.h"

namespace urbanray::mesh {
namespace {

std::vector<Vec2> square(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

std::vector<double> bounds(double extent, int columns) {
  std::vector<double> b;
  for (int i = 0; i <= columns; ++i) b.push_back(extent * i / columns);
  return b;
}

std::vector<Trapezoid> decompose_all(const FaceOutline& outline, std::vector<double> b) {
  const SlabDecomposition decomposition(outline, std::move(b));
  SlabDecomposition::Scratch scratch;
  std::vector<Trapezoid> out;
  for (std::size_t c = 0; c < decomposition.column_count(); ++c) {
    decomposition.decompose_column(c, scratch, out);
  }
  return out;
}

TEST(RegionArea, SquareInOneOrManyColumns) {
  FaceOutline outline;
  outline.included.push_back(square(0, 0, 10, 10));
  EXPECT_DOUBLE_EQ(region_area(outline, bounds(10, 1)), 100.0);
  EXPECT_NEAR(region_area(outline, bounds(10, 7)), 100.0, 1e-12);
  const auto trapezoids = decompose_all(outline, bounds(10, 1));
  ASSERT_EQ(trapezoids.size(), 1u);
  EXPECT_EQ(trapezoids[0].bottom0, 0.0);
  EXPECT_EQ(trapezoids[0].top1, 10.0);
}

TEST(RegionArea, HoleIsRemoved) {
  FaceOutline outline;
  outline.included.push_back(square(0, 0, 10, 10));
  outline.excluded.push_back(square(3, 3, 7, 7));
  EXPECT_NEAR(region_area(outline, bounds(10, 3)), 100.0 - 16.0, 1e-12);
}

TEST(RegionArea, OverlappingHolesRemoveTheirUnion) {
  FaceOutline outline;
  outline.included.push_back(square(0, 0, 10, 10));
  outline.excluded.push_back(square(1, 1, 5, 5));
  outline.excluded.push_back(square(3, 3, 7, 8));  // overlaps the first by 2 x 2
  EXPECT_NEAR(region_area(outline, bounds(10, 4)), 100.0 - (16.0 + 20.0 - 4.0), 1e-12);
}

TEST(RegionArea, HoleStickingOutRemovesOnlyItsInsidePart) {
  FaceOutline outline;
  outline.included.push_back(square(0, 0, 10, 10));
  outline.excluded.push_back(square(8, -2, 12, 3));  // 2 x 3 inside
  EXPECT_NEAR(region_area(outline, bounds(10, 3)), 100.0 - 6.0, 1e-12);
  outline.excluded.push_back(square(-5, -5, 20, -1));  // entirely outside
  EXPECT_NEAR(region_area(outline, bounds(10, 3)), 100.0 - 6.0, 1e-12);
}

TEST(RegionArea, TouchingHolesAndHolesOnTheEdge) {
  FaceOutline outline;
  outline.included.push_back(square(0, 0, 10, 10));
  outline.excluded.push_back(square(2, 2, 4, 4));
  outline.excluded.push_back(square(4, 2, 6, 4));   // shares an edge with the first
  outline.excluded.push_back(square(0, 6, 3, 10));  // on the included ring's corner
  EXPECT_NEAR(region_area(outline, bounds(10, 5)), 100.0 - 4.0 - 4.0 - 12.0, 1e-12);
}

TEST(RegionArea, RotatedHoleCrossingTheEdge) {
  // A square of side 2 sqrt 2 rotated 45 degrees, centred on the edge x = 10: half inside.
  FaceOutline outline;
  outline.included.push_back(square(0, 0, 10, 10));
  outline.excluded.push_back({{10, 3}, {12, 5}, {10, 7}, {8, 5}});
  EXPECT_NEAR(region_area(outline, bounds(10, 6)), 100.0 - 4.0, 1e-12);
}

TEST(RegionArea, ConcaveUShape) {
  FaceOutline outline;
  outline.included.push_back(
      {{0, 0}, {12, 0}, {12, 10}, {8, 10}, {8, 3}, {4, 3}, {4, 10}, {0, 10}});
  EXPECT_NEAR(region_area(outline, bounds(12, 1)), 92.0, 1e-12);
  EXPECT_NEAR(region_area(outline, bounds(12, 5)), 92.0, 1e-12);
}

TEST(RegionArea, OverlappingIncludedRingsGiveTheirUnion) {
  FaceOutline outline;
  outline.included.push_back(square(0, 0, 4, 4));
  outline.included.push_back(square(2, 2, 6, 6));
  EXPECT_NEAR(region_area(outline, bounds(6, 2)), 16.0 + 16.0 - 4.0, 1e-12);
}

TEST(SlabDecomposition, IntervalsBetweenTheSameEdgesMergeAcrossSlabs) {
  // A wide hole A and a small hole B above it: the strip under A is one trapezoid although
  // B's vertices cut the column into slabs.
  FaceOutline outline;
  outline.included.push_back(square(0, 0, 10, 10));
  outline.excluded.push_back(square(1, 1, 9, 2));  // A
  outline.excluded.push_back(square(4, 8, 5, 9));  // B
  const auto trapezoids = decompose_all(outline, bounds(10, 1));
  EXPECT_EQ(trapezoids.size(), 7u);
  double area = 0.0;
  for (const auto& t : trapezoids) area += t.area_m2();
  EXPECT_NEAR(area, 100.0 - 8.0 - 1.0, 1e-12);
}

TEST(SlabDecomposition, TrapezoidsStayInsideTheirColumn) {
  FaceOutline outline;
  outline.included.push_back({{0, 0}, {10, 1}, {7, 9}, {1, 6}});
  const SlabDecomposition decomposition(outline, bounds(10, 4));
  SlabDecomposition::Scratch scratch;
  for (std::size_t c = 0; c < 4; ++c) {
    std::vector<Trapezoid> out;
    decomposition.decompose_column(c, scratch, out);
    for (const auto& t : out) {
      EXPECT_GE(t.u0, 2.5 * static_cast<double>(c));
      EXPECT_LE(t.u1, 2.5 * static_cast<double>(c + 1));
      EXPECT_LT(t.u0, t.u1);
      EXPECT_LE(t.bottom0, t.top0);
      EXPECT_LE(t.bottom1, t.top1);
    }
  }
}

TEST(RegionArea, RandomOverlappingStarsDoNotDependOnTheColumns) {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> coordinate(-5.0, 55.0);
  for (int trial = 0; trial < 20; ++trial) {
    FaceOutline outline;
    outline.included.push_back(square(0, 0, 50, 40));
    for (int k = 0; k < 12; ++k) {
      auto ring = testing::random_star_polygon(rng(), 3 + rng() % 10,
                                               {coordinate(rng), coordinate(rng)}, 8.0);
      if (signed_area(ring) < 0.0) std::reverse(ring.begin(), ring.end());
      outline.excluded.push_back(std::move(ring));
    }
    const double one_column = region_area(outline, bounds(50, 1));
    const double many_columns = region_area(outline, bounds(50, 37));
    EXPECT_NEAR(one_column, many_columns, 1e-9 * one_column) << "trial " << trial;
    EXPECT_LE(one_column, 2000.0);
    EXPECT_GT(one_column, 0.0);
  }
}

}  // namespace
}  // namespace urbanray::mesh
