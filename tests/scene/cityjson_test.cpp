// CityJSON in: the vertex transform, semantic surfaces, Building with BuildingParts, the LoD
// choice, geometry templates, CityJSONSeq, triangulated input merged back into planar faces,
// inward solids turned, and errors that name line and column or the object.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/input_error.h"
#include "materials/building_type_registry.h"
#include "materials/material_catalog.h"
#include "mesh/mesh.h"
#include "scene/scene_importer.h"
#include "scene/scene_loader.h"

namespace urbanray::scene {
namespace {

// The 8 corners of a box [x0, x1] x [y0, y1] x [z0, z1] as integer vertices at scale 0.001.
std::string box_vertices(int x0, int y0, int z0, int x1, int y1, int z1) {
  auto v = [](int x, int y, int z) {
    return "[" + std::to_string(x) + "," + std::to_string(y) + "," + std::to_string(z) + "]";
  };
  return v(x0, y0, z0) + "," + v(x1, y0, z0) + "," + v(x1, y1, z0) + "," + v(x0, y1, z0) + "," +
         v(x0, y0, z1) + "," + v(x1, y0, z1) + "," + v(x1, y1, z1) + "," + v(x0, y1, z1);
}

// The box's six faces, outward, for corners starting at index `o`: floor, roof, 4 walls.
std::string box_faces(int o) {
  auto f = [&](int a, int b, int c, int d) {
    return "[[" + std::to_string(o + a) + "," + std::to_string(o + b) + "," +
           std::to_string(o + c) + "," + std::to_string(o + d) + "]]";
  };
  return f(0, 3, 2, 1) + "," + f(4, 5, 6, 7) + "," + f(0, 1, 5, 4) + "," + f(1, 2, 6, 5) + "," +
         f(2, 3, 7, 6) + "," + f(3, 0, 4, 7);
}

const char* kBoxSemantics =
    R"("semantics":{"surfaces":[{"type":"GroundSurface"},{"type":"RoofSurface"},
       {"type":"WallSurface"}],"values":[[0,1,2,2,2,2]]})";

std::string city(const std::string& objects, const std::string& vertices,
                 const std::string& extra = "") {
  return R"({"type":"CityJSON","version":"2.0","transform":{"scale":[0.001,0.001,0.001],
    "translate":[85000.0,447000.0,2.5]},"metadata":{"referenceSystem":
    "https://www.opengis.net/def/crs/EPSG/0/7415"},"CityObjects":{)" +
         objects + R"(},"vertices":[)" + vertices + "]" + extra + "}";
}

Scene load(const std::string& text, std::vector<std::string>& warnings) {
  return load_scene(SceneInput{"model.city.json", text}, warnings);
}

double area_of(const mesh::Mesh& mesh, mesh::SurfaceKind kind) {
  double area = 0;
  for (const mesh::Face& face : mesh.faces) {
    if (face.kind == kind) area += face.area_m2;
  }
  return area;
}

