// Valid scene files: every field of the full example, the defaults, and the bundled examples.
#include "scene/scene_loader.h"

#include <gtest/gtest.h>

#include <cmath>

#include "materials/building_type_registry.h"
#include "materials/material_catalog.h"
#include "scene_test_support.h"

namespace urbanray::scene {
namespace {

using testing::scene_with;
using testing::TempDir;

const std::string kDataDir = URBANRAY_TEST_DATA_DIR "/scene";
const std::string kExamplesDir = URBANRAY_TEST_DATA_DIR "/../../examples";

materials::MaterialId material(std::string_view name) {
  return *materials::MaterialCatalog::builtin().find(name);
}

TEST(SceneLoader, ReadsEveryFieldOfTheFullExample) {
  const std::string path = kDataDir + "/full.xml";
  const Scene scene = load_scene(path);

  EXPECT_EQ(scene.name, "two-buildings");
  EXPECT_EQ(scene.source_path, path);
  EXPECT_EQ(scene.location.latitude_deg, 57.70);
  EXPECT_EQ(scene.location.longitude_deg, 11.97);
  EXPECT_EQ(scene.location.utc_offset_h, 1.0);
  EXPECT_EQ(scene.location.elevation_m, 12.0);
  EXPECT_EQ(scene.settings.patch_size_m, 1.0);
  EXPECT_EQ(scene.settings.seed, 1u);

  ASSERT_TRUE(scene.ground.has_value());
  EXPECT_EQ(scene.ground->material, material("asphalt"));
  EXPECT_EQ(scene.ground->x0_m, -50.0);
  EXPECT_EQ(scene.ground->y0_m, -50.0);
  EXPECT_EQ(scene.ground->x1_m, 50.0);
  EXPECT_EQ(scene.ground->y1_m, 50.0);
  EXPECT_EQ(scene.ground->where.to_string(), path + ":4:3");

  ASSERT_EQ(scene.buildings.size(), 2u);
  const Building& box = scene.buildings[0];
  EXPECT_EQ(box.id, 1);
  EXPECT_EQ(box.footprint_m, (std::vector<Vec2>{{0, 0}, {20, 0}, {20, 10}, {0, 10}}));
  EXPECT_EQ(box.base_height_m, 0.0);
  EXPECT_EQ(box.height_m, 30.0);
  EXPECT_EQ(box.top_m(), 30.0);
  EXPECT_EQ(box.roof_u_axis_deg, 0.0);
  EXPECT_EQ(box.wall_material, material("red_brick"));
  EXPECT_EQ(box.roof_material, material("tar_paper"));
  EXPECT_EQ(box.where.to_string(), path + ":6:5");

  const Building& footprint = scene.buildings[1];
  EXPECT_EQ(footprint.id, 2);
  EXPECT_EQ(footprint.footprint_m, (std::vector<Vec2>{{30, 0}, {50, 0}, {50, 15}, {30, 15}}));
  EXPECT_EQ(footprint.height_m, 12.0);
  EXPECT_EQ(footprint.base_height_m, 0.0);
  EXPECT_EQ(footprint.roof_u_axis_deg, 0.0);
  EXPECT_EQ(footprint.wall_material, material("red_brick"));
  EXPECT_EQ(footprint.roof_material, material("tar_paper"));
  EXPECT_EQ(footprint.where.to_string(), path + ":8:5");

  ASSERT_EQ(scene.surfaces.size(), 1u);
  EXPECT_EQ(scene.surfaces[0].name, "plate");
  EXPECT_EQ(scene.surfaces[0].material, material("black"));
  EXPECT_EQ(scene.surfaces[0].polygon_m,
            (std::vector<Vec3>{{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}));
  EXPECT_EQ(scene.surfaces[0].where.to_string(), path + ":11:5");

  ASSERT_EQ(scene.sensors.size(), 2u);
  EXPECT_EQ(scene.sensors[0].name, "station");
  EXPECT_EQ(scene.sensors[0].position_m, (Vec3{5, -5, 1.1}));
  EXPECT_EQ(scene.sensors[0].type, SensorType::six_directional);
  EXPECT_EQ(scene.sensors[0].where.to_string(), path + ":14:5");
  EXPECT_EQ(scene.sensors[1].name, "wall");
  EXPECT_EQ(scene.sensors[1].position_m, (Vec3{5, -0.01, 10}));
  EXPECT_EQ(scene.sensors[1].type, SensorType::plane);
  EXPECT_EQ(scene.sensors[1].normal, (Vec3{0, -1, 0}));
}

TEST(SceneLoader, AppliesTheDocumentedDefaults) {
  const TempDir dir;
  const auto file = dir.write(
      "s.xml", scene_with("  <ground x0_m=\"0\" y0_m=\"0\" x1_m=\"1\" y1_m=\"1\"/>\n"
                          "  <buildings>\n"
                          "    <building id=\"0\" x_m=\"1\" y_m=\"2\" length_m=\"3\" width_m=\"4\" "
                          "height_m=\"5\"/>\n"
                          "  </buildings>\n"
                          "  <surfaces><surface name=\"s\"><polygon>0,0,0 1,0,0 0,1,0</polygon>"
                          "</surface></surfaces>\n"
                          "  <sensors><sensor name=\"p\" x_m=\"0\" y_m=\"0\" z_m=\"0\"/>"
                          "<sensor name=\"n\" x_m=\"0\" y_m=\"0\" z_m=\"0\" normal=\"0 0 -2\"/>"
                          "</sensors>\n"));
  const Scene scene = load_scene(file);
  EXPECT_EQ(scene.location.latitude_deg, 0.0);
  EXPECT_EQ(scene.location.longitude_deg, 0.0);
  EXPECT_EQ(scene.location.utc_offset_h, 0.0);
  EXPECT_EQ(scene.location.elevation_m, 0.0);
  EXPECT_EQ(scene.settings.patch_size_m, 1.0);
  EXPECT_EQ(scene.settings.seed, 1u);
  EXPECT_EQ(scene.ground->material, material("asphalt"));
  ASSERT_EQ(scene.buildings.size(), 1u);
  EXPECT_EQ(scene.buildings[0].id, 0);
  EXPECT_EQ(scene.buildings[0].base_height_m, 0.0);
  EXPECT_EQ(scene.buildings[0].roof_u_axis_deg, 0.0);
  EXPECT_EQ(scene.buildings[0].footprint_m, (std::vector<Vec2>{{1, 2}, {4, 2}, {4, 6}, {1, 6}}));
  EXPECT_EQ(scene.buildings[0].wall_material, material("red_brick"));
  EXPECT_EQ(scene.buildings[0].roof_material, material("tar_paper"));
  EXPECT_EQ(scene.surfaces[0].material, material("concrete"));
  EXPECT_EQ(scene.sensors[0].type, SensorType::plane);
  EXPECT_EQ(scene.sensors[0].normal, (Vec3{0, 0, 1}));
  EXPECT_EQ(scene.sensors[1].normal, (Vec3{0, 0, -1}));  // normalised
}

TEST(SceneLoader, AnEmptySceneHasNoGroundAndNothingInIt) {
  const TempDir dir;
  const Scene scene = load_scene(dir.write("s.xml", "<scene version=\"1\" name=\"empty\"/>"));
  EXPECT_EQ(scene.name, "empty");
  EXPECT_FALSE(scene.ground.has_value());
  EXPECT_TRUE(scene.buildings.empty());
  EXPECT_TRUE(scene.surfaces.empty());
  EXPECT_TRUE(scene.sensors.empty());
}

TEST(SceneLoader, RotatedBoxCornersFollowTheDocumentedFormula) {
  const TempDir dir;
  const auto file = dir.write(
      "s.xml",
      scene_with("  <buildings>\n"
                 "    <building id=\"1\" x_m=\"10\" y_m=\"5\" length_m=\"4\" width_m=\"2\" "
                 "height_m=\"3\" rotation_deg=\"90\" base_height_m=\"1.5\"/>\n"
                 "    <building id=\"2\" x_m=\"0\" y_m=\"0\" length_m=\"2\" width_m=\"1\" "
                 "height_m=\"3\" rotation_deg=\"30\"/>\n"
                 "  </buildings>\n"));
  const Scene scene = load_scene(file);
  // 90 degrees: e_L = (0, 1), e_W = (-1, 0), exactly.
  EXPECT_EQ(scene.buildings[0].footprint_m, (std::vector<Vec2>{{10, 5}, {10, 9}, {8, 9}, {8, 5}}));
  EXPECT_EQ(scene.buildings[0].roof_u_axis_deg, 90.0);
  EXPECT_EQ(scene.buildings[0].base_height_m, 1.5);
  EXPECT_EQ(scene.buildings[0].top_m(), 4.5);
  // 30 degrees: e_L = (sqrt(3)/2, 1/2), e_W = (-1/2, sqrt(3)/2).
  const double s3 = std::sqrt(3.0);
  const std::vector<Vec2> expected{{0, 0}, {s3, 1}, {s3 - 0.5, 1 + s3 / 2}, {-0.5, s3 / 2}};
  const auto& corners = scene.buildings[1].footprint_m;
  ASSERT_EQ(corners.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(corners[i].x, expected[i].x, 1e-12) << "corner " << i;
    EXPECT_NEAR(corners[i].y, expected[i].y, 1e-12) << "corner " << i;
  }
  EXPECT_EQ(scene.buildings[1].roof_u_axis_deg, 30.0);
}

TEST(SceneLoader, ClockwiseFootprintsAreStoredCounterClockwiseWithoutRepeats) {
  const TempDir dir;
  // Clockwise, with a doubled point and the closing point repeated.
  const auto file =
      dir.write("s.xml", scene_with("  <buildings><building id=\"1\" height_m=\"3\">"
                                    "<footprint>0,0 0,10 0,10 10,10 10,0 0,0</footprint></building>"
                                    "</buildings>\n"));
  const Scene scene = load_scene(file);
  EXPECT_EQ(scene.buildings[0].footprint_m,
            (std::vector<Vec2>{{10, 0}, {10, 10}, {0, 10}, {0, 0}}));
}

TEST(SceneLoader, ConcaveFootprintsAreKept) {
  const TempDir dir;
  const auto file =
      dir.write("s.xml", scene_with("  <buildings><building id=\"1\" height_m=\"3\"><footprint>\n"
                                    "    0,0 3,0 3,1 1,1 1,3 0,3\n"
                                    "  </footprint></building></buildings>\n"));
  EXPECT_EQ(load_scene(file).buildings[0].footprint_m,
            (std::vector<Vec2>{{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}}));
}

TEST(SceneLoader, SurfacesKeepTheirVertexOrder) {
  const TempDir dir;
  // Clockwise seen from above: the front faces down, and stays so.
  const auto file = dir.write(
      "s.xml",
      scene_with("  <surfaces><surface name=\"down\"><polygon>0,0,2 0,1,2 1,1,2 1,0,2 0,0,2"
                 "</polygon></surface>\n"
                 "  <surface name=\"wall\"><polygon>0,0,0 1,0,0 1,0,1 0,0,1</polygon>"
                 "</surface></surfaces>\n"));
  const Scene scene = load_scene(file);
  EXPECT_EQ(scene.surfaces[0].polygon_m,
            (std::vector<Vec3>{{0, 0, 2}, {0, 1, 2}, {1, 1, 2}, {1, 0, 2}}));
  EXPECT_EQ(scene.surfaces[1].polygon_m.size(), 4u);
}

TEST(SceneLoader, SensorsOnABuildingsSurfaceOrOutsideAreFine) {
  const TempDir dir;
  const auto file = dir.write(
      "s.xml",
      scene_with("  <buildings><building id=\"1\" x_m=\"0\" y_m=\"0\" length_m=\"10\" "
                 "width_m=\"10\" height_m=\"10\" base_height_m=\"2\"/></buildings>\n"
                 "  <sensors>\n"
                 "    <sensor name=\"on_wall\" x_m=\"5\" y_m=\"0\" z_m=\"5\" normal=\"0 -1 0\"/>\n"
                 "    <sensor name=\"on_roof\" x_m=\"5\" y_m=\"5\" z_m=\"12\"/>\n"
                 "    <sensor name=\"under\" x_m=\"5\" y_m=\"5\" z_m=\"1\"/>\n"
                 "    <sensor name=\"above\" x_m=\"5\" y_m=\"5\" z_m=\"12.5\"/>\n"
                 "  </sensors>\n"));
  EXPECT_EQ(load_scene(file).sensors.size(), 4u);
}

TEST(SceneLoader, ReadsAnXmlDeclarationCommentsAndWindowsLineEnds) {
  const TempDir dir;
  const auto file =
      dir.write("s.xml",
                "\xEF\xBB\xBF<?xml version=\"1.0\" encoding=\"UTF-8\"?>\r\n<!-- c -->\r\n"
                "<scene version=\"1\" name=\"crlf\">\r\n"
                "  <settings patch_size_m=\" 2.5 \" seed=\"42\"/>\r\n"
                "  <buildings><building id=\"1\" height_m=\"3\"><footprint>0,0\r\n1,0\r\n"
                "<!-- split -->0,1</footprint></building></buildings>\r\n"
                "</scene>\r\n");
  const Scene scene = load_scene(file);
  EXPECT_EQ(scene.settings.patch_size_m, 2.5);
  EXPECT_EQ(scene.settings.seed, 42u);
  EXPECT_EQ(scene.buildings[0].footprint_m, (std::vector<Vec2>{{0, 0}, {1, 0}, {0, 1}}));
  EXPECT_EQ(scene.buildings[0].where.to_string(), file.string() + ":5:14");
}

TEST(SceneLoader, BundledTwoBuildingsExampleLoads) {
  const Scene scene = load_scene(kExamplesDir + "/two-buildings/scene.xml");
  EXPECT_EQ(scene.name, "two-buildings");
  EXPECT_EQ(scene.buildings.size(), 2u);
  EXPECT_EQ(scene.surfaces.size(), 1u);
  EXPECT_EQ(scene.sensors.size(), 2u);
  // The ground covers both buildings.
  for (const Building& building : scene.buildings) {
    for (const Vec2& p : building.footprint_m) {
      EXPECT_GT(p.x, scene.ground->x0_m);
      EXPECT_LT(p.x, scene.ground->x1_m);
      EXPECT_GT(p.y, scene.ground->y0_m);
      EXPECT_LT(p.y, scene.ground->y1_m);
    }
  }
}

TEST(SceneLoader, BundledPseudoUrbanCityLoadsWithEveryBuildingTyped) {
  // examples/pseudo-urban/city.xml (scripts/make_pseudo_urban_city.py): 288 buildings, all
  // typed at random by <cityConfiguration>, skyscraper types only above 40 m.
  const Scene scene = load_scene(kExamplesDir + "/pseudo-urban/city.xml");
  ASSERT_EQ(scene.buildings.size(), 288u);
  ASSERT_TRUE(scene.city.has_value());
  EXPECT_EQ(scene.city->without_eligible_type, 0u);
  ASSERT_NE(scene.building_types, nullptr);
  for (const Building& building : scene.buildings) {
    ASSERT_TRUE(building.building_type.has_value()) << building.id;
    const std::string& name = scene.building_types->type(*building.building_type).name;
    if (name == "SkyscraperType1" || name == "GlassCurtainWall") {
      EXPECT_GE(building.height_m, 40.0) << building.id;
    }
  }
  EXPECT_EQ(scene.cameras.size(), 2u);
}

TEST(SceneLoader, BundledQuicExampleLoadsWithACanopyWarning) {
  std::vector<std::string> warnings;
  const Scene scene = load_scene(kExamplesDir + "/quic/scene.xml", warnings);
  EXPECT_EQ(scene.buildings.size(), 4u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], kExamplesDir +
                             "/quic/QU_buildings.inp: skipped 1 canopy building(s) "
                             "(Building Type 2, vegetation): urbanray models solid buildings only");
}

}  // namespace
}  // namespace urbanray::scene
