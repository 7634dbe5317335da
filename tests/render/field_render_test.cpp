// False-colour renders of the box scene: element values through the colour map, the range,
// windows' own values with material detail, what is not a value.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <tbb/global_control.h>

#include "materials/material_catalog.h"
#include "mesh/element.h"
#include "render/renderer.h"
#include "render_test_scene.h"

namespace urbanray::render {
namespace {

using testing::make_box_scene;

Camera south_wall_camera() {
  // Head-on to the south wall (y = 0), from 20 m: windows at x in [2, 4) and [6, 8), z in
  // [3.75, 5.25) on the middle floor; the ground below, the sky above the 9 m roof line.
  Camera camera;
  camera.eye = {5.0, -20.0, 4.5};
  camera.look_at = {5.0, 0.0, 4.5};
  camera.fov_deg = 40.0;
  camera.width = 96;
  camera.height = 64;
  return camera;
}

std::pair<int, int> pixel_of(const Camera& camera, const Vec3& point) {
  const auto p = CameraFrame(camera).project(point);
  EXPECT_TRUE(p.has_value());
  return {static_cast<int>(std::floor(p->x)), static_cast<int>(std::floor(p->y))};
}

// Glass elements 10, every other element its patch's height z / 10 (0 on the ground, < 1),
// and the north wall (out of view) 1000.
std::vector<double> test_field(const mesh::Mesh& mesh, const mesh::ElementTable& elements) {
  const auto glass = *materials::MaterialCatalog::builtin().find("glass");
  std::vector<double> values;
  for (const mesh::Element& element : elements.elements) {
    const mesh::Patch& patch = mesh.patches[element.patch_id];
    if (patch.kind == mesh::SurfaceKind::wall && patch.normal.y > 0.5) {
      values.push_back(1000.0);
    } else if (element.material == glass) {
      values.push_back(10.0);
    } else {
      values.push_back(patch.centroid_m.z / 10.0);
    }
  }
  return values;
}

TEST(FieldRender, WindowsShowTheirOwnValuesAndTheMaxIsTheMapsLastColour) {
  const auto box = make_box_scene();
  const Renderer renderer(box->mesh, *box->tracer);
  const mesh::ElementTable elements = mesh::detailed_elements(box->mesh);
  const std::vector<double> values = test_field(box->mesh, elements);
  FieldSettings settings;
  settings.view_shading = 0.0;
  settings.colour_bar = false;
  const Camera camera = south_wall_camera();
  const FieldImage field = renderer.render_field_image(camera, values, elements, settings);
  // The automatic range is that of what is seen: the ground's 0 to the windows' 10 (not the
  // hidden north wall's 1000).
  EXPECT_EQ(field.range, (ValueRange{0.0, 10.0}));
  const auto [wx, wy] = pixel_of(camera, {3.0, 0.0, 4.5});
  EXPECT_EQ(field.image.at(wx, wy), colour_map_srgb8(ColourMap::viridis, 1.0));
  // The wall beside the window: the 9 m wall is cut into 5 rows of 1.8 m patches (at most
  // 2 m), so (5, 4.5) is on the row z in [3.6, 5.4), centroid 4.5: value 0.45, t = 0.045.
  const auto [bx, by] = pixel_of(camera, {5.0, 0.0, 4.5});
  EXPECT_EQ(field.image.at(bx, by), colour_map_srgb8(ColourMap::viridis, 0.045));
  // The ground in front: value 0, the map's first colour.
  const auto [gx, gy] = pixel_of(camera, {5.0, -6.0, 0.0});
  EXPECT_EQ(field.image.at(gx, gy), colour_map_srgb8(ColourMap::viridis, 0.0));
  // Above the roof: the background.
  EXPECT_EQ(field.image.at(48, 0), (materials::Rgb8{srgb8_from_linear(kFieldBackground.r),
                                                    srgb8_from_linear(kFieldBackground.g),
                                                    srgb8_from_linear(kFieldBackground.b)}));
}

TEST(FieldRender, AccumulatingFramesIsTheMeanOfTheirSamples) {
  // A progressive viewer adds one frame after another to a film; with the same seed and
  // sample count, one accumulated frame is the render itself (colour bar off).
  const auto box = make_box_scene();
  const Renderer renderer(box->mesh, *box->tracer);
  const mesh::ElementTable elements = mesh::detailed_elements(box->mesh);
  const std::vector<double> values = test_field(box->mesh, elements);
  FieldSettings settings;
  settings.range = ValueRange{0.0, 10.0};
  settings.colour_bar = false;
  const Camera camera = south_wall_camera();
  ImageFilm film(camera.width, camera.height);
  renderer.accumulate_field(camera, values, elements, settings, film);
  EXPECT_EQ(film.to_srgb8(), renderer.render_field(camera, values, elements, settings));

  FieldSettings no_range = settings;
  no_range.range.reset();
  EXPECT_THROW(renderer.accumulate_field(camera, values, elements, no_range, film),
               std::invalid_argument);
  ImageFilm wrong_size(camera.width + 1, camera.height);
  EXPECT_THROW(renderer.accumulate_field(camera, values, elements, settings, wrong_size),
               std::invalid_argument);
}

TEST(FieldRender, WithoutMaterialDetailTheWindowHasItsPatchsValue) {
  const auto box = make_box_scene();
  const Renderer renderer(box->mesh, *box->tracer);
  const mesh::ElementTable elements = mesh::one_element_per_patch(box->mesh);
  const std::vector<double> values = test_field(box->mesh, elements);
  FieldSettings settings;
  settings.view_shading = 0.0;
  settings.range = ValueRange{0.0, 1.0};
  const Camera camera = south_wall_camera();
  const materials::Image image = renderer.render_field(camera, values, elements, settings);
  // The window at (3, 4.5) is on the patch x in [2, 4), z in [3.6, 5.4): centroid z 4.5,
  // value 0.45, as the wall around it.
  const auto [wx, wy] = pixel_of(camera, {3.0, 0.0, 4.5});
  EXPECT_EQ(image.at(wx, wy), colour_map_srgb8(ColourMap::viridis, 0.45));
}

TEST(FieldRender, AGivenRangeClampsAndTheAllElementsRangeIncludesHiddenOnes) {
  const auto box = make_box_scene();
  const Renderer renderer(box->mesh, *box->tracer);
  const mesh::ElementTable elements = mesh::detailed_elements(box->mesh);
  const std::vector<double> values = test_field(box->mesh, elements);
  FieldSettings settings;
  settings.view_shading = 0.0;
  settings.colour_map = ColourMap::inferno;
  settings.range = ValueRange{0.2, 0.4};
  const Camera camera = south_wall_camera();
  const materials::Image image = renderer.render_field(camera, values, elements, settings);
  const auto [wx, wy] = pixel_of(camera, {3.0, 0.0, 4.5});
  EXPECT_EQ(image.at(wx, wy), colour_map_srgb8(ColourMap::inferno, 1.0)) << "10 is above the range";
  const auto [gx, gy] = pixel_of(camera, {5.0, -6.0, 0.0});
  EXPECT_EQ(image.at(gx, gy), colour_map_srgb8(ColourMap::inferno, 0.0)) << "0 is below it";

  settings.range.reset();
  settings.auto_range = AutoRange::all;
  EXPECT_EQ(renderer.render_field_image(camera, values, elements, settings).range,
            (ValueRange{0.0, 1000.0}));
}

TEST(FieldRender, ViewShadingDarkensObliqueSurfacesOnly) {
  const auto box = make_box_scene();
  const Renderer renderer(box->mesh, *box->tracer);
  const mesh::ElementTable elements = mesh::one_element_per_patch(box->mesh);
  const std::vector<double> values(elements.elements.size(), 1.0);
  FieldSettings settings;
  settings.range = ValueRange{0.0, 1.0};
  settings.view_shading = 0.5;
  const Camera camera = south_wall_camera();
  const materials::Image image = renderer.render_field(camera, values, elements, settings);
  // The wall is seen head-on near the centre: |cos| ~ 1, the last colour.
  const auto [cx, cy] = pixel_of(camera, {5.0, 0.0, 4.5});
  const materials::Rgb8 last = colour_map_srgb8(ColourMap::viridis, 1.0);
  EXPECT_NEAR(image.at(cx, cy).g, last.g, 1);
  // The ground 6 m in front is seen at about 13 degrees: 1 - 0.5 + 0.5 |cos| of the linear
  // colour, clearly darker.
  const auto [gx, gy] = pixel_of(camera, {5.0, -6.0, 0.0});
  const double cos_view = 4.5 / std::hypot(14.0, 4.5);
  const LinearRgb expected =
      colour_map_linear(ColourMap::viridis, 1.0) * static_cast<float>(0.5 + 0.5 * cos_view);
  EXPECT_NEAR(image.at(gx, gy).g, srgb8_from_linear(expected.g), 2);
  EXPECT_LT(image.at(gx, gy).g, last.g - 30);
}

TEST(FieldRender, NoDataBackFacesAndACameraInsideTheBuilding) {
  const auto box = make_box_scene();
  const Renderer renderer(box->mesh, *box->tracer);
  const mesh::ElementTable elements = mesh::one_element_per_patch(box->mesh);
  std::vector<double> values(elements.elements.size(), std::numeric_limits<double>::quiet_NaN());
  FieldSettings settings;
  settings.colour_bar = false;
  const Camera camera = south_wall_camera();
  // Every value NaN: no range to find (it stays [0, 1]), every hit is "no data".
  const FieldImage none = renderer.render_field_image(camera, values, elements, settings);
  EXPECT_EQ(none.range, (ValueRange{0.0, 1.0}));
  const auto [cx, cy] = pixel_of(camera, {5.0, 0.0, 4.5});
  EXPECT_EQ(none.image.at(cx, cy).r, srgb8_from_linear(kFieldNoData.r));

  std::fill(values.begin(), values.end(), 1.0);
  Camera inside = camera;
  inside.eye = {5.0, 4.0, 4.0};
  inside.look_at = {0.0, 4.0, 4.0};
  inside.fov_deg = 60.0;
  const materials::Image image = renderer.render_field(inside, values, elements, settings);
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      ASSERT_EQ(image.at(x, y).r, srgb8_from_linear(kFieldBackFace.r)) << x << "," << y;
    }
  }
}

