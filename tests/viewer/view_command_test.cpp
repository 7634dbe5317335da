// End-to-end tests of `urbanray view`: under a virtual X display (xvfb-run, Mesa's software
// OpenGL) it renders frames and saves a screenshot of the asked size; without a display it
// fails at once with the fix in the message; input errors come before the display check.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_runner.h"
#include "materials/image.h"

namespace {

using namespace urbanray::cli_test;

// One 10 m x 8 m x 9 m building on a 60 m ground, three hourly steps around noon of a clear
// midsummer day in Gothenburg.
constexpr const char* kSceneXml = R"(<scene version="1" name="view-test">
  <location latitude_deg="57.70" longitude_deg="11.97" utc_offset_h="1" elevation_m="12"/>
  <settings patch_size_m="4.0" seed="1"/>
  <time start="2021-06-21T11:00" end="2021-06-21T13:00" step_min="60"/>
  <weather clear_sky="true"/>
  <ground material="asphalt" x0_m="-30" y0_m="-30" x1_m="30" y1_m="30"/>
  <buildings>
    <building id="1" x_m="0" y_m="0" length_m="10" width_m="8" height_m="9"/>
  </buildings>
  <cameras>
    <camera name="south" eye="5 -40 20" look_at="5 4 4" fov_deg="50" width="320" height="200"/>
  </cameras>
</scene>
)";

bool have_xvfb_run() { return std::system("command -v xvfb-run >/dev/null 2>&1") == 0; }

// A virtual display for the command. Under AddressSanitizer (CI's sanitizer build) leak
// checking is off for it: Mesa's OpenGL driver, which GLFW loads and unloads, leaves a few
// hundred bytes that LeakSanitizer reports from an unloaded module, without symbols to suppress
// them by. The viewer's own code is leak-checked by urbanray_viewer_tests (everything but the
// window).
std::string xvfb() {
  return "xvfb-run -a -s '-screen 0 640x480x24' env "
         "ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0\" ";
}

// Whether every pixel of column x has the same colour.
bool column_uniform(const urbanray::materials::Image& image, int x) {
  for (int y = 1; y < image.height(); ++y) {
    if (!(image.at(x, y) == image.at(x, 0))) return false;
  }
  return true;
}

class ViewCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("urbanray_view_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    scene_ = dir_ / "scene.xml";
    std::ofstream(scene_) << kSceneXml;
  }
  void TearDown() override { fs::remove_all(dir_); }

  // urbanray with the given arguments, with or without a display.
  Result view(const std::string& arguments, bool display) {
    const std::string command = std::string(URBANRAY_EXECUTABLE) + " " + arguments;
    if (!display) return run_shell("env -u DISPLAY " + command);
    return run_shell(xvfb() + command);
  }

  fs::path dir_;
  fs::path scene_;
};

TEST_F(ViewCommand, RendersFramesAndSavesAScreenshotOfTheAskedSize) {
  if (!have_xvfb_run()) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth)";
  const fs::path shot = dir_ / "shot.png";
  const Result result = view(
      "view " + scene_.string() + " --frames 3 --screenshot " + shot.string() + " --size 64x48",
      true);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("screenshot: " + shot.string()), std::string::npos) << result.output;
  ASSERT_TRUE(fs::exists(shot));
  const auto image = urbanray::materials::Image::read(shot);
  EXPECT_EQ(image.width(), 64);
  EXPECT_EQ(image.height(), 48);
  // A picture of sky, ground and a building, not one colour.
  bool uniform = true;
  for (int y = 0; y < image.height() && uniform; ++y) {
    for (int x = 0; x < image.width() && uniform; ++x) uniform = image.at(x, y) == image.at(0, 0);
  }
  EXPECT_FALSE(uniform);
  // The scene camera looks down by atan(16 / 44) = 20 deg with a 25 deg half-field: the top
  // row is sky (blue above red), the bottom row ground.
  const auto top = image.at(32, 0);
  EXPECT_GT(top.b, top.r);
}

TEST_F(ViewCommand, ShowsARunsFieldWithItsColourBar) {
  if (!have_xvfb_run()) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth)";
  const fs::path run = dir_ / "run";
  const Result ran = run_shell(
      std::string(URBANRAY_EXECUTABLE) + " run " + scene_.string() + " --out " + run.string() +
      " --sample-grid 2 --rays-per-point 16 --sensor-rays 16 --spin-up-days 0");
  ASSERT_EQ(ran.exit_code, 0) << ran.output;
  const fs::path field = dir_ / "temperature.png";
  const fs::path visual = dir_ / "visual.png";
  const Result shown =
      view("view " + scene_.string() + " --run " + run.string() +
               " --mode temperature --frames 2 --size 96x64 --screenshot " + field.string(),
           true);
  ASSERT_EQ(shown.exit_code, 0) << shown.output;
  const Result plain = view("view " + scene_.string() + " --run " + run.string() +
                                " --frames 2 --size 96x64 --screenshot " + visual.string(),
                            true);
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  const auto field_image = urbanray::materials::Image::read(field);
  const auto visual_image = urbanray::materials::Image::read(visual);
  ASSERT_EQ(field_image.width(), 96);
  ASSERT_EQ(field_image.height(), 64);
  // The colour bar's panel covers the right edge of the field picture (its last column is
  // the panel's margin: one colour), the visual picture shows the scene there.
  EXPECT_TRUE(column_uniform(field_image, 95));
  EXPECT_FALSE(column_uniform(visual_image, 95));
}

TEST_F(ViewCommand, WithoutADisplayItFailsAtOnceWithTheFix) {
  const Result result = view("view " + scene_.string() + " --frames 1", false);
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("no display"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("DISPLAY"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("xvfb-run -a urbanray view"), std::string::npos) << result.output;
}

TEST_F(ViewCommand, InputErrorsComeBeforeTheDisplay) {
  // A step field needs a run: exit code 2 even without a display.
  const Result no_run = view("view " + scene_.string() + " --mode temperature", false);
  EXPECT_EQ(no_run.exit_code, 2) << no_run.output;
  EXPECT_NE(no_run.output.find("--run"), std::string::npos) << no_run.output;
  const Result camera = view("view " + scene_.string() + " --camera north", false);
  EXPECT_EQ(camera.exit_code, 2) << camera.output;
  EXPECT_NE(camera.output.find("south"), std::string::npos) << camera.output;  // the known cameras
  const Result size = view("view " + scene_.string() + " --size 64by48", false);
  EXPECT_EQ(size.exit_code, 2) << size.output;
  EXPECT_NE(size.output.find("--size"), std::string::npos) << size.output;
  const Result shot = view(
      "view " + scene_.string() + " --screenshot " + (dir_ / "no/such/dir/x.png").string(), false);
  EXPECT_EQ(shot.exit_code, 2) << shot.output;
  const Result frames = view("view " + scene_.string() + " --frames 0", false);
  EXPECT_EQ(frames.exit_code, 2) << frames.output;
}

}  // namespace
