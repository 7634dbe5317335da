// Cutting slab trapezoids to row bands: analytic areas, vertex counts, shared kinks.
#include "mesh/trapezoid_clip.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mesh/polygon.h"

namespace urbanray::mesh {
namespace {

double area(const ConvexPolygon& polygon) { return signed_area(polygon.view()); }

bool is_convex_ccw(const ConvexPolygon& polygon) {
  const auto v = polygon.view();
  for (std::size_t k = 0; k < v.size(); ++k) {
    const Vec2 a = v[k];
    const Vec2 b = v[(k + 1) % v.size()];
    const Vec2 c = v[(k + 2) % v.size()];
    if (cross(b - a, c - b) <= 0.0) return false;
  }
  return true;
}

TEST(ClipTrapezoidToBand, BandInsideTheTrapezoidGivesTheCellRectangle) {
  const Trapezoid t{0.0, 2.0, -1.0, -3.0, 5.0, 6.0};
  const ConvexPolygon p = clip_trapezoid_to_band(t, 1.0, 2.5, 0.0);
  ASSERT_EQ(p.size, 4);
  EXPECT_EQ(p.vertices[0], (Vec2{0.0, 1.0}));
  EXPECT_EQ(p.vertices[1], (Vec2{2.0, 1.0}));
  EXPECT_EQ(p.vertices[2], (Vec2{2.0, 2.5}));
  EXPECT_EQ(p.vertices[3], (Vec2{0.0, 2.5}));
}

TEST(ClipTrapezoidToBand, TrapezoidInsideTheBandIsUnchanged) {
  const Trapezoid t{1.0, 3.0, 0.5, 0.25, 1.5, 1.0};
  const ConvexPolygon p = clip_trapezoid_to_band(t, 0.0, 2.0, 0.0);
  ASSERT_EQ(p.size, 4);
  EXPECT_DOUBLE_EQ(area(p), t.area_m2());
  EXPECT_TRUE(is_convex_ccw(p));
}

TEST(ClipTrapezoidToBand, ParallelRisingSidesGiveAPentagon) {
  // Between v = u and v = u + 1 over [0, 2], cut to [0.5, 1.5]: area 0.375 + 0.5.
  const Trapezoid t{0.0, 2.0, 0.0, 2.0, 1.0, 3.0};
  const ConvexPolygon p = clip_trapezoid_to_band(t, 0.5, 1.5, 0.0);
  EXPECT_EQ(p.size, 5);
  EXPECT_NEAR(area(p), 0.875, 1e-15);
  EXPECT_TRUE(is_convex_ccw(p));
}

TEST(ClipTrapezoidToBand, BothSidesKinkedGiveAHexagon) {
  // bottom from -1 to 1, top from 1 to 3 over [0, 2], cut to [0, 2]: 1.5 + 1.5.
  const Trapezoid t{0.0, 2.0, -1.0, 1.0, 1.0, 3.0};
  const ConvexPolygon p = clip_trapezoid_to_band(t, 0.0, 2.0, 0.0);
  EXPECT_EQ(p.size, 6);
  EXPECT_NEAR(area(p), 3.0, 1e-15);
  EXPECT_TRUE(is_convex_ccw(p));
}

TEST(ClipTrapezoidToBand, TriangleWhereTheSidesMeet) {
  const Trapezoid t{0.0, 4.0, 1.0, 0.0, 1.0, 4.0};  // sides meet at (0, 1)
  const ConvexPolygon p = clip_trapezoid_to_band(t, 0.0, 10.0, 0.0);
  EXPECT_EQ(p.size, 3);
  EXPECT_NEAR(area(p), 8.0, 1e-15);
}

TEST(ClipTrapezoidToBand, NoOverlapOrTouchingOnlyIsEmpty) {
  const Trapezoid t{0.0, 1.0, 0.0, 0.0, 1.0, 1.0};
  EXPECT_EQ(clip_trapezoid_to_band(t, 2.0, 3.0, 0.0).size, 0);
  EXPECT_EQ(clip_trapezoid_to_band(t, 1.0, 3.0, 0.0).size, 0);
  // A sloped side that only touches the band's corner.
  const Trapezoid slope{0.0, 1.0, 0.0, 0.0, 1.0, 0.0};
  EXPECT_EQ(clip_trapezoid_to_band(slope, 1.0, 2.0, 0.0).size, 0);
}

TEST(ClipTrapezoidToBand, NeighbouringBandsShareTheirCutsBitForBit) {
  const Trapezoid t{0.3, 2.9, 0.1, 3.7, 1.3, 4.9};
  const double cut = 2.2;
  const ConvexPolygon below = clip_trapezoid_to_band(t, 0.0, cut, 0.0);
  const ConvexPolygon above = clip_trapezoid_to_band(t, cut, 5.0, 0.0);
  int shared = 0;
  for (const Vec2& a : below.view()) {
    if (a.y != cut) continue;
    for (const Vec2& b : above.view()) shared += a == b ? 1 : 0;
  }
  EXPECT_EQ(shared, 2);
  EXPECT_NEAR(area(below) + area(above), t.area_m2(), 1e-14);
}

}  // namespace
}  // namespace urbanray::mesh
