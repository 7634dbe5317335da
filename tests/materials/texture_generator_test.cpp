// The texture generator (tools/texture_generator) against the PNGs committed under
// resources/building_types: regenerating gives the same pixels, the window maps use only the
// four map colours with the shapes the type.xml tables expect, and base textures tile.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <pugixml.hpp>
#include <string>
#include <vector>

#include "materials/image.h"
#include "texture_generator/noise.h"
#include "texture_generator/surface_textures.h"
#include "texture_generator/type_textures.h"

namespace urbanray::texture_generator {
namespace {

using materials::Image;
using materials::Rgb8;

const std::filesystem::path& shipped_types_folder() {
  static const std::filesystem::path folder =
      std::filesystem::path(URBANRAY_SOURCE_RESOURCE_DIR) / "building_types";
  return folder;
}

constexpr Rgb8 kRed{255, 0, 0}, kBlack{0, 0, 0}, kWhite{255, 255, 255}, kBlue{0, 0, 255};

std::string describe(Rgb8 c) {
  return "(" + std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b) + ")";
}

// "" when the images are equal, else where they first differ.
std::string first_difference(const Image& expected, const Image& actual) {
  if (expected.width() != actual.width() || expected.height() != actual.height()) {
    return "size " + std::to_string(actual.width()) + " x " + std::to_string(actual.height()) +
           ", expected " + std::to_string(expected.width()) + " x " +
           std::to_string(expected.height());
  }
  for (int y = 0; y < expected.height(); ++y) {
    for (int x = 0; x < expected.width(); ++x) {
      if (!(expected.at(x, y) == actual.at(x, y))) {
        return "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") is " +
               describe(actual.at(x, y)) + ", committed " + describe(expected.at(x, y));
      }
    }
  }
  return "";
}

class TemporaryFolder {
 public:
  explicit TemporaryFolder(const std::string& name)
      : path_(std::filesystem::temp_directory_path() / ("urbanray_texture_test_" + name)) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TemporaryFolder() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

std::vector<std::string> recipe_names() {
  std::vector<std::string> names;
  for (const TextureRecipe& recipe : shipped_recipes()) names.push_back(recipe.name);
  return names;
}

class ShippedType : public ::testing::TestWithParam<std::string> {
 protected:
  const TextureRecipe& recipe() const {
    const TextureRecipe* found = find_recipe(GetParam());
    EXPECT_NE(found, nullptr);
    return *found;
  }
  std::filesystem::path committed(const std::string& file) const {
    return shipped_types_folder() / GetParam() / file;
  }
};

TEST_P(ShippedType, RegeneratingGivesTheCommittedPixels) {
  const TemporaryFolder folder(GetParam());
  write_textures(draw_textures(recipe()), folder.path());
  for (const std::string file : {"base.png", "window.png", "window_map.png"}) {
    const Image generated = Image::read(folder.path() / file);
    const Image shipped = Image::read(committed(file));
    EXPECT_EQ(first_difference(shipped, generated), "")
        << GetParam() << "/" << file << " differs from the generator's output; regenerate "
        << "it (docs/textures.md)";
  }
}

TEST_P(ShippedType, ImagesHaveTheDocumentedSizes) {
  const Image base = Image::read(committed("base.png"));
  EXPECT_EQ(base.width(), 256);
  EXPECT_EQ(base.height(), 256);
  const Image window = Image::read(committed("window.png"));
  const Image map = Image::read(committed("window_map.png"));
  EXPECT_EQ(window.width(), 128);
  EXPECT_EQ(window.height(), window_height_pixels(recipe().window));
  EXPECT_EQ(map.width(), window.width());
  EXPECT_EQ(map.height(), window.height());
}

TEST_P(ShippedType, WindowMapUsesOnlyTheFourMapColours) {
  const Image map = Image::read(committed("window_map.png"));
  const std::array<Rgb8, 4> allowed = {kRed, kBlack, kWhite, kBlue};
  int glass_texels = 0;
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      const Rgb8 c = map.at(x, y);
      ASSERT_NE(std::find(allowed.begin(), allowed.end(), c), allowed.end())
          << GetParam() << ": pixel (" << x << ", " << y << ") is " << describe(c);
      if (c == kRed) ++glass_texels;
    }
  }
  EXPECT_GT(glass_texels, 0) << GetParam() << ": every shipped window has glass";
}

// The window's proportions are the type's: type.xml's window size (written by hand) and the
// recipe's agree, so the window texture is not squashed when stretched over a window.
TEST_P(ShippedType, WindowSizeMatchesTypeXml) {
  pugi::xml_document document;
  ASSERT_TRUE(document.load_file(committed("type.xml").c_str())) << committed("type.xml");
  const pugi::xml_node wall = document.child("building_type").child("wall");
  EXPECT_DOUBLE_EQ(wall.attribute("window_width_m").as_double(), recipe().window.width_m);
  EXPECT_DOUBLE_EQ(wall.attribute("window_height_m").as_double(), recipe().window.height_m);
  const pugi::xml_node tile = document.child("building_type").child("base_texture");
  EXPECT_DOUBLE_EQ(tile.attribute("width_m").as_double(), kTileMetres);
  EXPECT_DOUBLE_EQ(tile.attribute("height_m").as_double(), kTileMetres);
}

