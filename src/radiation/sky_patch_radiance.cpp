#include "radiation/sky_patch_radiance.h"

#include <cmath>
#include <numbers>

namespace urbanray::radiation {

double projected_solid_angle_sr(const sky::SkyPatch& patch) {
  const double degree = std::numbers::pi / 180.0;
  const double sin_max = std::sin(patch.altitude_max_deg * degree);
  const double sin_min = std::sin(patch.altitude_min_deg * degree);
  return std::numbers::pi * (sin_max * sin_max - sin_min * sin_min) *
         (patch.azimuth_max_deg - patch.azimuth_min_deg) / 360.0;
}

std::vector<double> patch_mean_radiance_W_m2_sr(const sky::SkyRadiance& sky,
                                                const std::vector<sky::SkyPatch>& patches) {
  std::vector<double> radiance(patches.size(), 0.0);
  const double dhi_W_m2 = sky.diffuse_horizontal_W_m2();
  if (dhi_W_m2 <= 0.0) return radiance;
  if (sky.is_isotropic()) {
    radiance.assign(patches.size(), dhi_W_m2 / std::numbers::pi);
    return radiance;
  }
  const std::vector<double> shares = sky.patch_shares(patches);
  for (std::size_t k = 0; k < patches.size(); ++k) {
    radiance[k] = shares[k] * dhi_W_m2 / projected_solid_angle_sr(patches[k]);
  }
  return radiance;
}

}  // namespace urbanray::radiation
