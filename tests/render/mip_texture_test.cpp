// Mipmapped textures (render/mip_texture.h): level sizes, box-filtered means in linear light,
// level selection by footprint, level 0 as the image itself; and the appearance reading the
// level of a footprint (render/surface_appearance.h).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "materials/image.h"
#include "materials/material_properties.h"
#include "materials/surface_textures.h"
#include "render/mip_texture.h"
#include "render/surface_appearance.h"
#include "render_test_scene.h"

namespace urbanray::render {
namespace {

materials::Image random_image(int width, int height, std::uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> byte(0, 255);
  materials::Image image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      image.set(x, y,
                {static_cast<std::uint8_t>(byte(random)), static_cast<std::uint8_t>(byte(random)),
                 static_cast<std::uint8_t>(byte(random))});
    }
  }
  return image;
}

LinearRgb decoded(materials::Rgb8 texel) {
  return {linear_from_srgb8(texel.r), linear_from_srgb8(texel.g), linear_from_srgb8(texel.b)};
}

// The mean of a level's texels, in double.
std::array<double, 3> level_mean(const MipTexture& texture, int level) {
  std::array<double, 3> sum{};
  for (int y = 0; y < texture.height(level); ++y) {
    for (int x = 0; x < texture.width(level); ++x) {
      const LinearRgb t = texture.texel(level, x, y);
      sum[0] += t.r;
      sum[1] += t.g;
      sum[2] += t.b;
    }
  }
  const double n = static_cast<double>(texture.width(level)) * texture.height(level);
  return {sum[0] / n, sum[1] / n, sum[2] / n};
}

TEST(MipTexture, LevelsHalveDownToOneTexel) {
  const MipTexture square(random_image(256, 256, 1));
  ASSERT_EQ(square.level_count(), 9);
  for (int level = 0; level < 9; ++level) {
    EXPECT_EQ(square.width(level), 256 >> level);
    EXPECT_EQ(square.height(level), 256 >> level);
  }
  // Odd and unequal sizes round down, each side at least 1.
  const MipTexture tall(random_image(128, 307, 2));
  const std::vector<std::pair<int, int>> sizes{{128, 307}, {64, 153}, {32, 76}, {16, 38}, {8, 19},
                                               {4, 9},     {2, 4},    {1, 2},   {1, 1}};
  ASSERT_EQ(tall.level_count(), static_cast<int>(sizes.size()));
  for (int level = 0; level < tall.level_count(); ++level) {
    EXPECT_EQ(tall.width(level), sizes[static_cast<std::size_t>(level)].first);
    EXPECT_EQ(tall.height(level), sizes[static_cast<std::size_t>(level)].second);
  }
  EXPECT_EQ(MipTexture(materials::Image(1, 1, {9, 9, 9})).level_count(), 1);
}

TEST(MipTexture, EveryLevelKeepsTheImagesMeanInLinearLight) {
  // Power-of-two sides: each level is exactly the mean of 2 x 2 blocks, so every level's mean
  // is level 0's (to float rounding), and the last texel is the image's linear mean.
  const MipTexture square(random_image(64, 32, 3));
  const std::array<double, 3> mean = level_mean(square, 0);
  for (int level = 1; level < square.level_count(); ++level) {
    const std::array<double, 3> m = level_mean(square, level);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(m[c], mean[c], 1e-5) << "level " << level;
  }
  // Odd sides: blocks of 3 at the edges weigh their texels a little less; the means stay
  // within a few per cent for random texels (whose mean is about 0.21 in linear light).
  const MipTexture odd(random_image(37, 51, 4));
  const std::array<double, 3> odd_mean = level_mean(odd, 0);
  for (int level = 1; level < odd.level_count(); ++level) {
    const std::array<double, 3> m = level_mean(odd, level);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(m[c], odd_mean[c], 0.03 * odd_mean[c]) << "level " << level;
  }
  // Averaging is in linear light: black and white texels give 0.5, not sRGB mid-grey 0.21.
  materials::Image checker(2, 2, {0, 0, 0});
  checker.set(0, 0, {255, 255, 255});
  checker.set(1, 1, {255, 255, 255});
  EXPECT_FLOAT_EQ(MipTexture(checker).texel(1, 0, 0).g, 0.5f);
}