// Seamless tiling: the wall skin is periodic over one tile, so the tile's last column runs on
// into its first. Points from a fixed hash sequence.
TEST_P(ShippedType, WallSkinRepeatsEveryTile) {
  for (std::uint32_t i = 0; i < 300; ++i) {
    const Vec2 p{kTileMetres * unit_interval(hash32(2 * i + 1)),
                 kTileMetres * unit_interval(hash32(2 * i + 2))};
    const Colour c = recipe().wall(p);
    for (const Vec2 shift :
         {Vec2{kTileMetres, 0.0}, Vec2{0.0, kTileMetres}, Vec2{-kTileMetres, 3.0 * kTileMetres}}) {
      const Colour shifted = recipe().wall(p + shift);
      EXPECT_NEAR(shifted.r, c.r, 1e-9) << GetParam() << " at " << p.x << ", " << p.y;
      EXPECT_NEAR(shifted.g, c.g, 1e-9);
      EXPECT_NEAR(shifted.b, c.b, 1e-9);
    }
  }
}

// Tests named by type, e.g. TextureGenerator/ShippedType.WindowMapUsesOnlyTheFourMapColours/Mud.
std::string type_name(const ::testing::TestParamInfo<std::string>& param) { return param.param; }
INSTANTIATE_TEST_SUITE_P(TextureGenerator, ShippedType, ::testing::ValuesIn(recipe_names()),
                         type_name);

TEST(TextureGenerator, ShipsTheFourteenTypesWithTheirFolders) {
  const std::vector<std::string> expected = {
      "CheckBoard",      "ConcreteType1",  "ConcreteType2",
      "DarkConcrete",    "European",       "GlassCurtainWall",
      "HalfAndHalf",     "Marble",         "Mud",
      "RedBrickType1",   "RedBrickType2",  "RoundWindows",
      "SkyscraperType1", "SkyscraperType2"};
  EXPECT_EQ(recipe_names(), expected);
  for (const std::string& name : expected) {
    EXPECT_TRUE(std::filesystem::exists(shipped_types_folder() / name / "type.xml")) << name;
  }
  EXPECT_EQ(find_recipe("Office"), nullptr);
}

Image committed_map(const std::string& type) {
  return Image::read(shipped_types_folder() / type / "window_map.png");
}

TEST(TextureGenerator, RoundWindowIsRoundInItsMap) {
  const Image map = committed_map("RoundWindows");
  EXPECT_EQ(map.at(0, 0), kWhite);
  EXPECT_EQ(map.at(map.width() - 1, 0), kWhite);
  EXPECT_EQ(map.at(0, map.height() - 1), kWhite);
  EXPECT_EQ(map.at(map.width() - 1, map.height() - 1), kWhite);
  EXPECT_EQ(map.nearest(0.5, 0.5), kRed);
  // On the horizontal diameter: wall at the edge, then the ring frame, then glass. The disc
  // has radius 0.75 - 0.05 = 0.70 m of the 1.5 m window (0.4667 of its width), the ring 8 cm.
  EXPECT_EQ(map.nearest(0.5 - 0.48, 0.5), kWhite);
  EXPECT_EQ(map.nearest(0.5 - 0.45, 0.5), kBlack);
  EXPECT_EQ(map.nearest(0.5 - 0.40, 0.5), kRed);
  // Along the diagonal, the corner beyond the disc is wall.
  EXPECT_EQ(map.nearest(0.5 + 0.34, 0.5 + 0.34), kWhite);
}

TEST(TextureGenerator, CheckBoardWindowIsAllGlass) {
  const Image map = committed_map("CheckBoard");
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) ASSERT_EQ(map.at(x, y), kRed) << x << ", " << y;
  }
}

TEST(TextureGenerator, HalfAndHalfWindowIsGlassAboveWallBelow) {
  const Image map = committed_map("HalfAndHalf");
  ASSERT_EQ(map.height() % 2, 0);
  for (int y = 0; y < map.height(); ++y) {
    const Rgb8 expected = y < map.height() / 2 ? kRed : kWhite;  // y counts down from the top
    for (int x = 0; x < map.width(); ++x) ASSERT_EQ(map.at(x, y), expected) << x << ", " << y;
  }
}

TEST(TextureGenerator, GlassCurtainWallHasASpandrelInItsBottomQuarter) {
  const Image map = committed_map("GlassCurtainWall");
  EXPECT_EQ(map.nearest(0.5, 0.1), kBlue);
  EXPECT_EQ(map.nearest(0.5, 0.2), kBlue);
  EXPECT_EQ(map.nearest(0.5, 0.25), kBlack);  // the transom between spandrel and glass
  EXPECT_EQ(map.nearest(0.5, 0.3), kRed);
  EXPECT_EQ(map.nearest(0.5, 0.9), kRed);
  EXPECT_EQ(map.nearest(0.0, 0.5), kBlack);  // the frame round it
}

