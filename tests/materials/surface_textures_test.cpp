// SurfaceTextures: one texture per ground or roof material, found on the search path by the
// material's name; the first root holding a material wins; a file named after no material
// is an error listing the known ones.
#include "materials/surface_textures.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/input_error.h"

namespace urbanray::materials {
namespace {

namespace fs = std::filesystem;

class Roots : public ::testing::Test {
 protected:
  void SetUp() override {
    base_ = fs::temp_directory_path() /
            ("urbanray_surface_textures_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(base_);
    fs::create_directories(base_ / "first");
    fs::create_directories(base_ / "second");
  }
  void TearDown() override { fs::remove_all(base_); }
  fs::path root(const char* name) const { return base_ / name; }

 private:
  fs::path base_;
};

MaterialId id(const char* name) { return *MaterialCatalog::builtin().find(name); }

TEST_F(Roots, TheFirstRootWithAMaterialsTextureWins) {
  Image(4, 4, {10, 20, 30}).write_png(root("first") / "asphalt.png");
  Image(8, 8, {200, 200, 200}).write_png(root("second") / "asphalt.png");
  Image(2, 2, {0, 128, 0}).write_png(root("second") / "grass.png");
  const SurfaceTextures textures = SurfaceTextures::scan(
      {root("first"), root("missing"), root("second")}, MaterialCatalog::builtin());
  EXPECT_EQ(textures.size(), 2u);
  ASSERT_NE(textures.texture_of(id("asphalt")), nullptr);
  EXPECT_EQ(textures.texture_of(id("asphalt"))->width(), 4);
  EXPECT_EQ(textures.texture_of(id("grass"))->at(0, 0), (Rgb8{0, 128, 0}));
  EXPECT_EQ(textures.texture_of(id("tar_paper")), nullptr);
}

TEST_F(Roots, AFileNamedAfterNoMaterialIsAnErrorListingTheKnownOnes) {
  Image(2, 2).write_png(root("first") / "asfalt.png");
  try {
    (void)SurfaceTextures::scan({root("first")}, MaterialCatalog::builtin());
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("asfalt.png"), std::string::npos) << message;
    EXPECT_NE(message.find("known: asphalt, "), std::string::npos) << message;
  }
}

TEST_F(Roots, OtherFilesAreIgnored) {
  std::ofstream(root("first") / "README.md") << "photographs go here\n";
  EXPECT_EQ(SurfaceTextures::scan({root("first")}, MaterialCatalog::builtin()).size(), 0u);
}

TEST(SurfaceTextures, TheShippedOnesCoverTheDefaultGroundAndRoof) {
  const SurfaceTextures& textures = SurfaceTextures::standard();
  EXPECT_NE(textures.texture_of(MaterialCatalog::builtin().default_ground()), nullptr);
  EXPECT_NE(textures.texture_of(MaterialCatalog::builtin().default_roof()), nullptr);
}

}  // namespace
}  // namespace urbanray::materials
