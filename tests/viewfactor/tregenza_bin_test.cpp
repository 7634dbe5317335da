// tregenza_patch_of agrees with sky::tregenza_patches(): every patch's centre and points near
// its corners map back to it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sky/perez_sky.h"
#include "viewfactor/tregenza_bin.h"

namespace urbanray::viewfactor {
namespace {

Vec3 direction(double altitude_deg, double azimuth_deg) {
  const double alt = altitude_deg * std::numbers::pi / 180.0;
  const double az = azimuth_deg * std::numbers::pi / 180.0;
  return {std::cos(alt) * std::sin(az), std::cos(alt) * std::cos(az), std::sin(alt)};
}

TEST(TregenzaBin, EveryPatchCentreAndCornerMapsBackToItsPatch) {
  const auto patches = sky::tregenza_patches();
  ASSERT_EQ(patches.size(), kTregenzaPatchCount);
  for (std::uint32_t k = 0; k < patches.size(); ++k) {
    const auto& patch = patches[k];
    EXPECT_EQ(tregenza_patch_of(patch.direction), k);
    const double da = 0.01 * (patch.altitude_max_deg - patch.altitude_min_deg);
    const double dz = 0.01 * (patch.azimuth_max_deg - patch.azimuth_min_deg);
    EXPECT_EQ(tregenza_patch_of(direction(patch.altitude_min_deg + da, patch.azimuth_min_deg + dz)), k);
    EXPECT_EQ(tregenza_patch_of(direction(patch.altitude_max_deg - da, patch.azimuth_max_deg - dz)), k);
  }
}

}  // namespace
}  // namespace urbanray::viewfactor
