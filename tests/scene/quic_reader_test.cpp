// QUIC QU_buildings.inp: the fixture read field by field, its buildings' corners worked out by
// hand, and each kind of bad file with its exact message and location.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "scene/building_builder.h"
#include "scene/quic_buildings_file.h"
#include "scene/quic_description.h"
#include "scene_test_support.h"

namespace urbanray::scene {
namespace {

using testing::throws_input_error;

const std::string kFixture = URBANRAY_TEST_DATA_DIR "/scene/QU_buildings.inp";

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void expect_corners(const std::vector<Vec2>& actual, const std::vector<Vec2>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < actual.size(); ++i) {
    EXPECT_NEAR(actual[i].x, expected[i].x, 1e-12) << "corner " << i;
    EXPECT_NEAR(actual[i].y, expected[i].y, 1e-12) << "corner " << i;
  }
}

TEST(QuicReader, ReadsTheFixture) {
  const QuicBuildingsFile file = read_quic_buildings(kFixture);
  EXPECT_EQ(file.path, kFixture);
  EXPECT_EQ(file.version, "6.1");
  EXPECT_EQ(file.wall_roughness_m, 0.1);
  EXPECT_EQ(file.canopies_skipped, 1);
  ASSERT_EQ(file.buildings.size(), 4u);

  const QuicBuilding& box = file.buildings[0];
  EXPECT_EQ(box.id, 1);
  EXPECT_EQ(box.where.to_string(), kFixture + ":5:1");
  EXPECT_EQ(box.geometry, QuicGeometry::rectangular);
  EXPECT_EQ(box.height_m, 15.0);
  EXPECT_EQ(box.base_height_m, 0.0);
  EXPECT_EQ(box.xfo_m, 10.0);
  EXPECT_EQ(box.yfo_m, 20.0);
  EXPECT_EQ(box.length_m, 30.0);
  EXPECT_EQ(box.width_m, 10.0);
  EXPECT_EQ(box.rotation_deg, 0.0);

  const QuicBuilding& rotated = file.buildings[1];
  EXPECT_EQ(rotated.id, 2);
  EXPECT_EQ(rotated.base_height_m, 2.0);
  EXPECT_EQ(rotated.rotation_deg, 30.0);

  const QuicBuilding& polygon = file.buildings[2];
  EXPECT_EQ(polygon.id, 3);
  EXPECT_EQ(polygon.geometry, QuicGeometry::polygon);
  EXPECT_EQ(polygon.height_m, 10.0);
  EXPECT_EQ(polygon.nodes_where.to_string(), kFixture + ":42:1");
  EXPECT_EQ(polygon.nodes_m,
            (std::vector<Vec2>{{0, 60}, {0, 80}, {20, 80}, {20, 70}, {10, 70}, {10, 60}, {0, 60}}));

  const QuicBuilding& ellipse = file.buildings[3];
  EXPECT_EQ(ellipse.id, 5);  // building 4 is the canopy
  EXPECT_EQ(ellipse.geometry, QuicGeometry::elliptical);
}

// Solid building i of the file as the scene builds it (quic_description.h, build_building).
Building quic_building(const QuicBuildingsFile& file, std::size_t i) {
  return build_building(quic_building_descriptions(file).at(i));
}

TEST(QuicReader, BuildingCornersWorkedOutByHand) {
  const QuicBuildingsFile file = read_quic_buildings(kFixture);
  // Box: front midpoint (10, 20), W = 10: corner (10, 15), L = 30 along x.
  const Building box = quic_building(file, 0);
  EXPECT_EQ(box.footprint_m, (std::vector<Vec2>{{10, 15}, {40, 15}, {40, 25}, {10, 25}}));
  EXPECT_EQ(box.roof_u_axis_deg, 0.0);
  EXPECT_EQ(box.height_m, 15.0);

  // Rotated 30 degrees about the front midpoint (50, 50); L = 20, W = 10:
  // e_L = (sqrt3/2, 1/2), e_W = (-1/2, sqrt3/2); corner = (50, 50) - 5 e_W = (52.5, 50 - 2.5
  // sqrt3).
  const double s3 = std::sqrt(3.0);
  const Building rotated = quic_building(file, 1);
  expect_corners(rotated.footprint_m, {{52.5, 50 - 2.5 * s3},
                                       {52.5 + 10 * s3, 60 - 2.5 * s3},
                                       {47.5 + 10 * s3, 60 + 2.5 * s3},
                                       {47.5, 50 + 2.5 * s3}});
  EXPECT_EQ(rotated.roof_u_axis_deg, 30.0);
  EXPECT_EQ(rotated.base_height_m, 2.0);
  EXPECT_EQ(rotated.top_m(), 22.0);

  // The L-shaped polygon is given clockwise with its closing node: stored reversed, unclosed.
  const Building polygon = quic_building(file, 2);
  EXPECT_EQ(polygon.footprint_m,
            (std::vector<Vec2>{{10, 60}, {10, 70}, {20, 70}, {20, 80}, {0, 80}, {0, 60}}));
  EXPECT_EQ(polygon.roof_u_axis_deg, 0.0);

  // Ellipse, as its bounding box: front midpoint (200, 100), rotated 90 degrees, L = 40, W = 20:
  // e_L = (0, 1), e_W = (-1, 0); corner = (200, 100) + (10, 0).
  const Building ellipse = quic_building(file, 3);
  EXPECT_EQ(ellipse.footprint_m,
            (std::vector<Vec2>{{210, 100}, {210, 140}, {190, 140}, {190, 100}}));
  EXPECT_EQ(ellipse.roof_u_axis_deg, 90.0);
}

TEST(QuicReader, AcceptsWindowsLineEndsAndEveryKnownVersion) {
  std::string text = read_text(kFixture);
  std::string crlf;
  for (const char c : text) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  EXPECT_EQ(parse_quic_buildings("q.inp", crlf).buildings.size(), 4u);
  for (const char* version : {"5.92", "6.01"}) {
    std::string other = text;
    other.replace(0, std::string("!QUIC 6.1").size(), std::string("!QUIC ") + version);
    EXPECT_EQ(parse_quic_buildings("q.inp", other).version, version);
  }
}

// --- Bad files. A one-building file; lines: 1 version, 2-4 header, 5 start, 6-17 values, 18 end.
struct Rect {
  std::string type = "1", geometry = "1", height = "12", base = "0", xfo = "680", yfo = "665",
              length = "45", width = "50", rotation = "0";
};

std::string one_rect(const Rect& r, const std::string& version = "6.1",
                     const std::string& count = "1") {
  return "!QUIC " + version + "\n0.1\t\t\t!Wall roughness length (m)\n" + count +
         "\t\t\t!Number of Buildings\n0\t\t\t!Number of Polygon Building Nodes\n"
         "!Start Building 1\n1\t\t\t!Group ID\n" +
         r.geometry + "\t\t\t!Geometry = Rectangular\n" + r.type +
         "\t\t\t!Building Type = Solid\n" + r.height + "\t\t\t!Height [m]\n" + r.base +
         "\t\t\t!Base Height (Zfo) [m]\n" +
         "702.5\t\t\t!Centroid X [m]\n665\t\t\t!Centroid Y [m]\n" + r.xfo + "\t\t\t!Xfo [m]\n" +
         r.yfo + "\t\t\t!Yfo [m]\n" + r.length + "\t\t\t!Length [m]\n" + r.width +
         "\t\t\t!Width [m]\n" + r.rotation + "\t\t\t!Rotation [deg]\n!End Building 1\n";
}

::testing::AssertionResult quic_fails(const std::string& text, int line, int column,
                                      const std::string& message) {
  return throws_input_error([&] { parse_quic_buildings("q.inp", text); }, "q.inp", line, column,
                            message);
}

TEST(QuicReaderErrors, UnsupportedVersionOrNoVersionLine) {
  EXPECT_TRUE(quic_fails(one_rect({}, "7.0"), 1, 7,
                         "unsupported QUIC version '7.0'; supported: 5.92, 6.01, 6.1"));
  EXPECT_TRUE(quic_fails("0.1 !Wall roughness length (m)\n", 1, 1,
                         "expected '!QUIC <version>' on the first line of a QU_buildings.inp file, "
                         "got '0.1 !Wall roughness length (m)'"));
}

TEST(QuicReaderErrors, WrongBuildingCount) {
  EXPECT_TRUE(quic_fails(one_rect({}, "6.1", "2"), 18, 0,
                         "expected '!Start Building <n>' (building 2 of the 2 given by Number of "
                         "Buildings), got the end of the file"));
  const std::string two = one_rect({}, "6.1", "1") + "!Start Building 2\n";
  EXPECT_TRUE(quic_fails(two, 19, 1,
                         "unexpected '!Start Building 2' after the last building (Number of "
                         "Buildings is 1)"));
  EXPECT_TRUE(quic_fails(one_rect({}, "6.1", "-1"), 3, 1,
                         "Number of Buildings must not be negative, got -1"));
  EXPECT_TRUE(quic_fails(one_rect({}, "6.1", "1.5"), 3, 1,
                         "Number of Buildings: expected an integer, got '1.5'"));
}

TEST(QuicReaderErrors, StartBuildingMissing) {
  std::string text = one_rect({});
  text.replace(text.find("!Start Building 1"), std::string("!Start Building 1").size(), "!Begin 1");
  EXPECT_TRUE(quic_fails(text, 6, 1,
                         "expected '!Start Building <n>' (building 1 of the 1 given by Number of "
                         "Buildings), got '1\t\t\t!Group ID'"));
}

TEST(QuicReaderErrors, UnparsableNumbers) {
  Rect r;
  r.height = "12m";
  EXPECT_TRUE(
      quic_fails(one_rect(r), 9, 1, "Height [m] of building 1: expected a number, got '12m'"));
  r = {};
  r.xfo = "  nan";
  EXPECT_TRUE(
      quic_fails(one_rect(r), 13, 3, "Xfo [m] of building 1: expected a finite number, got 'nan'"));
  r = {};
  r.width = "5 6";
  EXPECT_TRUE(
      quic_fails(one_rect(r), 16, 1, "expected one number for Width [m] of building 1, got '5 6'"));
}

TEST(QuicReaderErrors, NonPositiveSizes) {
  Rect r;
  r.height = "0";
  EXPECT_TRUE(quic_fails(one_rect(r), 9, 1,
                         "Height [m] of building 1 must be a positive number of metres, got 0"));
  r = {};
  r.length = "0";
  EXPECT_TRUE(quic_fails(one_rect(r), 15, 1,
                         "Length [m] of building 1 must be a positive number of metres, got 0"));
  r = {};
  r.width = "-5";
  EXPECT_TRUE(quic_fails(one_rect(r), 16, 1,
                         "Width [m] of building 1 must be a positive number of metres, got -5"));
  r = {};
  r.base = "-1";
  EXPECT_TRUE(quic_fails(one_rect(r), 10, 1,
                         "Base Height (Zfo) [m] of building 1 must not be negative, got -1"));
}

TEST(QuicReaderErrors, UnsupportedGeometryAndType) {
  Rect r;
  r.geometry = "3";
  EXPECT_TRUE(quic_fails(one_rect(r), 7, 1,
                         "unsupported Geometry 3 of building 1; supported: 1 (rectangular), 2 "
                         "(elliptical, read as its bounding box), 6 (polygon)"));
  r = {};
  r.type = "3";
  EXPECT_TRUE(quic_fails(one_rect(r), 8, 1,
                         "unsupported Building Type 3 of building 1; supported: 1 (solid), 2 "
                         "(canopy, skipped)"));
}

TEST(QuicReaderErrors, MissingValueLine) {
  std::string text = one_rect({});
  text.erase(text.find("0\t\t\t!Rotation [deg]\n"), std::string("0\t\t\t!Rotation [deg]\n").size());
  EXPECT_TRUE(quic_fails(
      text, 17, 1, "expected Rotation [deg] of building 1 (a number), got '!End Building 1'"));
}

// A polygon building: lines 5 start, 6-12 values, 13 polygon count, 14 "!Start Polygon 1",
// 15 node count, 16 comment, 17.. nodes.
std::string one_polygon(const std::string& polygons, const std::string& node_count,
                        const std::vector<std::string>& nodes, const std::string& total) {
  std::string text =
      "!QUIC 6.01\n0.1\t\t\t!Wall roughness length (m)\n1\t\t\t!Number of Buildings\n" + total +
      "\t\t\t!Number of Polygon Building Nodes\n"
      "!Start Building 7\n2\t\t\t!Group ID\n6\t\t\t!Geometry = Polygon\n"
      "1\t\t\t!Building Type = Solid\n10\t\t\t!Height [m]\n0\t\t\t!Base Height (Zfo) [m]\n"
      "637.5\t\t\t!Centroid X [m]\n546\t\t\t!Centroid Y [m]\n" +
      polygons + "\t\t\t!Number of Polygons\n!Start Polygon 1\n" + node_count +
      "\t\t\t!Number of Nodes\n!X [m]   Y [m]\n";
  for (const auto& node : nodes) text += node + "\n";
  return text + "!End Polygon 1\n!End Building 7\n";
}

TEST(QuicReaderErrors, PolygonCounts) {
  const std::vector<std::string> square{"0\t0", "10\t0", "10\t10", "0\t10", "0\t0"};
  EXPECT_EQ(
      parse_quic_buildings("q.inp", one_polygon("1", "5", square, "5")).buildings[0].nodes_m.size(),
      5u);
  EXPECT_TRUE(quic_fails(one_polygon("2", "5", square, "5"), 13, 1,
                         "building 7 has 2 polygons; only single-polygon buildings are supported "
                         "(not yet buildings with courtyards or several parts)"));
  EXPECT_TRUE(quic_fails(one_polygon("1", "5", square, "4"), 4, 1,
                         "Number of Polygon Building Nodes is 4 but the polygon buildings have 5 "
                         "nodes in all"));
  EXPECT_TRUE(quic_fails(one_polygon("1", "6", square, "6"), 22, 1,
                         "expected node 6 of the 6 of building 7 as two numbers \"x y\", got '!End "
                         "Polygon 1'"));
  EXPECT_TRUE(quic_fails(one_polygon("1", "5", {"0\t0", "10\t0", "10\tten", "0\t10", "0\t0"}, "5"),
                         19, 4, "node 3 of the 5 of building 7: expected a number, got 'ten'"));
}

TEST(QuicReaderErrors, SelfCrossingPolygonFootprint) {
  const QuicBuildingsFile file = parse_quic_buildings(
      "q.inp", one_polygon("1", "4", {"0\t0", "10\t10", "10\t0", "0\t10"}, "4"));
  EXPECT_TRUE(
      throws_input_error([&] { quic_building(file, 0); }, "q.inp", 14, 1,
                         "QUIC building 7: the footprint intersects itself: edge 1 (0,0 -> "
                         "10,10) crosses edge 3 (10,0 -> 0,10); expected a simple polygon"));
}

}  // namespace
}  // namespace urbanray::scene
