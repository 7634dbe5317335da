#include "sky/air_temperature_cycle.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "core/input_error.h"

namespace urbanray::sky {
namespace {

TEST(AirTemperatureCycle, ReachesMinAndMaxAtTheStatedHours) {
  const DailyTemperatureCycle cycle{12.0, 28.0, 5.5, 15.0};
  EXPECT_NEAR(air_temperature_C(cycle, 5.5), 12.0, 1e-12);
  EXPECT_NEAR(air_temperature_C(cycle, 15.0), 28.0, 1e-12);
  // Every hour lies within [min, max], and the extremes are where they should be.
  double lowest = 1e9, highest = -1e9, hour_low = -1.0, hour_high = -1.0;
  for (int k = 0; k < 24 * 60; ++k) {
    const double h = k / 60.0;
    const double t = air_temperature_C(cycle, h);
    EXPECT_GE(t, 12.0 - 1e-12);
    EXPECT_LE(t, 28.0 + 1e-12);
    if (t < lowest) {
      lowest = t;
      hour_low = h;
    }
    if (t > highest) {
      highest = t;
      hour_high = h;
    }
  }
  EXPECT_NEAR(hour_low, 5.5, 1.0 / 60.0);
  EXPECT_NEAR(hour_high, 15.0, 1.0 / 60.0);
  // Half-way in time through each half, the cosine gives the mean temperature.
  EXPECT_NEAR(air_temperature_C(cycle, (5.5 + 15.0) / 2.0), 20.0, 1e-12);
  EXPECT_NEAR(air_temperature_C(cycle, 15.0 + (24.0 - 9.5) / 2.0), 20.0, 1e-12);
}

TEST(AirTemperatureCycle, IsContinuousAtMidnightAndPeriodic) {
  const DailyTemperatureCycle cycle{};  // 15..25 C, 05 h and 15 h
  EXPECT_NEAR(air_temperature_C(cycle, 24.0 - 1e-9), air_temperature_C(cycle, 0.0), 1e-6);
  EXPECT_NEAR(air_temperature_C(cycle, 0.0), air_temperature_C(cycle, 24.0), 1e-12);
  EXPECT_NEAR(air_temperature_C(cycle, -1.0), air_temperature_C(cycle, 23.0), 1e-12);
  EXPECT_NEAR(air_temperature_C(cycle, 49.0), air_temperature_C(cycle, 1.0), 1e-12);
  // No jumps anywhere: one-minute steps change T by less than range * pi / (2 * 60 * 9).
  for (int k = 0; k < 3 * 24 * 60; ++k) {
    const double h = k / 60.0;
    EXPECT_LT(std::abs(air_temperature_C(cycle, h + 1.0 / 60.0) - air_temperature_C(cycle, h)),
              0.03)
        << h;
  }
  EXPECT_EQ(cycle.hour_of_min, 5.0);
  EXPECT_EQ(cycle.hour_of_max, 15.0);
}

TEST(AirTemperatureCycle, EqualHalvesAreASinusoid) {
  const DailyTemperatureCycle cycle{10.0, 20.0, 3.0, 15.0};
  for (double h = 0.0; h < 24.0; h += 0.5) {
    EXPECT_NEAR(air_temperature_C(cycle, h),
                15.0 - 5.0 * std::cos(std::numbers::pi * (h - 3.0) / 12.0), 1e-12)
        << h;
  }
}

TEST(AirTemperatureCycle, RejectsBadParameters) {
  EXPECT_NO_THROW(validate(DailyTemperatureCycle{}));
  EXPECT_THROW(validate(DailyTemperatureCycle{25.0, 15.0, 5.0, 15.0}), InputError);
  EXPECT_THROW(validate(DailyTemperatureCycle{15.0, 25.0, 16.0, 15.0}), InputError);
  EXPECT_THROW(validate(DailyTemperatureCycle{15.0, 25.0, 5.0, 24.0}), InputError);
  EXPECT_THROW(validate(DailyTemperatureCycle{15.0, 25.0, -1.0, 15.0}), InputError);
}

}  // namespace
}  // namespace urbanray::sky