TEST(CityJson, ABoxSolidWithSemanticsIsOneBuildingOnTheGroundInTheLocalFrame) {
  // 10 x 20 x 6 m, its base 1 m above the model's z origin.
  const std::string text = city(R"("b1":{"type":"Building","attributes":{"yearOfConstruction":1931,
        "function":"residential","measuredHeight":6.0},"geometry":[{"type":"Solid","lod":"2.2",
        "boundaries":[[)" + box_faces(0) +
                                    "]]," + kBoxSemantics + "}]}",
                                box_vertices(0, 0, 1000, 10000, 20000, 7000));
  std::vector<std::string> warnings;
  const Scene scene = load(text, warnings);
  ASSERT_EQ(scene.buildings.size(), 1u);
  const Building& b = scene.buildings[0];
  EXPECT_EQ(b.hull.size(), 6u);
  EXPECT_EQ(b.attributes.source_id, "b1");
  EXPECT_EQ(b.attributes.year_of_construction, 1931);
  EXPECT_EQ(b.attributes.function, "residential");
  EXPECT_EQ(b.attributes.measured_height_m, 6.0);
  EXPECT_DOUBLE_EQ(b.height_m, 6.0);
  EXPECT_EQ(b.base_height_m, 0.0);
  EXPECT_EQ(scene.georeference.crs, "EPSG:7415");
  EXPECT_EQ(scene.georeference.origin_m, (Vec3{85000, 447000, 0}));
  // PROJ: the origin is in Delft, about 52.0 N 4.36 E.
  EXPECT_NEAR(scene.location.latitude_deg, 52.01, 0.05);
  EXPECT_NEAR(scene.location.longitude_deg, 4.36, 0.05);
  const mesh::Mesh mesh = mesh::build_mesh(scene);
  EXPECT_EQ(mesh.faces.size(), 6u);  // 4 walls, the roof, the ground (the floor touches it)
  EXPECT_NEAR(area_of(mesh, mesh::SurfaceKind::wall), 2 * (10 + 20) * 6.0, 1e-9);
  EXPECT_NEAR(area_of(mesh, mesh::SurfaceKind::roof), 200.0, 1e-9);
  for (const mesh::Face& face : mesh.faces) {
    if (face.kind == mesh::SurfaceKind::roof) {
      EXPECT_NEAR(face.frame.normal.z, 1.0, 1e-12);
    }
  }
}

TEST(CityJson, TriangulatedFacesWithoutSemanticsMergeBackIntoSixPlanarOnes) {
  // Each quad of the box as two triangles, no semantics: classified by their normals.
  std::string triangles;
  const int quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                           {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  for (const auto& q : quads) {
    auto tri = [](int a, int b, int c) {
      return "[[" + std::to_string(a) + "," + std::to_string(b) + "," + std::to_string(c) + "]]";
    };
    triangles +=
        (triangles.empty() ? "" : ",") + tri(q[0], q[1], q[2]) + "," + tri(q[0], q[2], q[3]);
  }
  const std::string text =
      city(R"("b":{"type":"Building","geometry":[{"type":"Solid","lod":"1","boundaries":[[)" +
               triangles + "]]}]}",
           box_vertices(0, 0, 0, 8000, 8000, 4000));
  std::vector<std::string> warnings;
  const Scene scene = load(text, warnings);
  ASSERT_EQ(scene.buildings.size(), 1u);
  ASSERT_EQ(scene.buildings[0].hull.size(), 6u);
  int roofs = 0, floors = 0, walls = 0;
  for (const HullPolygon& p : scene.buildings[0].hull) {
    (p.kind == HullSurfaceKind::roof ? roofs : p.kind == HullSurfaceKind::floor ? floors : walls)++;
    EXPECT_TRUE(p.holes_m.empty());
  }
  EXPECT_EQ(roofs, 1);
  EXPECT_EQ(floors, 1);
  EXPECT_EQ(walls, 4);
}

TEST(CityJson, TouchingBuildingPartsLoseTheirPartyWall) {
  // A building of two parts, 10 x 10 x 10 and 10 x 10 x 6, side by side along x.
  const std::string text = city(
      R"("B":{"type":"Building","children":["P1","P2"],"attributes":{"yearOfConstruction":1900}},
         "P1":{"type":"BuildingPart","parents":["B"],"geometry":[{"type":"Solid","lod":"2",
           "boundaries":[[)" +
          box_faces(0) + "]]," + kBoxSemantics + R"(}]},
         "P2":{"type":"BuildingPart","parents":["B"],"geometry":[{"type":"Solid","lod":"2",
           "boundaries":[[)" +
          box_faces(8) + "]]," + kBoxSemantics + "}]}",
      box_vertices(0, 0, 0, 10000, 10000, 10000) + "," +
          box_vertices(10000, 0, 0, 20000, 10000, 6000));
  std::vector<std::string> warnings;
  const Scene scene = load(text, warnings);
  ASSERT_EQ(scene.buildings.size(), 2u);
  EXPECT_EQ(scene.buildings[1].attributes.year_of_construction, 1900);  // from its parent
  const mesh::Mesh mesh = mesh::build_mesh(scene);
  EXPECT_NEAR(mesh.shared_walls.hidden_area_m2, 2 * 60.0, 1e-9);
  EXPECT_NEAR(area_of(mesh, mesh::SurfaceKind::wall), 400.0 - 60.0 + 3 * 60.0, 1e-9);
}

TEST(CityJson, TheHighestLodByDefaultAndTheOneAskedForByLod) {
  const std::string geometry_lod1 =
      R"({"type":"Solid","lod":"1.2","boundaries":[[)" + box_faces(0) + "]]}";
  const std::string geometry_lod2 =
      R"({"type":"Solid","lod":"2.2","boundaries":[[)" + box_faces(8) + "]]}";
  const std::string model = city(
      R"("b":{"type":"Building","geometry":[)" + geometry_lod1 + "," + geometry_lod2 + "]}",
      box_vertices(0, 0, 0, 10000, 10000, 5000) + "," + box_vertices(0, 0, 0, 10000, 10000, 8000));
  std::vector<std::string> warnings;
  EXPECT_DOUBLE_EQ(load(model, warnings).buildings.at(0).height_m, 8.0);
  // Through a scene file: <city file=... lod="1">.
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "urbanray-lod";
  std::filesystem::create_directories(folder);
  { std::ofstream(folder / "model.json") << model; }
  const std::string scene_xml = R"(<scene version="1" name="lod"><buildings>
    <city file="model.json" lod="1"/></buildings></scene>)";
  const Scene lod1 = load_scene(SceneInput{(folder / "scene.xml").string(), scene_xml}, warnings);
  EXPECT_DOUBLE_EQ(lod1.buildings.at(0).height_m, 5.0);
  std::filesystem::remove_all(folder);
}

TEST(CityJson, AGeometryTemplateIsPlacedByItsMatrixAtItsReferencePoint) {
  // A 2 x 2 x 3 m template box, scaled by 2 in x and placed at vertex 0 = (5, 5, 0) m.
  const std::string templates = R"(,"geometry-templates":{"templates":[{"type":"Solid","lod":"2",
      "boundaries":[[)" + box_faces(0) +
                                R"(]]}],"vertices-templates":[[0,0,0],[2,0,0],[2,2,0],
      [0,2,0],[0,0,3],[2,0,3],[2,2,3],[0,2,3]]})";
  const std::string text = city(
      R"("b":{"type":"Building","geometry":[{"type":"GeometryInstance","template":0,
        "boundaries":[0],"transformationMatrix":[2,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}]})",
      "[5000,5000,0]", templates);
  std::vector<std::string> warnings;
  const Scene scene = load(text, warnings);
  ASSERT_EQ(scene.buildings.size(), 1u);
  const mesh::Mesh mesh = mesh::build_mesh(scene);
  EXPECT_NEAR(area_of(mesh, mesh::SurfaceKind::roof), 4.0 * 2.0, 1e-9);
  EXPECT_NEAR(area_of(mesh, mesh::SurfaceKind::wall), 2 * (4.0 + 2.0) * 3.0, 1e-9);
}

TEST(CityJson, ACityJsonSeqIsItsHeaderThenOneFeatureALine) {
  const std::string header =
      R"({"type":"CityJSON","version":"2.0","transform":{"scale":[0.001,0.001,0.001],
        "translate":[0,0,0]},"CityObjects":{},"vertices":[]})";
  std::string header_line = header;
  std::erase(header_line, '\n');
  auto feature = [](const std::string& id, int x0) {
    return R"({"type":"CityJSONFeature","id":")" + id + R"(","CityObjects":{")" + id +
           R"(":{"type":"Building","geometry":[{"type":"Solid","lod":"1","boundaries":[[)" +
           box_faces(0) + "]]}]}},\"vertices\":[" + box_vertices(x0, 0, 0, x0 + 5000, 5000, 3000) +
           "]}";
  };
  const std::string text = header_line + "\n" + feature("a", 0) + "\n" + feature("b", 20000) + "\n";
  std::vector<std::string> warnings;
  const Scene scene = load(text, warnings);
  ASSERT_EQ(scene.buildings.size(), 2u);
  EXPECT_EQ(scene.buildings[1].attributes.source_id, "b");
  EXPECT_TRUE(scene.georeference.crs.empty());
}

TEST(CityJson, AnInwardFacingSolidIsTurnedWithAWarningNamingIt) {
  std::string faces = box_faces(0);
  // Reverse every ring: [[a,b,c,d]] -> [[d,c,b,a]] by reading the corners backwards.
  const int quads[6][4] = {{1, 2, 3, 0}, {7, 6, 5, 4}, {4, 5, 1, 0},
                           {5, 6, 2, 1}, {6, 7, 3, 2}, {7, 4, 0, 3}};
  faces.clear();
  for (const auto& q : quads) {
    faces += (faces.empty() ? "[[" : ",[[") + std::to_string(q[0]) + "," + std::to_string(q[1]) +
             "," + std::to_string(q[2]) + "," + std::to_string(q[3]) + "]]";
  }
  const std::string text =
      city(R"("inside-out":{"type":"Building","geometry":[{"type":"Solid","lod":"1",
        "boundaries":[[)" +
               faces + "]]}]}",
           box_vertices(0, 0, 0, 4000, 4000, 4000));
  std::vector<std::string> warnings;
  const Scene scene = load(text, warnings);
  const mesh::Mesh mesh = mesh::build_mesh(scene);
  for (const mesh::Face& face : mesh.faces) {
    if (face.kind == mesh::SurfaceKind::roof) {
      EXPECT_GT(face.frame.normal.z, 0.99);
    }
  }
  bool named = false;
  for (const std::string& w : warnings) named |= w.find("inside-out") != std::string::npos;
  EXPECT_TRUE(named);
}

TEST(CityJson, TheBundledSmallCityHidesExactlyItsPartyWalls) {
  // Three gable walls of 10 x 6 m plus a 10 x 3.5 m gable triangle shared by the terraced
  // houses, and the tower's 14 x 14 m floor on its podium's roof: each on both sides.
  std::vector<std::string> warnings;
  const Scene scene = load_scene(URBANRAY_EXAMPLES_DIR "/small-city/scene.xml", warnings);
  EXPECT_EQ(scene.buildings.size(), 7u);
  EXPECT_EQ(scene.georeference.crs, "EPSG:3006");
  EXPECT_EQ(scene.location.utc_offset_h, 1.0);  // 11.96 E
  const mesh::Mesh mesh = mesh::build_mesh(scene);
  EXPECT_NEAR(mesh.shared_walls.hidden_area_m2, 2 * (3 * (60.0 + 17.5) + 196.0), 1e-6);
  // The courtyard block: its roof has the yard as a hole, 36^2 - 16^2 m2.
  int block_id = -1;
  for (const Building& b : scene.buildings) {
    if (b.attributes.source_id == "courtyard-block") block_id = b.id;
  }
  double roof = 0;
  for (const mesh::Face& face : mesh.faces) {
    if (face.kind == mesh::SurfaceKind::roof && face.building_id == block_id) roof += face.area_m2;
  }
  EXPECT_NEAR(roof, 36.0 * 36.0 - 16.0 * 16.0, 1e-6);
  // The period's local times use the UTC offset taken from the model's longitude.
  ASSERT_TRUE(scene.period.has_value());
}

TEST(CityJson, CityConfigurationRulesSelectByTheModelsAttributes) {
  // The small city: four terraced houses (residential, 1912-1915), a courtyard block
  // (residential, 1934) and a tower of two parts (office, 1972, from their parent).
  const std::string xml = R"(<scene version="1" name="rules"><buildings>
      <city file="small-city.city.json"/></buildings>
    <cityConfiguration seed="3">
      <building_genre perc="50" function="office">GlassCurtainWall</building_genre>
      <building_genre perc="50" function="residential" max_year="1930">RedBrickType1</building_genre>
    </cityConfiguration></scene>)";
  std::vector<std::string> warnings;
  const Scene scene =
      load_scene(SceneInput{URBANRAY_EXAMPLES_DIR "/small-city/rules.xml", xml}, warnings);
  ASSERT_NE(scene.building_types, nullptr);
  for (const Building& b : scene.buildings) {
    const std::string& id = b.attributes.source_id;
    if (id == "courtyard-block") {
      EXPECT_FALSE(b.building_type.has_value()) << "1934 is after max_year";
      continue;
    }
    ASSERT_TRUE(b.building_type.has_value()) << id;
    const std::string type = scene.building_types->type(*b.building_type).name;
    EXPECT_EQ(type, id.rfind("tower", 0) == 0 ? "GlassCurtainWall" : "RedBrickType1") << id;
  }
}

TEST(CityJson, RoadsAndWaterBodiesBecomeTheGroundsMaterials) {
  // A 10 m box; a road west of it (x -20 .. -5) and a pond east of it (x 15 .. 25), both
  // y 0 .. 10, flat multisurfaces; the ground is the box with a 10 m margin.
  const std::string covers =
      R"(,"road-1":{"type":"Road","geometry":[{"type":"MultiSurface","lod":"1","boundaries":
           [[[8,9,10,11]]]}]},
         "pond-1":{"type":"WaterBody","geometry":[{"type":"MultiSurface","lod":"1","boundaries":
           [[[12,13,14,15]]]}]})";
  const std::string text =
      city(R"("box":{"type":"Building","geometry":[{"type":"Solid","lod":"1","boundaries":[[)" +
               box_faces(0) + "]]," + kBoxSemantics + "}]}" + covers,
           box_vertices(0, 0, 0, 10000, 10000, 10000) +
               ",[-20000,0,0],[-5000,0,0],[-5000,10000,0],[-20000,10000,0]"
               ",[15000,0,0],[25000,0,0],[25000,10000,0],[15000,10000,0]");
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "urbanray-covers";
  std::filesystem::create_directories(folder);
  std::ofstream(folder / "covers.city.json") << text;
  auto scene_with = [&](const std::string& city_children) {
    std::vector<std::string> warnings;
    return load_scene(
        SceneInput{(folder / "scene.xml").string(),
                   R"(<scene version="1" name="covers"><buildings><city file="covers.city.json">)" +
                       city_children + "</city></buildings></scene>"},
        warnings);
  };
  const Scene scene = scene_with(R"(<cover type="Road" is="granite"/>)");
  const mesh::Mesh mesh = mesh::build_mesh(scene);
  const auto& catalog = materials::MaterialCatalog::builtin();
  std::size_t road = 0, pond = 0, rest = 0;
  for (const mesh::Patch& patch : mesh.patches) {
    if (patch.kind != mesh::SurfaceKind::ground) continue;
    const Vec3& c = patch.centroid_m;
    const std::string_view name = catalog.name(patch.material);
    if (c.y > 0 && c.y < 10 && c.x < -5) {
      EXPECT_EQ(name, "granite") << c.x << " " << c.y;
      ++road;
    } else if (c.y > 0 && c.y < 10 && c.x > 15) {
      EXPECT_EQ(name, "water") << c.x << " " << c.y;
      ++pond;
    } else {
      EXPECT_EQ(name, "asphalt") << c.x << " " << c.y;
      ++rest;
    }
  }
  EXPECT_EQ(road, 5u * 10u);  // the road's part on the ground (x -10 .. -5), 1 m patches
  EXPECT_EQ(pond, 5u * 10u);
  EXPECT_GT(rest, 0u);
  try {
    scene_with(R"(<cover type="Street" is="granite"/>)");
    ADD_FAILURE() << "an unknown cover type loaded";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("unknown ground cover type 'Street'; valid: Road"),
              std::string::npos)
        << error.what();
  }
  std::filesystem::remove_all(folder);
}

