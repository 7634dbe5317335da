// `urbanray import quic`: the written scene is valid, holds the ground and buildings worked
// out by hand, and loads back to exactly the buildings that <buildings quic="..."/> gives.
#include "scene/quic_import.h"

#include <gtest/gtest.h>

#include <cmath>

#include "scene/scene_loader.h"
#include "scene_test_support.h"

namespace urbanray::scene {
namespace {

using testing::TempDir;
using testing::throws_input_error;

const std::string kFixture = URBANRAY_TEST_DATA_DIR "/scene/QU_buildings.inp";
const std::string kQuicScene = URBANRAY_TEST_DATA_DIR "/scene/quic_scene.xml";

void expect_same_buildings(const std::vector<Building>& a, const std::vector<Building>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE("building " + std::to_string(a[i].id));
    EXPECT_EQ(a[i].id, b[i].id);
    EXPECT_EQ(a[i].footprint_m, b[i].footprint_m);  // bit for bit
    EXPECT_EQ(a[i].base_height_m, b[i].base_height_m);
    EXPECT_EQ(a[i].height_m, b[i].height_m);
    EXPECT_EQ(a[i].roof_u_axis_deg, b[i].roof_u_axis_deg);
    EXPECT_EQ(a[i].wall_material, b[i].wall_material);
    EXPECT_EQ(a[i].roof_material, b[i].roof_material);
  }
}

TEST(QuicImport, RoundTripsToTheSameBuildings) {
  const TempDir dir;
  const std::string xml = import_quic_as_scene_xml(kFixture);
  std::vector<std::string> warnings;
  const Scene imported = load_scene(dir.write("imported.xml", xml), warnings);
  EXPECT_TRUE(warnings.empty());  // the canopy was left out of the written scene

  // The QUIC buildings as <buildings quic="..."> reads them (after the explicit building 10).
  Scene referenced = load_scene(kQuicScene, warnings);
  ASSERT_EQ(referenced.buildings.size(), 5u);
  EXPECT_EQ(referenced.buildings[0].id, 10);
  referenced.buildings.erase(referenced.buildings.begin());
  expect_same_buildings(imported.buildings, referenced.buildings);
}

TEST(QuicImport, WritesDefaultsAndAGroundCoveringTheBuildings) {
  const TempDir dir;
  const Scene scene = load_scene(dir.write("imported.xml", import_quic_as_scene_xml(kFixture)));
  EXPECT_EQ(scene.name, "QU_buildings");
  EXPECT_EQ(scene.location.latitude_deg, 0.0);
  EXPECT_EQ(scene.location.longitude_deg, 0.0);
  EXPECT_EQ(scene.location.utc_offset_h, 0.0);
  EXPECT_EQ(scene.location.elevation_m, 0.0);
  EXPECT_EQ(scene.settings.patch_size_m, 1.0);
  EXPECT_EQ(scene.settings.seed, 1u);
  // Footprints span x 0 (building 3) .. 210 (building 5), y 15 (building 1) .. 140
  // (building 5); the tallest top is building 2's, 2 + 20 = 22 m.
  ASSERT_TRUE(scene.ground.has_value());
  EXPECT_EQ(scene.ground->x0_m, -22.0);
  EXPECT_EQ(scene.ground->y0_m, -7.0);
  EXPECT_EQ(scene.ground->x1_m, 232.0);
  EXPECT_EQ(scene.ground->y1_m, 162.0);
  ASSERT_EQ(scene.buildings.size(), 4u);
  EXPECT_EQ(scene.buildings[0].footprint_m,
            (std::vector<Vec2>{{10, 15}, {40, 15}, {40, 25}, {10, 25}}));
}

TEST(QuicImport, WritesBoxesAsAttributesAndPolygonsAsFootprints) {
  const std::string xml = import_quic_as_scene_xml(kFixture);
  EXPECT_NE(
      xml.find("<building id=\"1\" x_m=\"10\" y_m=\"15\" length_m=\"30\" width_m=\"10\" "
               "height_m=\"15\" rotation_deg=\"0\" base_height_m=\"0\" material=\"red_brick\" "
               "roof_material=\"tar_paper\" />"),
      std::string::npos)
      << xml;
  EXPECT_NE(
      xml.find("<building id=\"3\" height_m=\"10\" base_height_m=\"0\" material=\"red_brick\" "
               "roof_material=\"tar_paper\">"),
      std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<footprint>10,60 10,70 20,70 20,80 0,80 0,60</footprint>"), std::string::npos)
      << xml;
  EXPECT_NE(xml.find("1 canopy building(s) (vegetation) skipped"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<!-- QUIC building 5 is elliptical: written as its bounding box. -->"),
            std::string::npos)
      << xml;
  EXPECT_EQ(xml.find("id=\"4\""), std::string::npos) << xml;
}

TEST(QuicImport, BadFilesReportTheirLocation) {
  const TempDir dir;
  const auto inp = dir.write("QU_buildings.inp", "!QUIC 4.0\n");
  EXPECT_TRUE(throws_input_error([&] { import_quic_as_scene_xml(inp); }, inp.string(), 1, 7,
                                 "unsupported QUIC version '4.0'; supported: 5.92, 6.01, 6.1"));
  const std::string missing = (dir.path() / "none.inp").string();
  EXPECT_TRUE(
      throws_input_error([&] { import_quic_as_scene_xml(missing); }, missing, 0, 0,
                         "cannot read the QUIC buildings file: no such file or no permission"));
}

TEST(QuicImport, DuplicateBuildingNumbersAreAnError) {
  const TempDir dir;
  const std::string block =
      "1\t\t\t!Group ID\n1\t\t\t!Geometry\n1\t\t\t!Type\n5\t\t\t!Height\n0\t\t\t!Zfo\n0\t\t\t!cx\n"
      "0\t\t\t!cy\n0\t\t\t!Xfo\n0\t\t\t!Yfo\n4\t\t\t!Length\n4\t\t\t!Width\n0\t\t\t!Rotation\n";
  const auto inp = dir.write(
      "QU_buildings.inp", "!QUIC 6.1\n0.1\n2\n0\n!Start Building 1\n" + block +
                              "!End Building 1\n!Start Building 1\n" + block + "!End Building 1\n");
  EXPECT_TRUE(throws_input_error(
      [&] { import_quic_as_scene_xml(inp); }, inp.string(), 19, 1,
      "QUIC building 1: duplicate building number (first defined at " + inp.string() + ":5:1)"));
}

}  // namespace
}  // namespace urbanray::scene
