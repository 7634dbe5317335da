// Building types in scene files: <building genre>, <buildingList>, <cityConfiguration> (thesis
// 3.2.2) and their rules (docs/scene-format.md, "Building types and pseudo-urban cities"),
// with the three test types of tests/data/scenes/city_types (Brick, Concrete, Tower).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "materials/building_type_registry.h"
#include "materials/material_catalog.h"
#include "materials/material_database.h"
#include "scene/scene_loader.h"
#include "scene_test_support.h"

namespace urbanray::scene {
namespace {

using testing::scene_with;
using testing::TempDir;
using testing::throws_input_error;

const materials::BuildingTypeRegistry& test_types() {
  static const materials::BuildingTypeRegistry registry = materials::BuildingTypeRegistry::scan(
      {URBANRAY_TEST_DATA_DIR "/scenes/city_types"}, materials::MaterialDatabase::standard());
  return registry;
}

materials::BuildingTypeId type(std::string_view name) { return *test_types().find(name); }

materials::MaterialId material(std::string_view name) {
  return *materials::MaterialCatalog::builtin().find(name);
}

Scene load(const std::filesystem::path& file, std::vector<std::string>* warnings = nullptr) {
  std::vector<std::string> ignored;
  return load_scene(file, test_types(), warnings ? *warnings : ignored);
}

// Writes the scene to s.xml and expects the error at s.xml:line:column; "$FILE" in the
// message stands for the file's path (for messages that point at a second place).
::testing::AssertionResult city_scene_fails(const std::string& xml, int line, int column,
                                            std::string message) {
  const TempDir dir;
  const std::filesystem::path file = dir.write("s.xml", xml);
  for (std::size_t at = message.find("$FILE"); at != std::string::npos;
       at = message.find("$FILE")) {
    message.replace(at, 5, file.string());
  }
  return throws_input_error([&] { load(file); }, file.string(), line, column, message);
}

// `count` box buildings with ids 1..count, 10 m apart, of the given heights (cycled).
std::string boxes(int count, const std::vector<double>& heights_m = {10}) {
  std::string text = "  <buildings>\n";
  for (int i = 0; i < count; ++i) {
    text += "    <building id=\"" + std::to_string(i + 1) + "\" x_m=\"" + std::to_string(10 * i) +
            "\" y_m=\"0\" length_m=\"5\" width_m=\"5\" height_m=\"" +
            std::to_string(heights_m[static_cast<std::size_t>(i) % heights_m.size()]) + "\"/>\n";
  }
  return text + "  </buildings>\n";
}

std::map<std::string, int> types_tally(const Scene& scene) {
  std::map<std::string, int> tally;
  for (const Building& building : scene.buildings) {
    tally[building.building_type ? test_types().type(*building.building_type).name : "none"]++;
  }
  return tally;
}

TEST(SceneCity, TheTestTypesLoad) {
  EXPECT_EQ(test_types().names_joined(), "Brick, Concrete, Tower");
}

TEST(SceneCity, ATypeAttributeGivesTheTypeAndItsMaterials) {
  const TempDir dir;
  const auto file = dir.write(
      "s.xml", scene_with("  <buildings>\n"
                          "    <building id=\"1\" x_m=\"0\" y_m=\"0\" length_m=\"5\" width_m=\"5\""
                          " height_m=\"9\" genre=\"Concrete\"/>\n"
                          "    <building id=\"2\" x_m=\"9\" y_m=\"0\" length_m=\"5\" width_m=\"5\""
                          " height_m=\"9\" genre=\"Concrete\" material=\"marble\"/>\n"
                          "    <building id=\"3\" x_m=\"19\" y_m=\"0\" length_m=\"5\" width_m=\"5\""
                          " height_m=\"9\" genre=\"Tower\" roof_material=\"grass\"/>\n"
                          "    <building id=\"4\" x_m=\"29\" y_m=\"0\" length_m=\"5\" width_m=\"5\""
                          " height_m=\"9\"/>\n"
                          "  </buildings>\n"));
  const Scene scene = load(file);
  ASSERT_EQ(scene.buildings.size(), 4u);
  // The type's base and roof materials, unless the file names them.
  EXPECT_EQ(scene.buildings[0].building_type, type("Concrete"));
  EXPECT_EQ(scene.buildings[0].wall_material, material("light_concrete"));
  EXPECT_EQ(scene.buildings[0].roof_material, material("gravel"));
  EXPECT_EQ(scene.buildings[1].wall_material, material("marble"));
  EXPECT_EQ(scene.buildings[1].roof_material, material("gravel"));
  EXPECT_EQ(scene.buildings[2].building_type, type("Tower"));
  EXPECT_EQ(scene.buildings[2].wall_material, material("steel"));
  EXPECT_EQ(scene.buildings[2].roof_material, material("grass"));
  // No type: today's defaults.
  EXPECT_FALSE(scene.buildings[3].building_type.has_value());
  EXPECT_EQ(scene.buildings[3].wall_material, material("red_brick"));
  EXPECT_EQ(scene.buildings[3].roof_material, material("tar_paper"));
  EXPECT_FALSE(scene.city.has_value());
  EXPECT_EQ(scene.building_types, &test_types());  // what building_type indexes
}

TEST(SceneCity, TheBuildingListAssignsByIdIncludingQuicBuildings) {
  const TempDir dir;
  const auto file = dir.write(
      "s.xml",
      scene_with("  <buildings quic=\"" URBANRAY_TEST_DATA_DIR "/scene/QU_buildings.inp\">\n"
                 "    <building id=\"10\" x_m=\"120\" y_m=\"120\" length_m=\"10\" width_m=\"10\""
                 " height_m=\"5\" genre=\"Brick\"/>\n"
                 "  </buildings>\n"
                 "  <buildingList>\n"
                 "    <building id=\"2\"><building_genre>Tower</building_genre></building>\n"
                 "    <building id=\"10\"><building_genre> Brick </building_genre></building>\n"
                 "  </buildingList>\n"));
  const Scene scene = load(file);
  std::map<int, std::optional<materials::BuildingTypeId>> by_id;
  for (const Building& building : scene.buildings) by_id[building.id] = building.building_type;
  EXPECT_EQ(by_id.at(10), type("Brick"));  // genre= and the list agree: fine
  EXPECT_EQ(by_id.at(2), type("Tower"));   // a QUIC building
  EXPECT_FALSE(by_id.at(1).has_value());   // the thesis: others keep their base materials
  EXPECT_FALSE(by_id.at(3).has_value());
  for (const Building& building : scene.buildings) {
    if (building.id == 2) {
      EXPECT_EQ(building.wall_material, material("steel"));
    }
    if (building.id == 1) {
      EXPECT_EQ(building.wall_material, material("red_brick"));
    }
  }
}

TEST(SceneCity, ACityConfigurationSharesTheOthersInItsProportions) {
  const TempDir dir;
  const auto file =
      dir.write("s.xml", scene_with(boxes(20) + "  <buildingList>\n"
                                                "    <building id=\"3\"><building_genre>Tower"
                                                "</building_genre></building>\n"
                                                "    <building id=\"4\"><building_genre>Tower"
                                                "</building_genre></building>\n"
                                                "  </buildingList>\n"
                                                "  <cityConfiguration seed=\"7\">\n"
                                                "    <building_genre perc=\"50\">Brick"
                                                "</building_genre>\n"
                                                "    <building_genre perc=\"25\">Concrete"
                                                "</building_genre>\n"
                                                "    <building_genre perc=\"25\">Tower"
                                                "</building_genre>\n"
                                                "  </cityConfiguration>\n"));
  const Scene scene = load(file);
  // 18 buildings drawn: Hamilton quotas 9, 4.5, 4.5 -> 9, and one of the tied 4.5s rounds up.
  ASSERT_TRUE(scene.city.has_value());
  const CityAssignmentReport& city = *scene.city;
  EXPECT_EQ(city.seed, 7u);
  EXPECT_EQ(city.seed_source, CitySeedSource::city_configuration);
  EXPECT_EQ(city.explicitly_typed, 2u);
  EXPECT_EQ(city.without_eligible_type, 0u);
  ASSERT_EQ(city.types.size(), 3u);
  EXPECT_EQ(city.types[0].type, type("Brick"));
  EXPECT_EQ(city.types[0].percent, 50.0);
  EXPECT_EQ(city.types[0].buildings, 9u);
  EXPECT_EQ(city.types[1].buildings + city.types[2].buildings, 9u);
  EXPECT_TRUE(city.types[1].buildings == 4 || city.types[1].buildings == 5);
  // The explicit ones kept their type; everyone has one.
  EXPECT_EQ(scene.buildings[2].building_type, type("Tower"));
  EXPECT_EQ(scene.buildings[3].building_type, type("Tower"));
  const auto tally = types_tally(scene);
  EXPECT_EQ(tally.count("none"), 0u);
  EXPECT_EQ(tally.at("Brick"), 9);
  EXPECT_EQ(tally.at("Tower"), 2 + static_cast<int>(city.types[2].buildings));
  // Materials follow the drawn types.
  for (const Building& building : scene.buildings) {
    EXPECT_EQ(building.wall_material, test_types().type(*building.building_type).base_material);
  }
  // The same file and seed: the same city.
  const Scene again = load(file);
  for (std::size_t i = 0; i < scene.buildings.size(); ++i) {
    EXPECT_EQ(again.buildings[i].building_type, scene.buildings[i].building_type);
  }
}

TEST(SceneCity, TheSeedComesFromCityConfigurationThenSettingsElseIsFresh) {
  const std::string types =
      "  <cityConfiguration>\n"
      "    <building_genre perc=\"50\">Brick</building_genre>\n"
      "    <building_genre perc=\"50\">Concrete</building_genre>\n"
      "  </cityConfiguration>\n";
  const TempDir dir;
  const Scene from_settings =
      load(dir.write("a.xml", scene_with("  <settings seed=\"31\"/>\n" + boxes(4) + types)));
  EXPECT_EQ(from_settings.city->seed, 31u);
  EXPECT_EQ(from_settings.city->seed_source, CitySeedSource::settings);
  // Without any seed, as in the thesis, each load draws a fresh one (std::random_device).
  const auto unseeded = dir.write("b.xml", scene_with(boxes(4) + types));
  const Scene first = load(unseeded);
  const Scene second = load(unseeded);
  EXPECT_EQ(first.city->seed_source, CitySeedSource::random_device);
  EXPECT_NE(first.city->seed, second.city->seed);  // equal 64-bit draws: chance 2^-64
  // ... and writing the reported seed back repeats that city.
  const std::string seeded_types = "  <cityConfiguration seed=\"" +
                                   std::to_string(first.city->seed) + "\">" +
                                   types.substr(types.find('\n'));
  const Scene repeated = load(dir.write("c.xml", scene_with(boxes(4) + seeded_types)));
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(repeated.buildings[i].building_type, first.buildings[i].building_type);
  }
}

TEST(SceneCity, RulesKeepTowersToTallBuildings) {
  const TempDir dir;
  // Heights cycle 10, 10, 10, 50: 5 of 20 buildings are 50 m tall.
  const auto file =
      dir.write("s.xml", scene_with(boxes(20, {10, 10, 10, 50}) +
                                    "  <cityConfiguration seed=\"3\">\n"
                                    "    <building_genre perc=\"40\" min_height_m=\"40\">Tower"
                                    "</building_genre>\n"
                                    "    <building_genre perc=\"60\" max_height_m=\"40\">Brick"
                                    "</building_genre>\n"
                                    "  </cityConfiguration>\n"));
  const Scene scene = load(file);
  for (const Building& building : scene.buildings) {
    EXPECT_EQ(building.building_type, building.height_m >= 40 ? type("Tower") : type("Brick"));
  }
  // Tower wanted 8 but only 5 buildings are tall: its shortfall went to Brick.
  EXPECT_EQ(scene.city->types[0].buildings, 5u);
  EXPECT_EQ(scene.city->types[1].buildings, 15u);
}

TEST(SceneCity, FootprintRulesUseTheFootprintArea) {
  const TempDir dir;
  const auto file = dir.write(
      "s.xml",
      scene_with("  <buildings>\n"
                 "    <building id=\"1\" x_m=\"0\" y_m=\"0\" length_m=\"20\" width_m=\"30\""
                 " height_m=\"9\"/>\n"
                 "    <building id=\"2\" height_m=\"9\"><footprint>30,0 31,0 31,2 30,2"
                 "</footprint></building>\n"
                 "  </buildings>\n"
                 "  <cityConfiguration seed=\"1\">\n"
                 "    <building_genre perc=\"50\" min_footprint_m2=\"600\">Concrete"
                 "</building_genre>\n"
                 "    <building_genre perc=\"50\" max_footprint_m2=\"600\">Brick"
                 "</building_genre>\n"
                 "  </cityConfiguration>\n"));
  const Scene scene = load(file);
  EXPECT_EQ(scene.buildings[0].building_type, type("Concrete"));  // 600 m2: min is inclusive
  EXPECT_EQ(scene.buildings[1].building_type, type("Brick"));     // 2 m2
}

TEST(SceneCity, BuildingsNoTypeAdmitsKeepNoTypeAndAreReported) {
  const TempDir dir;
  const auto file = dir.write(
      "s.xml", scene_with(boxes(6, {10, 30, 50}) + "  <cityConfiguration seed=\"1\">\n"
                                                   "    <building_genre perc=\"50\" "
                                                   "max_height_m=\"20\">Brick</building_genre>\n"
                                                   "    <building_genre perc=\"50\" "
                                                   "min_height_m=\"40\">Tower</building_genre>\n"
                                                   "  </cityConfiguration>\n"));
  std::vector<std::string> warnings;
  const Scene scene = load(file, &warnings);
  EXPECT_EQ(scene.city->without_eligible_type, 2u);
  for (const Building& building : scene.buildings) {
    EXPECT_EQ(building.building_type.has_value(), building.height_m != 30);
    if (building.height_m == 30) {
      EXPECT_EQ(building.wall_material, material("red_brick"));
    }
  }
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], file.string() +
                             ":10:3: <cityConfiguration>: 2 of 6 buildings meet the rules of no "
                             "<building_genre> and keep no building type");
}

