// The two ways to a picture give the same bytes: render_visual and render_field write the image
// straight from each row of tiles' sums, the progressive accumulate_visual and
// accumulate_field add to a film first (ImageFilm::to_srgb8). Both average a pixel's samples
// in sample order, so they must agree exactly, for any number of samples per pixel, by day
// and at night, with and without material detail.
#include <gtest/gtest.h>

#include <vector>

#include "mesh/element.h"
#include "render/image_film.h"
#include "render/renderer.h"
#include "render_test_scene.h"
#include "sky/perez_sky.h"

namespace urbanray::render {
namespace {

// 37 x 23: not a multiple of the 4 x 4 tiles.
Camera overview() { return testing::box_overview_camera(37, 23); }

TEST(ImagePaths, RenderVisualIsTheFilmsPictureExactly) {
  const auto box = testing::make_box_scene();
  const Renderer renderer(box->mesh, *box->tracer);
  const Camera camera = overview();
  for (const Vec3 sun : {sky::direction_from_angles(50.0, 210.0), Vec3{0.3, 0.2, -0.5}}) {
    for (const int spp : {1, 2, 4, 5}) {
      VisualSettings settings;
      settings.sun_direction = sun;
      settings.samples_per_pixel = spp;
      settings.seed = 11;
      ImageFilm film(camera.width, camera.height);
      renderer.accumulate_visual(camera, settings, film);
      EXPECT_EQ(renderer.render_visual(camera, settings), film.to_srgb8())
          << spp << " spp, sun z " << sun.z;
    }
  }
}

TEST(ImagePaths, RenderFieldIsTheFilmsPictureExactly) {
  const auto box = testing::make_box_scene();
  const Renderer renderer(box->mesh, *box->tracer);
  const Camera camera = overview();
  for (const bool detail : {false, true}) {
    const mesh::ElementTable elements =
        detail ? mesh::detailed_elements(box->mesh) : mesh::one_element_per_patch(box->mesh);
    std::vector<double> values(elements.elements.size());
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = static_cast<double>(i % 7);
    for (const int spp : {1, 3, 4}) {
      FieldSettings settings;
      settings.samples_per_pixel = spp;
      settings.seed = 5;
      settings.range = ValueRange{0.0, 6.0};
      settings.colour_bar = false;  // accumulate_field draws none
      ImageFilm film(camera.width, camera.height);
      renderer.accumulate_field(camera, values, elements, settings, film);
      EXPECT_EQ(renderer.render_field(camera, values, elements, settings), film.to_srgb8())
          << spp << " spp, detail " << detail;
    }
  }
}

}  // namespace
}  // namespace urbanray::render
