// The renderer over the merged primitives (what `urbanray render` and `view` use) draws the
// pictures it draws over the mesh's own primitives: the same surfaces, patches and face
// (u, v), so the same pixels but for rays through the edges the two sets do not share.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <vector>

#include "materials/image.h"
#include "mesh/element.h"
#include "render/renderer.h"
#include "render_test_scene.h"
#include "sky/perez_sky.h"

namespace urbanray::render {
namespace {

// Pixels whose channels differ by more than one level.
std::size_t differing_pixels(const materials::Image& a, const materials::Image& b) {
  std::size_t count = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      const materials::Rgb8 p = a.at(x, y);
      const materials::Rgb8 q = b.at(x, y);
      const int d = std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
      count += d > 1 ? 1 : 0;
    }
  }
  return count;
}

Camera camera() { return testing::box_overview_camera(160, 120); }

// At most 1 pixel in 500: the rays that pass within float rounding of an edge.
constexpr double kEdgePixelShare = 0.002;

TEST(MergedGeometry, VisualPicturesAreTheMeshPrimitivesPictures) {
  const auto box = testing::make_box_scene();
  VisualSettings settings;
  settings.sun_direction = sky::direction_from_angles(50.0, 210.0);
  settings.samples_per_pixel = 2;
  settings.seed = 3;
  const materials::Image mesh_image =
      Renderer(box->mesh, *box->tracer).render_visual(camera(), settings);
  const materials::Image merged_image =
      Renderer(box->mesh, *box->merged_tracer).render_visual(camera(), settings);
  EXPECT_LE(static_cast<double>(differing_pixels(mesh_image, merged_image)),
            kEdgePixelShare * mesh_image.width() * mesh_image.height());
}

TEST(MergedGeometry, FalseColourPicturesShowTheSameElements) {
  const auto box = testing::make_box_scene();
  const mesh::ElementTable elements = mesh::detailed_elements(box->mesh);
  // A value per element that differs between neighbours: its index, cycled.
  std::vector<double> values;
  for (std::size_t e = 0; e < elements.elements.size(); ++e)
    values.push_back(static_cast<double>(e % 17));
  FieldSettings settings;
  settings.samples_per_pixel = 1;
  settings.range = ValueRange{0.0, 16.0};
  const materials::Image mesh_image =
      Renderer(box->mesh, *box->tracer).render_field(camera(), values, elements, settings);
  const materials::Image merged_image =
      Renderer(box->mesh, *box->merged_tracer).render_field(camera(), values, elements, settings);
  EXPECT_LE(static_cast<double>(differing_pixels(mesh_image, merged_image)),
            kEdgePixelShare * mesh_image.width() * mesh_image.height());
}

}  // namespace
}  // namespace urbanray::render