TEST(SceneCity, TheThesisCityWithTheShippedTypes) {
  // load_scene(path): BuildingTypeRegistry::standard(), the shipped resources/building_types.
  const Scene scene = load_scene(URBANRAY_TEST_DATA_DIR "/scenes/thesis_city.xml");
  const materials::BuildingTypeRegistry& shipped = materials::BuildingTypeRegistry::standard();
  EXPECT_EQ(scene.building_types, &shipped);
  ASSERT_EQ(scene.buildings.size(), 18u);
  EXPECT_EQ(scene.buildings[0].building_type, shipped.find("RedBrickType1"));
  EXPECT_EQ(scene.buildings[1].building_type, shipped.find("European"));
  ASSERT_TRUE(scene.city.has_value());
  EXPECT_EQ(scene.city->seed, 7u);
  EXPECT_EQ(scene.city->explicitly_typed, 2u);
  ASSERT_EQ(scene.city->types.size(), 8u);
  for (const CityTypeCount& type : scene.city->types) {
    EXPECT_EQ(type.buildings, 2u) << shipped.type(type.type).name;  // 16 x 12.5 %
  }
  for (const Building& building : scene.buildings) {
    ASSERT_TRUE(building.building_type.has_value());
    if (building.building_type == shipped.find("SkyscraperType1")) {
      EXPECT_GE(building.height_m, 40.0) << building.id;
    }
    EXPECT_EQ(building.wall_material, shipped.type(*building.building_type).base_material);
    EXPECT_EQ(building.roof_material, shipped.type(*building.building_type).roof_material);
  }
}

