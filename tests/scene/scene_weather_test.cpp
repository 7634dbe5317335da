// <time> and <weather>: the simulation period in local standard time and the weather source.
#include <gtest/gtest.h>

#include "core/input_error.h"
#include "scene/scene_loader.h"
#include "scene_test_support.h"

namespace urbanray::scene {
namespace {

using testing::scene_fails;
using testing::scene_with;
using testing::TempDir;

constexpr const char* kLocation =
    "  <location latitude_deg=\"57.7\" longitude_deg=\"11.97\" utc_offset_h=\"1\"/>\n";

TEST(SceneTime, PeriodInLocalStandardTime) {
  TempDir dir;
  const auto path = dir.write(
      "s.xml",
      scene_with(
          std::string(kLocation) +
          "  <time start=\"2003-07-30T00:00\" end=\"2003-08-01T23:00\" step_min=\"60\"/>\n"));
  const Scene scene = load_scene(path);
  ASSERT_TRUE(scene.period.has_value());
  const sky::SimulationPeriod& period = *scene.period;
  EXPECT_EQ(period.start.year, 2003);
  EXPECT_EQ(period.start.month, 7);
  EXPECT_EQ(period.start.day, 30);
  EXPECT_EQ(period.start.utc_offset_h, 1.0);
  EXPECT_EQ(period.end.day, 1);
  EXPECT_EQ(period.end.hour, 23);
  // Three days of hourly steps, both ends included.
  EXPECT_EQ(period.step_count(), 72u);
  const sky::LocalDateTime step25 = period.step_time(25);
  EXPECT_EQ(step25.month, 7);
  EXPECT_EQ(step25.day, 31);
  EXPECT_EQ(step25.hour, 1);
  EXPECT_EQ(step25.minute, 0);
  EXPECT_EQ(period.step_time(71).month, 8);
  EXPECT_EQ(period.step_time(71).hour, 23);
}

TEST(SceneTime, DefaultStepIsAnHourAndAnEqualOffsetIsAccepted) {
  TempDir dir;
  const auto path = dir.write(
      "s.xml", scene_with(std::string(kLocation) +
                          "  <time start=\"2024-02-28T22:00+01:00\" end=\"2024-03-01T02:30\"/>\n"));
  const Scene scene = load_scene(path);
  EXPECT_EQ(scene.period->step_min, 60.0);
  // 22:00 on the 28th to 02:30 on 1 March across the leap day: 28.5 h -> 29 steps.
  EXPECT_EQ(scene.period->step_count(), 29u);
  EXPECT_EQ(scene.period->step_time(26).day, 1);
  EXPECT_EQ(scene.period->step_time(2).day, 29);
}

TEST(SceneTime, Errors) {
  EXPECT_TRUE(scene_fails(
      scene_with(std::string(kLocation) +
                 "  <time start=\"2003-07-30T00:00-07:00\" end=\"2003-07-31T00:00\"/>\n"),
      3, 9,
      "<time start=\"2003-07-30T00:00-07:00\">: times are in the scene's local "
      "standard time (UTC+1 h, from <location utc_offset_h>); expected no offset "
      "or that one"));
  EXPECT_TRUE(
      scene_fails(scene_with(std::string(kLocation) +
                             "  <time start=\"2003-07-30T00:00\" end=\"2003-07-29T00:00\"/>\n"),
                  3, 34,
                  "<time end=\"2003-07-29T00:00\">: the end comes before the start "
                  "(2003-07-30T00:00); expected end >= start"));
  EXPECT_TRUE(scene_fails(
      scene_with(std::string(kLocation) +
                 "  <time start=\"2003-07-30T00:00\" end=\"2003-07-31T00:00\" step_min=\"0\"/>\n"),
      3, 57, "<time step_min=\"0\">: step_min must be a positive number of minutes"));
  EXPECT_TRUE(scene_fails(scene_with("  <time start=\"2003-07-30T00:00\"/>\n"), 2, 3,
                          "<time>: missing required attribute end"));
}

TEST(SceneTime, InvalidDateNamesTheAttribute) {
  TempDir dir;
  const auto path = dir.write(
      "s.xml", scene_with(std::string(kLocation) +
                          "  <time start=\"2003-13-30T00:00\" end=\"2003-07-31T00:00\"/>\n"));
  try {
    load_scene(path);
    FAIL() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.location().line, 3);
    EXPECT_EQ(error.location().column, 9);
    EXPECT_NE(error.message().find("<time start=\"2003-13-30T00:00\">"), std::string::npos)
        << error.what();
    EXPECT_NE(error.message().find("month"), std::string::npos) << error.what();
  }
}

TEST(SceneWeather, ClearSkyWithParameters) {
  TempDir dir;
  const auto path = dir.write(
      "s.xml",
      scene_with(
          "  <weather clear_sky=\"true\" linke_turbidity=\"4.5\" air_temperature_min_C=\"10\" "
          "air_temperature_max_C=\"28\" relative_humidity_percent=\"45\" "
          "wind_speed_m_s=\"3.5\"/>\n"));
  const Scene scene = load_scene(path);
  ASSERT_TRUE(scene.weather.has_value());
  EXPECT_EQ(scene.weather->kind, sky::WeatherSourceKind::clear_sky);
  EXPECT_EQ(scene.weather->synthetic.linke_turbidity, 4.5);
  EXPECT_EQ(scene.weather->synthetic.air_temperature.min_C, 10.0);
  EXPECT_EQ(scene.weather->synthetic.air_temperature.max_C, 28.0);
  EXPECT_EQ(scene.weather->synthetic.air_temperature.hour_of_min, 5.0);  // default
  EXPECT_EQ(scene.weather->synthetic.relative_humidity_percent, 45.0);
  EXPECT_EQ(scene.weather->synthetic.wind_speed_m_s, 3.5);
}

TEST(SceneWeather, FilesAreResolvedRelativeToTheScene) {
  TempDir dir;
  dir.write("weather.epw", "not read at load time\n");
  const auto path = dir.write("s.xml", scene_with("  <weather epw=\"weather.epw\"/>\n"));
  const Scene scene = load_scene(path);
  EXPECT_EQ(scene.weather->kind, sky::WeatherSourceKind::epw);
  EXPECT_EQ(scene.weather->file, dir.path() / "weather.epw");
}

TEST(SceneWeather, Errors) {
  EXPECT_TRUE(
      scene_fails(scene_with("  <weather/>\n"), 2, 3,
                  "<weather>: expected exactly one of epw=\"file.epw\", umep=\"MetFile.txt\" "
                  "or clear_sky=\"true\""));
  EXPECT_TRUE(scene_fails(scene_with("  <weather clear_sky=\"yes\"/>\n"), 2, 12,
                          "<weather clear_sky=\"yes\">: expected clear_sky=\"true\""));
  EXPECT_TRUE(scene_fails(
      scene_with("  <weather clear_sky=\"true\" relative_humidity_percent=\"120\"/>\n"), 2, 29,
      "<weather relative_humidity_percent=\"120\">: relative_humidity_percent must "
      "be within [0, 100]"));
  EXPECT_TRUE(
      scene_fails(scene_with("  <weather epw=\"w.epw\" linke_turbidity=\"3\"/>\n"), 2, 3,
                  "<weather>: the clear-sky parameters (linke_turbidity, air_temperature_*, "
                  "hour_of_*, relative_humidity_percent) apply only with clear_sky=\"true\""));
  EXPECT_TRUE(
      scene_fails(scene_with("  <weather epw=\"w.epw\" sky_emissivity=\"idso\"/>\n"), 2, 24,
                  "<weather sky_emissivity=\"idso\">: unknown clear-sky emissivity 'idso'; valid: "
                  "clark_allen, brutsaert, prata, konzelmann"));
  EXPECT_TRUE(scene_fails(scene_with("  <weather clear_sky=\"true\" air_temperature_min_C=\"30\" "
                                     "air_temperature_max_C=\"20\"/>\n"),
                          2, 3, "<weather>: air_temperature_max_C is below air_temperature_min_C"));
}

TEST(SceneWeather, MissingFileNamesTheResolvedPath) {
  TempDir dir;
  const auto path = dir.write("s.xml", scene_with("  <weather umep=\"MetFile.txt\"/>\n"));
  EXPECT_TRUE(
      testing::throws_input_error([&] { load_scene(path); }, path.string(), 2, 12,
                                  "<weather umep=\"MetFile.txt\">: weather file not found: " +
                                      (dir.path() / "MetFile.txt").string()));
}

}  // namespace
}  // namespace urbanray::scene
