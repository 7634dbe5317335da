// FaceLayout: the thesis' window layout on face coordinates (docs/building-types.md, "Layout
// rules"), on hand-computed faces.
#include "materials/face_layout.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace urbanray::materials {
namespace {

constexpr MaterialId kBrick{1};
constexpr MaterialId kGlass{2};
constexpr MaterialId kFrame{3};
constexpr MaterialId kSteel{4};

BuildingType make_type(WallProperties wall) {
  BuildingType type;
  type.name = "Test";
  type.wall = wall;
  type.base_material = kBrick;
  type.window_material = kGlass;
  type.roof_material = kBrick;
  type.base_tile_m = {2.0, 0.5};
  return type;
}

// Table 3.1 rows (w width, w height, w gap, floor height, w perc, edge gap).
const WallProperties kRedBrickType1{1.75, 1.75, 1.75, 3.50, 0.90, 0.10};
const WallProperties kEuropean{2.50, 2.50, 2.00, 4.00, 0.95, 0.05};
const WallProperties kHalfAndHalf{1.50, 13.50, 0.00, 7.00, 1.00, 0.00};
const WallProperties kRoundWindows{1.50, 1.50, 1.50, 3.00, 0.80, 0.20};

TEST(FaceLayout, RedBrickType1OnATenBySevenFace) {
  const BuildingType type = make_type(kRedBrickType1);
  const FaceLayout layout = FaceLayout::windowed(type, {10.0, 7.0});
  // n = floor(0.9 * 10 / 3.5) = 2; the row 1.75 + 1.75 + 1.75 = 5.25 m is centred:
  // (10 - 5.25) / 2 = 2.375 m at each end. Floors = floor(7 / 3.5) = 2.
  EXPECT_EQ(layout.windows_per_floor(), 2);
  EXPECT_EQ(layout.floors(), 2);
  EXPECT_DOUBLE_EQ(layout.first_window_u_m(), 2.375);
  EXPECT_FALSE(layout.is_uniform());
  EXPECT_EQ(layout.building_type(), &type);
  EXPECT_EQ(layout.base_material(), kBrick);

  // Windows at u in [2.375, 4.125) and [5.875, 7.625); v in [0.875, 2.625), [4.375, 6.125).
  const auto first = layout.window_at({3.0, 1.0});
  ASSERT_TRUE(first.has_value());
  EXPECT_DOUBLE_EQ(first->min_m.x, 2.375);
  EXPECT_DOUBLE_EQ(first->max_m.x, 4.125);
  EXPECT_DOUBLE_EQ(first->min_m.y, 0.875);
  EXPECT_DOUBLE_EQ(first->max_m.y, 2.625);
  const auto last = layout.window_at({7.0, 5.0});
  ASSERT_TRUE(last.has_value());
  EXPECT_DOUBLE_EQ(last->min_m.x, 5.875);
  EXPECT_DOUBLE_EQ(last->max_m.x, 7.625);
  EXPECT_DOUBLE_EQ(last->min_m.y, 4.375);
  EXPECT_DOUBLE_EQ(last->max_m.y, 6.125);

  // Half-open edges: [u0, u0 + ww) x [v0, v0 + wh).
  EXPECT_TRUE(layout.window_at({2.375, 0.875}).has_value());
  EXPECT_FALSE(layout.window_at({4.125, 1.0}).has_value());
  EXPECT_FALSE(layout.window_at({3.0, 2.625}).has_value());
  EXPECT_FALSE(layout.window_at({2.374, 1.0}).has_value());
  EXPECT_FALSE(layout.window_at({3.0, 0.874}).has_value());
  EXPECT_TRUE(layout.window_at({5.875, 4.375}).has_value());
  EXPECT_FALSE(layout.window_at({7.625, 4.375}).has_value());
  // Between the windows, at the ends, between floors, above the last whole floor: wall.
  EXPECT_FALSE(layout.window_at({5.0, 1.0}).has_value());
  EXPECT_FALSE(layout.window_at({1.0, 1.0}).has_value());
  EXPECT_FALSE(layout.window_at({9.0, 1.0}).has_value());
  EXPECT_FALSE(layout.window_at({3.0, 3.0}).has_value());
  EXPECT_FALSE(layout.window_at({3.0, 6.5}).has_value());
  EXPECT_FALSE(layout.window_at({-1.0, 1.0}).has_value());
  EXPECT_FALSE(layout.window_at({3.0, -1.0}).has_value());
}

TEST(FaceLayout, AboveTheLastWholeFloorIsWall) {
  const BuildingType type = make_type(kRedBrickType1);
  // 8.0 m: floors = floor(8 / 3.5) = 2; a third floor's window would start at 7.875.
  const FaceLayout layout = FaceLayout::windowed(type, {10.0, 8.0});
  EXPECT_EQ(layout.floors(), 2);
  EXPECT_FALSE(layout.window_at({3.0, 7.9}).has_value());
  EXPECT_EQ(layout.at({3.0, 7.9}).skin, Skin::base);
}

TEST(FaceLayout, PointsFarOffTheFaceAreWall) {
  const BuildingType type = make_type(kRedBrickType1);
  const FaceLayout layout = FaceLayout::windowed(type, {10.0, 7.0});
  for (const Vec2 uv : {Vec2{1e300, 1.0}, Vec2{-1e300, 1.0}, Vec2{3.0, 1e300},
                        Vec2{std::nan(""), 1.0}, Vec2{3.0, std::nan("")}}) {
    EXPECT_FALSE(layout.window_at(uv).has_value()) << uv.x << " " << uv.y;
    EXPECT_EQ(layout.at(uv).material, kBrick);
  }
}

TEST(FaceLayout, TextureCoordinates) {
  const BuildingType type = make_type(kRedBrickType1);
  const FaceLayout layout = FaceLayout::windowed(type, {10.0, 7.0});
  // On a window: stretched, (u - u0) / ww and (v - v0) / wh.
  const LayoutSample window = layout.at({2.375 + 0.25 * 1.75, 4.375 + 0.75 * 1.75});
  EXPECT_EQ(window.skin, Skin::window);
  EXPECT_EQ(window.material, kGlass);  // no window map: the window material
  EXPECT_DOUBLE_EQ(window.texture_st.x, 0.25);
  EXPECT_DOUBLE_EQ(window.texture_st.y, 0.75);
  // On the wall: tiled in metres, face uv over the tile size (2.0 m x 0.5 m).
  const LayoutSample wall = layout.at({5.0, 3.0});
  EXPECT_EQ(wall.skin, Skin::base);
  EXPECT_EQ(wall.material, kBrick);
  EXPECT_DOUBLE_EQ(wall.texture_st.x, 2.5);
  EXPECT_DOUBLE_EQ(wall.texture_st.y, 6.0);
}

TEST(FaceLayout, NoWindowsOnAThreeMetreWideEuropeanFace) {
  const BuildingType type = make_type(kEuropean);
  // 0.95 * 3 / (2.5 + 2.0) = 0.63: no window, although the face is wider than one.
  const FaceLayout layout = FaceLayout::windowed(type, {3.0, 12.0});
  EXPECT_EQ(layout.windows_per_floor(), 0);
  EXPECT_EQ(layout.floors(), 3);
  for (double u = 0.0; u < 3.0; u += 0.1) {
    for (double v = 0.0; v < 12.0; v += 0.1) {
      ASSERT_FALSE(layout.window_at({u, v}).has_value()) << u << " " << v;
      ASSERT_EQ(layout.at({u, v}).material, kBrick);
    }
  }
}

TEST(FaceLayout, NoWindowsOnAFaceLowerThanOneFloor) {
  const BuildingType type = make_type(kRedBrickType1);
  const FaceLayout layout = FaceLayout::windowed(type, {10.0, 3.4});
  EXPECT_EQ(layout.windows_per_floor(), 2);
  EXPECT_EQ(layout.floors(), 0);
  EXPECT_FALSE(layout.window_at({3.0, 1.0}).has_value());
}

TEST(FaceLayout, NarrowFacesAreNotSignFlipped) {
  // The thesis listing flips plane_width when it is < 1.0 (meant: < 0). With a 0.9 m wide
  // face that would be -0.9 m; here the width stays 0.9 m and the face has no windows, and a
  // wall of small windows narrower than 1 m still gets its window.
  const WallProperties small{0.30, 0.30, 0.10, 1.00, 0.90, 0.10};
  const BuildingType type = make_type(small);
  const FaceLayout layout = FaceLayout::windowed(type, {0.9, 2.0});
  // n = floor(0.9 * 0.9 / 0.4) = 2, row 0.3 + 0.1 + 0.3 = 0.7, first at (0.9 - 0.7) / 2 = 0.1.
  EXPECT_EQ(layout.windows_per_floor(), 2);
  EXPECT_EQ(layout.floors(), 2);
  EXPECT_NEAR(layout.first_window_u_m(), 0.1, 1e-15);
  EXPECT_TRUE(layout.window_at({0.2, 0.5}).has_value());
  EXPECT_TRUE(layout.window_at({0.6, 1.5}).has_value());
  EXPECT_FALSE(layout.window_at({0.45, 0.5}).has_value());

  const BuildingType red_brick = make_type(kRedBrickType1);
  const FaceLayout narrow = FaceLayout::windowed(red_brick, {0.8, 7.0});
  EXPECT_EQ(narrow.windows_per_floor(), 0);
  EXPECT_FALSE(narrow.window_at({0.4, 1.0}).has_value());
}

TEST(FaceLayout, QuotientsARoundingBelowAnIntegerCountAsThatInteger) {
  // In decimals 0.5 * 12 / (0.8 + 0.4) = 5 windows and 3.3 / 1.1 = 3 floors; in binary both
  // quotients come out a rounding below the integer.
  const WallProperties wall{0.8, 0.5, 0.4, 1.1, 0.5, 0.5};
  ASSERT_LT(wall.window_fraction * 12.0 / (wall.window_width_m + wall.window_gap_m), 5.0);
  ASSERT_LT(3.3 / wall.floor_height_m, 3.0);
  const BuildingType type = make_type(wall);
  const FaceLayout layout = FaceLayout::windowed(type, {12.0, 3.3});
  EXPECT_EQ(layout.windows_per_floor(), 5);
  EXPECT_EQ(layout.floors(), 3);
  // The row 5 * 0.8 + 4 * 0.4 = 5.6 m, centred: 3.2 m at each end.
  EXPECT_NEAR(layout.first_window_u_m(), 3.2, 1e-12);
  EXPECT_TRUE(layout.window_at({3.2 + 4 * 1.2 + 0.4, 2.2 + 0.55}).has_value());
}

TEST(FaceLayout, ATallerWindowIsClippedToItsFloorWithTheTextureOfTheWholeWindow) {
  const BuildingType type = make_type(kHalfAndHalf);
  // n = floor(1 * 6 / 1.5) = 4, no gaps: the row covers the whole 6 m; floors = 2.
  const FaceLayout layout = FaceLayout::windowed(type, {6.0, 14.0});
  EXPECT_EQ(layout.windows_per_floor(), 4);
  EXPECT_EQ(layout.floors(), 2);
  EXPECT_DOUBLE_EQ(layout.first_window_u_m(), 0.0);
  // The 13.5 m window centred on the 7 m floor starts 3.25 m below it: t = (v + 3.25) / 13.5.
  const LayoutSample bottom = layout.at({0.0, 0.0});
  EXPECT_EQ(bottom.skin, Skin::window);
  EXPECT_DOUBLE_EQ(bottom.texture_st.x, 0.0);
  EXPECT_DOUBLE_EQ(bottom.texture_st.y, 3.25 / 13.5);
  const LayoutSample second_floor = layout.at({4.5 + 0.75, 7.0 + 3.5});
  EXPECT_DOUBLE_EQ(second_floor.texture_st.x, 0.5);
  EXPECT_DOUBLE_EQ(second_floor.texture_st.y, 0.5);
  const auto rect = layout.window_at({5.0, 8.0});
  ASSERT_TRUE(rect.has_value());
  EXPECT_DOUBLE_EQ(rect->min_m.x, 4.5);
  EXPECT_DOUBLE_EQ(rect->max_m.x, 6.0);
  EXPECT_DOUBLE_EQ(rect->min_m.y, 7.0);
  EXPECT_DOUBLE_EQ(rect->max_m.y, 14.0);
  // Every point of both floors is window.
  for (double u = 0.0; u < 6.0; u += 0.05) {
    for (double v = 0.0; v < 14.0; v += 0.05) ASSERT_EQ(layout.at({u, v}).skin, Skin::window);
  }
}

TEST(FaceLayout, UniformIsOneMaterialEverywhere) {
  const FaceLayout layout = FaceLayout::uniform(kSteel);
  EXPECT_TRUE(layout.is_uniform());
  EXPECT_EQ(layout.building_type(), nullptr);
  EXPECT_EQ(layout.windows_per_floor(), 0);
  const LayoutSample sample = layout.at({3.0, 4.0});
  EXPECT_EQ(sample.material, kSteel);
  EXPECT_EQ(sample.skin, Skin::base);
  EXPECT_FALSE(layout.window_at({3.0, 4.0}).has_value());
  EXPECT_TRUE(FaceLayout().is_uniform());
}

// A round window's map: a disc of glass (red) of diameter = the map's width, a black ring
// frame, white corners, as helper TEXGEN draws window_map.png.
WindowMap round_window_map(int size, double frame_fraction) {
  WindowMap map;
  map.colours = Image(size, size, Rgb8{255, 255, 255});
  const double r = 0.5 * size;
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const double dx = x + 0.5 - r, dy = y + 0.5 - r;
      const double d = std::sqrt(dx * dx + dy * dy);
      if (d < r * (1.0 - frame_fraction)) {
        map.colours.set(x, y, Rgb8{255, 0, 0});
      } else if (d < r) {
        map.colours.set(x, y, Rgb8{0, 0, 0});
      }
    }
  }
  map.table = {{Rgb8{255, 0, 0}, kGlass}, {Rgb8{0, 0, 0}, kFrame}, {Rgb8{255, 255, 255}, kBrick}};
  return map;
}

