#include "sky/diffuse_split.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "sky/clear_sky.h"

namespace urbanray::sky {
namespace {

TEST(ErbsDiffuseFraction, MatchesThePaperFormula) {
  // kt = 0.2: 1 - 0.09 * 0.2.
  EXPECT_NEAR(erbs_diffuse_fraction(0.2), 0.982, 1e-12);
  // kt = 0.5: 0.9511 - 0.0802 + 1.097 - 2.07975 + 0.771.
  EXPECT_NEAR(erbs_diffuse_fraction(0.5), 0.65915, 1e-12);
  // kt = 0.9: the clear-sky constant.
  EXPECT_NEAR(erbs_diffuse_fraction(0.9), 0.165, 1e-12);
  EXPECT_NEAR(erbs_diffuse_fraction(0.0), 1.0, 1e-12);
  EXPECT_NEAR(erbs_diffuse_fraction(-0.1), 1.0, 1e-12);
}

TEST(ErbsDiffuseFraction, IsContinuousAtTheBreakpoints) {
  // The published coefficients meet to within 3e-4 at both breakpoints (0.98020 vs 0.97993 at
  // 0.22; 0.16527 vs 0.165 at 0.80).
  for (double kt : {0.22, 0.80}) {
    EXPECT_NEAR(erbs_diffuse_fraction(kt - 1e-9), erbs_diffuse_fraction(kt + 1e-9), 5e-4) << kt;
  }
}

TEST(ErbsDiffuseFraction, DecreasesWithClearness) {
  double previous = 2.0;
  for (double kt = 0.0; kt <= 0.78; kt += 0.01) {
    const double kd = erbs_diffuse_fraction(kt);
    EXPECT_LT(kd, previous + 5e-4) << kt;  // allow the 3e-4 step at 0.22
    EXPECT_GE(kd, 0.165);
    EXPECT_LE(kd, 1.0);
    previous = kd;
  }
}

TEST(SplitGlobalErbs, ClosesGlobalEqualsBeamPlusDiffuse) {
  for (double zenith = 0.0; zenith <= 86.0; zenith += 2.0) {
    for (double ghi : {5.0, 50.0, 200.0, 500.0, 900.0, 1200.0}) {
      const IrradianceSplit s = split_global_erbs(ghi, zenith, 172);
      const double cos_z = std::cos(zenith * std::numbers::pi / 180.0);
      EXPECT_NEAR(ghi, s.dni_W_m2 * cos_z + s.dhi_W_m2, 1e-9) << zenith << " " << ghi;
      EXPECT_GE(s.dni_W_m2, 0.0);
      EXPECT_GE(s.dhi_W_m2, 0.0);
      EXPECT_LE(s.dni_W_m2, extraterrestrial_normal_irradiance_W_m2(172));
    }
  }
}

TEST(SplitGlobalErbs, MatchesHandComputedSplit) {
  // z = 60, day 172: E0 cos z = 1322.494 * 0.5 = 661.247; GHI = 330.6236 -> kt = 0.5,
  // DHI = 0.65915 GHI = 217.931, DNI = (GHI - DHI) / 0.5 = 225.385.
  const double e0h = extraterrestrial_normal_irradiance_W_m2(172) * 0.5;
  const IrradianceSplit s = split_global_erbs(0.5 * e0h, 60.0, 172);
  EXPECT_NEAR(s.clearness_index, 0.5, 1e-9);
  EXPECT_NEAR(s.dhi_W_m2, 0.65915 * 0.5 * e0h, 1e-6);
  EXPECT_NEAR(s.dni_W_m2, (1.0 - 0.65915) * 0.5 * e0h / 0.5, 1e-6);
  EXPECT_NEAR(e0h, 661.247, 1e-3);
}

TEST(SplitGlobalErbs, NoSunMeansAllDiffuseOrNothing) {
  // Night: nothing.
  IrradianceSplit s = split_global_erbs(0.0, 120.0, 10);
  EXPECT_EQ(s.dni_W_m2, 0.0);
  EXPECT_EQ(s.dhi_W_m2, 0.0);
  // Twilight or sun just above the horizon: whatever arrives is diffuse.
  s = split_global_erbs(8.0, 91.0, 10);
  EXPECT_EQ(s.dni_W_m2, 0.0);
  EXPECT_EQ(s.dhi_W_m2, 8.0);
  s = split_global_erbs(8.0, 88.0, 10);
  EXPECT_EQ(s.dni_W_m2, 0.0);
  EXPECT_EQ(s.dhi_W_m2, 8.0);
  // Negative readings (pyranometer night offset) give no light.
  s = split_global_erbs(-2.0, 40.0, 10);
  EXPECT_EQ(s.dni_W_m2, 0.0);
  EXPECT_EQ(s.dhi_W_m2, 0.0);
}

TEST(SplitGlobalErbs, OvercastIsMostlyDiffuseAndClearIsMostlyBeam) {
  const double e0h =
      extraterrestrial_normal_irradiance_W_m2(172) * std::cos(30.0 * std::numbers::pi / 180);
  EXPECT_GT(split_global_erbs(0.1 * e0h, 30.0, 172).dhi_W_m2 / (0.1 * e0h), 0.98);
  EXPECT_NEAR(split_global_erbs(0.85 * e0h, 30.0, 172).dhi_W_m2 / (0.85 * e0h), 0.165, 1e-12);
}

TEST(SplitGlobalErbs, ClampsClearnessAboveOne) {
  const double e0h =
      extraterrestrial_normal_irradiance_W_m2(172) * std::cos(20.0 * std::numbers::pi / 180);
  const IrradianceSplit s = split_global_erbs(1.1 * e0h, 20.0, 172);
  EXPECT_EQ(s.clearness_index, 1.0);
  // The beam of kt = 1 (kd = 0.165): 0.835 E0; the excess over E0 cos z is diffuse.
  EXPECT_NEAR(s.dni_W_m2, 0.835 * extraterrestrial_normal_irradiance_W_m2(172), 1e-9);
  EXPECT_NEAR(s.dni_W_m2 * std::cos(20.0 * std::numbers::pi / 180) + s.dhi_W_m2, 1.1 * e0h, 1e-9);
}

}  // namespace
}  // namespace urbanray::sky
