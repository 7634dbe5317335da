#include "sky/sky_longwave.h"

#include <cmath>

#include <gtest/gtest.h>

namespace urbanray::sky {
namespace {

TEST(EnergyPlusSkyLongwave, ReproducesTheManualExample) {
  // EnergyPlus Engineering Reference: 293 K dry bulb, 283 K dew point, clear sky, about
  // 340 W/m2. By hand: eps = 0.787 + 0.764 ln(283/273) = 0.8144850;
  // sigma T^4 = 5.670374419e-8 * 293^4 = 417.9125 W/m2; L = 340.381 W/m2.
  EXPECT_NEAR(energyplus_sky_emissivity(283.0, 0.0), 0.8144850, 1e-6);
  EXPECT_NEAR(energyplus_sky_longwave_W_m2(293.0, 283.0, 0.0), 340.381, 0.5);
  EXPECT_NEAR(energyplus_sky_longwave_W_m2(293.0, 283.0, 0.0), 340.381, 1e-3);
}

TEST(EnergyPlusSkyLongwave, CloudsRaiseIt) {
  // N = 5: factor 1 + 0.112 - 0.0875 + 0.035 = 1.0595 -> 360.634 W/m2.
  EXPECT_NEAR(energyplus_sky_longwave_W_m2(293.0, 283.0, 5.0), 360.634, 1e-3);
  double previous = 0.0;
  for (double n = 0.0; n <= 10.0; n += 1.0) {
    const double l = energyplus_sky_longwave_W_m2(293.0, 283.0, n);
    EXPECT_GT(l, previous) << n;
    previous = l;
  }
  // Overcast: factor 1 + 0.224 - 0.35 + 0.28 = 1.154.
  EXPECT_NEAR(energyplus_sky_emissivity(283.0, 10.0), 0.8144850 * 1.154, 1e-6);
}

TEST(VapourPressure, MatchesPublishedSaturationValues) {
  // Saturation vapour pressure over water (Smithsonian / WMO tables): 6.112 hPa at 0 C,
  // 23.39 hPa at 20 C, 42.46 hPa at 30 C; Alduchov & Eskridge claim 0.4 % over -40..50 C.
  EXPECT_NEAR(saturation_vapour_pressure_hPa(0.0), 6.1094, 1e-12);
  EXPECT_NEAR(saturation_vapour_pressure_hPa(0.0), 6.112, 6.112 * 0.004);
  EXPECT_NEAR(saturation_vapour_pressure_hPa(20.0), 23.39, 23.39 * 0.004);
  EXPECT_NEAR(saturation_vapour_pressure_hPa(30.0), 42.46, 42.46 * 0.004);
  // By hand: 6.1094 exp(17.625 * 20 / 263.04) = 23.3344 hPa; 60 % of it.
  EXPECT_NEAR(saturation_vapour_pressure_hPa(20.0), 23.3344, 1e-4);
  EXPECT_NEAR(vapour_pressure_hPa(20.0, 60.0), 14.00064, 1e-4);
}

TEST(VapourPressure, DewPointInvertsIt) {
  // 20 C at 60 % RH has its dew point at 12.0 C (psychrometric tables).
  EXPECT_NEAR(dew_point_C(20.0, 60.0), 12.0, 0.05);
  EXPECT_NEAR(dew_point_C(20.0, 100.0), 20.0, 1e-9);
  for (double t : {-10.0, 5.0, 25.0, 35.0}) {
    for (double rh : {20.0, 50.0, 90.0}) {
      EXPECT_NEAR(saturation_vapour_pressure_hPa(dew_point_C(t, rh)), vapour_pressure_hPa(t, rh),
                  1e-9 * vapour_pressure_hPa(t, rh) + 1e-12);
    }
  }
}

TEST(BrutsaertSkyLongwave, MatchesHandValues) {
  // e = 14.00064 hPa, T = 293.15 K: eps = 1.24 (14.00064 / 293.15)^(1/7) = 0.803000;
  // sigma T^4 = 418.766 W/m2 -> 336.269 W/m2 clear; half cloud: (0.5 + 0.5 * 0.803) * 418.766 =
  // 377.518 W/m2.
  const double e = 14.000644;
  EXPECT_NEAR(brutsaert_clear_sky_emissivity(e, 293.15), 0.803000, 1e-6);
  EXPECT_NEAR(brutsaert_sky_longwave_W_m2(293.15, e, 0.0), 336.269, 1e-3);
  EXPECT_NEAR(brutsaert_sky_longwave_W_m2(293.15, e, 0.5), 377.518, 1e-3);
  // Overcast: a black body at air temperature.
  EXPECT_NEAR(brutsaert_sky_longwave_W_m2(293.15, e, 1.0),
              kStefanBoltzmann_W_m2_K4 * std::pow(293.15, 4.0), 1e-9);
}

TEST(ClearSkyEmissivity, PrataAndKonzelmannByHand) {
  // e = 14 hPa, T = 293.15 K. Prata (1996): w = 46.5 x 14 / 293.15 = 2.22071 cm,
  // eps = 1 - 3.22071 exp(-sqrt(1.2 + 6.66212)) = 0.804920. Konzelmann et al. (1994):
  // eps = 0.23 + 0.484 (1400 / 293.15)^(1/8) = 0.818471.
  EXPECT_NEAR(prata_clear_sky_emissivity(14.0, 293.15), 0.804920, 1e-6);
  EXPECT_NEAR(konzelmann_clear_sky_emissivity(14.0, 293.15), 0.818471, 1e-6);
  // Cold dry air (5 hPa, 0 C) radiates less: 0.733287 and 0.751995.
  EXPECT_NEAR(prata_clear_sky_emissivity(5.0, 273.15), 0.733287, 1e-6);
  EXPECT_NEAR(konzelmann_clear_sky_emissivity(5.0, 273.15), 0.751995, 1e-6);
}

TEST(ClearSkyEmissivity, EveryModelByNameGivesTheSkyItsLongwave) {
  // 20 C, 60 % (e = 14.02 hPa, dew point 12.0 C): the four clear skies within 0.02 of each
  // other in emissivity (the spread of published comparisons at mid-latitude summer air),
  // an overcast sky a black body at air temperature whichever the model.
  const double dew_C = dew_point_C(20.0, 60.0);
  const double black = black_body_exitance_W_m2(293.15);
  for (const std::string& name : clear_sky_emissivity_names()) {
    const ClearSkyEmissivity model = *clear_sky_emissivity_from_string(name);
    EXPECT_EQ(to_string(model), name);
    const double clear = sky_longwave_W_m2(model, 20.0, 60.0, dew_C, 0.0) / black;
    EXPECT_GT(clear, 0.79) << name;
    EXPECT_LT(clear, 0.83) << name;
    if (model != ClearSkyEmissivity::clark_allen) {
      EXPECT_NEAR(sky_longwave_W_m2(model, 20.0, 60.0, dew_C, 1.0), black, 1e-9) << name;
    }
  }
  EXPECT_FALSE(clear_sky_emissivity_from_string("idso").has_value());
  // Clark & Allen with Walton's factor is the EnergyPlus model, cover in tenths.
  EXPECT_DOUBLE_EQ(sky_longwave_W_m2(ClearSkyEmissivity::clark_allen, 20.0, 60.0, dew_C, 0.4),
                   energyplus_sky_longwave_W_m2(293.15, dew_C + 273.15, 4.0));
}

TEST(CloudySkyEmissivity, IsCrawfordDuchon) {
  EXPECT_NEAR(cloudy_sky_emissivity(0.7, 0.0), 0.7, 1e-15);
  EXPECT_NEAR(cloudy_sky_emissivity(0.7, 1.0), 1.0, 1e-15);
  EXPECT_NEAR(cloudy_sky_emissivity(0.7, 0.25), 0.25 + 0.75 * 0.7, 1e-15);
}

TEST(SkyLongwave, ModelsAgreeOnTheManualCase) {
  // The two clear-sky models on the same air (293 K, dew point 283 K) differ by a few percent,
  // as published comparisons of clear-sky emissivity formulas report.
  const double e = saturation_vapour_pressure_hPa(283.0 - 273.15);
  const double brutsaert = brutsaert_sky_longwave_W_m2(293.0, e, 0.0);
  const double energyplus = energyplus_sky_longwave_W_m2(293.0, 283.0, 0.0);
  EXPECT_NEAR(brutsaert / energyplus, 1.0, 0.05);
  EXPECT_DOUBLE_EQ(kStefanBoltzmann_W_m2_K4, 5.670374419e-8);
}

}  // namespace
}  // namespace urbanray::sky
