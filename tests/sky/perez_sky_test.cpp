#include "sky/perez_sky.h"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

namespace urbanray::sky {
namespace {

constexpr double kPi = std::numbers::pi;

// Independent check of the normalisation: stratified cosine-weighted Monte Carlo (fixed seed).
// With p(omega) = cos(zeta) / pi, the integral of L cos(zeta) over the hemisphere is pi E[L].
double monte_carlo_horizontal_irradiance(const SkyRadiance& sky, int strata_per_axis) {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  double sum = 0.0;
  for (int i = 0; i < strata_per_axis; ++i) {
    for (int j = 0; j < strata_per_axis; ++j) {
      const double u1 = (i + uniform(rng)) / strata_per_axis;
      const double u2 = (j + uniform(rng)) / strata_per_axis;
      const double r = std::sqrt(u1);
      const double phi = 2.0 * kPi * u2;
      const Vec3 direction{r * std::cos(phi), r * std::sin(phi), std::sqrt(1.0 - u1)};
      sum += sky.radiance_W_m2_sr(direction);
    }
  }
  return kPi * sum / (static_cast<double>(strata_per_axis) * strata_per_axis);
}

// A second, different deterministic quadrature: midpoint rule in (sin^2 zeta, phi) on a
// shifted grid (u = sin^2 zeta uniform makes the weight constant).
double grid_horizontal_irradiance(const SkyRadiance& sky, int n_u, int n_phi) {
  double sum = 0.0;
  for (int i = 0; i < n_u; ++i) {
    const double u = (i + 0.5) / n_u;  // u = sin^2(zeta); d(u)/2 dphi = cos sin dzeta dphi
    const double zeta_deg = std::asin(std::sqrt(u)) * 180.0 / kPi;
    for (int j = 0; j < n_phi; ++j) {
      sum += sky.radiance_W_m2_sr(zeta_deg, (j + 0.25) * 360.0 / n_phi);
    }
  }
  return sum * (0.5 / n_u) * (2.0 * kPi / n_phi);
}

struct SkyCase {
  const char* name;
  PerezSkyInput input;
};

const SkyCase kCases[] = {
    {"clear high sun", {100.0, 850.0, 30.0, 180.0, 172}},
    {"clear low sun", {60.0, 500.0, 75.0, 250.0, 172}},
    {"very low sun", {30.0, 200.0, 86.0, 90.0, 10}},
    {"hazy clear", {100.0, 550.0, 35.0, 160.0, 120}},
    {"intermediate", {250.0, 300.0, 50.0, 135.0, 100}},
    {"mostly cloudy", {250.0, 90.0, 40.0, 220.0, 300}},
    {"thin cloud", {300.0, 80.0, 40.0, 200.0, 250}},
    {"overcast", {200.0, 0.0, 60.0, 170.0, 355}},
    {"bright overcast", {450.0, 0.0, 20.0, 180.0, 172}},
};

TEST(PerezSkyClearness, MatchesTheFormula) {
  // DHI 100, DNI 700, z = 30 deg: k Z^3 = 1.041 (pi/6)^3 = 0.149432;
  // eps = (8 + 0.149432) / 1.149432 = 7.089959.
  EXPECT_NEAR(perez_sky_clearness(100.0, 700.0, 30.0), 7.089959, 1e-6);
  // No beam: eps = 1 exactly.
  EXPECT_NEAR(perez_sky_clearness(100.0, 0.0, 50.0), 1.0, 1e-15);
  // Delta = DHI m / E0.
  EXPECT_NEAR(perez_sky_brightness(136.7, 2.0, 1367.0), 0.2, 1e-15);
}

TEST(PerezClearnessBins, HaveThePublishedBoundaries) {
  const double bounds[] = {1.065, 1.23, 1.5, 1.95, 2.8, 4.5, 6.2};
  EXPECT_EQ(perez_clearness_bin(1.0), 1);
  for (int k = 0; k < 7; ++k) {
    EXPECT_EQ(perez_clearness_bin(bounds[k] - 1e-9), k + 1) << bounds[k];
    EXPECT_EQ(perez_clearness_bin(bounds[k]), k + 2) << bounds[k];
  }
  EXPECT_EQ(perez_clearness_bin(50.0), 8);
}

TEST(PerezCoefficients, MatchTheTableByHand) {
  // Bin 8, Z = 30 deg (0.523599 rad), Delta = 0.1:
  //   a = -1.05 + 0.0289 Z + 0.1 (0.426 + 0.359 Z) = -0.973471, and so on for b..e.
  const PerezCoefficients clear = perez_all_weather_coefficients(7.0, 0.1, 30.0);
  EXPECT_NEAR(clear.a, -0.973471, 1e-6);
  EXPECT_NEAR(clear.b, -0.186531, 1e-6);
  EXPECT_NEAR(clear.c, 21.758266, 1e-6);
  EXPECT_NEAR(clear.d, -5.651501, 1e-6);
  EXPECT_NEAR(clear.e, 1.378685, 1e-6);
  // Bin 1, Z = 60 deg, Delta = 0.3: c = exp((0.3 (2.8 + 0.6004 Z))^1.2375) - 1,
  // d = -exp(0.3 (1.8734 + 0.6297 Z)) + 0.9738 + 0.3 * 0.2809.
  const PerezCoefficients overcast = perez_all_weather_coefficients(1.0, 0.3, 60.0);
  EXPECT_NEAR(overcast.a, 0.550721, 1e-6);
  EXPECT_NEAR(overcast.b, -0.422983, 1e-6);
  EXPECT_NEAR(overcast.c, 1.816622, 1e-6);
  EXPECT_NEAR(overcast.d, -1.079877, 1e-6);
  EXPECT_NEAR(overcast.e, 0.045791, 1e-6);
}

TEST(PerezRelativeRadiance, IsTheModelFunction) {
  const PerezCoefficients p{-1.0, -0.3, 10.0, -3.0, 0.45};
  const double zeta = 0.7, gamma = 0.4;
  const double expected =
      (1.0 - std::exp(-0.3 / std::cos(zeta))) *
      (1.0 + 10.0 * std::exp(-3.0 * gamma) + 0.45 * std::cos(gamma) * std::cos(gamma));
  EXPECT_NEAR(perez_relative_radiance(p, zeta, gamma), expected, 1e-12);
}

TEST(SkyRadiance, IntegratesToTheDiffuseIrradiance) {
  for (const SkyCase& c : kCases) {
    const SkyRadiance sky = SkyRadiance::perez(c.input);
    ASSERT_FALSE(sky.is_isotropic()) << c.name;
    const double mc = monte_carlo_horizontal_irradiance(sky, 700);
    EXPECT_NEAR(mc, c.input.dhi_W_m2, 0.005 * c.input.dhi_W_m2)
        << c.name << " bin " << sky.clearness_bin();
    // The deterministic grid is far more accurate than 0.5 %; hold it to 0.1 %.
    const double grid = grid_horizontal_irradiance(sky, 400, 300);
    EXPECT_NEAR(grid, c.input.dhi_W_m2, 0.001 * c.input.dhi_W_m2)
        << c.name << " bin " << sky.clearness_bin();
  }
}

TEST(SkyRadiance, CoversSeveralClearnessBins) {
  int seen[9] = {};
  for (const SkyCase& c : kCases) ++seen[SkyRadiance::perez(c.input).clearness_bin()];
  EXPECT_GT(seen[1], 0);
  EXPECT_GT(seen[8], 0);
  int distinct = 0;
  for (int b = 1; b <= 8; ++b) distinct += seen[b] > 0;
  EXPECT_EQ(distinct, 8);
}

TEST(SkyRadiance, ClearSkyIsBrightestAroundTheSun) {
  const PerezSkyInput input{100.0, 850.0, 40.0, 135.0, 172};
  const SkyRadiance sky = SkyRadiance::perez(input);
  EXPECT_EQ(sky.clearness_bin(), 8);
  const double near_sun = sky.radiance_W_m2_sr(37.0, 135.0);
  const double opposite = sky.radiance_W_m2_sr(40.0, 315.0);
  const double zenith = sky.radiance_W_m2_sr(0.0, 0.0);
  EXPECT_GT(near_sun, 3.0 * opposite);
  EXPECT_GT(near_sun, zenith);
  // Circumsolar falls off with angle from the sun.
  EXPECT_GT(sky.radiance_W_m2_sr(40.0, 140.0), sky.radiance_W_m2_sr(40.0, 160.0));
  EXPECT_GT(sky.radiance_W_m2_sr(40.0, 160.0), sky.radiance_W_m2_sr(40.0, 200.0));
  // And the clear sky brightens toward the horizon (negative b).
  EXPECT_GT(sky.radiance_W_m2_sr(85.0, 315.0), sky.radiance_W_m2_sr(40.0, 315.0));
}

TEST(SkyRadiance, OvercastIsBrighterAtTheZenithThanTheHorizon) {
  const SkyRadiance sky = SkyRadiance::perez({200.0, 0.0, 60.0, 180.0, 355});
  EXPECT_EQ(sky.clearness_bin(), 1);
  EXPECT_GT(sky.radiance_W_m2_sr(0.0, 0.0), sky.radiance_W_m2_sr(85.0, 0.0));
}

TEST(SkyRadiance, IsotropicIsExact) {
  const SkyRadiance sky = SkyRadiance::isotropic(150.0);
  EXPECT_TRUE(sky.is_isotropic());
  EXPECT_DOUBLE_EQ(sky.radiance_W_m2_sr(10.0, 20.0), 150.0 / kPi);
  EXPECT_DOUBLE_EQ(sky.radiance_W_m2_sr(direction_from_angles(80.0, 300.0)), 150.0 / kPi);
  EXPECT_EQ(sky.radiance_W_m2_sr(Vec3{0.0, 0.0, -1.0}), 0.0);
  EXPECT_NEAR(monte_carlo_horizontal_irradiance(sky, 100), 150.0, 1e-9);
}

TEST(SkyRadiance, DarkSkyAndNightSky) {
  const SkyRadiance dark = SkyRadiance::perez({0.0, 0.0, 30.0, 180.0, 172});
  EXPECT_EQ(dark.radiance_W_m2_sr(10.0, 10.0), 0.0);
  for (double share : dark.patch_shares(tregenza_patches())) EXPECT_EQ(share, 0.0);
  // Twilight diffuse light with the sun below the horizon: isotropic.
  const SkyRadiance twilight = SkyRadiance::perez({5.0, 0.0, 93.0, 270.0, 172});
  EXPECT_TRUE(twilight.is_isotropic());
  EXPECT_DOUBLE_EQ(twilight.radiance_W_m2_sr(45.0, 0.0), 5.0 / kPi);
}

TEST(TregenzaPatches, HaveTheStandardBandsAndSolidAngles) {
  const std::vector<SkyPatch> patches = tregenza_patches();
  ASSERT_EQ(patches.size(), 145u);
  const int counts[] = {30, 30, 24, 24, 18, 12, 6, 1};
  std::size_t index = 0;
  double total = 0.0;
  for (int band = 0; band < 8; ++band) {
    for (int j = 0; j < counts[band]; ++j, ++index) {
      const SkyPatch& p = patches[index];
      EXPECT_DOUBLE_EQ(p.altitude_min_deg, 12.0 * band);
      EXPECT_DOUBLE_EQ(p.altitude_max_deg, band == 7 ? 90.0 : 12.0 * (band + 1));
      EXPECT_NEAR(p.azimuth_max_deg - p.azimuth_min_deg, 360.0 / counts[band], 1e-12);
      const Vec3& d = p.direction;
      EXPECT_NEAR(d.x * d.x + d.y * d.y + d.z * d.z, 1.0, 1e-12);
      total += p.solid_angle_sr;
    }
  }
  EXPECT_NEAR(total, 2.0 * kPi, 1e-12);
  // Patch 0 points north at 6 deg altitude; patch 7 of the first band (12 deg each) points
  // 84 deg east of north; the last is the zenith.
  EXPECT_NEAR(patches[0].direction.y, std::cos(6.0 * kPi / 180.0), 1e-12);
  EXPECT_NEAR(patches[0].direction.x, 0.0, 1e-12);
  EXPECT_NEAR(std::atan2(patches[7].direction.x, patches[7].direction.y) * 180.0 / kPi, 84.0, 1e-9);
  EXPECT_NEAR(patches[144].direction.z, 1.0, 1e-12);
  // The cap: 2 pi (1 - sin 84 deg) = 0.034416 sr.
  EXPECT_NEAR(patches[144].solid_angle_sr, 2.0 * kPi * (1.0 - std::sin(84.0 * kPi / 180.0)), 1e-12);
}

TEST(TregenzaPatches, IsotropicSharesAreProjectedSolidAngles) {
  const std::vector<SkyPatch> patches = tregenza_patches();
  const std::vector<double> shares = SkyRadiance::isotropic(120.0).patch_shares(patches);
  double sum = 0.0;
  for (std::size_t p = 0; p < patches.size(); ++p) {
    // Isotropic: share = (sin^2 alt_max - sin^2 alt_min) / n, n the band's patch count.
    const double s1 = std::sin(patches[p].altitude_max_deg * kPi / 180.0);
    const double s0 = std::sin(patches[p].altitude_min_deg * kPi / 180.0);
    const double n = 360.0 / (patches[p].azimuth_max_deg - patches[p].azimuth_min_deg);
    EXPECT_NEAR(shares[p], (s1 * s1 - s0 * s0) / n, 1e-12) << p;
    sum += shares[p];
  }
  EXPECT_NEAR(sum, 1.0, 1e-12);
}

TEST(TregenzaPatches, PerezSharesSumToOne) {
  const std::vector<SkyPatch> patches = tregenza_patches();
  for (const SkyCase& c : kCases) {
    const SkyRadiance sky = SkyRadiance::perez(c.input);
    const std::vector<double> shares = sky.patch_shares(patches);
    double sum = 0.0;
    std::size_t brightest = 0;
    for (std::size_t p = 0; p < shares.size(); ++p) {
      EXPECT_GE(shares[p], 0.0);
      sum += shares[p];
      if (shares[p] / patches[p].solid_angle_sr >
          shares[brightest] / patches[brightest].solid_angle_sr) {
        brightest = p;
      }
    }
    // The 16 x 16 sub-grid per patch differs from the normalisation grid; both are accurate
    // to about 1e-5 on these skies.
    EXPECT_NEAR(sum, 1.0, 2e-4) << c.name;
    if (sky.clearness_bin() == 8) {
      // The brightest patch per steradian is the one around the sun.
      const Vec3 sun = direction_from_angles(c.input.sun_zenith_deg, c.input.sun_azimuth_deg);
      const Vec3& d = patches[brightest].direction;
      EXPECT_GT(d.x * sun.x + d.y * sun.y + d.z * sun.z, std::cos(15.0 * kPi / 180.0)) << c.name;
    }
  }
}

}  // namespace
}  // namespace urbanray::sky
