#include "sky/perez_sky.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "core/angles.h"
#include "core/check.h"
#include "sky/clear_sky.h"

namespace urbanray::sky {
namespace {

constexpr double kPi = std::numbers::pi;

// Perez, Seals & Michalsky (1993), Table 1 (with the 1993 erratum): per clearness bin,
// a1 a2 a3 a4, b1..b4, c1..c4, d1..d4, e1..e4.
constexpr std::array<std::array<double, 20>, 8> kCoefficientTable = {{
    {1.3525, -0.2576, -0.2690, -1.4366, -0.7670, 0.0007, 1.2734, -0.1233, 2.8000,  0.6004,
     1.2375, 1.0000,  1.8734,  0.6297,  0.9738,  0.2809, 0.0356, -0.1246, -0.5718, 0.9938},
    {-1.2219, -0.7730, 1.4148,  1.1016,  -0.2054, 0.0367, -3.9128, 0.9156, 6.9750,  0.1774,
     6.4477,  -0.1239, -1.5798, -0.5081, -1.7812, 0.1080, 0.2624,  0.0672, -0.2190, -0.4285},
    {-1.1000,  -0.2515, 0.8952,  0.0156, 0.2782, -0.1812, -4.5000, 1.1766, 24.7219, -13.0812,
     -37.7000, 34.8438, -5.0000, 1.5218, 3.9229, -2.6204, -0.0156, 0.1597, 0.4199,  -0.5562},
    {-0.5484,  -0.6654, -0.2672, 0.7117, 0.7234, -0.6219, -5.6812, 2.6297,  33.3389, -18.3000,
     -62.2500, 52.0781, -3.5000, 0.0016, 1.1477, 0.1062,  0.4659,  -0.3296, -0.0876, -0.0329},
    {-0.6000,  -0.3566, -2.5000, 2.3250,  0.2937, 0.0496, -5.6812, 1.8415, 21.0000, -4.7656,
     -21.5906, 7.2492,  -3.5000, -0.1554, 1.4062, 0.3988, 0.0032,  0.0766, -0.0656, -0.1294},
    {-1.0156, -0.3670, 1.0078,  1.4051,  0.2875,  -0.5328, -3.8500, 3.3750, 14.0000, -0.9999,
     -7.1406, 7.5469,  -3.4000, -0.1078, -1.0750, 1.5702,  -0.0672, 0.4016, 0.3017,  -0.4844},
    {-1.0000, 0.0211,  0.5025,  -0.5119, -0.3000, 0.1922, 0.7023, -1.6317, 19.0000, -5.0000,
     1.2438,  -1.9094, -4.0000, 0.0250,  0.3844,  0.2656, 1.0468, -0.3788, -2.4517, 1.4656},
    {-1.0500,  0.0289,  0.4260,  0.3590, -0.3250, 0.1156, 0.7781, 0.0025,  31.0625, -14.5000,
     -46.1148, 55.3750, -7.2312, 0.4050, 13.3500, 0.6234, 1.5000, -0.6426, 1.8564,  0.5636},
}};

// Lower bounds of clearness bins 2..8 (Perez et al. 1990, Table 1).
constexpr std::array<double, 7> kBinLowerBounds = {1.065, 1.230, 1.500, 1.950, 2.800, 4.500, 6.200};

constexpr double kMinimumBrightness = 0.01;
constexpr double kMinimumCosZeta = 0.01;

double dot(const Vec3& p, const Vec3& q) { return p.x * q.x + p.y * q.y + p.z * q.z; }

// Integral of cos(zeta) sin(zeta) d zeta between two zeniths (radians): the projected solid
// angle of a ring per radian of azimuth.
double projected_ring_weight(double zeta0_rad, double zeta1_rad) {
  const double s0 = std::sin(zeta0_rad);
  const double s1 = std::sin(zeta1_rad);
  return 0.5 * (s1 * s1 - s0 * s0);
}

}  // namespace

double perez_sky_clearness(double dhi_W_m2, double dni_W_m2, double sun_zenith_deg) {
  UR_CHECK_GT(dhi_W_m2, 0.0, "sky clearness needs a positive diffuse irradiance");
  const double z = sun_zenith_deg * kRadiansPerDegree;
  const double kz3 = 1.041 * z * z * z;
  return ((dhi_W_m2 + std::max(dni_W_m2, 0.0)) / dhi_W_m2 + kz3) / (1.0 + kz3);
}

double perez_sky_brightness(double dhi_W_m2, double relative_air_mass,
                            double extraterrestrial_normal_W_m2) {
  UR_CHECK_GT(extraterrestrial_normal_W_m2, 0.0, "positive extraterrestrial irradiance");
  return dhi_W_m2 * relative_air_mass / extraterrestrial_normal_W_m2;
}

int perez_clearness_bin(double sky_clearness) {
  int bin = 1;
  for (const double bound : kBinLowerBounds) {
    if (sky_clearness >= bound) ++bin;
  }
  return bin;
}

PerezCoefficients perez_all_weather_coefficients(double sky_clearness, double sky_brightness,
                                                 double sun_zenith_deg) {
  const int bin = perez_clearness_bin(sky_clearness);
  const auto& k = kCoefficientTable[static_cast<std::size_t>(bin - 1)];
  const double z = sun_zenith_deg * kRadiansPerDegree;
  const double delta = std::max(sky_brightness, kMinimumBrightness);
  // x = x1 + x2 Z + Delta (x3 + x4 Z), Perez et al. (1993).
  const auto linear = [&](std::size_t first) {
    return k[first] + k[first + 1] * z + delta * (k[first + 2] + k[first + 3] * z);
  };
  PerezCoefficients p;
  p.a = linear(0);
  p.b = linear(4);
  p.e = linear(16);
  if (bin == 1) {
    // The overcast bin's own forms for c and d (Perez et al. 1993, Table 1 note).
    p.c = std::exp(std::pow(delta * (k[8] + k[9] * z), k[10])) - k[11];
    p.d = -std::exp(delta * (k[12] + k[13] * z)) + k[14] + delta * k[15];
  } else {
    p.c = linear(8);
    p.d = linear(12);
  }
  return p;
}

double perez_relative_radiance(const PerezCoefficients& p, double zeta_rad, double gamma_rad) {
  const double cos_zeta = std::max(std::cos(zeta_rad), kMinimumCosZeta);
  const double cos_gamma = std::cos(gamma_rad);
  const double gradation = 1.0 + p.a * std::exp(p.b / cos_zeta);
  const double indicatrix = 1.0 + p.c * std::exp(p.d * gamma_rad) + p.e * cos_gamma * cos_gamma;
  return std::max(gradation * indicatrix, 0.0);
}

Vec3 direction_from_angles(double zenith_deg, double azimuth_deg) {
  const double zenith = zenith_deg * kRadiansPerDegree;
  const double azimuth = azimuth_deg * kRadiansPerDegree;
  return {std::sin(zenith) * std::sin(azimuth), std::sin(zenith) * std::cos(azimuth),
          std::cos(zenith)};
}

std::vector<SkyPatch> tregenza_patches() {
  constexpr std::array<int, 8> kPatchesPerBand = {30, 30, 24, 24, 18, 12, 6, 1};
  std::vector<SkyPatch> patches;
  patches.reserve(145);
  for (std::size_t band = 0; band < kPatchesPerBand.size(); ++band) {
    const int n = kPatchesPerBand[band];
    const double alt0 = 12.0 * static_cast<double>(band);
    const double alt1 = band + 1 == kPatchesPerBand.size() ? 90.0 : alt0 + 12.0;
    const double width_deg = 360.0 / n;
    const double band_solid_angle =
        2.0 * kPi * (std::sin(alt1 * kRadiansPerDegree) - std::sin(alt0 * kRadiansPerDegree));
    for (int j = 0; j < n; ++j) {
      SkyPatch patch;
      patch.altitude_min_deg = alt0;
      patch.altitude_max_deg = alt1;
      patch.azimuth_min_deg = (j - 0.5) * width_deg;
      patch.azimuth_max_deg = (j + 0.5) * width_deg;
      patch.solid_angle_sr = band_solid_angle / n;
      // The cap's centre is the zenith; a band patch's is its mid altitude and azimuth.
      const double centre_altitude = n == 1 ? 90.0 : 0.5 * (alt0 + alt1);
      patch.direction = direction_from_angles(90.0 - centre_altitude, j * width_deg);
      patches.push_back(patch);
    }
  }
  UR_CHECK_EQ(patches.size(), 145, "Tregenza has 145 patches");
  return patches;
}

SkyRadiance SkyRadiance::isotropic(double dhi_W_m2) {
  UR_CHECK(std::isfinite(dhi_W_m2), "finite diffuse irradiance");
  SkyRadiance sky;
  sky.dhi_W_m2_ = std::max(dhi_W_m2, 0.0);
  sky.isotropic_ = true;
  sky.scale_W_m2_sr_ = sky.dhi_W_m2_ / kPi;
  return sky;
}

SkyRadiance SkyRadiance::perez(const PerezSkyInput& input) {
  UR_CHECK(std::isfinite(input.dhi_W_m2) && std::isfinite(input.dni_W_m2) &&
               std::isfinite(input.sun_zenith_deg) && std::isfinite(input.sun_azimuth_deg),
           "finite sky state");
  if (input.dhi_W_m2 <= 0.0 || input.sun_zenith_deg >= 90.0) {
    return isotropic(input.dhi_W_m2);
  }
  SkyRadiance sky;
  sky.dhi_W_m2_ = input.dhi_W_m2;
  sky.isotropic_ = false;
  const double zenith_deg = std::max(input.sun_zenith_deg, 0.0);
  sky.sun_direction_ = direction_from_angles(zenith_deg, input.sun_azimuth_deg);
  sky.clearness_ = perez_sky_clearness(input.dhi_W_m2, input.dni_W_m2, zenith_deg);
  sky.brightness_ =
      perez_sky_brightness(input.dhi_W_m2, relative_air_mass(zenith_deg),
                           extraterrestrial_normal_irradiance_W_m2(input.day_of_year));
  sky.bin_ = perez_clearness_bin(sky.clearness_);
  sky.coefficients_ = perez_all_weather_coefficients(sky.clearness_, sky.brightness_, zenith_deg);

  // Normalise: integral of l cos(zeta) d omega on a fine zenith x azimuth grid, cell
  // centres, exact projected-solid-angle weights per cell.
  constexpr int kZenithCells = 180;
  constexpr int kAzimuthCells = 360;
  const double d_zeta = 0.5 * kPi / kZenithCells;
  const double d_phi = 2.0 * kPi / kAzimuthCells;
  double integral = 0.0;
  sky.scale_W_m2_sr_ = 1.0;
  for (int i = 0; i < kZenithCells; ++i) {
    const double zeta0 = i * d_zeta;
    const double weight = projected_ring_weight(zeta0, zeta0 + d_zeta) * d_phi;
    const double zeta_deg = (zeta0 + 0.5 * d_zeta) / kRadiansPerDegree;
    double ring = 0.0;
    for (int j = 0; j < kAzimuthCells; ++j) {
      ring += sky.radiance_W_m2_sr(zeta_deg, (j + 0.5) * d_phi / kRadiansPerDegree);
    }
    integral += ring * weight;
  }
  UR_CHECK_GT(integral, 0.0, "the Perez sky has positive radiance somewhere");
  sky.scale_W_m2_sr_ = input.dhi_W_m2 / integral;
  return sky;
}

double SkyRadiance::radiance_W_m2_sr(const Vec3& direction) const {
  if (direction.z <= 0.0) return 0.0;
  if (isotropic_) return scale_W_m2_sr_;
  const double zeta = std::acos(std::min(direction.z, 1.0));
  const double gamma = std::acos(std::clamp(dot(direction, sun_direction_), -1.0, 1.0));
  return scale_W_m2_sr_ * perez_relative_radiance(coefficients_, zeta, gamma);
}

double SkyRadiance::radiance_W_m2_sr(double zenith_deg, double azimuth_deg) const {
  if (zenith_deg >= 90.0) return 0.0;
  return radiance_W_m2_sr(direction_from_angles(zenith_deg, azimuth_deg));
}

std::vector<double> SkyRadiance::patch_shares(const std::vector<SkyPatch>& patches) const {
  std::vector<double> shares(patches.size(), 0.0);
  if (dhi_W_m2_ <= 0.0) return shares;
  constexpr int kSub = 16;
  for (std::size_t p = 0; p < patches.size(); ++p) {
    const SkyPatch& patch = patches[p];
    // In zenith terms: zeta from 90 - alt_max to 90 - alt_min.
    const double zeta_top = (90.0 - patch.altitude_max_deg) * kRadiansPerDegree;
    const double zeta_bottom = (90.0 - patch.altitude_min_deg) * kRadiansPerDegree;
    const double phi0 = patch.azimuth_min_deg * kRadiansPerDegree;
    const double d_phi = (patch.azimuth_max_deg - patch.azimuth_min_deg) * kRadiansPerDegree / kSub;
    const double d_zeta = (zeta_bottom - zeta_top) / kSub;
    double sum = 0.0;
    for (int i = 0; i < kSub; ++i) {
      const double zeta0 = zeta_top + i * d_zeta;
      const double weight = projected_ring_weight(zeta0, zeta0 + d_zeta) * d_phi;
      if (isotropic_) {
        sum += scale_W_m2_sr_ * weight * kSub;
        continue;
      }
      const double zeta_deg = (zeta0 + 0.5 * d_zeta) / kRadiansPerDegree;
      for (int j = 0; j < kSub; ++j) {
        const double phi_deg = (phi0 + (j + 0.5) * d_phi) / kRadiansPerDegree;
        sum += radiance_W_m2_sr(zeta_deg, phi_deg) * weight;
      }
    }
    shares[p] = sum / dhi_W_m2_;
  }
  return shares;
}

}  // namespace urbanray::sky
