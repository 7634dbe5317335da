// Sky radiance for diffuse light: the Perez, Seals & Michalsky (1993) all-weather model and
// the isotropic sky, normalised to a given diffuse horizontal irradiance, and the 145
// Tregenza sky patches, so that the view-factor work can weight sky rays by direction.
//
// Directions are unit vectors in the world frame (x east, y north, z up); azimuth is in
// degrees clockwise from north.
#pragma once

#include <vector>

#include "core/vec.h"

namespace urbanray::sky {

// Perez et al. (1990), "Modeling daylight availability and irradiance components from direct
// and global irradiance", Solar Energy 44(5), 271-289: sky clearness
//   eps = ((DHI + DNI) / DHI + k Z^3) / (1 + k Z^3),  k = 1.041, Z the solar zenith in radians.
// Requires DHI > 0.
double perez_sky_clearness(double dhi_W_m2, double dni_W_m2, double sun_zenith_deg);

// Perez et al. (1990): sky brightness Delta = DHI m / E0, with m the relative air mass
// (Kasten & Young 1989, clear_sky.h) and E0 the extraterrestrial normal irradiance.
double perez_sky_brightness(double dhi_W_m2, double relative_air_mass,
                            double extraterrestrial_normal_W_m2);

// The 8 clearness bins of Perez et al. (1990) Table 1 / Perez et al. (1993) Table 1, 1..8:
// lower bounds 1, 1.065, 1.23, 1.5, 1.95, 2.8, 4.5, 6.2 (a bin includes its lower bound).
int perez_clearness_bin(double sky_clearness);

// The five parameters of the relative radiance function.
struct PerezCoefficients {
  double a = 0.0, b = 0.0, c = 0.0, d = 0.0, e = 0.0;
};

// Perez, R., Seals, R. & Michalsky, J. (1993), "All-weather model for sky luminance
// distribution - preliminary configuration and validation", Solar Energy 50(3), 235-245
// (Table 1, with the erratum in Solar Energy 51(5), 423): for each parameter x of a..e,
//   x = x1 + x2 Z + Delta (x3 + x4 Z),
// except in bin 1, where c = exp((Delta (c1 + c2 Z))^c3) - c4 and
// d = -exp(Delta (d1 + d2 Z)) + d3 + Delta d4. Z is the solar zenith in radians. Delta is
// floored at 0.01, the bottom of the model's fitted range.
PerezCoefficients perez_all_weather_coefficients(double sky_clearness, double sky_brightness,
                                                 double sun_zenith_deg);

// Relative radiance of a sky element (Perez et al. 1993, the model's defining equation):
//   l(zeta, gamma) = (1 + a exp(b / cos zeta)) (1 + c exp(d gamma) + e cos^2 gamma),
// zeta the element's zenith, gamma its angle from the sun, both in radians. cos zeta is
// floored at 0.01 so that the horizon band stays finite, and negative values (which the
// fitted coefficients can give far from the sun in rare states) are clamped to 0.
double perez_relative_radiance(const PerezCoefficients& coefficients, double zeta_rad,
                               double gamma_rad);

// The sky state Perez needs.
struct PerezSkyInput {
  double dhi_W_m2 = 0.0;         // diffuse horizontal irradiance
  double dni_W_m2 = 0.0;         // direct normal irradiance
  double sun_zenith_deg = 0.0;   // true (or apparent) solar zenith
  double sun_azimuth_deg = 0.0;  // clockwise from north
  int day_of_year = 1;           // for the extraterrestrial irradiance in Delta
};

// Unit vector toward (zenith, azimuth) in the world frame.
Vec3 direction_from_angles(double zenith_deg, double azimuth_deg);

// A sky patch: its centre direction, bounds and solid angle.
struct SkyPatch {
  Vec3 direction;                 // centre, unit vector
  double altitude_min_deg = 0.0;  // bounds of the patch (altitude = 90 - zenith)
  double altitude_max_deg = 0.0;
  double azimuth_min_deg = 0.0;  // may be negative (the first patch straddles north)
  double azimuth_max_deg = 0.0;
  double solid_angle_sr = 0.0;
};

// The 145 Tregenza patches (Tregenza, P. R. (1987), "Subdivision of the sky hemisphere for
// luminance measurements", Lighting Research and Technology 19(1), 13-14): seven 12-degree
// altitude bands from the horizon with 30, 30, 24, 24, 18, 12, 6 patches and a polar cap of
// 1 from 84 to 90 degrees. In each band patch 0 is centred on north and the count runs
// clockwise (north, east, ...); bands run from the horizon up. The solid angle of a patch in
// a band is 2 pi (sin alt_max - sin alt_min) / n, so all sum to 2 pi.
std::vector<SkyPatch> tregenza_patches();

// Absolute sky radiance over the upper hemisphere, normalised so that the integral of
// L cos(zeta) over the hemisphere is the diffuse horizontal irradiance.
class SkyRadiance {
 public:
  // L = DHI / pi in every direction.
  static SkyRadiance isotropic(double dhi_W_m2);
  // The Perez all-weather distribution. The normalisation is done once here by quadrature on
  // a 0.5 x 1 degree (zenith x azimuth) grid with exact projected-solid-angle cell weights.
  // With DHI <= 0 the sky is dark; with the sun at or below the horizon (zenith >= 90) the
  // model has no meaning and the sky falls back to isotropic.
  static SkyRadiance perez(const PerezSkyInput& input);

  // Radiance in W m-2 sr-1 toward a unit direction (0 below the horizon, z <= 0).
  double radiance_W_m2_sr(const Vec3& direction) const;
  double radiance_W_m2_sr(double zenith_deg, double azimuth_deg) const;

  // Each patch's share of DHI: the integral of L cos zeta over the patch (a 16 x 16 sub-grid
  // quadrature with exact cell weights) divided by DHI. Sums to 1 up to quadrature error; all
  // zero for a dark sky. Exact for the isotropic sky.
  std::vector<double> patch_shares(const std::vector<SkyPatch>& patches) const;

  double diffuse_horizontal_W_m2() const { return dhi_W_m2_; }
  bool is_isotropic() const { return isotropic_; }
  // For the Perez sky: its clearness, brightness, bin and coefficients (zero when isotropic).
  double sky_clearness() const { return clearness_; }
  double sky_brightness() const { return brightness_; }
  int clearness_bin() const { return bin_; }
  const PerezCoefficients& coefficients() const { return coefficients_; }
  // Radiance per unit relative radiance: L = scale * l.
  double scale_W_m2_sr() const { return scale_W_m2_sr_; }

 private:
  SkyRadiance() = default;

  double dhi_W_m2_ = 0.0;
  bool isotropic_ = true;
  double clearness_ = 0.0;
  double brightness_ = 0.0;
  int bin_ = 0;
  PerezCoefficients coefficients_;
  Vec3 sun_direction_{0.0, 0.0, 1.0};
  double scale_W_m2_sr_ = 0.0;
};

}  // namespace urbanray::sky
