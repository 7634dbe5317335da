// The sky as the view-factor rays see it: one mean radiance per Tregenza patch.
//
// The sky-view accumulator bins each element's escaping cosine-weighted rays by Tregenza
// patch: w_ik = (1/pi) * integral over the visible part of patch k of cos(theta_i) d omega.
// With the patch's radiance taken as its mean L_k, the diffuse sky irradiance on element i is
//   E_i = integral L cos(theta_i) d omega = pi * sum_k w_ik L_k.
// L_k comes from the patch's share of the diffuse horizontal irradiance: share_k DHI =
// integral over patch k of L cos(zeta) d omega = L_k P_k, with P_k = integral over the patch
// of cos(zeta) d omega = pi (sin^2 a_max - sin^2 a_min) * (azimuth width / 360) its projected
// solid angle. The isotropic sky gives L_k = DHI / pi exactly.
#pragma once

#include <algorithm>
#include <numbers>
#include <span>
#include <vector>

#include "core/vec.h"
#include "sky/perez_sky.h"
#include "viewfactor/sky_view.h"

namespace urbanray::radiation {

// Projected solid angle (integral of cos zenith d omega) of a sky patch, sr.
double projected_solid_angle_sr(const sky::SkyPatch& patch);

namespace detail {
// pi sum_k w_k L_patch(k) + max(0, sky_view_factor - sum_k w_k) DHI over k in [0, count), the
// terms in order: the one sum of the dense and the sparse weights below.
template <typename WeightAt, typename PatchAt>
double diffuse_sky_sum_W_m2(std::size_t count, const WeightAt& weight_at, const PatchAt& patch_at,
                            double sky_view_factor, std::span<const double> patch_radiance_W_m2_sr,
                            double dhi_W_m2) {
  double binned = 0.0;
  double weighted_radiance = 0.0;
  for (std::size_t k = 0; k < count; ++k) {
    const double w = weight_at(k);
    binned += w;
    weighted_radiance += w * patch_radiance_W_m2_sr[patch_at(k)];
  }
  return std::numbers::pi * weighted_radiance + std::max(0.0, sky_view_factor - binned) * dhi_W_m2;
}
}  // namespace detail

// The diffuse sky irradiance on a plane whose cosine-weighted rays escaped through the
// Tregenza patches with shares `weights` (w_k): pi sum_k w_k L_k, plus DHI times any share of
// the sky view that was not binned (rays below the horizon counted as sky).
template <typename Weight>
double diffuse_sky_irradiance_W_m2(std::span<const Weight> weights, double sky_view_factor,
                                   std::span<const double> patch_radiance_W_m2_sr,
                                   double dhi_W_m2) {
  return detail::diffuse_sky_sum_W_m2(
      weights.size(), [&](std::size_t k) { return static_cast<double>(weights[k]); },
      [](std::size_t k) { return k; }, sky_view_factor, patch_radiance_W_m2_sr, dhi_W_m2);
}

// The same from the sparse weights of the patches the rays escaped through (SkyPatchWeights:
// patch ids in increasing order): the dense sum without its zero terms (x + 0 = x), so the
// very same number.
inline double diffuse_sky_irradiance_W_m2(const viewfactor::SkyPatchWeights& weights,
                                          double sky_view_factor,
                                          std::span<const double> patch_radiance_W_m2_sr,
                                          double dhi_W_m2) {
  return detail::diffuse_sky_sum_W_m2(
      weights.patch.size(), [&](std::size_t k) { return static_cast<double>(weights.weight[k]); },
      [&](std::size_t k) { return static_cast<std::size_t>(weights.patch[k]); }, sky_view_factor,
      patch_radiance_W_m2_sr, dhi_W_m2);
}

// L_k for every patch, W m-2 sr-1, in the order of `patches`, from a sky radiance
// distribution (SkyRadiance::patch_shares: 16 x 16 cells per patch, normalised on its own
// finer grid). The reference the per-step quadrature below is tested against.
std::vector<double> patch_mean_radiance_W_m2_sr(const sky::SkyRadiance& sky,
                                                const std::vector<sky::SkyPatch>& patches);

// The per-step path: the Perez sky (Perez, Seals & Michalsky 1993, perez_sky.h) integrated
// over each patch on a fixed grid of kCellsPerSide x kCellsPerSide cells (cell centres, exact
// projected-solid-angle weights), set up once. The normalisation is the same quadrature summed
// over all patches, so sum_k L_k P_k = DHI exactly: the sky's light is conserved, and a step
// costs 145 x 64 radiance evaluations instead of SkyRadiance::perez's 64,800 + 37,120.
class TregenzaSkyQuadrature {
 public:
  static constexpr int kCellsPerSide = 8;

  explicit TregenzaSkyQuadrature(const std::vector<sky::SkyPatch>& patches);

  // L_k of the isotropic sky: DHI / pi.
  std::vector<double> isotropic(double dhi_W_m2) const;
  // L_k of the Perez sky. With DHI <= 0 the sky is dark; with the sun at or below the horizon
  // it falls back to isotropic (as SkyRadiance::perez).
  std::vector<double> perez(const sky::PerezSkyInput& input) const;

 private:
  struct Cell {
    Vec3 direction;
    double zeta_rad;
    double weight_sr;  // integral of cos(zeta) d omega over the cell
  };
  std::vector<double> projected_sr_;  // P_k
  std::vector<Cell> cells_;           // kCellsPerSide^2 per patch, patch-major
};

}  // namespace urbanray::radiation
