// Visual renders of the box scene: what must be true of the picture, independent of goldens.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <tbb/global_control.h>

#include "materials/material_catalog.h"
#include "materials/material_properties.h"
#include "materials/surface_textures.h"
#include "render/camera_samples.h"
#include "render/renderer.h"
#include "render/surface_appearance.h"
#include "render_test_scene.h"
#include "sky/perez_sky.h"

namespace urbanray::render {
namespace {

using testing::make_box_scene;

// The pixel where a world point appears.
std::pair<int, int> pixel_of(const Camera& camera, const Vec3& point) {
  const auto p = CameraFrame(camera).project(point);
  EXPECT_TRUE(p.has_value());
  return {static_cast<int>(std::floor(p->x)), static_cast<int>(std::floor(p->y))};
}

Camera camera_at(Vec3 eye, Vec3 look_at, int width, int height, double fov_deg) {
  Camera camera;
  camera.eye = eye;
  camera.look_at = look_at;
  camera.width = width;
  camera.height = height;
  camera.fov_deg = fov_deg;
  return camera;
}

TEST(VisualRender, ShadowedGroundIsDarkerThanLitGroundByTheSunTerm) {
  const auto box = make_box_scene();
  // Without surface textures, so the ground is its flat albedo grey.
  const materials::SurfaceTextures no_textures;
  const Renderer renderer(box->mesh, *box->tracer, no_textures);
  // Sun due south at 45 degrees: the 9 m box throws its shadow 9 m north, over y in (8, 17).
  VisualSettings settings;
  settings.sun_direction = sky::direction_from_angles(45.0, 180.0);
  // Seen from the north, over the shadow.
  const Camera camera = camera_at({5.0, 45.0, 40.0}, {5.0, 5.0, 0.0}, 128, 96, 50.0);
  const materials::Image image = renderer.render_visual(camera, settings);
  const auto [sx, sy] = pixel_of(camera, {5.0, 12.5, 0.0});   // in the shadow
  const auto [lx, ly] = pixel_of(camera, {-9.0, 12.5, 0.0});  // beside it, in the sun
  const materials::Rgb8 shadowed = image.at(sx, sy);
  const materials::Rgb8 lit = image.at(lx, ly);
  EXPECT_LT(shadowed.r, lit.r);
  // Exactly: asphalt's grey albedo a times ambient (the ground sees the whole sky), plus the
  // sun term 0.8 cos 45 where lit.
  const double a =
      materials::material_properties(materials::MaterialCatalog::builtin().default_ground()).albedo;
  EXPECT_NEAR(shadowed.r, srgb8_from_linear(a * settings.sky_ambient), 1);
  EXPECT_NEAR(lit.r,
              srgb8_from_linear(
                  a * (settings.sky_ambient + settings.sun_irradiance_scale * std::sqrt(0.5))),
              1);
  EXPECT_EQ(shadowed.r, shadowed.g);
  EXPECT_EQ(shadowed.g, shadowed.b);
}

TEST(VisualRender, WindowsShowTheWindowTextureAndWallsTheBaseTexture) {
  const auto box = make_box_scene();
  const Renderer renderer(box->mesh, *box->tracer);
  // Night (no sun) and an ambient of 2: a wall sees half the sky, so its light is exactly 1
  // and each pixel is its texel's colour.
  VisualSettings settings;
  settings.sun_direction = {0.0, 0.6, -0.8};
  settings.sky_ambient = 2.0;
  // Head-on to the south wall (y = 0), whose u runs east: windows at x in [2, 4) and [6, 8),
  // the middle floor's at z in [3.75, 5.25).
  const Camera camera = camera_at({5.0, -20.0, 4.5}, {5.0, 0.0, 4.5}, 64, 48, 30.0);
  const materials::Image image = renderer.render_visual(camera, settings);
  const auto [wx, wy] = pixel_of(camera, {3.0, 0.0, 4.5});
  EXPECT_EQ(image.at(wx, wy), testing::kWindowTexel);
  // The base texture tiles every metre: (5.25, 4.25) is the centre of texel (0, bottom row) of
  // the 2 x 2 checker, which is kBaseTexelB; (5.75, 4.25) is kBaseTexelA.
  const auto [bx, by] = pixel_of(camera, {5.25, 0.0, 4.25});
  EXPECT_EQ(image.at(bx, by), testing::kBaseTexelB);
  const auto [ax, ay] = pixel_of(camera, {5.75, 0.0, 4.25});
  EXPECT_EQ(image.at(ax, ay), testing::kBaseTexelA);
}

TEST(VisualRender, ACameraInsideTheBuildingSeesBackFaces) {
  const auto box = make_box_scene();
  const Renderer renderer(box->mesh, *box->tracer);
  VisualSettings settings;
  settings.sun_direction = sky::direction_from_angles(40.0, 200.0);
  // Looking west, level: the lowest rays (30 degrees down at the image's bottom edge) meet
  // the walls above z = 1, before the open floor (a building has no floor face).
  const Camera camera = camera_at({5.0, 4.0, 4.0}, {0.0, 4.0, 4.0}, 48, 32, 60.0);
  const materials::Image image = renderer.render_visual(camera, settings);
  ASSERT_EQ(image.width(), 48);
  ASSERT_EQ(image.height(), 32);
  // Every sample hits a wall or the roof from behind: reflectance x 0.15 x 0.35 at most, dark.
  const std::uint8_t brightest = srgb8_from_linear(1.0 * kBackFaceAmbient * settings.sky_ambient);
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const materials::Rgb8 c = image.at(x, y);
      EXPECT_LE(std::max({c.r, c.g, c.b}), brightest) << x << "," << y;
    }
  }
}