TEST(FieldRender, DeterministicForASeedWithOneOrTwoThreads) {
  const auto box = make_box_scene();
  const Renderer renderer(box->mesh, *box->tracer);
  const mesh::ElementTable elements = mesh::detailed_elements(box->mesh);
  const std::vector<double> values = test_field(box->mesh, elements);
  FieldSettings settings;
  settings.seed = 11;
  Camera camera = south_wall_camera();
  camera.eye = {-14.0, -20.0, 12.0};
  const auto render_with = [&](int threads) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                    static_cast<std::size_t>(threads));
    return renderer.render_field(camera, values, elements, settings);
  };
  const materials::Image one = render_with(1);
  const materials::Image two = render_with(2);
  for (int y = 0; y < camera.height; ++y) {
    for (int x = 0; x < camera.width; ++x) ASSERT_EQ(one.at(x, y), two.at(x, y)) << x << "," << y;
  }
}

TEST(FieldRender, InvalidArgumentsThrow) {
  const auto box = make_box_scene();
  const Renderer renderer(box->mesh, *box->tracer);
  const mesh::ElementTable elements = mesh::one_element_per_patch(box->mesh);
  const std::vector<double> values(elements.elements.size(), 1.0);
  const Camera camera = south_wall_camera();
  FieldSettings settings;
  const std::vector<double> short_field(3, 1.0);
  try {
    renderer.render_field(camera, short_field, elements, settings);
    FAIL() << "a field of the wrong size must throw";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(
        std::string(error.what()),
        "the field has 3 values for " + std::to_string(elements.elements.size()) + " elements");
  }
  settings.range = ValueRange{2.0, 2.0};
  EXPECT_THROW(renderer.render_field(camera, values, elements, settings), std::invalid_argument);
  settings.range.reset();
  settings.samples_per_pixel = 0;
  EXPECT_THROW(renderer.render_field(camera, values, elements, settings), std::invalid_argument);
}

}  // namespace
}  // namespace urbanray::render
