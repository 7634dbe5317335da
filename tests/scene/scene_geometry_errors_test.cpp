// Bad scene files, stage 3 (meaning): sizes, ranges, geometry, ids, names, materials, sensors
// and referenced files; each error's exact text and location.
#include <gtest/gtest.h>

#include <filesystem>

#include "scene/scene_loader.h"
#include "scene_test_support.h"

namespace urbanray::scene {
namespace {

using testing::scene_fails;
using testing::scene_with;
using testing::TempDir;
using testing::throws_input_error;

const std::string kDataDir = URBANRAY_TEST_DATA_DIR "/scene";
// The shipped resources/materials.xml's names, sorted (docs/materials.md).
const std::string kMaterials =
    "asphalt, black, clay_tile, clear_glass, concrete, dark_concrete, glass, granite, grass, "
    "gravel, ideal_reflector, light_concrete, limestone, marble, metal_roof, mud_brick, "
    "red_brick, slate, soil, steel, tar_paper, water, white, white_pigment, window_frame, wood";

// <buildings> holding one <building> on line 3 (its first attribute at column 15).
std::string one_building(const std::string& attributes, const std::string& content = "") {
  return scene_with("  <buildings>\n    <building " + attributes +
                    (content.empty() ? "/>" : ">" + content + "</building>") +
                    "\n  </buildings>\n");
}

TEST(SceneGeometryErrors, ZeroAndNegativeBuildingSizes) {
  const std::string box = " x_m=\"0\" y_m=\"0\" length_m=\"1\" width_m=\"1\"";
  EXPECT_TRUE(
      scene_fails(one_building("id=\"1\" height_m=\"-3\"" + box), 3, 22,
                  "<building height_m=\"-3\">: height_m must be a positive number of metres"));
  EXPECT_TRUE(
      scene_fails(one_building("id=\"1\" height_m=\"0\"" + box), 3, 22,
                  "<building height_m=\"0\">: height_m must be a positive number of metres"));
  EXPECT_TRUE(scene_fails(
      one_building("id=\"1\" length_m=\"0\" height_m=\"3\" x_m=\"0\" y_m=\"0\" width_m=\"1\""), 3,
      22, "<building length_m=\"0\">: length_m must be a positive number of metres"));
  EXPECT_TRUE(scene_fails(
      one_building("id=\"1\" width_m=\"-2\" height_m=\"3\" x_m=\"0\" y_m=\"0\" length_m=\"1\""), 3,
      22, "<building width_m=\"-2\">: width_m must be a positive number of metres"));
  EXPECT_TRUE(
      scene_fails(one_building("id=\"1\" base_height_m=\"-1\" height_m=\"3\"" + box), 3, 22,
                  "<building base_height_m=\"-1\">: base_height_m must be zero or a positive "
                  "number of metres"));
  EXPECT_TRUE(
      scene_fails(one_building("id=\"-1\" height_m=\"3\"" + box), 3, 15,
                  "<building id=\"-1\">: id must be a non-negative integer (at most 2147483647)"));
}

TEST(SceneGeometryErrors, ZeroAndNegativePatchSize) {
  EXPECT_TRUE(scene_fails(
      scene_with("  <settings patch_size_m=\"0\"/>\n"), 2, 13,
      "<settings patch_size_m=\"0\">: patch_size_m must be a positive number of metres"));
  EXPECT_TRUE(scene_fails(
      scene_with("  <settings patch_size_m=\"-1\"/>\n"), 2, 13,
      "<settings patch_size_m=\"-1\">: patch_size_m must be a positive number of metres"));
}

TEST(SceneGeometryErrors, EmptyOrInvertedGround) {
  EXPECT_TRUE(scene_fails(scene_with("  <ground x0_m=\"5\" y0_m=\"0\" x1_m=\"5\" y1_m=\"1\"/>\n"),
                          2, 29, "<ground x1_m=\"5\">: x1_m must be greater than x0_m (5)"));
  EXPECT_TRUE(scene_fails(scene_with("  <ground x0_m=\"0\" y0_m=\"0\" x1_m=\"1\" y1_m=\"-1\"/>\n"),
                          2, 38, "<ground y1_m=\"-1\">: y1_m must be greater than y0_m (0)"));
}

TEST(SceneGeometryErrors, LocationOutOfRange) {
  EXPECT_TRUE(
      scene_fails(scene_with("  <location latitude_deg=\"91\"/>\n"), 2, 13,
                  "<location latitude_deg=\"91\">: latitude_deg must be within [-90, 90] degrees"));
  EXPECT_TRUE(
      scene_fails(scene_with("  <location longitude_deg=\"-181\"/>\n"), 2, 13,
                  "<location longitude_deg=\"-181\">: longitude_deg must be within [-180, 180] "
                  "degrees"));
  EXPECT_TRUE(
      scene_fails(scene_with("  <location utc_offset_h=\"15\"/>\n"), 2, 13,
                  "<location utc_offset_h=\"15\">: utc_offset_h must be within [-12, 14] hours"));
}

TEST(SceneGeometryErrors, BoxAndFootprintMixedOrMissing) {
  EXPECT_TRUE(scene_fails(
      one_building("id=\"2\" height_m=\"3\" length_m=\"4\"", "<footprint>0,0 1,0 0,1</footprint>"),
      3, 5,
      "<building id=\"2\">: a building is either a box (x_m, y_m, length_m, "
      "width_m, rotation_deg) or a <footprint>, not both; found length_m and a "
      "<footprint>"));
  EXPECT_TRUE(
      scene_fails(one_building("id=\"2\" height_m=\"3\""), 3, 5,
                  "<building id=\"2\">: no geometry; expected either the box attributes x_m, "
                  "y_m, length_m, width_m or a <footprint> child"));
  EXPECT_TRUE(
      scene_fails(one_building("id=\"2\" height_m=\"3\" x_m=\"0\" y_m=\"0\" length_m=\"1\""), 3, 5,
                  "<building id=\"2\">: a box building needs x_m, y_m, length_m and width_m; "
                  "missing width_m (or give a <footprint> child instead)"));
}

TEST(SceneGeometryErrors, FootprintWithFewerThanThreeDistinctPoints) {
  EXPECT_TRUE(
      scene_fails(one_building("id=\"1\" height_m=\"3\"", "<footprint>0,0 1,0 0,0</footprint>"), 3,
                  35, "<footprint>: a footprint needs at least 3 distinct points, got 2"));
  EXPECT_TRUE(scene_fails(one_building("id=\"1\" height_m=\"3\"", "<footprint> </footprint>"), 3,
                          35, "<footprint>: a footprint needs at least 3 distinct points, got 0"));
}

TEST(SceneGeometryErrors, FootprintWithZeroArea) {
  EXPECT_TRUE(
      scene_fails(one_building("id=\"1\" height_m=\"3\"", "<footprint>0,0 1,0 2,0</footprint>"), 3,
                  35, "<footprint>: the footprint has zero area (its points lie on one line)"));
}

TEST(SceneGeometryErrors, SelfCrossingFootprint) {
  EXPECT_TRUE(scene_fails(
      one_building("id=\"1\" height_m=\"3\"", "<footprint>0,0 1,1 1,0 0,1</footprint>"), 3, 35,
      "<footprint>: the footprint intersects itself: edge 1 (0,0 -> 1,1) crosses "
      "edge 3 (1,0 -> 0,1); expected a simple polygon"));
  EXPECT_TRUE(scene_fails(
      one_building("id=\"1\" height_m=\"3\"", "<footprint>0,0 4,0 4,4 2,0 0,4</footprint>"), 3, 35,
      "<footprint>: the footprint intersects itself: edge 1 (0,0 -> 4,0) touches "
      "edge 3 (4,4 -> 2,0); expected a simple polygon"));
}

TEST(SceneGeometryErrors, DuplicateBuildingIds) {
  const TempDir dir;
  const auto file = dir.write("s.xml", scene_with("  <buildings>\n"
                                                  "    <building id=\"1\" height_m=\"3\" x_m=\"0\" "
                                                  "y_m=\"0\" length_m=\"1\" width_m=\"1\"/>\n"
                                                  "    <building id=\"1\" height_m=\"3\" x_m=\"5\" "
                                                  "y_m=\"0\" length_m=\"1\" width_m=\"1\"/>\n"
                                                  "  </buildings>\n"));
  EXPECT_TRUE(throws_input_error(
      [&] { load_scene(file); }, file.string(), 4, 5,
      "<building id=\"1\">: duplicate building id 1 (first defined at " + file.string() + ":3:5)"));
}

TEST(SceneGeometryErrors, DuplicateBuildingIdsBetweenQuicAndExplicit) {
  const TempDir dir;
  std::filesystem::copy_file(kDataDir + "/QU_buildings.inp", dir.path() / "QU_buildings.inp");
  const auto file =
      dir.write("s.xml", scene_with("  <buildings quic=\"QU_buildings.inp\">\n"
                                    "    <building id=\"3\" height_m=\"3\" x_m=\"500\" y_m=\"0\" "
                                    "length_m=\"1\" width_m=\"1\"/>\n"
                                    "  </buildings>\n"));
  // QUIC building 3 ("!Start Building 3" on line 33) comes after the explicit buildings.
  const std::string inp = (dir.path() / "QU_buildings.inp").string();
  EXPECT_TRUE(throws_input_error(
      [&] { load_scene(file); }, inp, 33, 1,
      "QUIC building 3: duplicate building id 3 (first defined at " + file.string() + ":3:5)"));
}

TEST(SceneGeometryErrors, SensorInsideABuilding) {
  const TempDir dir;
  const auto file =
      dir.write("s.xml", scene_with("  <buildings>\n"
                                    "    <building id=\"1\" height_m=\"10\" x_m=\"0\" y_m=\"0\" "
                                    "length_m=\"10\" width_m=\"10\"/>\n"
                                    "  </buildings>\n"
                                    "  <sensors>\n"
                                    "    <sensor name=\"in\" x_m=\"5\" y_m=\"5\" z_m=\"5\"/>\n"
                                    "  </sensors>\n"));
  EXPECT_TRUE(throws_input_error([&] { load_scene(file); }, file.string(), 6, 5,
                                 "<sensor name=\"in\">: the sensor at 5,5,5 is inside building 1 "
                                 "(defined at " +
                                     file.string() +
                                     ":3:5); expected a position outside "
                                     "every building or on its surface"));
}

TEST(SceneGeometryErrors, SensorTypeAndNormal) {
  EXPECT_TRUE(scene_fails(scene_with("  <sensors><sensor name=\"s\" x_m=\"0\" y_m=\"0\" z_m=\"0\" "
                                     "type=\"cube\"/></sensors>\n"),
                          2, 53,
                          "<sensor type=\"cube\">: unknown sensor type 'cube'; valid: plane, "
                          "six_directional"));
  EXPECT_TRUE(scene_fails(scene_with("  <sensors><sensor name=\"s\" x_m=\"0\" y_m=\"0\" z_m=\"-1\" "
                                     "type=\"six_directional\" normal=\"0 0 1\"/></sensors>\n"),
                          2, 77,
                          "<sensor normal=\"0 0 1\">: a six_directional sensor takes no "
                          "normal; remove it or use type=\"plane\""));
  EXPECT_TRUE(scene_fails(scene_with("  <sensors><sensor name=\"s\" x_m=\"0\" y_m=\"0\" z_m=\"0\" "
                                     "normal=\"0 0 0\"/></sensors>\n"),
                          2, 53, "<sensor normal=\"0 0 0\">: normal must be a nonzero vector"));
  // rotation_deg and posture belong to six-directional sensors.
  EXPECT_TRUE(scene_fails(scene_with("  <sensors><sensor name=\"s\" x_m=\"0\" y_m=\"0\" z_m=\"0\" "
                                     "rotation_deg=\"18\"/></sensors>\n"),
                          2, 53,
                          "<sensor rotation_deg=\"18\">: rotation_deg turns the arms of a "
                          "six_directional sensor: a finite angle, on one"));
  EXPECT_TRUE(scene_fails(scene_with("  <sensors><sensor name=\"s\" x_m=\"0\" y_m=\"0\" z_m=\"0\" "
                                     "type=\"six_directional\" posture=\"lying\"/></sensors>\n"),
                          2, 76,
                          "<sensor posture=\"lying\">: the posture of a six_directional sensor's "
                          "mean radiant temperature; valid: standing, sphere"));
}

TEST(SceneGeometryErrors, DuplicateAndEmptyNames) {
  const TempDir dir;
  const auto file =
      dir.write("s.xml", scene_with("  <sensors>\n"
                                    "    <sensor name=\"a\" x_m=\"0\" y_m=\"0\" z_m=\"0\"/>\n"
                                    "    <sensor name=\"a\" x_m=\"1\" y_m=\"0\" z_m=\"0\"/>\n"
                                    "  </sensors>\n"));
  EXPECT_TRUE(
      throws_input_error([&] { load_scene(file); }, file.string(), 4, 5,
                         "<sensor name=\"a\">: duplicate sensor name 'a' (first defined at " +
                             file.string() + ":3:5)"));
  const auto surfaces = dir.write(
      "t.xml", scene_with("  <surfaces>\n"
                          "    <surface name=\"p\"><polygon>0,0,0 1,0,0 0,1,0</polygon></surface>\n"
                          "    <surface name=\"p\"><polygon>0,0,1 1,0,1 0,1,1</polygon></surface>\n"
                          "  </surfaces>\n"));
  EXPECT_TRUE(
      throws_input_error([&] { load_scene(surfaces); }, surfaces.string(), 4, 5,
                         "<surface name=\"p\">: duplicate surface name 'p' (first defined at " +
                             surfaces.string() + ":3:5)"));
  EXPECT_TRUE(scene_fails("<scene version=\"1\" name=\"\"/>", 1, 20,
                          "<scene name=\"\">: name must not be empty"));
}

TEST(SceneGeometryErrors, MissingQuicFile) {
  const TempDir dir;
  const auto file = dir.write("s.xml", scene_with("  <buildings quic=\"nothere.inp\"/>\n"));
  EXPECT_TRUE(
      throws_input_error([&] { load_scene(file); }, file.string(), 2, 14,
                         "<buildings quic=\"nothere.inp\">: QUIC buildings file not found: " +
                             (dir.path() / "nothere.inp").string()));
}

TEST(SceneGeometryErrors, UnknownMaterial) {
  EXPECT_TRUE(scene_fails(
      one_building("id=\"1\" height_m=\"3\" x_m=\"0\" y_m=\"0\" length_m=\"1\" "
                   "width_m=\"1\" material=\"brik\""),
      3, 76, "<building material=\"brik\">: unknown material 'brik'; valid: " + kMaterials));
  EXPECT_TRUE(scene_fails(
      scene_with("  <ground material=\"lava\" x0_m=\"0\" y0_m=\"0\" x1_m=\"1\" y1_m=\"1\"/>\n"), 2,
      11, "<ground material=\"lava\">: unknown material 'lava'; valid: " + kMaterials));
}

TEST(SceneGeometryErrors, NonPlanarSurface) {
  // Newell normal (1, -1, 2); every vertex lies 0.5 / sqrt(6) = 0.204 m from the plane through
  // the vertex mean; the size is the bounding-box diagonal sqrt(3).
  EXPECT_TRUE(
      scene_fails(scene_with("  <surfaces><surface name=\"bent\"><polygon>0,0,0 1,0,0 1,1,0 0,1,1"
                             "</polygon></surface></surfaces>\n"),
                  2, 34,
                  "<polygon>: the polygon is not planar: point 1 (0,0,0) lies 0.204 m from the "
                  "best-fit plane; expected at most 1.73e-06 m (1e-6 of the polygon's size)"));
}

TEST(SceneGeometryErrors, DegenerateOrSelfCrossingSurface) {
  EXPECT_TRUE(scene_fails(scene_with("  <surfaces><surface name=\"bent\"><polygon>0,0,0 1,0,0 0,0,0"
                                     "</polygon></surface></surfaces>\n"),
                          2, 34, "<polygon>: a polygon needs at least 3 distinct points, got 2"));
  EXPECT_TRUE(scene_fails(scene_with("  <surfaces><surface name=\"bent\"><polygon>0,0,0 1,1,1 2,2,2"
                                     "</polygon></surface></surfaces>\n"),
                          2, 34,
                          "<polygon>: the polygon has zero area (its points lie on one line)"));
  EXPECT_TRUE(
      scene_fails(scene_with("  <surfaces><surface name=\"bent\"><polygon>0,0,0 2,0,2 2,0,0 0,0,1"
                             "</polygon></surface></surfaces>\n"),
                  2, 34,
                  "<polygon>: the polygon intersects itself: edge 1 (0,0,0 -> 2,0,2) crosses "
                  "edge 3 (2,0,0 -> 0,0,1); expected a simple polygon"));
  // Symmetric: the lobes' areas cancel, so Newell's normal vanishes.
  EXPECT_TRUE(
      scene_fails(scene_with("  <surfaces><surface name=\"bent\"><polygon>0,0,0 1,0,1 1,0,0 0,0,1"
                             "</polygon></surface></surfaces>\n"),
                  2, 34,
                  "<polygon>: the polygon intersects itself: edge 1 (0,0,0 -> 1,0,1) crosses "
                  "edge 3 (1,0,0 -> 0,0,1); expected a simple polygon"));
}

}  // namespace
}  // namespace urbanray::scene
