#include "sky/clear_sky.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "core/input_error.h"

namespace urbanray::sky {
namespace {

TEST(ExtraterrestrialIrradiance, FollowsTheEarthOrbit) {
  // (r0/r)^2 at perihelion (early January, 0.98329 AU) is 1/0.98329^2 = 1.03428 and at
  // aphelion (early July, 1.01671 AU) 1/1.01671^2 = 0.96740; Spencer's five-term series is
  // within 0.0015 of both, and near 1 around the equinoxes.
  EXPECT_NEAR(eccentricity_correction(3), 1.03428, 0.0015);
  EXPECT_NEAR(eccentricity_correction(185), 0.96740, 0.0015);
  EXPECT_NEAR(eccentricity_correction(81), 1.0073, 0.003);
  // 1367 W/m2 times the correction.
  EXPECT_NEAR(extraterrestrial_normal_irradiance_W_m2(1), 1367.0 * eccentricity_correction(1),
              1e-9);
  // Hand value: Gamma = 0 on day 1, so (r0/r)^2 = 1.000110 + 0.034221 + 0.000719.
  EXPECT_NEAR(eccentricity_correction(1), 1.035050, 1e-9);
}

TEST(RelativeAirMass, MatchesKastenYoungTable) {
  // Kasten & Young's (1989) formula, evaluated by hand: 0.9997 at the zenith, 1.9943 at 60 deg
  // and 37.92 at the horizon.
  EXPECT_NEAR(relative_air_mass(0.0), 0.9997, 1e-4);
  EXPECT_NEAR(relative_air_mass(60.0), 1.9943, 1e-4);
  EXPECT_NEAR(relative_air_mass(90.0), 37.92, 0.01);
  EXPECT_TRUE(std::isinf(relative_air_mass(95.0)));
  // Close to 1 / cos z for high sun (plane-parallel atmosphere).
  EXPECT_NEAR(relative_air_mass(45.0), std::sqrt(2.0), 2e-3);
}

TEST(IneichenPerez, HighSunWithClearSkyIsNear1100) {
  const ClearSkyIrradiance sky = ineichen_perez_clear_sky(0.0, 81, {0.0, 2.0});
  EXPECT_GT(sky.ghi_W_m2, 1000.0);
  EXPECT_LT(sky.ghi_W_m2, 1120.0);
  EXPECT_GT(sky.dni_W_m2, 950.0);
  EXPECT_GT(sky.dhi_W_m2, 40.0);
  EXPECT_LT(sky.dhi_W_m2, 130.0);
}

TEST(IneichenPerez, MatchesHandValueFromThePaperEquations) {
  // z = 30 deg, day 172, sea level, TL = 3.
  //   I0 = 1367 (1.000110 + 0.034221 cos G + 0.001280 sin G + 0.000719 cos 2G + 0.000077 sin 2G),
  //   G = 2 pi 171/365                                   -> I0 = 1322.494 W/m2
  //   AM = 1/(cos 30 + 0.50572 (66.07995)^-1.6364)       -> 1.154 ... (Kasten & Young)
  //   fh1 = fh2 = 1, cg1 = 0.868, cg2 = 0.0387
  //   GHI = 0.868 I0 cos 30 exp(-0.0387 AM (1 + 2))      -> 869.477 W/m2
  //   DNI = 0.827 I0 exp(-0.09 AM 2)                     -> 888.563 W/m2
  //   bound = GHI (1 - (0.1 - 0.2 e^-3)/(0.1 + 0.882)) / cos 30 = 911.93 > DNI: not active
  //   DHI = GHI - DNI cos 30                             -> 99.959 W/m2
  const ClearSkyIrradiance sky = ineichen_perez_clear_sky(30.0, 172, {0.0, 3.0});
  EXPECT_NEAR(sky.ghi_W_m2, 869.477, 0.01);
  EXPECT_NEAR(sky.dni_W_m2, 888.563, 0.01);
  EXPECT_NEAR(sky.dhi_W_m2, 99.959, 0.01);
}

TEST(IneichenPerez, BeamBoundIsActiveForAVeryClearSky) {
  // z = 0, day 81, TL = 2: the model DNI (0.827 I0 e^-0.09 AM = 1040.79) exceeds the bound
  // GHI (1 - (0.1 - 0.2 e^-2)/0.982) = 1024.08, which then applies.
  const ClearSkyIrradiance sky = ineichen_perez_clear_sky(0.0, 81, {0.0, 2.0});
  EXPECT_NEAR(sky.ghi_W_m2, 1106.239, 0.01);
  EXPECT_NEAR(sky.dni_W_m2, 1024.079, 0.01);
}

TEST(IneichenPerez, ClosesGlobalEqualsBeamPlusDiffuse) {
  for (double zenith = 0.0; zenith < 90.0; zenith += 2.5) {
    for (double tl : {1.5, 2.0, 3.0, 5.0, 7.0}) {
      for (double h : {0.0, 500.0, 2500.0}) {
        const ClearSkyIrradiance s = ineichen_perez_clear_sky(zenith, 200, {h, tl});
        const double cos_z = std::cos(zenith * std::numbers::pi / 180.0);
        EXPECT_NEAR(s.ghi_W_m2, s.dni_W_m2 * cos_z + s.dhi_W_m2, 1e-9)
            << "zenith " << zenith << " TL " << tl << " h " << h;
        EXPECT_GE(s.dni_W_m2, 0.0);
        EXPECT_GE(s.dhi_W_m2, 0.0);
        EXPECT_LE(s.dni_W_m2, extraterrestrial_normal_irradiance_W_m2(200));
      }
    }
  }
}

TEST(IneichenPerez, DecreasesWithTurbidity) {
  for (double zenith : {0.0, 30.0, 60.0, 80.0}) {
    double previous_ghi = std::numeric_limits<double>::infinity();
    double previous_dni = std::numeric_limits<double>::infinity();
    for (double tl = 1.0; tl <= 8.0; tl += 0.5) {
      const ClearSkyIrradiance s = ineichen_perez_clear_sky(zenith, 100, {0.0, tl});
      EXPECT_LT(s.ghi_W_m2, previous_ghi) << "zenith " << zenith << " TL " << tl;
      EXPECT_LT(s.dni_W_m2, previous_dni) << "zenith " << zenith << " TL " << tl;
      previous_ghi = s.ghi_W_m2;
      previous_dni = s.dni_W_m2;
    }
  }
}

TEST(IneichenPerez, DecreasesTowardTheHorizon) {
  double previous = std::numeric_limits<double>::infinity();
  for (double zenith = 0.0; zenith < 90.0; zenith += 1.0) {
    const double ghi = ineichen_perez_clear_sky(zenith, 100).ghi_W_m2;
    EXPECT_LT(ghi, previous) << zenith;
    previous = ghi;
  }
  // Without the high-air-mass factor, GHI at 1 deg elevation is of order 1 W/m2, not tens.
  EXPECT_LT(ineichen_perez_clear_sky(89.0, 100).ghi_W_m2, 5.0);
}

TEST(IneichenPerez, HigherSiteGetsMoreBeam) {
  const ClearSkyIrradiance sea = ineichen_perez_clear_sky(30.0, 172, {0.0, 3.0});
  const ClearSkyIrradiance high = ineichen_perez_clear_sky(30.0, 172, {1500.0, 3.0});
  EXPECT_GT(high.dni_W_m2, sea.dni_W_m2);
  EXPECT_GT(high.ghi_W_m2, sea.ghi_W_m2);
  // Hand values at h = 1500 m: fh1 = e^-0.1875, fh2 = e^-1.2, cg1 = 0.94435, cg2 = 0.0975.
  EXPECT_NEAR(high.ghi_W_m2, 920.687, 0.01);
  EXPECT_NEAR(high.dni_W_m2, 924.681, 0.01);
}

TEST(IneichenPerez, ZeroBelowTheHorizon) {
  for (double zenith : {90.0, 91.0, 120.0, 180.0}) {
    const ClearSkyIrradiance s = ineichen_perez_clear_sky(zenith, 100);
    EXPECT_EQ(s.ghi_W_m2, 0.0);
    EXPECT_EQ(s.dni_W_m2, 0.0);
    EXPECT_EQ(s.dhi_W_m2, 0.0);
  }
}

TEST(IneichenPerez, HighAirMassFactorIsThePaperCorrigendum) {
  ClearSkyParameters with_factor{0.0, 3.0, true};
  const double am = relative_air_mass(60.0);
  EXPECT_NEAR(ineichen_perez_clear_sky(60.0, 100, with_factor).ghi_W_m2,
              ineichen_perez_clear_sky(60.0, 100).ghi_W_m2 * std::exp(0.01 * std::pow(am, 1.8)),
              1e-9);
}

TEST(ClearSkyParameters, RejectsOutOfRangeValues) {
  EXPECT_NO_THROW(validate(ClearSkyParameters{}));
  EXPECT_THROW(validate(ClearSkyParameters{0.0, 0.5}), InputError);
  EXPECT_THROW(validate(ClearSkyParameters{0.0, 12.0}), InputError);
  EXPECT_THROW(validate(ClearSkyParameters{-1000.0, 3.0}), InputError);
  try {
    validate(ClearSkyParameters{0.0, 0.5});
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("linke_turbidity=\"0.5\""), std::string::npos)
        << error.what();
  }
  EXPECT_EQ(kDefaultLinkeTurbidity, 3.0);
}

}  // namespace
}  // namespace urbanray::sky
