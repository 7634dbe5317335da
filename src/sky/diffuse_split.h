// Splitting measured global horizontal irradiance into direct normal and diffuse
// horizontal, for weather records that give only the global value.
#pragma once

namespace urbanray::sky {

// Above this solar zenith the clearness index GHI / (E0 cos z) is ill-conditioned (cos z <
// 0.052; pyranometer cosine error and refraction dominate), so all of GHI is taken as diffuse.
inline constexpr double kErbsMaxZenith_deg = 87.0;

// Diffuse fraction DHI / GHI from the clearness index kt, Erbs, D. G., Klein, S. A. & Duffie,
// J. A. (1982), "Estimation of the diffuse radiation fraction for hourly, daily and
// monthly-average global radiation", Solar Energy 28(4), 293-302:
//   kt <= 0.22:        kd = 1 - 0.09 kt
//   0.22 < kt <= 0.80: kd = 0.9511 - 0.1604 kt + 4.388 kt^2 - 16.638 kt^3 + 12.336 kt^4
//   kt > 0.80:         kd = 0.165
// kt < 0 is treated as 0.
double erbs_diffuse_fraction(double clearness_index);

struct IrradianceSplit {
  double dni_W_m2 = 0.0;         // direct normal
  double dhi_W_m2 = 0.0;         // diffuse horizontal
  double clearness_index = 0.0;  // kt = GHI / (E0 cos z), clamped to [0, 1]; 0 when no sun
};

// Splits GHI with Erbs et al. (1982) so that GHI = DNI cos z + DHI exactly:
//   kt = GHI / (E0 cos z), DHI = kd(kt) GHI, DNI = (GHI - DHI) / cos z,
// with E0 the extraterrestrial normal irradiance of the day (clear_sky.h). kt is clamped to
// [0, 1]: above 1 (cloud enhancement, or a timing error) the beam is that of kt = 1 and the
// excess of GHI over E0 cos z is counted as diffuse, so DNI never exceeds E0. With the sun beyond
// kErbsMaxZenith_deg, or GHI <= 0, there is no beam: DHI = max(GHI, 0), DNI = 0.
IrradianceSplit split_global_erbs(double ghi_W_m2, double zenith_deg, int day_of_year);

}  // namespace urbanray::sky