TEST(WindowMap, NearestTexelLookups) {
  WindowMap map;
  map.colours = Image(2, 2, Rgb8{255, 0, 0});
  map.colours.set(0, 0, Rgb8{0, 0, 0});    // top-left texel: t near 1, s near 0
  map.colours.set(1, 1, Rgb8{0, 0, 255});  // bottom-right texel: t near 0, s near 1
  map.table = {{Rgb8{255, 0, 0}, kGlass}, {Rgb8{0, 0, 0}, kFrame}, {Rgb8{0, 0, 255}, kSteel}};
  EXPECT_EQ(map.material_at({0.25, 0.75}), kFrame);
  EXPECT_EQ(map.material_at({0.75, 0.25}), kSteel);
  EXPECT_EQ(map.material_at({0.25, 0.25}), kGlass);
  EXPECT_EQ(map.material_at({0.75, 0.75}), kGlass);
}

TEST(FaceLayout, ARoundWindowIsRound) {
  BuildingType type = make_type(kRoundWindows);
  type.window_map = round_window_map(64, 0.1);
  // n = floor(0.8 * 12 / 3) = 3, row 7.5 m, first window at 2.25 m; floors = 2.
  const FaceLayout layout = FaceLayout::windowed(type, {12.0, 6.0});
  ASSERT_EQ(layout.windows_per_floor(), 3);
  ASSERT_EQ(layout.floors(), 2);
  ASSERT_DOUBLE_EQ(layout.first_window_u_m(), 2.25);
  // Window (0, 0): u in [2.25, 3.75), v in [0.75, 2.25).
  const LayoutSample centre = layout.at({3.0, 1.5});
  EXPECT_EQ(centre.skin, Skin::window);
  EXPECT_EQ(centre.material, kGlass);
  const LayoutSample corner = layout.at({2.26, 0.76});
  EXPECT_EQ(corner.skin, Skin::window);  // the window's texture, drawn as wall there
  EXPECT_EQ(corner.material, kBrick);
  const LayoutSample ring = layout.at({3.0, 0.75 + 0.02});
  EXPECT_EQ(ring.material, kFrame);
}

