// The one physics settings struct (core/physics_settings.h): the words of <physics> and the
// command line read back, and the models' own settings take their defaults from it.
#include "core/physics_settings.h"

#include <gtest/gtest.h>

#include <numbers>

#include "core/angles.h"

namespace urbanray {
namespace {

TEST(PhysicsSettings, ChoicesReadBackFromTheirWords) {
  for (const DiffuseSky sky : {DiffuseSky::perez, DiffuseSky::isotropic}) {
    EXPECT_EQ(diffuse_sky_from_string(to_string(sky)), sky);
  }
  for (const BelowHorizonMiss miss :
       {BelowHorizonMiss::ground_beyond_domain, BelowHorizonMiss::sky}) {
    EXPECT_EQ(below_horizon_miss_from_string(to_string(miss)), miss);
  }
  EXPECT_EQ(to_string(BelowHorizonMiss::ground_beyond_domain), "ground");
  EXPECT_FALSE(diffuse_sky_from_string("Perez"));
  EXPECT_FALSE(below_horizon_miss_from_string("ground_beyond_domain"));
}

TEST(PhysicsSettings, TheDefaultsAreTheDocumentedOnes) {
  // docs/scene-format.md, <physics>.
  EXPECT_EQ(kDefaultPhysics.sample_grid_n, 4);
  EXPECT_EQ(kDefaultPhysics.rays_per_point, 64);
  EXPECT_EQ(kDefaultPhysics.sensor_rays, 4096);
  EXPECT_EQ(kDefaultPhysics.sky, DiffuseSky::perez);
  EXPECT_EQ(kDefaultPhysics.below_horizon, BelowHorizonMiss::ground_beyond_domain);
  EXPECT_EQ(kDefaultPhysics.spin_up_days, 1);
  EXPECT_EQ(kDefaultPhysics.indoor_temperature_C, 20.0);
  EXPECT_FALSE(kDefaultPhysics.deep_soil_temperature_C);
}

TEST(Angles, TheConversionsGoEachWayAndKeepTheirForm) {
  EXPECT_DOUBLE_EQ(radians(180.0), std::numbers::pi);
  EXPECT_DOUBLE_EQ(degrees(std::numbers::pi / 2.0), 90.0);
  EXPECT_DOUBLE_EQ(kRadiansPerDegree * kDegreesPerRadian, 1.0);
  // radians(x) is x * pi / 180 as written, bit for bit (the form the sun and sky formulas use).
  for (const double x : {0.1, 12.0, 33.3, 89.0, 123.456}) {
    EXPECT_EQ(radians(x), x * std::numbers::pi / 180.0);
    EXPECT_EQ(degrees(x), x * 180.0 / std::numbers::pi);
  }
}

}  // namespace
}  // namespace urbanray
