// `urbanray import cityjson|raster`: the scene written refers to the data and loads into the
// same buildings as the data given alone, with the site and the ground written out.
#include "scene/city_import.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/atomic_file.h"
#include "core/input_error.h"
#include "mesh/mesh.h"
#include "scene/scene_loader.h"

namespace urbanray::scene {
namespace {

TEST(CityImport, TheSmallCitysSceneLoadsIntoTheModelsBuildings) {
  const std::filesystem::path model = URBANRAY_EXAMPLES_DIR "/small-city/small-city.city.json";
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / "urbanray-city-import" / "scenes";
  std::filesystem::create_directories(folder);
  const std::filesystem::path scene_path = folder / "small-city.xml";
  const std::string text = import_city_as_scene_xml(model, CityModelFormat::city_json, scene_path);
  write_file_atomically(scene_path, text);
  EXPECT_NE(text.find("<city file=\""), std::string::npos) << text;
  EXPECT_NE(text.find("<location latitude_deg=\"57.69"), std::string::npos) << text;
  EXPECT_NE(text.find("utc_offset_h=\"1\""), std::string::npos) << text;

  std::vector<std::string> warnings;
  const Scene imported = load_scene(scene_path, warnings);
  const Scene alone = load_scene(model, warnings);
  ASSERT_EQ(imported.buildings.size(), alone.buildings.size());
  EXPECT_EQ(imported.georeference.origin_m, alone.georeference.origin_m);
  ASSERT_TRUE(imported.ground && alone.ground);
  EXPECT_NEAR(imported.ground->x0_m, alone.ground->x0_m, 1e-3);
  EXPECT_NEAR(imported.ground->y1_m, alone.ground->y1_m, 1e-3);
  EXPECT_NEAR(mesh::build_mesh(imported).shared_walls.hidden_area_m2,
              mesh::build_mesh(alone).shared_walls.hidden_area_m2, 1e-9);
  std::filesystem::remove_all(folder.parent_path());
}

TEST(CityImport, AModelOfAnotherFormatIsRefusedSayingWhatItLooksLike) {
  const std::filesystem::path model = URBANRAY_EXAMPLES_DIR "/small-city/small-city.city.json";
  try {
    import_city_as_scene_xml(model, CityModelFormat::city_gml, "scene.xml");
    FAIL() << "imported";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("not a CityGML model: the file looks like a CityJSON"),
              std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace urbanray::scene
