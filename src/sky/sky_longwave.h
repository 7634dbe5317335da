// Downwelling longwave radiation from the sky, for weather records that do not give it:
// the EnergyPlus (Walton / Clark & Allen) model and Brutsaert's clear-sky emissivity with
// the Crawford & Duchon cloud correction; plus the humidity helpers they need.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/physical_constants.h"

namespace urbanray::sky {

// Sky emissivity of the EnergyPlus Engineering Reference ("Sky Radiation Modeling"), the
// Clark & Allen (1978) clear-sky emissivity with Walton's (1983) cloud factor:
//   eps = (0.787 + 0.764 ln(Tdp / 273)) (1 + 0.0224 N - 0.0035 N^2 + 0.00028 N^3),
// Tdp the dew point in K, N the opaque sky cover in tenths (0 clear .. 10 overcast).
double energyplus_sky_emissivity(double dew_point_K, double opaque_sky_cover_tenths);

// L = eps sigma T^4 with T the dry-bulb air temperature in K.
double energyplus_sky_longwave_W_m2(double air_temperature_K, double dew_point_K,
                                    double opaque_sky_cover_tenths);

// Saturation vapour pressure over water, hPa, from the Magnus form of Alduchov, O. A. &
// Eskridge, R. E. (1996), "Improved Magnus form approximation of saturation vapor pressure",
// J. Appl. Meteor. 35, 601-609, the AERK coefficients: e_s = 6.1094 exp(17.625 T / (T + 243.04)),
// T in C; within 0.4% from -40 C to 50 C.
double saturation_vapour_pressure_hPa(double temperature_C);

// Actual vapour pressure e = RH/100 e_s(T), hPa; RH in percent, 0..100.
double vapour_pressure_hPa(double temperature_C, double relative_humidity_pct);

// Dew point in C, the inverse of the same Magnus form: with g = ln(RH/100) + 17.625 T /
// (243.04 + T), Tdp = 243.04 g / (17.625 - g). RH must be > 0.
double dew_point_C(double temperature_C, double relative_humidity_pct);

// Brutsaert, W. (1975), "On a derivable formula for long-wave radiation from clear skies",
// Water Resources Research 11(5), 742-744: eps = 1.24 (e / T)^(1/7), e in hPa, T in K.
double brutsaert_clear_sky_emissivity(double vapour_pressure_hPa, double air_temperature_K);

// Crawford, T. M. & Duchon, C. E. (1999), "An improved parameterization for estimating
// effective atmospheric emissivity for use in calculating daytime downwelling longwave
// radiation", J. Appl. Meteor. 38, 474-480: eps = c + (1 - c) eps_clear, c the cloud
// fraction 0..1 (clouds radiate as black bodies at air temperature).
double cloudy_sky_emissivity(double clear_sky_emissivity, double cloud_fraction);

// Prata, A. J. (1996), "A new long-wave formula for estimating downward clear-sky radiation
// at the surface", Q. J. R. Meteorol. Soc. 122, 1127-1151: eps = 1 - (1 + w) exp(-(1.2 +
// 3 w)^(1/2)), w = 46.5 e / T the precipitable water in cm, e in hPa, T in K.
double prata_clear_sky_emissivity(double vapour_pressure_hPa, double air_temperature_K);

// Konzelmann, T., van de Wal, R. S. W., Greuell, W., Bintanja, R., Henneken, E. A. C. &
// Abe-Ouchi, A. (1994), "Parameterization of global and longwave incoming radiation for the
// Greenland Ice Sheet", Global Planet. Change 9, 143-164: eps = 0.23 + 0.484 (e / T)^(1/8),
// e in Pa, T in K.
double konzelmann_clear_sky_emissivity(double vapour_pressure_hPa, double air_temperature_K);

// The clear-sky emissivity a weather source completes its sky longwave with
// (<weather sky_emissivity=...>).
enum class ClearSkyEmissivity : std::uint8_t {
  clark_allen,  // EnergyPlus's (above), with Walton's cloud factor: the default
  brutsaert,
  prata,
  konzelmann,
};
std::string_view to_string(ClearSkyEmissivity model);
std::optional<ClearSkyEmissivity> clear_sky_emissivity_from_string(std::string_view name);
std::vector<std::string> clear_sky_emissivity_names();

// The sky's downwelling longwave, W/m2, for a cloud fraction 0..1: Clark & Allen with
// Walton's factor (N = 10 x the fraction, in tenths), the others with Crawford & Duchon's.
double sky_longwave_W_m2(ClearSkyEmissivity model, double air_temperature_C,
                         double relative_humidity_pct, double dew_point_C, double cloud_fraction);

// L = eps sigma T^4 with Brutsaert's clear-sky emissivity and the Crawford & Duchon cloud
// correction.
double brutsaert_sky_longwave_W_m2(double air_temperature_K, double vapour_pressure_hPa,
                                   double cloud_fraction);

}  // namespace urbanray::sky
