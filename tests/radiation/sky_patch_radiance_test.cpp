// The per-step Tregenza sky quadrature against the reference (SkyRadiance's finer
// quadrature), and the conservation it is built for.
#include "radiation/sky_patch_radiance.h"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

namespace urbanray::radiation {
namespace {

TEST(TregenzaSkyQuadrature, ConservesTheDiffuseHorizontalIrradiance) {
  const auto patches = sky::tregenza_patches();
  const TregenzaSkyQuadrature quadrature(patches);
  for (const sky::PerezSkyInput input :
       {sky::PerezSkyInput{120.0, 700.0, 40.0, 180.0, 212},   // clear
        sky::PerezSkyInput{300.0, 50.0, 60.0, 250.0, 212},    // overcast
        sky::PerezSkyInput{90.0, 600.0, 80.0, 95.0, 172}}) {  // low sun
    const std::vector<double> radiance = quadrature.perez(input);
    double horizontal_W_m2 = 0.0;
    for (std::size_t k = 0; k < patches.size(); ++k) {
      horizontal_W_m2 += radiance[k] * projected_solid_angle_sr(patches[k]);
    }
    EXPECT_NEAR(horizontal_W_m2, input.dhi_W_m2, 1e-9 * input.dhi_W_m2);

    // The coarser per-step grid agrees with the reference patch by patch: within 1 % of
    // the patch's radiance, or 0.1 % of DHI/pi where the radiance is small.
    const std::vector<double> reference =
        patch_mean_radiance_W_m2_sr(sky::SkyRadiance::perez(input), patches);
    for (std::size_t k = 0; k < patches.size(); ++k) {
      EXPECT_NEAR(radiance[k], reference[k],
                  0.01 * reference[k] + 1e-3 * input.dhi_W_m2 / std::numbers::pi)
          << "patch " << k;
    }
  }
}

TEST(TregenzaSkyQuadrature, DarkAndIsotropicSkies) {
  const auto patches = sky::tregenza_patches();
  const TregenzaSkyQuadrature quadrature(patches);
  for (const double value : quadrature.perez({0.0, 0.0, 40.0, 180.0, 212})) EXPECT_EQ(value, 0.0);
  // Sun below the horizon: isotropic, L = DHI / pi.
  for (const double value : quadrature.perez({30.0, 0.0, 95.0, 180.0, 212})) {
    EXPECT_DOUBLE_EQ(value, 30.0 / std::numbers::pi);
  }
}

// The sparse sky bins give the dense sum's very number: the zero terms it leaves out add
// nothing. A Perez sky, and an element that sees a scattered third of the patches.
TEST(DiffuseSkyIrradiance, SparseWeightsGiveTheDenseSumExactly) {
  const auto patches = sky::tregenza_patches();
  const TregenzaSkyQuadrature quadrature(patches);
  const std::vector<double> radiance =
      quadrature.perez(sky::PerezSkyInput{120.0, 700.0, 40.0, 180.0, 212});
  std::vector<float> dense(viewfactor::kTregenzaPatchCount, 0.0f);
  std::vector<std::uint8_t> ids;
  std::vector<float> weights;
  for (std::size_t k = 0; k < dense.size(); k += 3) {
    dense[k] = static_cast<float>(0.001 * static_cast<double>(k % 7 + 1));
    ids.push_back(static_cast<std::uint8_t>(k));
    weights.push_back(dense[k]);
  }
  const double sky_view_factor = 0.45;  // more than the bins: misses counted as sky
  const double from_dense = diffuse_sky_irradiance_W_m2(
      std::span<const float>(dense), sky_view_factor, std::span<const double>(radiance), 120.0);
  const double from_sparse =
      diffuse_sky_irradiance_W_m2(viewfactor::SkyPatchWeights{std::span<const std::uint8_t>(ids),
                                                              std::span<const float>(weights)},
                                  sky_view_factor, std::span<const double>(radiance), 120.0);
  EXPECT_GT(from_dense, 0.0);
  EXPECT_EQ(from_sparse, from_dense);
}

}  // namespace
}  // namespace urbanray::radiation
