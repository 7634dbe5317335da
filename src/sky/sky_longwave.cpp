#include "sky/sky_longwave.h"

#include <cmath>

#include "core/check.h"
#include "core/enum_names.h"

namespace urbanray::sky {

double energyplus_sky_emissivity(double dew_point_K, double opaque_sky_cover_tenths) {
  UR_CHECK(dew_point_K > 0.0 && std::isfinite(dew_point_K), "dew point is a positive kelvin");
  UR_CHECK(opaque_sky_cover_tenths >= 0.0 && opaque_sky_cover_tenths <= 10.0,
           "opaque sky cover in tenths, 0..10");
  const double n = opaque_sky_cover_tenths;
  const double clear = 0.787 + 0.764 * std::log(dew_point_K / 273.0);     // Clark & Allen
  const double cloud = 1.0 + n * (0.0224 + n * (-0.0035 + n * 0.00028));  // Walton
  return clear * cloud;
}

double energyplus_sky_longwave_W_m2(double air_temperature_K, double dew_point_K,
                                    double opaque_sky_cover_tenths) {
  UR_CHECK_GT(air_temperature_K, 0.0, "air temperature is a positive kelvin");
  return energyplus_sky_emissivity(dew_point_K, opaque_sky_cover_tenths) *
         black_body_exitance_W_m2(air_temperature_K);
}

double saturation_vapour_pressure_hPa(double temperature_C) {
  UR_CHECK(std::isfinite(temperature_C) && temperature_C > -243.04, "temperature in C");
  return 6.1094 * std::exp(17.625 * temperature_C / (temperature_C + 243.04));
}

double vapour_pressure_hPa(double temperature_C, double relative_humidity_pct) {
  UR_CHECK(relative_humidity_pct >= 0.0 && relative_humidity_pct <= 100.0, "RH in 0..100 %");
  return relative_humidity_pct / 100.0 * saturation_vapour_pressure_hPa(temperature_C);
}

double dew_point_C(double temperature_C, double relative_humidity_pct) {
  UR_CHECK(relative_humidity_pct > 0.0 && relative_humidity_pct <= 100.0, "RH in (0, 100] %");
  const double g =
      std::log(relative_humidity_pct / 100.0) + 17.625 * temperature_C / (243.04 + temperature_C);
  return 243.04 * g / (17.625 - g);
}

double brutsaert_clear_sky_emissivity(double vapour_pressure_hPa, double air_temperature_K) {
  UR_CHECK(vapour_pressure_hPa >= 0.0 && air_temperature_K > 0.0,
           "vapour pressure >= 0 hPa and a positive kelvin");
  return 1.24 * std::pow(vapour_pressure_hPa / air_temperature_K, 1.0 / 7.0);
}

double prata_clear_sky_emissivity(double vapour_pressure_hPa, double air_temperature_K) {
  UR_CHECK(vapour_pressure_hPa >= 0.0 && air_temperature_K > 0.0,
           "vapour pressure >= 0 hPa and a positive kelvin");
  const double w_cm = 46.5 * vapour_pressure_hPa / air_temperature_K;
  return 1.0 - (1.0 + w_cm) * std::exp(-std::sqrt(1.2 + 3.0 * w_cm));
}

double konzelmann_clear_sky_emissivity(double vapour_pressure_hPa, double air_temperature_K) {
  UR_CHECK(vapour_pressure_hPa >= 0.0 && air_temperature_K > 0.0,
           "vapour pressure >= 0 hPa and a positive kelvin");
  return 0.23 + 0.484 * std::pow(100.0 * vapour_pressure_hPa / air_temperature_K, 1.0 / 8.0);
}

namespace {
constexpr EnumName<ClearSkyEmissivity> kEmissivityNames[] = {
    {ClearSkyEmissivity::clark_allen, "clark_allen"},
    {ClearSkyEmissivity::brutsaert, "brutsaert"},
    {ClearSkyEmissivity::prata, "prata"},
    {ClearSkyEmissivity::konzelmann, "konzelmann"},
};
}  // namespace

std::string_view to_string(ClearSkyEmissivity model) { return name_of(kEmissivityNames, model); }

std::optional<ClearSkyEmissivity> clear_sky_emissivity_from_string(std::string_view name) {
  return value_named(kEmissivityNames, name);
}

std::vector<std::string> clear_sky_emissivity_names() { return names_of(kEmissivityNames); }

double sky_longwave_W_m2(ClearSkyEmissivity model, double air_temperature_C,
                         double relative_humidity_pct, double dew_point_C, double cloud_fraction) {
  UR_CHECK(cloud_fraction >= 0.0 && cloud_fraction <= 1.0, "cloud fraction in 0..1");
  const double t_K = air_temperature_C + kZeroCelsius_K;
  if (model == ClearSkyEmissivity::clark_allen) {
    return energyplus_sky_longwave_W_m2(t_K, dew_point_C + kZeroCelsius_K, 10.0 * cloud_fraction);
  }
  const double e_hPa = vapour_pressure_hPa(air_temperature_C, relative_humidity_pct);
  const double clear =
      model == ClearSkyEmissivity::brutsaert ? brutsaert_clear_sky_emissivity(e_hPa, t_K)
      : model == ClearSkyEmissivity::prata   ? prata_clear_sky_emissivity(e_hPa, t_K)
                                             : konzelmann_clear_sky_emissivity(e_hPa, t_K);
  return cloudy_sky_emissivity(clear, cloud_fraction) * black_body_exitance_W_m2(t_K);
}

double cloudy_sky_emissivity(double clear_sky_emissivity, double cloud_fraction) {
  UR_CHECK(cloud_fraction >= 0.0 && cloud_fraction <= 1.0, "cloud fraction in 0..1");
  return cloud_fraction + (1.0 - cloud_fraction) * clear_sky_emissivity;
}

double brutsaert_sky_longwave_W_m2(double air_temperature_K, double vapour_pressure_hPa,
                                   double cloud_fraction) {
  const double eps = cloudy_sky_emissivity(
      brutsaert_clear_sky_emissivity(vapour_pressure_hPa, air_temperature_K), cloud_fraction);
  return eps * black_body_exitance_W_m2(air_temperature_K);
}

}  // namespace urbanray::sky