TEST(TextureGenerator, FramedWindowsHaveTheirMullions) {
  // RedBrickType1: a cross mullion, so the centre is frame and the four pane centres glass.
  const Image cross = committed_map("RedBrickType1");
  EXPECT_EQ(cross.nearest(0.5, 0.5), kBlack);
  for (const double s : {0.25, 0.75}) {
    for (const double t : {0.25, 0.75}) EXPECT_EQ(cross.nearest(s, t), kRed) << s << ", " << t;
  }
  EXPECT_EQ(cross.at(0, 0), kBlack);  // the frame
  // European: the shutters at both sides are frame colour.
  const Image shutters = committed_map("European");
  EXPECT_EQ(shutters.nearest(0.05, 0.5), kBlack);
  EXPECT_EQ(shutters.nearest(0.95, 0.5), kBlack);
  EXPECT_EQ(shutters.nearest(0.35, 0.3), kRed);
  // Marble: an arched window, wall in the corners above the arch.
  const Image arch = committed_map("Marble");
  EXPECT_EQ(arch.at(0, 0), kWhite);
  EXPECT_EQ(arch.at(arch.width() - 1, 0), kWhite);
  EXPECT_EQ(arch.at(0, arch.height() - 1), kBlack);
  EXPECT_EQ(arch.nearest(0.3, 0.9), kRed);
}

TEST(TextureGenerator, DrawingIsDeterministic) {
  const TextureRecipe* recipe = find_recipe("Mud");
  ASSERT_NE(recipe, nullptr);
  const TypeTextures first = draw_textures(*recipe);
  const TypeTextures second = draw_textures(*recipe);
  EXPECT_EQ(first_difference(first.base, second.base), "");
  EXPECT_EQ(first_difference(first.window, second.window), "");
  EXPECT_EQ(first_difference(first.window_map, second.window_map), "");
}

// The ground and roof textures (resources/surface_textures/<material>.png).
class ShippedSurface : public ::testing::TestWithParam<std::string> {
 protected:
  const SurfaceTextureRecipe& recipe() const {
    const auto& recipes = shipped_surface_recipes();
    const auto found =
        std::find_if(recipes.begin(), recipes.end(),
                     [&](const SurfaceTextureRecipe& r) { return r.material == GetParam(); });
    EXPECT_NE(found, recipes.end());
    return *found;
  }
};

std::vector<std::string> surface_materials() {
  std::vector<std::string> names;
  for (const SurfaceTextureRecipe& recipe : shipped_surface_recipes())
    names.push_back(recipe.material);
  return names;
}

TEST_P(ShippedSurface, RegeneratingGivesTheCommittedPixels) {
  const TemporaryFolder folder("surface_" + GetParam());
  write_surface_texture(recipe(), folder.path());
  const std::string file = GetParam() + ".png";
  const Image shipped =
      Image::read(std::filesystem::path(URBANRAY_SOURCE_RESOURCE_DIR) / "surface_textures" / file);
  EXPECT_EQ(shipped.width(), kSurfaceSizePixels);
  EXPECT_EQ(first_difference(shipped, Image::read(folder.path() / file)), "")
      << "surface_textures/" << file
      << " differs from the generator's output; regenerate it (docs/textures.md)";
}

TEST_P(ShippedSurface, SkinRepeatsEveryTile) {
  // Tiled over the ground, the texture has no seam: the skin is periodic over kTileMetres.
  for (const Vec2 p : {Vec2{0.13, 0.71}, Vec2{1.37, 0.05}, Vec2{0.97, 1.93}}) {
    const Colour a = recipe().skin(p);
    const Colour b = recipe().skin(p + Vec2{kTileMetres, -kTileMetres});
    EXPECT_NEAR(a.r, b.r, 1e-9);
    EXPECT_NEAR(a.g, b.g, 1e-9);
    EXPECT_NEAR(a.b, b.b, 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(TextureGenerator, ShippedSurface, ::testing::ValuesIn(surface_materials()),
                         type_name);

TEST(TextureGenerator, ShipsASurfaceTextureForTheDefaultGroundAndRoof) {
  const std::vector<std::string> names = surface_materials();
  for (const char* material : {"asphalt", "tar_paper", "grass", "concrete"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), material), names.end()) << material;
  }
  // Exactly the files the generator writes, so a stale texture cannot linger.
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(
           std::filesystem::path(URBANRAY_SOURCE_RESOURCE_DIR) / "surface_textures")) {
    if (entry.path().extension() == ".png") files.push_back(entry.path().stem().string());
  }
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, names);
}

}  // namespace
}  // namespace urbanray::texture_generator
