// tregenza_patch_of agrees with sky::tregenza_patches(): every patch's centre and points near
// its corners map back to it. tregenza_patch_of_ray gives tregenza_patch_of(normalize(d))
// always: on random ray directions, and on directions at and around every patch edge.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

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
    EXPECT_EQ(tregenza_patch_of(direction(patch.altitude_min_deg + da, patch.azimuth_min_deg + dz)),
              k);
    EXPECT_EQ(tregenza_patch_of(direction(patch.altitude_max_deg - da, patch.azimuth_max_deg - dz)),
              k);
  }
}

// A ray direction as the sampling makes it: a unit vector rounded to float.
Vec3 as_ray(const Vec3& d) { return to_double(to_float(d)); }

void expect_ray_patch_exact(const Vec3& d) {
  ASSERT_EQ(tregenza_patch_of_ray(d), tregenza_patch_of(normalize(d)))
      << "direction " << d.x << " " << d.y << " " << d.z;
}

TEST(TregenzaBin, RayPatchEqualsExactPatchOnRandomRayDirections) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> gauss;
  for (int i = 0; i < 1000000; ++i) {
    const Vec3 d = normalize(Vec3{gauss(rng), gauss(rng), std::abs(gauss(rng))});
    expect_ray_patch_exact(as_ray(d));
  }
}

TEST(TregenzaBin, RayPatchEqualsExactPatchAtAndAroundEveryPatchEdge) {
  const auto patches = sky::tregenza_patches();
  for (const auto& patch : patches) {
    for (const double altitude : {patch.altitude_min_deg, patch.altitude_max_deg}) {
      for (const double azimuth : {patch.azimuth_min_deg, patch.azimuth_max_deg,
                                   0.5 * (patch.azimuth_min_deg + patch.azimuth_max_deg)}) {
        // The edge itself, float steps and hairs to either side, in both coordinates.
        for (const double step : {0.0, 1e-12, -1e-12, 1e-9, -1e-9, 1e-7, -1e-7, 1e-5, -1e-5}) {
          const Vec3 at_edge = direction(altitude + step, azimuth);
          expect_ray_patch_exact(at_edge);
          expect_ray_patch_exact(as_ray(at_edge));
          expect_ray_patch_exact(as_ray(direction(altitude, azimuth + step)));
          expect_ray_patch_exact(as_ray(direction(altitude + step, azimuth - step)));
          // Not normalised: the exact path.
          expect_ray_patch_exact(at_edge * 2.0);
        }
        // Neighbouring doubles of the edge's z.
        Vec3 d = direction(altitude, azimuth);
        for (int k = 0; k < 4; ++k) {
          d.z = std::nextafter(d.z, 2.0);
          expect_ray_patch_exact(d);
        }
      }
    }
  }
}

TEST(TregenzaBin, RayPatchEqualsExactPatchOnAxesAndSignedZeros) {
  const std::vector<Vec3> directions{
      {0, 0, 1},      {0.0, -0.0, 1},  {-0.0, 0.0, 1}, {1, 0, 1e-3},    {-1, 0, 1e-3},
      {0, 1, 1e-3},   {0, -1, 1e-3},   {-0.0, 1, 0.5}, {-0.0, -1, 0.5}, {0.0, -1, 0.5},
      {1, -0.0, 0.5}, {-1, -0.0, 0.5}, {1, 1, 1},      {-1, 1, 1},      {1, -1, 1},
      {-1, -1, 1},    {1e-300, 1, 1},  {1e-300, 0, 1}};
  for (const Vec3& d : directions) {
    expect_ray_patch_exact(d);
    expect_ray_patch_exact(normalize(d));
    expect_ray_patch_exact(as_ray(normalize(d)));
  }
}

}  // namespace
}  // namespace urbanray::viewfactor
