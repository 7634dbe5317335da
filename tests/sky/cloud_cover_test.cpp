// Cloud cover from the clearness of the shortwave (Crawford & Duchon 1999, eq. 13), carried
// through the night and the low sun; the file's own cover where it gives one.
#include "sky/cloud_cover.h"

#include <gtest/gtest.h>

namespace urbanray::sky {
namespace {

TEST(CloudCover, TheFractionIsWhatTheClearSkyLacks) {
  EXPECT_DOUBLE_EQ(cloud_fraction_from_clearness(800.0, 800.0), 0.0);
  EXPECT_DOUBLE_EQ(cloud_fraction_from_clearness(200.0, 800.0), 0.75);
  EXPECT_DOUBLE_EQ(cloud_fraction_from_clearness(0.0, 800.0), 1.0);
  // Brighter than the model's clear sky (cloud edges, a turbid model): clear, not negative.
  EXPECT_DOUBLE_EQ(cloud_fraction_from_clearness(900.0, 800.0), 0.0);
  EXPECT_DOUBLE_EQ(cloud_fraction_from_clearness(10.0, 0.0), 0.0);
}

TEST(CloudCover, NightsAndLowSunCarryTheNearestEstimate) {
  // Night, low sun, two daytime steps, low sun, night.
  const std::vector<StepCloud> steps{{std::nullopt, 0, 0, -20},    {std::nullopt, 50, 100, 5},
                                     {std::nullopt, 400, 800, 40}, {std::nullopt, 700, 700, 50},
                                     {std::nullopt, 20, 100, 6},   {std::nullopt, 0, 0, -10}};
  const std::vector<CloudEstimate> clouds = cloud_cover(steps);
  ASSERT_EQ(clouds.size(), 6u);
  EXPECT_EQ(clouds[0].source, CloudSource::carried);  // before the first: the first
  EXPECT_DOUBLE_EQ(clouds[0].fraction, 0.5);
  EXPECT_DOUBLE_EQ(clouds[1].fraction, 0.5);  // the sun at 5 degrees says nothing
  EXPECT_EQ(clouds[2].source, CloudSource::clearness);
  EXPECT_DOUBLE_EQ(clouds[2].fraction, 0.5);
  EXPECT_DOUBLE_EQ(clouds[3].fraction, 0.0);
  EXPECT_EQ(clouds[4].source, CloudSource::carried);
  EXPECT_DOUBLE_EQ(clouds[4].fraction, 0.0);
  EXPECT_DOUBLE_EQ(clouds[5].fraction, 0.0);
}

TEST(CloudCover, TheFilesCoverWinsAndAPeriodOfNightsIsClear) {
  const std::vector<StepCloud> steps{{0.8, 700, 700, 50}, {std::nullopt, 0, 0, -5}};
  const std::vector<CloudEstimate> clouds = cloud_cover(steps);
  EXPECT_EQ(clouds[0].source, CloudSource::weather);
  EXPECT_DOUBLE_EQ(clouds[0].fraction, 0.8);
  EXPECT_DOUBLE_EQ(clouds[1].fraction, 0.8);
  const std::vector<StepCloud> night{{std::nullopt, 0, 0, -30}, {std::nullopt, 0, 0, -25}};
  for (const CloudEstimate& c : cloud_cover(night)) {
    EXPECT_EQ(c.source, CloudSource::none);
    EXPECT_DOUBLE_EQ(c.fraction, 0.0);
  }
}

}  // namespace
}  // namespace urbanray::sky