TEST(FaceLayout, GlassAreaOfARoundWindowFaceIsTheDiscArea) {
  BuildingType type = make_type(kRoundWindows);
  // No frame ring: the glass is the disc inscribed in each 1.5 m window square.
  type.window_map = round_window_map(512, 0.0);
  const Vec2 extent{12.0, 6.0};
  const FaceLayout layout = FaceLayout::windowed(type, extent);
  ASSERT_EQ(layout.windows_per_floor() * layout.floors(), 6);
  // A fine jittered grid (fixed seed): each sample is glass or not.
  std::mt19937_64 random(20240501);
  std::uniform_real_distribution<double> jitter(0.0, 1.0);
  constexpr int kCellsU = 1200, kCellsV = 600;
  long glass = 0;
  for (int i = 0; i < kCellsU; ++i) {
    for (int j = 0; j < kCellsV; ++j) {
      const Vec2 uv{(i + jitter(random)) * extent.x / kCellsU,
                    (j + jitter(random)) * extent.y / kCellsV};
      if (layout.at(uv).material == kGlass) ++glass;
    }
  }
  const double samples = static_cast<double>(kCellsU) * kCellsV;
  const double fraction = static_cast<double>(glass) / samples;
  // Six discs of radius 0.75 m on 72 m2: pi r^2 * 6 / 72 = 0.14726.
  const double expected = 6.0 * M_PI * 0.75 * 0.75 / (extent.x * extent.y);
  // Stratified sampling: well under the binomial error sqrt(p (1 - p) / N) = 4.2e-4; the map's
  // 512-texel staircase adds ~1e-4.
  const double binomial_error = std::sqrt(expected * (1.0 - expected) / samples);
  EXPECT_NEAR(fraction, expected, 3.0 * binomial_error);
}