TEST(VisualRender, LookingAtNothingShowsTheSkyGradient) {
  const auto box = make_box_scene();
  const Renderer renderer(box->mesh, *box->tracer);
  VisualSettings settings;
  settings.sun_direction = sky::direction_from_angles(30.0, 90.0);
  settings.samples_per_pixel = 1;
  const Camera camera = camera_at({0.0, 0.0, 500.0}, {0.0, 100.0, 560.0}, 32, 24, 60.0);
  const materials::Image image = renderer.render_visual(camera, settings);
  const CameraFrame frame(camera);
  for (int y = 0; y < camera.height; ++y) {
    for (int x = 0; x < camera.width; ++x) {
      const rt::Ray ray =
          frame.ray(x, y, pixel_sample_offset(settings.seed, x, y, 0, 1, camera.width));
      const LinearRgb sky = sky_background(settings, to_double(ray.direction));
      const materials::Rgb8 c = image.at(x, y);
      EXPECT_EQ(c.r, srgb8_from_linear(sky.r)) << x << "," << y;
      EXPECT_EQ(c.b, srgb8_from_linear(sky.b)) << x << "," << y;
    }
  }
  // Toward the zenith the sky is deeper blue: less red at the top than at the bottom.
  EXPECT_LT(image.at(16, 0).r, image.at(16, 23).r);
  // At night the same view is dimmed.
  settings.sun_direction = {0.0, 0.0, -1.0};
  const materials::Image night = renderer.render_visual(camera, settings);
  EXPECT_LT(night.at(16, 12).b, image.at(16, 12).b);
}

TEST(VisualRender, DeterministicForASeedWithOneOrTwoThreads) {
  const auto box = make_box_scene();
  const Renderer renderer(box->mesh, *box->tracer);
  VisualSettings settings;
  settings.sun_direction = sky::direction_from_angles(50.0, 210.0);
  settings.samples_per_pixel = 4;
  settings.seed = 7;
  const Camera camera = camera_at({-14.0, -20.0, 12.0}, {5.0, 4.0, 3.0}, 61, 37, 50.0);
  const auto render_with = [&](int threads) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                    static_cast<std::size_t>(threads));
    return renderer.render_visual(camera, settings);
  };
  const materials::Image one = render_with(1);
  const materials::Image two = render_with(2);
  const materials::Image again = render_with(2);
  int differing = 0;
  for (int y = 0; y < camera.height; ++y) {
    for (int x = 0; x < camera.width; ++x) {
      ASSERT_EQ(one.at(x, y), two.at(x, y)) << x << "," << y;
      ASSERT_EQ(two.at(x, y), again.at(x, y)) << x << "," << y;
    }
  }
  // Another seed jitters differently: edge pixels change.
  settings.seed = 8;
  const materials::Image other = renderer.render_visual(camera, settings);
  for (int y = 0; y < camera.height; ++y) {
    for (int x = 0; x < camera.width; ++x) differing += other.at(x, y) == one.at(x, y) ? 0 : 1;
  }
  EXPECT_GT(differing, 0);
}

TEST(VisualRender, StratifiedSamplesCoverThePixelCells) {
  for (const int spp : {1, 4, 9, 16}) {
    const int k = static_cast<int>(std::lround(std::sqrt(spp)));
    std::vector<int> cells(static_cast<std::size_t>(spp), 0);
    for (int s = 0; s < spp; ++s) {
      const Vec2 o = pixel_sample_offset(3, 5, 6, s, spp, 40);
      ASSERT_GE(o.x, 0.0);
      ASSERT_LT(o.x, 1.0);
      ASSERT_GE(o.y, 0.0);
      ASSERT_LT(o.y, 1.0);
      ++cells[static_cast<std::size_t>(static_cast<int>(o.y * k) * k + static_cast<int>(o.x * k))];
    }
    for (const int c : cells) EXPECT_EQ(c, 1) << spp << " samples";
  }
  // Beyond the k x k grid (5 = 2 x 2 + 1) the extra sample is anywhere in the pixel.
  const Vec2 extra = pixel_sample_offset(3, 5, 6, 4, 5, 40);
  EXPECT_GE(extra.x, 0.0);
  EXPECT_LT(extra.x, 1.0);
}

