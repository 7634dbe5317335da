// Map coordinates: a scene moved by (85,000, 447,000, 0) m - Delft in EPSG:7415 - gives the
// same results as at the origin, bit for bit. The scene builder moves both to the same local
// frame (scene/local_origin.h); without it, single-precision ray tracing at x = 85,000 m
// resolves only 8 mm and sky view factors differ by up to 0.27.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "pipeline/run.h"
#include "pipeline_test_support.h"
#include "scene/scene_importer.h"
#include "scene/scene_loader.h"

namespace urbanray::pipeline {
namespace {

// Two blocks across a street, a courtyard in one, and a sensor, offset by (dx, dy). Every
// coordinate is a multiple of 1/8 m, exactly representable at both offsets.
std::string scene_text(double dx, double dy) {
  auto x = [&](double v) { return std::to_string(v + dx); };
  auto y = [&](double v) { return std::to_string(v + dy); };
  return R"(<scene version="1" name="moved">
  <location latitude_deg="52.0" longitude_deg="4.36" utc_offset_h="1"/>
  <settings patch_size_m="2" seed="3"/>
  <time start="2003-07-30T10:00" end="2003-07-30T14:00" step_min="60"/>
  <weather clear_sky="true"/>
  <ground x0_m=")" +
         x(-20) + R"(" y0_m=")" + y(-20) + R"(" x1_m=")" + x(50.5) + R"(" y1_m=")" + y(40.25) +
         R"("/>
  <buildings>
    <building id="1" x_m=")" +
         x(0) + R"(" y_m=")" + y(0) + R"(" length_m="12.5" width_m="20" height_m="15"/>
    <building id="2" height_m="9.5"><footprint>)" +
         x(20) + "," + y(0) + " " + x(36) + "," + y(0) + " " + x(36) + "," + y(20) + " " + x(20) +
         "," + y(20) + R"(</footprint>
      <hole>)" +
         x(24) + "," + y(4) + " " + x(32) + "," + y(4) + " " + x(32) + "," + y(16) + " " + x(24) +
         "," + y(16) + R"(</hole></building>
  </buildings>
  <sensors><sensor name="street" x_m=")" +
         x(16.25) + R"(" y_m=")" + y(10) +
         R"(" z_m="1.5" type="six_directional"/></sensors>
</scene>)";
}

std::unique_ptr<pipeline::Run> run_of(double dx, double dy) {
  std::vector<std::string> warnings;
  scene::Scene scene =
      scene::load_scene(scene::SceneInput{"moved.xml", scene_text(dx, dy)}, warnings);
  RunOptions options = testing::quick_options(scene);
  return run_scene(std::move(scene), options);
}

TEST(LocalOrigin, ASceneInMapCoordinatesGivesTheResultsOfTheSceneAtTheOrigin) {
  const std::unique_ptr<pipeline::Run> here = run_of(0, 0);
  const std::unique_ptr<pipeline::Run> there = run_of(85000, 447000);
  EXPECT_EQ(here->scene().georeference.origin_m, (Vec3{0, 0, 0}));
  EXPECT_EQ(there->scene().georeference.origin_m, (Vec3{85000, 447000, 0}));
  ASSERT_EQ(here->mesh().vertices.size(), there->mesh().vertices.size());
  EXPECT_TRUE(std::equal(here->mesh().vertices.begin(), here->mesh().vertices.end(),
                         there->mesh().vertices.begin()));
  ASSERT_EQ(here->recorder().columns(), there->recorder().columns());
  ASSERT_GT(here->recorder().recorded_steps(), 0u);
  for (std::size_t r = 0; r < here->recorder().recorded_steps(); ++r) {
    for (std::size_t c = 0; c < here->recorder().columns().size(); ++c) {
      const std::span<const double> a = here->recorder().values(r, c);
      const std::span<const double> b = there->recorder().values(r, c);
      ASSERT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end()))
          << "step " << r << ", " << here->recorder().columns()[c]->name;
    }
  }
}

}  // namespace
}  // namespace urbanray::pipeline
