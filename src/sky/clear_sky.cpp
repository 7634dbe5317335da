#include "sky/clear_sky.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "core/angles.h"
#include "core/check.h"
#include "core/input_error.h"
#include "core/number_format.h"

namespace urbanray::sky {
namespace {}  // namespace

double eccentricity_correction(int day_of_year) {
  UR_CHECK(day_of_year >= 1 && day_of_year <= 366, "day of year in 1..366");
  // Spencer (1971): day angle in radians.
  const double gamma = 2.0 * std::numbers::pi * (day_of_year - 1) / 365.0;
  return 1.000110 + 0.034221 * std::cos(gamma) + 0.001280 * std::sin(gamma) +
         0.000719 * std::cos(2.0 * gamma) + 0.000077 * std::sin(2.0 * gamma);
}

double extraterrestrial_normal_irradiance_W_m2(int day_of_year) {
  return kSolarConstant_W_m2 * eccentricity_correction(day_of_year);
}

double relative_air_mass(double zenith_deg) {
  UR_CHECK(std::isfinite(zenith_deg) && zenith_deg >= 0.0, "zenith is a finite angle >= 0");
  if (zenith_deg > 90.0) return std::numeric_limits<double>::infinity();
  // Kasten & Young (1989), their approximation formula.
  return 1.0 / (std::cos(zenith_deg * kRadiansPerDegree) +
                0.50572 * std::pow(96.07995 - zenith_deg, -1.6364));
}

void validate(const ClearSkyParameters& parameters) {
  if (!(parameters.linke_turbidity >= 1.0 && parameters.linke_turbidity <= 10.0)) {
    throw InputError("clear sky linke_turbidity=\"" + format_number(parameters.linke_turbidity) +
                     "\": out of range; expected a Linke turbidity from 1 (clean dry "
                     "atmosphere) to 10 (typical 2 to 7)");
  }
  if (!(parameters.elevation_m >= -500.0 && parameters.elevation_m <= 9000.0)) {
    throw InputError("clear sky elevation_m=\"" + format_number(parameters.elevation_m) +
                     "\": out of range; expected metres above sea level in [-500, 9000]");
  }
}

ClearSkyIrradiance ineichen_perez_clear_sky(double zenith_deg, int day_of_year,
                                            const ClearSkyParameters& parameters) {
  UR_CHECK(std::isfinite(zenith_deg), "zenith is finite");
  ClearSkyIrradiance result;
  if (zenith_deg >= 90.0) return result;  // sun at or below the horizon
  const double zenith = std::max(zenith_deg, 0.0);
  const double cos_z = std::cos(zenith * kRadiansPerDegree);
  const double i0 = extraterrestrial_normal_irradiance_W_m2(day_of_year);
  const double am = relative_air_mass(zenith);
  const double h = parameters.elevation_m;
  const double tl = parameters.linke_turbidity;

  // Altitude corrections, Ineichen & Perez (2002) p. 156.
  const double fh1 = std::exp(-h / 8000.0);
  const double fh2 = std::exp(-h / 1250.0);
  const double cg1 = 5.09e-5 * h + 0.868;
  const double cg2 = 3.92e-5 * h + 0.0387;

  // Global horizontal.
  double ghi = cg1 * i0 * cos_z * std::exp(-cg2 * am * (fh1 + fh2 * (tl - 1.0)));
  if (parameters.high_air_mass_factor) ghi *= std::exp(0.01 * std::pow(am, 1.8));

  // Beam normal, limited by the paper's empirical bound relating beam to global (p. 157) so
  // that the diffuse part never goes negative.
  const double b = 0.664 + 0.163 / fh1;
  const double dni_model = b * i0 * std::exp(-0.09 * am * (tl - 1.0));
  const double beam_fraction = 1.0 - (0.1 - 0.2 * std::exp(-tl)) / (0.1 + 0.882 / fh1);
  const double dni_bound = ghi * std::max(beam_fraction, 0.0) / cos_z;
  const double dni = std::max(std::min(dni_model, dni_bound), 0.0);

  result.ghi_W_m2 = std::max(ghi, 0.0);
  result.dni_W_m2 = dni;
  result.dhi_W_m2 = std::max(result.ghi_W_m2 - dni * cos_z, 0.0);
  return result;
}

}  // namespace urbanray::sky
