// The real city models (third-party data, README "Test data"): Delft (CityJSON 2.0, LoD1,
// triangulated), a Rotterdam subset (LoD2 multisurfaces) and Den Haag (LoD2 solids with
// BuildingParts, zipped). Each imports into valid faces in the local frame, with the object
// counts the files have, and the touching buildings of Delft and Den Haag lose their party
// walls.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>

#include "core/planar_region.h"
#include "materials/material_catalog.h"
#include "mesh/mesh.h"
#include "scene/footprint.h"
#include "scene/scene_loader.h"
#include "support/third_party_data.h"

namespace urbanray::scene {
namespace {

struct Imported {
  Scene scene;
  mesh::Mesh mesh;
};

Imported import(const std::filesystem::path& path) {
  std::vector<std::string> warnings;
  Imported imported{load_scene(path, warnings), {}};
  imported.mesh = mesh::build_mesh(imported.scene);
  const auto& walls = imported.mesh.shared_walls;
  std::cout << path.filename().string() << ": " << imported.scene.buildings.size() << " buildings, "
            << imported.mesh.faces.size() << " faces, " << imported.mesh.patches.size()
            << " patches, party walls " << walls.hidden_area_m2 << " m2 hidden ("
            << walls.face_pairs << " contacts, " << walls.faces_hidden << " faces hidden whole)\n";
  return imported;
}

// Every face has area, lies near the local origin, and every building hull polygon is valid.
void expect_sound(const Imported& imported, double extent_m) {
  for (const mesh::Face& face : imported.mesh.faces) {
    EXPECT_GT(face.area_m2, 0.0) << "face " << face.id;
    EXPECT_LT(std::abs(face.frame.origin.x), extent_m) << "face " << face.id;
    EXPECT_LT(std::abs(face.frame.origin.y), extent_m) << "face " << face.id;
  }
  for (const Building& building : imported.scene.buildings) {
    EXPECT_GT(building.height_m, 0.0) << building.attributes.source_id;
    EXPECT_FALSE(building.hull.empty()) << building.attributes.source_id;
  }
}

TEST(CityData, DelftImportsItsBuildingsAndCutsItsPartyWalls) {
  UR_REQUIRE_THIRD_PARTY_DATA(path, "city/delft.json");
  const Imported delft = import(path);
  EXPECT_EQ(delft.scene.buildings.size(), 160u);
  EXPECT_EQ(delft.scene.georeference.crs, "EPSG:7415");
  EXPECT_NEAR(delft.scene.location.latitude_deg, 52.01, 0.02);
  expect_sound(delft, 2000.0);
  // The 5,563 triangles merge into a few planar faces per building.
  EXPECT_LT(delft.mesh.faces.size(), 1500u);
  EXPECT_GT(delft.mesh.shared_walls.hidden_area_m2, 1000.0);
}

TEST(CityData, DelftRoadsLawnsAndWaterBecomeTheGroundsMaterials) {
  UR_REQUIRE_THIRD_PARTY_DATA(path, "city/delft.json");
  const Imported delft = import(path);
  // 143 Road, 126 PlantCover, 81 LandUse and 3 WaterBody objects (LoD1 multisurfaces).
  ASSERT_NE(delft.scene.ground->land_cover, nullptr);
  const auto& catalog = materials::MaterialCatalog::builtin();
  std::map<std::string, double> area_m2;
  double ground_m2 = 0.0;
  for (const mesh::Patch& patch : delft.mesh.patches) {
    if (patch.kind != mesh::SurfaceKind::ground) continue;
    area_m2[std::string(catalog.name(patch.material))] += patch.area_m2;
    ground_m2 += patch.area_m2;
  }
  std::cout << "Delft ground " << ground_m2 << " m2:";
  for (const auto& [name, area] : area_m2) std::cout << " " << name << " " << area;
  std::cout << "\n";
  // The tile is a town centre: roads and squares (asphalt, the ground's default too), lawns
  // and canals.
  EXPECT_GT(area_m2["grass"], 0.02 * ground_m2);
  EXPECT_GT(area_m2["water"], 0.01 * ground_m2);
  EXPECT_GT(area_m2["asphalt"], 0.3 * ground_m2);
}

TEST(CityData, RotterdamLod2MultiSurfacesImport) {
  UR_REQUIRE_THIRD_PARTY_DATA(path, "city/rotterdam_subset.json");
  const Imported rotterdam = import(path);
  EXPECT_EQ(rotterdam.scene.buildings.size(), 16u);
  expect_sound(rotterdam, 2000.0);
}

TEST(CityData, DenHaagBuildingPartsImportFromTheZip) {
  UR_REQUIRE_THIRD_PARTY_DATA(path, "city/DenHaag_01.city.json.zip");
  const Imported den_haag = import(path);
  // 844 buildings: 337 with geometry of their own, the others as their 1,653 parts.
  EXPECT_EQ(den_haag.scene.buildings.size(), 337u + 1653u);
  expect_sound(den_haag, 5000.0);
  EXPECT_GT(den_haag.mesh.shared_walls.hidden_area_m2, 10000.0);
}

TEST(CityData, BerlinCityGmlImportsItsLod2Buildings) {
  UR_REQUIRE_THIRD_PARTY_DATA(path, "city/berlin_open_data_sample_data.citygml");
  const Imported berlin = import(path);
  EXPECT_EQ(berlin.scene.buildings.size(), 61u);
  EXPECT_EQ(berlin.scene.georeference.crs, "EPSG:25833");
  EXPECT_NEAR(berlin.scene.location.latitude_deg, 52.51, 0.02);
  EXPECT_NEAR(berlin.scene.location.longitude_deg, 13.39, 0.02);
  expect_sound(berlin, 2000.0);
  EXPECT_GT(berlin.mesh.shared_walls.hidden_area_m2, 1000.0);
}

TEST(CityData, TheFzkHausLod0FootprintIsExtrudedToItsRoofEdge) {
  UR_REQUIRE_THIRD_PARTY_DATA(path, "city/FZK-Haus-LoD0-KIT-IAI-KHH-B36-V1.gml");
  const Imported haus = import(path);
  ASSERT_EQ(haus.scene.buildings.size(), 1u);
  const Building& b = haus.scene.buildings[0];
  // The FZK-Haus: a 12 x 10 m footprint; roof edge 6.52 m above it (its measuredHeight).
  EXPECT_NEAR(b.height_m, 6.52, 1e-6);
  EXPECT_NEAR(std::abs(signed_area(b.footprint_m)), 120.0, 1e-6);
  EXPECT_EQ(b.attributes.year_of_construction, 2020);
  EXPECT_EQ(b.attributes.storeys_above_ground, 2);
  EXPECT_EQ(haus.scene.georeference.crs, "EPSG:25832");
  double walls = 0;
  for (const mesh::Face& face : haus.mesh.faces) {
    if (face.kind == mesh::SurfaceKind::wall) walls += face.area_m2;
  }
  EXPECT_NEAR(walls, 44.0 * 6.52, 1e-6);
}

}  // namespace
}  // namespace urbanray::scene