// skin_at is at() without the window map's material: the same skin and texture coordinates
// at every point, on and off the windows, of a face with a window map and of a bare type.
TEST(FaceLayout, SkinAtIsAtWithoutTheMaterial) {
  BuildingType round = make_type(kRoundWindows);
  round.window_map = round_window_map(64, 0.1);
  const BuildingType bare = make_type(kRedBrickType1);
  const Vec2 extent{12.0, 7.0};
  const BuildingType* const types[] = {&round, &bare};
  for (const BuildingType* type : types) {
    const FaceLayout layout = FaceLayout::windowed(*type, extent);
    int windows = 0;
    for (int i = -2; i <= 122; ++i) {
      for (int j = -2; j <= 72; ++j) {
        const Vec2 uv{i * 0.1 + 0.013, j * 0.1 + 0.017};
        const LayoutSample full = layout.at(uv);
        const FaceLayout::SkinSample skin = layout.skin_at(uv);
        ASSERT_EQ(skin.skin, full.skin) << uv.x << "," << uv.y;
        ASSERT_EQ(skin.texture_st.x, full.texture_st.x);
        ASSERT_EQ(skin.texture_st.y, full.texture_st.y);
        if (skin.skin == Skin::window) ++windows;
      }
    }
    EXPECT_GT(windows, 100);  // the grid crosses the windows
  }
}

}  // namespace
}  // namespace urbanray::materials
