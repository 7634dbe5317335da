// The scene sources' seam (scene/scene_importer.h): each input goes to the importer that reads
// it - scene XML from a file or from text, a QUIC project on its own - and becomes the same
// kind of scene; an input no importer reads is refused naming what it looks like and what
// urbanray reads, never with an XML parser's complaint at some byte.
#include "scene/scene_importer.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/input_error.h"
#include "scene/input_kind.h"
#include "scene/quic_import.h"
#include "scene/scene_loader.h"
#include "scene_test_support.h"
#include "support/third_party_data.h"

namespace urbanray::scene {
namespace {

using testing::TempDir;

const std::string kQuicFixture = URBANRAY_TEST_DATA_DIR "/scene/QU_buildings.inp";

// The message of loading `text` as the file `name`.
std::string refusal(const std::string& name, const std::string& text) {
  std::vector<std::string> warnings;
  try {
    load_scene(SceneInput{name, text}, warnings);
  } catch (const InputError& error) {
    return error.what();
  }
  return "(loaded)";
}

const std::string kReadable =
    "; urbanray reads urbanray scene XML: a <scene version=\"1\"> XML file "
    "(docs/scene-format.md); QUIC project: a QU_buildings.inp (QUIC 5.92, 6.01, 6.1; its "
    "first line \"!QUIC <version>\"); CityJSON: a CityJSON 1.0, 1.1 or 2.0 model or a "
    "CityJSONSeq, also zipped (Building and BuildingPart, any LoD); CityGML: a CityGML 1.0 or "
    "2.0 model (Building and BuildingPart, LoD0 to LoD2, libcitygml); OBJ: a Wavefront OBJ "
    "model, Z up, in metres (each object or group a building)";

TEST(SceneImporter, AGeoJsonFileIsNamedAsOneWithTheImportersThereAre) {
  EXPECT_EQ(refusal("streets.geojson", "{\"type\": \"FeatureCollection\", \"features\": []}"),
            "streets.geojson:1:1: not a scene urbanray can read: the file looks like a GeoJSON "
            "file (JSON with \"type\": \"FeatureCollection\")" +
                kReadable);
}

TEST(SceneImporter, ACityJsonModelWithoutVerticesSaysWhatItLacks) {
  EXPECT_EQ(
      refusal("delft.json", "{\"type\": \"CityJSON\", \"version\": \"2.0\", \"CityObjects\": {}}"),
      "delft.json:1:1: not a CityJSON model: it has no \"vertices\" (a CityJSON file has "
      "\"type\", \"version\", \"CityObjects\" and \"vertices\")");
}

TEST(SceneImporter, OtherFormatsAreNamedByTheirFirstBytes) {
  const auto looks_like = [](const std::string& text) { return input_kind(text); };
  EXPECT_EQ(looks_like(std::string("II*\0\x08\0\0\0", 8)), "a TIFF image (a GeoTIFF raster?)");
  EXPECT_EQ(looks_like(std::string("MM\0*\0\0\0\x08", 8)), "a TIFF image (a GeoTIFF raster?)");
  EXPECT_EQ(looks_like("<?xml version=\"1.0\"?>\n<!-- Berlin -->\n<core:CityModel "
                       "xmlns:core=\"http://www.opengis.net/citygml/1.0\">"),
            "a CityGML city model (XML with a <CityModel> root)");
  EXPECT_EQ(looks_like("# Blender\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), "a Wavefront OBJ mesh");
  EXPECT_EQ(looks_like("LOCATION,Gothenburg,,SWE,SRC-TMYx,025260,57.663,12.280,1.0,154.0\n"),
            "an EnergyPlus weather file (EPW; give it to urbanray run --epw)");
  EXPECT_EQ(looks_like("{\"type\": \"FeatureCollection\", \"features\": []}"),
            "a GeoJSON file (JSON with \"type\": \"FeatureCollection\")");
  EXPECT_EQ(looks_like(std::string("\x89PNG\r\n\x1a\n", 8)), "a PNG image");
  EXPECT_EQ(looks_like("PK\x03\x04..."), "a ZIP archive (a zipped city model?)");
  EXPECT_EQ(looks_like("x,y,z\n1,2,3\n"), "a text file starting \"x,y,z\"");
  EXPECT_EQ(first_xml_element("\xEF\xBB\xBF<?xml version=\"1.0\"?><!DOCTYPE x><scene a=\"1\">"),
            "scene");
}

TEST(SceneImporter, ACityGmlModelIsReadByItsImporterAndAnotherXmlRootGetsTheSceneReaders) {
  const SceneInput model{"berlin.gml", "<?xml version=\"1.0\"?>\n<CityModel/>\n"};
  EXPECT_EQ(importer_for(model), &citygml_scene_importer());
  EXPECT_EQ(refusal(model.path, model.text), "(loaded)");  // a model without buildings
  // An XML file of another root is still a scene file with a mistake in it.
  EXPECT_NE(refusal("s.xml", "<scenery version=\"1\" name=\"t\"/>\n").find("s.xml:1:1: <scenery"),
            std::string::npos)
      << refusal("s.xml", "<scenery version=\"1\" name=\"t\"/>\n");
}

TEST(SceneImporter, SceneXmlTextInMemoryLoadsAsAFileWouldAndItsErrorsNameItsLines) {
  const std::string body = testing::scene_with(
      "  <buildings><building id=\"1\" x_m=\"0\" y_m=\"0\" length_m=\"10\" width_m=\"8\" "
      "height_m=\"12\"/></buildings>\n");
  std::vector<std::string> warnings;
  const Scene from_text = load_scene(SceneInput{"inline.xml", body}, warnings);
  const TempDir dir;
  const Scene from_file = load_scene(dir.write("s.xml", body), warnings);
  ASSERT_EQ(from_text.buildings.size(), 1u);
  EXPECT_EQ(from_text.buildings[0].footprint_m, from_file.buildings[0].footprint_m);
  EXPECT_EQ(importer_for(SceneInput{"inline.xml", body}), &xml_scene_importer());
  EXPECT_EQ(refusal("inline.xml",
                    testing::scene_with("  <buildings><building id=\"1\"/>\n</buildings>\n")),
            "inline.xml:2:14: <building>: missing required attribute height_m");
}

TEST(SceneImporter, AQuicProjectAloneIsTheSceneImportQuicWrites) {
  std::vector<std::string> warnings;
  const Scene project = load_scene(kQuicFixture, warnings);
  ASSERT_EQ(warnings.size(), 1u);  // its canopy
  EXPECT_NE(warnings[0].find("skipped 1 canopy building"), std::string::npos);
  const TempDir dir;
  const Scene imported =
      load_scene(dir.write("imported.xml", import_quic_as_scene_xml(kQuicFixture)));
  EXPECT_EQ(project.name, "QU_buildings");
  ASSERT_TRUE(project.ground && imported.ground);
  EXPECT_EQ(project.ground->x0_m, imported.ground->x0_m);
  EXPECT_EQ(project.ground->y1_m, imported.ground->y1_m);
  EXPECT_EQ(project.ground->material, imported.ground->material);
  ASSERT_EQ(project.buildings.size(), imported.buildings.size());
  for (std::size_t i = 0; i < project.buildings.size(); ++i) {
    EXPECT_EQ(project.buildings[i].id, imported.buildings[i].id);
    EXPECT_EQ(project.buildings[i].footprint_m, imported.buildings[i].footprint_m);  // bit for bit
    EXPECT_EQ(project.buildings[i].roof_u_axis_deg, imported.buildings[i].roof_u_axis_deg);
  }
  EXPECT_EQ(importer_for(read_scene_input(kQuicFixture)), &quic_scene_importer());
}

TEST(SceneImporter, AQuicProjectsErrorsNameTheQuicFileAndBuilding) {
  const TempDir dir;
  const std::string text =
      "!QUIC 6.1\n0.1 !roughness\n1 !buildings\n0 !nodes\n!Start Building 4\n1\n1\n1\n-15\n0\n"
      "0\n0\n0\n0\n10\n10\n0\n!End Building 4\n";
  const std::string message = refusal("QU_buildings.inp", text);
  EXPECT_EQ(message.rfind("QU_buildings.inp:", 0), 0u) << message;
  EXPECT_NE(message.find("Height [m] of building 4 must be a positive number"), std::string::npos)
      << message;
}

TEST(SceneImporter, TheThirdPartyModelsUrbanrayDoesNotReadAreNamedForWhatTheyAre) {
  UR_REQUIRE_THIRD_PARTY_DATA(delft, "city/delft.json");
  UR_REQUIRE_THIRD_PARTY_DATA(berlin, "city/berlin_open_data_sample_data.citygml");
  UR_REQUIRE_THIRD_PARTY_DATA(dsm, "measurements/gothenburg/gustav_adolfs/DSM_GA.tif");
  const auto refused = [](const std::filesystem::path& path) {
    try {
      load_scene(path);
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("(loaded)");
  };
  EXPECT_EQ(refused(delft), "(loaded)");   // CityJSON is read (cityjson_test.cpp)
  EXPECT_EQ(refused(berlin), "(loaded)");  // CityGML is read (city_data_test.cpp)
  EXPECT_NE(refused(dsm).find("the file looks like a TIFF image"), std::string::npos)
      << refused(dsm);
}

}  // namespace
}  // namespace urbanray::scene
