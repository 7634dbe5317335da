#include "radiation/sky_patch_radiance.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/angles.h"
#include "core/check.h"
#include "sky/clear_sky.h"

namespace urbanray::radiation {
namespace {}  // namespace

double projected_solid_angle_sr(const sky::SkyPatch& patch) {
  const double sin_max = std::sin(patch.altitude_max_deg * kRadiansPerDegree);
  const double sin_min = std::sin(patch.altitude_min_deg * kRadiansPerDegree);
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

TregenzaSkyQuadrature::TregenzaSkyQuadrature(const std::vector<sky::SkyPatch>& patches) {
  constexpr int n = kCellsPerSide;
  for (const sky::SkyPatch& patch : patches) {
    projected_sr_.push_back(projected_solid_angle_sr(patch));
    const double zeta_top = (90.0 - patch.altitude_max_deg) * kRadiansPerDegree;
    const double zeta_bottom = (90.0 - patch.altitude_min_deg) * kRadiansPerDegree;
    const double d_zeta = (zeta_bottom - zeta_top) / n;
    const double d_phi = (patch.azimuth_max_deg - patch.azimuth_min_deg) * kRadiansPerDegree / n;
    for (int i = 0; i < n; ++i) {
      const double zeta0 = zeta_top + i * d_zeta;
      const double s0 = std::sin(zeta0), s1 = std::sin(zeta0 + d_zeta);
      // integral of cos(zeta) sin(zeta) d zeta d phi over the cell.
      const double weight_sr = 0.5 * (s1 * s1 - s0 * s0) * d_phi;
      const double zeta = zeta0 + 0.5 * d_zeta;
      for (int j = 0; j < n; ++j) {
        const double phi = patch.azimuth_min_deg * kRadiansPerDegree + (j + 0.5) * d_phi;
        // Azimuth clockwise from north: x east = sin(phi), y north = cos(phi).
        const Vec3 direction{std::sin(zeta) * std::sin(phi), std::sin(zeta) * std::cos(phi),
                             std::cos(zeta)};
        cells_.push_back({direction, zeta, weight_sr});
      }
    }
  }
}

std::vector<double> TregenzaSkyQuadrature::isotropic(double dhi_W_m2) const {
  return std::vector<double>(projected_sr_.size(), std::max(0.0, dhi_W_m2) / std::numbers::pi);
}

std::vector<double> TregenzaSkyQuadrature::perez(const sky::PerezSkyInput& input) const {
  UR_CHECK(std::isfinite(input.dhi_W_m2) && std::isfinite(input.dni_W_m2) &&
               std::isfinite(input.sun_zenith_deg) && std::isfinite(input.sun_azimuth_deg),
           "finite sky state");
  if (input.dhi_W_m2 <= 0.0 || input.sun_zenith_deg >= 90.0) return isotropic(input.dhi_W_m2);
  // The model's parameters, as SkyRadiance::perez computes them.
  const double zenith_deg = std::max(input.sun_zenith_deg, 0.0);
  const Vec3 sun = sky::direction_from_angles(zenith_deg, input.sun_azimuth_deg);
  const double clearness = sky::perez_sky_clearness(input.dhi_W_m2, input.dni_W_m2, zenith_deg);
  const double brightness =
      sky::perez_sky_brightness(input.dhi_W_m2, sky::relative_air_mass(zenith_deg),
                                sky::extraterrestrial_normal_irradiance_W_m2(input.day_of_year));
  const sky::PerezCoefficients coefficients =
      sky::perez_all_weather_coefficients(clearness, brightness, zenith_deg);

  // Step 1: each patch's integral of l cos(zeta) d omega, and their sum.
  const std::size_t cells_per_patch = static_cast<std::size_t>(kCellsPerSide * kCellsPerSide);
  std::vector<double> radiance(projected_sr_.size(), 0.0);
  double total = 0.0;
  for (std::size_t k = 0; k < projected_sr_.size(); ++k) {
    double sum = 0.0;
    for (std::size_t c = k * cells_per_patch; c < (k + 1) * cells_per_patch; ++c) {
      const Cell& cell = cells_[c];
      const double gamma = std::acos(std::clamp(dot(cell.direction, sun), -1.0, 1.0));
      sum += sky::perez_relative_radiance(coefficients, cell.zeta_rad, gamma) * cell.weight_sr;
    }
    radiance[k] = sum;
    total += sum;
  }
  UR_CHECK_GT(total, 0.0, "the Perez sky has positive radiance somewhere");
  // Step 2: normalise to DHI and divide by each patch's projected solid angle.
  for (std::size_t k = 0; k < radiance.size(); ++k) {
    radiance[k] = input.dhi_W_m2 * radiance[k] / total / projected_sr_[k];
  }
  return radiance;
}

}  // namespace urbanray::radiation