TEST(SceneCity, ASceneNamingNoTypeLeavesTheRegistryAlone) {
  const TempDir dir;
  const Scene scene = load(dir.write("s.xml", scene_with(boxes(3))));
  EXPECT_EQ(scene.building_types, nullptr);
  EXPECT_FALSE(scene.city.has_value());
  for (const Building& building : scene.buildings) EXPECT_FALSE(building.building_type);
}

TEST(SceneCity, UnknownTypeNamesListTheKnownOnes) {
  EXPECT_TRUE(city_scene_fails(
      scene_with("  <buildings>\n"
                 "    <building id=\"1\" x_m=\"0\" y_m=\"0\" length_m=\"5\" width_m=\"5\""
                 " height_m=\"9\" genre=\"Offce\"/>\n"
                 "  </buildings>\n"),
      3, 76,
      "<building genre=\"Offce\">: unknown building type 'Offce'; known: Brick, Concrete, Tower"));
  EXPECT_TRUE(city_scene_fails(scene_with(boxes(1) + "  <buildingList>\n"
                                                     "    <building id=\"1\"><building_genre>\n"
                                                     "      Towr</building_genre></building>\n"
                                                     "  </buildingList>\n"),
                               7, 7,
                               "<building_genre>Towr</building_genre>: unknown building type "
                               "'Towr'; known: Brick, Concrete, Tower"));
  EXPECT_TRUE(
      city_scene_fails(scene_with(boxes(1) + "  <cityConfiguration>\n"
                                             "    <building_genre perc=\"100\">RedBrickType1"
                                             "</building_genre>\n"
                                             "  </cityConfiguration>\n"),
                       6, 32,
                       "<building_genre>RedBrickType1</building_genre>: unknown building "
                       "type 'RedBrickType1'; known: Brick, Concrete, Tower"));
}

