// Golden images: one small scene (the box of render_test_scene.h on its ground, 64 x 48,
// 4 samples per pixel) per mode, compared with tests/data/render/*.png within a tolerance
// (every channel within 2 levels on at least 99.5 % of the pixels), so that a change to the
// shading shows up while last-bit differences between ray-tracing kernels do not.
//
// To regenerate after an intended change, run the test with URBANRAY_UPDATE_GOLDEN=1 in the
// environment: it writes the goldens and passes; look at them before committing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "mesh/element.h"
#include "render/renderer.h"
#include "render_test_scene.h"
#include "sky/perez_sky.h"

namespace urbanray::render {
namespace {

constexpr int kTolerance = 2;             // levels per channel
constexpr double kRequiredShare = 0.995;  // of the pixels within the tolerance

std::filesystem::path golden_path(const std::string& name) {
  return std::filesystem::path(URBANRAY_TEST_DATA_DIR) / "render" / (name + ".png");
}

bool updating_goldens() {
  const char* value = std::getenv("URBANRAY_UPDATE_GOLDEN");
  return value != nullptr && std::string(value) == "1";
}

void compare_with_golden(const materials::Image& image, const std::string& name) {
  const std::filesystem::path path = golden_path(name);
  if (updating_goldens()) {
    std::filesystem::create_directories(path.parent_path());
    image.write_png(path);
    std::cout << "wrote " << path << "\n";
    return;
  }
  ASSERT_TRUE(std::filesystem::exists(path))
      << path << " is missing: run with URBANRAY_UPDATE_GOLDEN=1 to write it";
  const materials::Image golden = materials::Image::read(path);
  ASSERT_EQ(golden.width(), image.width());
  ASSERT_EQ(golden.height(), image.height());
  int within = 0;
  int worst = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const materials::Rgb8 a = image.at(x, y);
      const materials::Rgb8 b = golden.at(x, y);
      const int d = std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
      worst = std::max(worst, d);
      within += d <= kTolerance ? 1 : 0;
    }
  }
  const double share = static_cast<double>(within) / (image.width() * image.height());
  EXPECT_GE(share, kRequiredShare) << name << ": largest channel difference " << worst;
}

Camera golden_camera() { return testing::box_overview_camera(64, 48); }

TEST(GoldenImage, Visual) {
  const auto box = testing::make_box_scene();
  const Renderer renderer(box->mesh, *box->tracer);
  VisualSettings settings;
  settings.sun_direction = sky::direction_from_angles(50.0, 210.0);
  settings.samples_per_pixel = 4;
  settings.seed = 1;
  compare_with_golden(renderer.render_visual(golden_camera(), settings), "box_visual");
}

TEST(GoldenImage, FalseColourWithColourBar) {
  const auto box = testing::make_box_scene();
  const Renderer renderer(box->mesh, *box->tracer);
  const mesh::ElementTable elements = mesh::detailed_elements(box->mesh);
  // Each element's patch height (m); the windows 9, the top of the range.
  const auto glass = testing::test_building_type().window_material;
  std::vector<double> values;
  for (const mesh::Element& element : elements.elements) {
    values.push_back(element.material == glass ? 9.0
                                               : box->mesh.patches[element.patch_id].centroid_m.z);
  }
  FieldSettings settings;
  settings.label = "z";
  settings.unit = "m";
  settings.samples_per_pixel = 4;
  settings.seed = 1;
  compare_with_golden(renderer.render_field(golden_camera(), values, elements, settings),
                      "box_field");
}

}  // namespace
}  // namespace urbanray::render