std::string error_of(const std::string& text) {
  std::vector<std::string> warnings;
  try {
    load(text, warnings);
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

TEST(CityJson, MalformedJsonNamesTheLineAndColumn) {
  const std::string text = "{\"type\":\"CityJSON\",\"version\":\"2.0\",\n  \"CityObjects\": {,}}";
  const std::string error = error_of(text);
  EXPECT_NE(error.find("model.city.json:2:"), std::string::npos) << error;
  EXPECT_NE(error.find("malformed JSON"), std::string::npos) << error;
}

TEST(CityJson, AVertexOutOfRangeNamesTheObject) {
  const std::string text = city(
      R"("broken-7":{"type":"Building","geometry":[{"type":"Solid","lod":"1","boundaries":[[)" +
          box_faces(4) + "]]}]}",
      box_vertices(0, 0, 0, 1000, 1000, 1000));
  const std::string error = error_of(text);
  EXPECT_NE(error.find("CityObject \"broken-7\""), std::string::npos) << error;
  EXPECT_NE(error.find("out of range"), std::string::npos) << error;
}

TEST(CityJson, AnUnknownVersionListsTheOnesRead) {
  const std::string error =
      error_of(R"({"type":"CityJSON","version":"3.0","CityObjects":{},"vertices":[]})");
  EXPECT_NE(error.find("1.0, 1.1 and 2.0"), std::string::npos) << error;
}

}  // namespace
}  // namespace urbanray::scene