TEST(SceneCity, BuildingListErrors) {
  const auto entry = [](const std::string& id, const std::string& type) {
    return "    <building id=\"" + id + "\"><building_genre>" + type +
           "</building_genre></building>\n";
  };
  // An id of no building: just the id and where.
  EXPECT_TRUE(city_scene_fails(
      scene_with(boxes(2) + "  <buildingList>\n" + entry("99", "Tower") + "  </buildingList>\n"), 7,
      15, "<building id=\"99\">: no building of the scene has id 99"));
  EXPECT_TRUE(city_scene_fails(scene_with(boxes(2) + "  <buildingList>\n" + entry("2", "Tower") +
                                          entry("2", "Tower") + "  </buildingList>\n"),
                               8, 15,
                               "<building id=\"2\">: building 2 is listed twice in "
                               "<buildingList> (first at $FILE:7:5)"));
  // genre= and the list name different types for building 1: both places named.
  EXPECT_TRUE(city_scene_fails(
      scene_with("  <buildings>\n"
                 "    <building id=\"1\" x_m=\"0\" y_m=\"0\" length_m=\"5\" width_m=\"5\""
                 " height_m=\"9\" genre=\"Brick\"/>\n"
                 "  </buildings>\n"
                 "  <buildingList>\n" +
                 entry("1", "Tower") + "  </buildingList>\n"),
      6, 38,
      "<building_genre>Tower</building_genre>: building 1 already has building type Brick from "
      "<building genre=\"Brick\"> at $FILE:3:76; give each building one type"));
  // Schema: the type is a required child with a name as text.
  EXPECT_TRUE(city_scene_fails(scene_with(boxes(1) + "  <buildingList>\n"
                                                     "    <building id=\"1\"/>\n"
                                                     "  </buildingList>\n"),
                               6, 5, "<building>: missing required element <building_genre>"));
  EXPECT_TRUE(city_scene_fails(
      scene_with(boxes(1) + "  <buildingList>\n" + entry("1", " ") + "  </buildingList>\n"), 6, 22,
      "<building_genre>: expected a building type's name as its text"));
  EXPECT_TRUE(city_scene_fails(scene_with(boxes(1) + "  <buildingList>\n"
                                                     "    <building id=\"1\" genre=\"Brick\"/>\n"
                                                     "  </buildingList>\n"),
                               6, 22, "<building genre>: unknown attribute; valid: id"));
}