TEST(MipTexture, LevelZeroIsTheImageItselfAndScaled) {
  const materials::Image image = random_image(16, 8, 5);
  const MipTexture texture(image);
  const MipTexture scaled(image, 0.5f);
  std::mt19937 random(6);
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
  for (int i = 0; i < 500; ++i) {
    const double s = coordinate(random);
    const double t = coordinate(random);
    EXPECT_EQ(texture.nearest(s, t, 0), decoded(image.nearest(s, t)));
    EXPECT_EQ(texture.nearest_tiled(s, t, 0), decoded(image.nearest_tiled(s, t)));
    EXPECT_EQ(scaled.nearest_tiled(s, t, 0), decoded(image.nearest_tiled(s, t)) * 0.5f);
  }
  EXPECT_EQ(texture.nearest(1.0, 1.0, 0), decoded(image.at(15, 0)));
  EXPECT_EQ(texture.nearest(0.0, 0.0, 0), decoded(image.at(0, 7)));
}

TEST(MipTexture, TheLevelIsTheNearestToTheFootprint) {
  const MipTexture texture(random_image(64, 64, 7));  // levels 0 .. 6
  EXPECT_EQ(texture.level_for(0.0f), 0);
  EXPECT_EQ(texture.level_for(std::numeric_limits<float>::quiet_NaN()), 0);
  EXPECT_EQ(texture.level_for(1.0f), 0);
  EXPECT_EQ(texture.level_for(1.41f), 0);
  // round(log2(x)): level k for footprints in [2^(k - 1/2), 2^(k + 1/2)).
  EXPECT_EQ(texture.level_for(1.42f), 1);
  EXPECT_EQ(texture.level_for(2.0f), 1);
  EXPECT_EQ(texture.level_for(2.82f), 1);
  EXPECT_EQ(texture.level_for(2.83f), 2);
  EXPECT_EQ(texture.level_for(16.0f), 4);
  EXPECT_EQ(texture.level_for(64.0f), 6);
  EXPECT_EQ(texture.level_for(1e30f), 6);
  EXPECT_EQ(texture.level_for(std::numeric_limits<float>::infinity()), 6);
}

TEST(SurfaceAppearance, AFarSurfaceShowsItsTexturesMean) {
  // The ground seen with a footprint of a whole tile reads the one-texel level: the texture's
  // mean, scaled to the albedo, everywhere; up close it reads level 0's grain.
  const auto box = testing::make_box_scene();
  const SurfaceAppearance appearance(box->mesh);
  const materials::MaterialId ground = materials::MaterialCatalog::builtin().default_ground();
  const materials::Image* texture = materials::SurfaceTextures::standard().texture_of(ground);
  ASSERT_NE(texture, nullptr);
  const double albedo = materials::material_properties(ground).albedo;
  const float far = 1e3f;
  std::mt19937 random(8);
  std::uniform_real_distribution<double> coordinate(0.0, 20.0);
  float lowest = 1.0f, highest = 0.0f;
  for (int i = 0; i < 200; ++i) {
    const Vec2 uv{coordinate(random), coordinate(random)};
    EXPECT_NEAR(relative_luminance(appearance.material_colour(ground, uv, far)), albedo,
                2e-3 * albedo);
    const float near = relative_luminance(appearance.material_colour(ground, uv, 0.0f));
    lowest = std::min(lowest, near);
    highest = std::max(highest, near);
  }
  EXPECT_LT(lowest, highest);
}

TEST(SurfaceAppearance, AFarWallShowsItsBaseTexturesMean) {
  // The test type's base texture is a checker of two texels (render_test_scene.h): from afar
  // the wall is their linear mean, not one of them.
  const auto box = testing::make_box_scene();
  const SurfaceAppearance appearance(box->mesh);
  std::uint32_t wall_patch = 0;
  for (std::uint32_t p = 0; p < box->mesh.patches.size(); ++p) {
    if (box->mesh.patches[p].kind == mesh::SurfaceKind::wall) wall_patch = p;
  }
  const LinearRgb a = decoded(testing::kBaseTexelA);
  const LinearRgb b = decoded(testing::kBaseTexelB);
  const LinearRgb far = appearance.reflectance(wall_patch, {0.3, 0.2}, false, 100.0f);
  EXPECT_NEAR(far.r, 0.5f * (a.r + b.r), 1e-6f);
  EXPECT_NEAR(far.g, 0.5f * (a.g + b.g), 1e-6f);
  const LinearRgb near = appearance.reflectance(wall_patch, {0.3, 0.2}, false, 0.0f);
  EXPECT_TRUE(near == a || near == b);
}

}  // namespace
}  // namespace urbanray::render