TEST(VisualRender, ATexturedGroundReflectsItsAlbedoOnAverage) {
  // The ground's surface texture gives it colour and grain; its mean luminance over one tile
  // (at every texel's centre) is the material's albedo, as the flat grey's is.
  const auto box = make_box_scene();
  const SurfaceAppearance appearance(box->mesh);
  const materials::MaterialId ground = materials::MaterialCatalog::builtin().default_ground();
  const materials::Image* texture = materials::SurfaceTextures::standard().texture_of(ground);
  ASSERT_NE(texture, nullptr);
  double sum = 0.0;
  float lowest = 1.0f, highest = 0.0f;
  for (int y = 0; y < texture->height(); ++y) {
    for (int x = 0; x < texture->width(); ++x) {
      const Vec2 uv{(x + 0.5) / texture->width() * materials::kSurfaceTextureTile_m,
                    (y + 0.5) / texture->height() * materials::kSurfaceTextureTile_m};
      const float luminance = relative_luminance(appearance.material_colour(ground, uv));
      sum += luminance;
      lowest = std::min(lowest, luminance);
      highest = std::max(highest, luminance);
    }
  }
  const double albedo = materials::material_properties(ground).albedo;
  EXPECT_NEAR(sum / (texture->width() * texture->height()), albedo, 1e-4 * albedo);
  EXPECT_LT(lowest, highest);  // a texture, not a flat grey
}

TEST(VisualRender, WithoutMaterialDetailWallsShowNoWindows) {
  // Detail off: the physics' uniform wall, the base skin over the windows too.
  const auto box = make_box_scene();
  const SurfaceAppearance appearance(box->mesh);
  // A patch of the south wall (y = 0) and a point inside its window at u in [2, 4), v in
  // [3.75, 5.25) (render_test_scene.h).
  std::uint32_t wall_patch = 0;
  for (std::uint32_t p = 0; p < box->mesh.patches.size(); ++p) {
    const mesh::Patch& patch = box->mesh.patches[p];
    if (patch.kind == mesh::SurfaceKind::wall && patch.normal.y < -0.99 &&
        patch.centroid_m.x > 2.0 && patch.centroid_m.x < 4.0 && patch.centroid_m.z > 3.6 &&
        patch.centroid_m.z < 5.4) {
      wall_patch = p;
    }
  }
  const materials::FaceLayout& layout = box->mesh.face_of_patch(wall_patch).layout;
  Vec2 in_window{3.0, 4.5};
  ASSERT_EQ(layout.at(in_window).skin, materials::Skin::window);
  const LinearRgb window = appearance.reflectance(wall_patch, in_window, true);
  const LinearRgb plain = appearance.reflectance(wall_patch, in_window, false);
  const LinearRgb window_texel{linear_from_srgb8(testing::kWindowTexel.r),
                               linear_from_srgb8(testing::kWindowTexel.g),
                               linear_from_srgb8(testing::kWindowTexel.b)};
  EXPECT_EQ(window.b, window_texel.b);
  EXPECT_NE(plain.b, window_texel.b);
  // Off the windows both agree.
  const Vec2 on_wall{5.0, 4.5};
  EXPECT_EQ(appearance.reflectance(wall_patch, on_wall, true).r,
            appearance.reflectance(wall_patch, on_wall, false).r);
}

TEST(VisualRender, AccumulatingFramesIsTheMeanOfTheirSamples) {
  // One frame of 4 samples accumulated is the 4-sample render; four 1-sample frames of
  // different seeds add 4 samples to each pixel, like the render, so the two films agree
  // where the pixel is uniform (the sky above the box) and both differ from one frame alone
  // only at edges.
  const auto box = make_box_scene();
  const Renderer renderer(box->mesh, *box->tracer);
  Camera camera;
  camera.eye = {-25.0, -30.0, 20.0};
  camera.look_at = {5.0, 4.0, 3.0};
  camera.width = 64;
  camera.height = 40;
  VisualSettings settings;
  settings.samples_per_pixel = 4;
  ImageFilm film(camera.width, camera.height);
  renderer.accumulate_visual(camera, settings, film);
  EXPECT_EQ(film.to_srgb8(), renderer.render_visual(camera, settings));

  ImageFilm progressive(camera.width, camera.height);
  VisualSettings frame = settings;
  frame.samples_per_pixel = 1;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    frame.seed = seed;
    renderer.accumulate_visual(camera, frame, progressive);
  }
  EXPECT_EQ(progressive.to_srgb8().at(camera.width / 2, 0),
            film.to_srgb8().at(camera.width / 2, 0));
  ImageFilm wrong_size(camera.width, camera.height + 1);
  EXPECT_THROW(renderer.accumulate_visual(camera, settings, wrong_size), std::invalid_argument);
}

TEST(VisualRender, InvalidArgumentsThrow) {
  const auto box = make_box_scene();
  const Renderer renderer(box->mesh, *box->tracer);
  VisualSettings settings;
  settings.samples_per_pixel = 0;
  const Camera camera = camera_at({-14.0, -20.0, 12.0}, {5.0, 4.0, 3.0}, 8, 8, 50.0);
  EXPECT_THROW(renderer.render_visual(camera, settings), std::invalid_argument);
  settings.samples_per_pixel = 1;
  Camera bad = camera;
  bad.look_at = bad.eye;
  EXPECT_THROW(renderer.render_visual(bad, settings), std::invalid_argument);
}

}  // namespace
}  // namespace urbanray::render