TEST(SceneCity, CityConfigurationErrors) {
  const auto city = [](const std::string& types) {
    return scene_with(boxes(1) + "  <cityConfiguration>\n" + types + "  </cityConfiguration>\n");
  };
  const auto type = [](const std::string& attributes, const std::string& name) {
    return "    <building_genre " + attributes + ">" + name + "</building_genre>\n";
  };
  // The city starts at line 5, its first type at line 6.
  EXPECT_TRUE(city_scene_fails(
      city(type("perc=\"50\"", "Brick") + type("perc=\"37.5\"", "Tower")), 5, 3,
      "<cityConfiguration>: the percentages sum to 87.5; they must sum to 100 (within 1e-6; "
      "they are not normalised)"));
  EXPECT_TRUE(city_scene_fails(
      city(type("perc=\"50\"", "Brick") + type("perc=\"50.01\"", "Tower")), 5, 3,
      "<cityConfiguration>: the percentages sum to 100.01; they must sum to 100 (within 1e-6; "
      "they are not normalised)"));
  EXPECT_TRUE(
      city_scene_fails(city(type("perc=\"0\"", "Brick") + type("perc=\"100\"", "Tower")), 6, 21,
                       "<building_genre perc=\"0\">: perc must be within (0, 100] percent"));
  EXPECT_TRUE(
      city_scene_fails(city(type("perc=\"150\"", "Brick")), 6, 21,
                       "<building_genre perc=\"150\">: perc must be within (0, 100] percent"));
  EXPECT_TRUE(city_scene_fails(city(type("perc=\"50\"", "Brick") + type("perc=\"50\"", "Brick")), 7,
                               31,
                               "<building_genre>Brick</building_genre>: duplicate building type in "
                               "<cityConfiguration> (first at $FILE:6:5); list each building "
                               "type once"));
  EXPECT_TRUE(city_scene_fails(city(type("perc=\"100\" min_height_m=\"-1\"", "Brick")), 6, 32,
                               "<building_genre min_height_m=\"-1\">: min_height_m must be zero or "
                               "a positive number of metres"));
  EXPECT_TRUE(city_scene_fails(
      city(type("perc=\"100\" max_footprint_m2=\"-5\"", "Brick")), 6, 32,
      "<building_genre max_footprint_m2=\"-5\">: max_footprint_m2 must be zero or a positive "
      "number of square metres"));
  EXPECT_TRUE(city_scene_fails(
      city(type("perc=\"100\" min_height_m=\"40\" max_height_m=\"40\"", "Brick")), 6, 50,
      "<building_genre max_height_m=\"40\">: max_height_m must be greater than min_height_m (40)"));
  EXPECT_TRUE(city_scene_fails(
      city(type("perc=\"100\" min_footprint_m2=\"90\" max_footprint_m2=\"9\"", "Brick")), 6, 54,
      "<building_genre max_footprint_m2=\"9\">: max_footprint_m2 must be greater than "
      "min_footprint_m2 (90)"));
  EXPECT_TRUE(city_scene_fails(
      city(""), 5, 3, "<cityConfiguration>: expected at least one <building_genre> child"));
  // Schema.
  EXPECT_TRUE(city_scene_fails(city("    <building_genre>Brick</building_genre>\n"), 6, 5,
                               "<building_genre>: missing required attribute perc"));
  EXPECT_TRUE(city_scene_fails(
      city(type("perc=\"100\" min_hieght_m=\"3\"", "Brick")), 6, 32,
      "<building_genre min_hieght_m>: unknown attribute; valid: perc, "
      "min_height_m, max_height_m, min_footprint_m2, max_footprint_m2, function, roof_type, "
      "min_year, max_year, min_storeys, max_storeys"));
  EXPECT_TRUE(city_scene_fails(city(type("perc=\"half\"", "Brick")), 6, 21,
                               "<building_genre perc=\"half\">: expected a number, got 'half'"));
  EXPECT_TRUE(city_scene_fails(city("    <genre perc=\"100\">Brick</genre>\n"), 6, 5,
                               "<genre>: unknown element in <cityConfiguration>; valid: "
                               "building_genre"));
  EXPECT_TRUE(city_scene_fails(
      scene_with(boxes(1) + "  <cityConfiguration seed=\"-7\">\n" + type("perc=\"100\"", "Brick") +
                 "  </cityConfiguration>\n"),
      5, 22, "<cityConfiguration seed=\"-7\">: expected a non-negative integer, got '-7'"));
}

}  // namespace
}  // namespace urbanray::scene
