// The forcing of a run: spin-up days in front of the period, and an early stop that keeps the
// deep-soil temperature of the whole period.
#include "pipeline/run_forcing.h"

#include <gtest/gtest.h>

#include <vector>

#include "core/input_error.h"
#include "core/physical_constants.h"
#include "pipeline_test_support.h"
#include "sky/local_time.h"

namespace urbanray::pipeline {
namespace {

std::vector<sky::ForcingStep> numbered(std::size_t count) {
  std::vector<sky::ForcingStep> steps(count);
  for (std::size_t i = 0; i < count; ++i) steps[i].air_temperature_C = static_cast<double>(i);
  return steps;
}

TEST(WithSpinUp, RepeatsTheFirstDayInFront) {
  const std::vector<sky::ForcingStep> period = numbered(5);
  const std::vector<sky::ForcingStep> forcing = with_spin_up(period, 2, 3);
  ASSERT_EQ(forcing.size(), 3 * 2 + 5u);
  const std::vector<double> expected = {0, 1, 0, 1, 0, 1, 0, 1, 2, 3, 4};
  for (std::size_t i = 0; i < forcing.size(); ++i) {
    EXPECT_EQ(forcing[i].air_temperature_C, expected[i]) << i;
  }
  EXPECT_EQ(with_spin_up(period, 2, 0).size(), 5u);
}

TEST(RunForcing, TheCanyonHasOneSpinUpDayBeforeItsThreeDays) {
  const scene::Scene scene = testing::canyon();
  std::vector<std::string> warnings;
  const RunForcing forcing = run_forcing(scene, testing::quick_options(scene), warnings);
  EXPECT_EQ(forcing.step_s, 1800.0);
  EXPECT_EQ(forcing.spin_up_steps, 48u);
  ASSERT_EQ(forcing.steps.size(), 48u + 144u);
  // The spin-up day is the first day again.
  EXPECT_EQ(sky::format_iso(forcing.steps[0].time), sky::format_iso(forcing.steps[48].time));
  EXPECT_FALSE(forcing.deep_soil_temperature_K.has_value());  // the energy balance's default
}

TEST(RunForcing, AnEarlyStopFixesTheWholeForcingsMeanAsTheDeepSoilTemperature) {
  const scene::Scene scene = testing::canyon();
  RunOptions options = testing::quick_options(scene);
  std::vector<std::string> warnings;
  const RunForcing whole = run_forcing(scene, options, warnings);
  double sum_C = 0.0;
  for (const sky::ForcingStep& step : whole.steps) sum_C += step.air_temperature_C;
  options.last_period_step = 10;
  const RunForcing early = run_forcing(scene, options, warnings);
  EXPECT_EQ(early.steps.size(), 48u + 11u);
  ASSERT_TRUE(early.deep_soil_temperature_K.has_value());
  EXPECT_EQ(*early.deep_soil_temperature_K,
            sum_C / static_cast<double>(whole.steps.size()) + kZeroCelsius_K);
}

TEST(RunForcing, ANegativeSpinUpIsAnInputError) {
  const scene::Scene scene = testing::canyon();
  RunOptions options = testing::quick_options(scene);
  options.physics.spin_up_days = -1;
  std::vector<std::string> warnings;
  EXPECT_THROW(run_forcing(scene, options, warnings), InputError);
}

}  // namespace
}  // namespace urbanray::pipeline
