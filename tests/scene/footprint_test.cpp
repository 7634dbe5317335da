// Footprint geometry: box corners, orientation, simplicity and point-in-polygon, against
// values worked out by hand.
#include "scene/footprint.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/input_error.h"

namespace urbanray::scene {
namespace {

void expect_near(const std::vector<Vec2>& actual, const std::vector<Vec2>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < actual.size(); ++i) {
    EXPECT_NEAR(actual[i].x, expected[i].x, 1e-12) << "point " << i;
    EXPECT_NEAR(actual[i].y, expected[i].y, 1e-12) << "point " << i;
  }
}

TEST(UnitDirection, IsExactAtQuarterTurns) {
  EXPECT_EQ(unit_direction_deg(0), (Vec2{1, 0}));
  EXPECT_EQ(unit_direction_deg(90), (Vec2{0, 1}));
  EXPECT_EQ(unit_direction_deg(180), (Vec2{-1, 0}));
  EXPECT_EQ(unit_direction_deg(-90), (Vec2{0, -1}));
  EXPECT_EQ(unit_direction_deg(450), (Vec2{0, 1}));
  EXPECT_NEAR(unit_direction_deg(60).x, 0.5, 1e-15);
  EXPECT_NEAR(unit_direction_deg(60).y, std::sqrt(3.0) / 2, 1e-15);
}

TEST(BoxFootprint, AxisAlignedBox) {
  EXPECT_EQ(box_footprint({1, 2}, 20, 10, 0),
            (std::vector<Vec2>{{1, 2}, {21, 2}, {21, 12}, {1, 12}}));
}

TEST(BoxFootprint, RotatesCounterClockwiseAboutTheCorner) {
  // 45 degrees: e_L = (1, 1)/sqrt2, e_W = (-1, 1)/sqrt2; L = W = sqrt2 gives a diamond.
  const double r = std::sqrt(2.0);
  expect_near(box_footprint({0, 0}, r, r, 45), {{0, 0}, {1, 1}, {0, 2}, {-1, 1}});
  // 180 degrees: the box lies to the south-west of its corner.
  EXPECT_EQ(box_footprint({0, 0}, 4, 2, 180),
            (std::vector<Vec2>{{0, 0}, {-4, 0}, {-4, -2}, {0, -2}}));
  // -30 degrees (clockwise 30): e_L = (sqrt3/2, -1/2), e_W = (1/2, sqrt3/2).
  const double s3 = std::sqrt(3.0);
  expect_near(box_footprint({10, 0}, 2, 2, -30),
              {{10, 0}, {10 + s3, -1}, {11 + s3, -1 + s3}, {11, s3}});
  // Always counter-clockwise, with area L * W.
  EXPECT_NEAR(signed_area(box_footprint({3, 4}, 7, 5, 123.4)), 35.0, 1e-9);
}

TEST(SignedArea, PositiveCounterClockwiseNegativeClockwise) {
  EXPECT_EQ(signed_area({{0, 0}, {2, 0}, {2, 3}, {0, 3}}), 6.0);
  EXPECT_EQ(signed_area({{0, 0}, {0, 3}, {2, 3}, {2, 0}}), -6.0);
  // L shape: 3x1 + 1x2 = 5.
  EXPECT_EQ(signed_area({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}}), 5.0);
}

TEST(NormalisedFootprint, ReversesClockwiseAndDropsRepeats) {
  const FileLocation where{"f", 1, 1};
  EXPECT_EQ(normalised_footprint({{0, 0}, {0, 5}, {5, 5}, {5, 5}, {5, 0}, {0, 0}}, where, "c"),
            (std::vector<Vec2>{{5, 0}, {5, 5}, {0, 5}, {0, 0}}));
  const std::vector<Vec2> ccw{{0, 0}, {5, 0}, {5, 5}, {0, 5}};
  EXPECT_EQ(normalised_footprint(ccw, where, "c"), ccw);
}

TEST(NormalisedFootprint, ErrorsNameTheContextAndLocation) {
  const FileLocation where{"f.xml", 4, 9};
  try {
    normalised_footprint({{0, 0}, {2, 2}, {2, 0}, {0, 2}}, where, "<footprint>");
    FAIL() << "a bow-tie was accepted";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(),
                 "f.xml:4:9: <footprint>: the footprint intersects itself: edge 1 "
                 "(0,0 -> 2,2) crosses edge 3 (2,0 -> 0,2); expected a simple polygon");
  }
}

TEST(EdgeContact, FindsCrossingsTouchesAndFoldBacks) {
  EXPECT_FALSE(find_edge_contact({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}}).has_value());
  // Bow-tie: edges 0 and 2 cross properly.
  const auto bow_tie = find_edge_contact({{0, 0}, {1, 1}, {1, 0}, {0, 1}});
  ASSERT_TRUE(bow_tie.has_value());
  EXPECT_EQ(bow_tie->first_edge, 0u);
  EXPECT_EQ(bow_tie->second_edge, 2u);
  EXPECT_TRUE(bow_tie->crossing);
  // A vertex on a non-adjacent edge.
  const auto touch = find_edge_contact({{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}});
  ASSERT_TRUE(touch.has_value());
  EXPECT_EQ(touch->first_edge, 0u);
  EXPECT_EQ(touch->second_edge, 2u);
  EXPECT_FALSE(touch->crossing);
  // A spike: edge 1 runs out and edge 2 straight back along it.
  const std::vector<Vec2> spike{{0, 0}, {4, 0}, {6, 0}, {5, 0}, {4, 4}};
  const auto fold = find_edge_contact(spike);
  ASSERT_TRUE(fold.has_value());
  EXPECT_EQ(fold->first_edge, 1u);
  EXPECT_EQ(fold->second_edge, 2u);
  EXPECT_EQ(describe_edge_contact(*fold, spike),
            "edge 2 (4,0 -> 6,0) overlaps edge 3 (6,0 -> 5,0)");
  // The same figure-eight vertex visited twice: non-adjacent edges touch there.
  EXPECT_TRUE(find_edge_contact({{0, 0}, {2, 1}, {4, 0}, {4, 2}, {2, 1}, {0, 2}}).has_value());
}

TEST(StrictlyInside, InteriorOnlyBoundaryIsOutside) {
  const std::vector<Vec2> l_shape{{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}};
  EXPECT_TRUE(strictly_inside(l_shape, {0.5, 0.5}));
  EXPECT_TRUE(strictly_inside(l_shape, {2.5, 0.5}));
  EXPECT_TRUE(strictly_inside(l_shape, {0.5, 2.5}));
  EXPECT_FALSE(strictly_inside(l_shape, {2, 2}));    // in the notch
  EXPECT_FALSE(strictly_inside(l_shape, {1.5, 1}));  // on an edge
  EXPECT_FALSE(strictly_inside(l_shape, {0, 0}));    // on a corner
  EXPECT_FALSE(strictly_inside(l_shape, {-1, 0.5}));
  EXPECT_TRUE(strictly_inside(l_shape, {0.5, 1e-6}));
}

}  // namespace
}  // namespace urbanray::scene
