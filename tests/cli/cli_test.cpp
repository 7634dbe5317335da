// End-to-end tests of the urbanray command line: each runs the built executable.
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.h"

namespace {

using namespace urbanray::cli_test;

// A scene whose areas are known exactly: two buildings, a free plate, a 100 m x 80 m ground.
constexpr const char* kSceneXml = R"(<scene version="1" name="cli-test">
  <location latitude_deg="57.70" longitude_deg="11.97" utc_offset_h="1" elevation_m="12"/>
  <settings patch_size_m="2.0" seed="1"/>
  <ground material="asphalt" x0_m="-50" y0_m="-40" x1_m="50" y1_m="40"/>
  <buildings>
    <building id="1" x_m="0" y_m="0" length_m="20" width_m="10" height_m="30"/>
    <building id="2" height_m="12"><footprint>30,0 50,0 50,15 30,15</footprint></building>
  </buildings>
  <surfaces>
    <surface name="plate" material="black"><polygon>0,-20,1 1,-20,1 1,-19,1 0,-19,1</polygon></surface>
  </surfaces>
</scene>
)";

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("urbanray_cli_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    scene_ = dir_ / "scene.xml";
    std::ofstream(scene_) << kSceneXml;
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
  fs::path scene_;
};

TEST_F(Cli, VersionAndHelp) {
  const auto version = run_urbanray("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.output.find("urbanray 0."), std::string::npos) << version.output;

  const auto help = run_urbanray("--help");
  EXPECT_EQ(help.exit_code, 0);
  for (const char* command : {"info", "patches", "import", "run"}) {
    EXPECT_NE(help.output.find(command), std::string::npos) << command;
  }
  const auto info_help = run_urbanray("info --help");
  EXPECT_EQ(info_help.exit_code, 0);
  EXPECT_NE(info_help.output.find("--json"), std::string::npos);
}

TEST_F(Cli, UsageErrorsExitWithTwo) {
  EXPECT_EQ(run_urbanray("").exit_code, 2);
  EXPECT_EQ(run_urbanray("frobnicate").exit_code, 2);
  EXPECT_EQ(run_urbanray("info").exit_code, 2);
  EXPECT_EQ(run_urbanray("info " + scene_.string() + " --no-such-flag").exit_code, 2);
}

TEST_F(Cli, InfoJsonHasCountsAndAnalyticAreas) {
  const auto result = run_urbanray("info --json " + scene_.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const auto json = nlohmann::json::parse(result.output);
  EXPECT_EQ(json.at("buildings").get<int>(), 2);
  // 4 + 4 walls, 2 roofs, 1 free surface, 1 ground.
  EXPECT_EQ(json.at("faces").get<int>(), 12);
  EXPECT_GT(json.at("patches").get<int>(), 0);
  EXPECT_GE(json.at("triangles").get<int>(), json.at("patches").get<int>());
  const auto& area = json.at("area_m2");
  EXPECT_NEAR(area.at("wall").get<double>(), 2 * (20 + 10) * 30 + 2 * (20 + 15) * 12, 1e-6);
  EXPECT_NEAR(area.at("roof").get<double>(), 20 * 10 + 20 * 15, 1e-6);
  EXPECT_NEAR(area.at("ground").get<double>(), 100 * 80 - 20 * 10 - 20 * 15, 1e-6);
  EXPECT_NEAR(area.at("free").get<double>(), 1.0, 1e-9);
}

TEST_F(Cli, PatchesCsvHasHeaderAndOneRowPerPatch) {
  const auto csv_path = dir_ / "patches.csv";
  const auto result = run_urbanray("patches " + scene_.string() + " -o " + csv_path.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const auto info = nlohmann::json::parse(run_urbanray("info --json " + scene_.string()).output);
  std::istringstream csv(read_file(csv_path));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "patch_id,building_id,surface,face_id,cx_m,cy_m,cz_m,nx,ny,nz,area_m2,material");
  int rows = 0;
  double area_m2 = 0.0;
  while (std::getline(csv, line)) {
    ++rows;
    const auto last_comma = line.rfind(',');
    const auto area_comma = line.rfind(',', last_comma - 1);
    area_m2 += std::stod(line.substr(area_comma + 1, last_comma - area_comma - 1));
  }
  EXPECT_EQ(rows, info.at("patches").get<int>());
  EXPECT_NEAR(area_m2, 2640 + 500 + (8000 - 500) + 1, 1e-6);
}

TEST_F(Cli, BadSceneExitsWithTwoNamesTheLocationAndWritesNothing) {
  const auto bad = dir_ / "bad.xml";
  std::ofstream(bad)
      << "<scene version=\"1\" name=\"bad\">\n  <settings patch_sise_m=\"1\"/>\n</scene>\n";
  const auto csv_path = dir_ / "out.csv";
  const auto result = run_urbanray("patches " + bad.string() + " -o " + csv_path.string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find(bad.string() + ":2:13"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("patch_sise_m"), std::string::npos) << result.output;
  EXPECT_FALSE(fs::exists(csv_path));

  const auto missing = run_urbanray("info " + (dir_ / "missing.xml").string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("missing.xml"), std::string::npos) << missing.output;
}

TEST_F(Cli, RunWithUnbuiltBackendListsTheBuiltOnesAndCreatesNoFolder) {
  const auto out = dir_ / "results";
  const auto scene = dir_ / "timed.xml";
  std::string xml = kSceneXml;
  xml.replace(xml.find("  <ground"), 0,
              "  <time start=\"2021-07-30T00:00\" end=\"2021-07-30T23:00\"/>\n"
              "  <weather clear_sky=\"true\"/>\n");
  std::ofstream(scene) << xml;
  const auto result =
      run_urbanray("run " + scene.string() + " --out " + out.string() + " --backend optix");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find("optix"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("brute_force"), std::string::npos) << result.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Cli, ImportQuicWritesALoadableScene) {
  const auto imported = dir_ / "imported.xml";
  const auto result = run_urbanray(
      "import quic " URBANRAY_TEST_DATA_DIR "/scene/QU_buildings.inp -o " + imported.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const auto info = run_urbanray("info --json " + imported.string());
  ASSERT_EQ(info.exit_code, 0) << info.output;
  EXPECT_GT(nlohmann::json::parse(info.output).at("buildings").get<int>(), 0);
}

TEST_F(Cli, AFileNoImporterReadsExitsWithTwoSayingWhatItLooksLike) {
  const auto model = dir_ / "streets.geojson";
  std::ofstream(model) << "{\"type\": \"FeatureCollection\", \"features\": []}\n";
  const auto out = dir_ / "results";
  const auto result = run_urbanray("run " + model.string() + " --out " + out.string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find(model.string() + ":1:1: not a scene urbanray can read: the file "
                                                "looks like a GeoJSON file"),
            std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("urbanray scene XML"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("QUIC project"), std::string::npos) << result.output;
  EXPECT_EQ(result.output.find("malformed XML"), std::string::npos) << result.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Cli, AQuicProjectGivenAloneIsAScene) {
  const auto info = run_urbanray("info --json " URBANRAY_TEST_DATA_DIR "/scene/QU_buildings.inp");
  ASSERT_EQ(info.exit_code, 0) << info.output;
  EXPECT_EQ(
      nlohmann::json::parse(info.output.substr(info.output.find('{'))).at("buildings").get<int>(),
      4);
}

TEST_F(Cli, BundledExampleRuns) {
  const auto result = run_urbanray("info --json " URBANRAY_EXAMPLES_DIR "/two-buildings/scene.xml");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_EQ(nlohmann::json::parse(result.output).at("buildings").get<int>(), 2);
}

TEST_F(Cli, SunReproducesTheSpaPaperExample) {
  const auto result = run_urbanray(
      "sun --lat 39.742476 --lon -105.1786 --time 2003-10-17T12:30:30-07:00 --elevation 1830.14 "
      "--pressure 820 --temperature 11 --delta-t 67 --slope 30 --azimuth-rotation -10 --json");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const auto json = nlohmann::json::parse(result.output);
  // Reda & Andreas (2004), Table A5.1, to the digits published.
  EXPECT_NEAR(json.at("zenith_deg").get<double>(), 50.127954, 5e-7);
  EXPECT_NEAR(json.at("apparent_zenith_deg").get<double>(), 50.11162, 5e-6);
  EXPECT_NEAR(json.at("elevation_deg").get<double>(), 39.888378, 5e-7);
  EXPECT_NEAR(json.at("azimuth_deg").get<double>(), 194.34024, 5e-6);
  EXPECT_NEAR(json.at("incidence_deg").get<double>(), 25.18700, 5e-6);
  EXPECT_NEAR(json.at("equation_of_time_min").get<double>(), 14.641503, 1e-5);
  EXPECT_EQ(json.at("sunrise").get<std::string>(), "2003-10-17T06:12:43-07:00");
  const auto direction = json.at("sun_direction");
  ASSERT_EQ(direction.size(), 3u);
  const double norm = std::hypot(direction[0].get<double>(), direction[1].get<double>(),
                                 direction[2].get<double>());
  EXPECT_NEAR(norm, 1.0, 1e-12);
  EXPECT_LT(direction[1].get<double>(), 0.0);  // azimuth 194: the sun is to the south
}

TEST_F(Cli, SunInPolarNightHasNoSunrise) {
  const auto result =
      run_urbanray("sun --lat 69.65 --lon 18.96 --time 2021-12-21T12:00+01:00 --json");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const auto json = nlohmann::json::parse(result.output);
  EXPECT_TRUE(json.at("sunrise").is_null());
  EXPECT_TRUE(json.at("sunset").is_null());
  EXPECT_GT(json.at("zenith_deg").get<double>(), 90.0);
  EXPECT_EQ(run_urbanray("sun --lat 95 --lon 0 --time 2021-12-21T12:00Z").exit_code, 2);
}

TEST_F(Cli, WeatherWritesOneRowPerStep) {
  const auto scene = dir_ / "weather.xml";
  std::ofstream(scene)
      << "<scene version=\"1\" name=\"w\">\n"
         "  <location latitude_deg=\"57.7\" longitude_deg=\"11.97\" utc_offset_h=\"1\"/>\n"
         "  <time start=\"2021-06-21T00:00\" end=\"2021-06-21T23:00\" step_min=\"60\"/>\n"
         "  <weather clear_sky=\"true\"/>\n"
         "</scene>\n";
  const auto csv_path = dir_ / "forcing.csv";
  const auto result = run_urbanray("weather " + scene.string() + " --csv " + csv_path.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  std::istringstream csv(read_file(csv_path));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line,
            "time,sun_zenith_deg,sun_azimuth_deg,dni_W_m2,dhi_W_m2,ghi_W_m2,air_temperature_C,"
            "relative_humidity_percent,wind_speed_m_s,sky_longwave_W_m2");
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 24);

  // Without <time> there is nothing to tabulate: an input error, and no file.
  const auto csv2 = dir_ / "none.csv";
  const auto missing = run_urbanray("weather " + scene_.string() + " --csv " + csv2.string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("<time"), std::string::npos) << missing.output;
  EXPECT_FALSE(fs::exists(csv2));
}

TEST_F(Cli, ViewfactorsWritesPatchAndPairTables) {
  const auto out = dir_ / "vf";
  const auto result = run_urbanray("viewfactors " + scene_.string() + " --out " + out.string() +
                                   " --rays-per-point 16");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  std::istringstream patches(read_file(out / "patches.csv"));
  std::string header;
  std::getline(patches, header);
  EXPECT_EQ(header,
            "patch_id,building_id,surface,face_id,cx_m,cy_m,cz_m,nx,ny,nz,area_m2,material,"
            "sky_view_factor,sky_view_factor_stderr");
  std::istringstream pairs(read_file(out / "viewfactors.csv"));
  std::getline(pairs, header);
  EXPECT_EQ(header, "from_patch,to_patch,F,F_stderr");
  std::string row;
  EXPECT_TRUE(
      static_cast<bool>(std::getline(pairs, row)));  // buildings see each other and the ground
}

}  // namespace
