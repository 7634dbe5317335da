// The viewer session on the render tests' box scene, without a window: progressive frames,
// the interactive resolution of a drag, reset, modes with material detail on and off, and the
// status line on screen but not in screenshots.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "render/colour_map.h"
#include "render/renderer.h"
#include "render_test_scene.h"
#include "test_modes.h"
#include "test_view_source.h"
#include "viewer/display_picture.h"
#include "viewer/frame_pass.h"
#include "viewer/viewer_session.h"

namespace urbanray::viewer {
namespace {

using render::testing::make_box_scene;

constexpr int kWidth = 96;
constexpr int kHeight = 64;

render::Camera south_wall_camera() {
  // Head-on to the south wall (y = 0) from 20 m; middle-floor windows at x in [2, 4) and
  // [6, 8), z in [3.75, 5.25).
  return render::Camera{.eye = {5.0, -20.0, 4.5},
                        .look_at = {5.0, 0.0, 4.5},
                        .fov_deg = 40.0,
                        .width = kWidth,
                        .height = kHeight};
}

struct Fixture {
  std::unique_ptr<render::testing::BoxScene> box = make_box_scene();
  render::Renderer renderer{box->mesh, *box->tracer};
  testing::BoxViewSource source{box->mesh};
};

int channel_difference(materials::Rgb8 a, materials::Rgb8 b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

double mean_level(const materials::Image& image) {
  double sum = 0.0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const materials::Rgb8 c = image.at(x, y);
      sum += c.r + c.g + c.b;
    }
  }
  return sum / (3.0 * image.width() * image.height());
}

TEST(ViewerSession, AStillViewAddsASampleEachFrameUpToTheCap) {
  Fixture f;
  ViewerSession session(f.renderer, f.source, south_wall_camera(), {}, 4);
  for (int i = 1; i <= 4; ++i) {
    const FramePictures frame = session.render_frame(kWidth, kHeight, 0.1 * i);
    EXPECT_TRUE(frame.pass_added);
    EXPECT_EQ(session.film().samples_per_pixel(), i);
    EXPECT_EQ(frame.picture.width(), kWidth);
    EXPECT_EQ(frame.picture.height(), kHeight);
  }
  EXPECT_FALSE(session.render_frame(kWidth, kHeight, 1.0).pass_added);
  EXPECT_EQ(session.film().restarts(), 1u);
}

TEST(ViewerSession, TheConvergedPictureIsTheRendersOfAsManySamples) {
  // 64 passes of one sample (seeds 0-63) against one render of 64 samples: different jitter,
  // the same expected value, so the pictures agree to within noise.
  Fixture f;
  ViewerSession session(f.renderer, f.source, south_wall_camera(), {}, 64);
  FramePictures frame;
  for (int i = 0; i < 64; ++i) frame = session.render_frame(kWidth, kHeight, 0.0);
  render::VisualSettings visual;
  visual.sun_direction = f.source.sun_direction(0);
  visual.samples_per_pixel = 64;
  const materials::Image reference =
      f.renderer.render_visual(session.orbit().camera(kWidth, kHeight), visual);
  double total_difference = 0.0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x)
      total_difference += channel_difference(frame.picture.at(x, y), reference.at(x, y));
  }
  EXPECT_LT(total_difference / (kWidth * kHeight), 1.5);
}

TEST(ViewerSession, ADragRendersAtHalfSizeUntilTheCameraSettles) {
  Fixture f;
  ViewerSession session(f.renderer, f.source, south_wall_camera());
  session.render_frame(kWidth, kHeight, 0.0);
  session.render_frame(kWidth, kHeight, 0.05);
  ASSERT_EQ(session.film().samples_per_pixel(), 2);

  const double yaw = session.orbit().yaw_rad();
  session.on_mouse_button(MouseButton::left, true, 40.0, 30.0);
  session.on_cursor_moved(60.0, 30.0, kHeight, 1.0);
  EXPECT_NEAR(session.orbit().yaw_rad(), yaw + 20.0 * kOrbitRadiansPerPixel, 1e-12);
  EXPECT_TRUE(session.camera_moving(1.0));
  FramePictures frame = session.render_frame(kWidth, kHeight, 1.0);
  EXPECT_EQ(session.film().film().width(), kWidth / 2);
  EXPECT_EQ(session.film().film().height(), kHeight / 2);
  EXPECT_EQ(session.film().samples_per_pixel(), 1);  // restarted
  EXPECT_EQ(frame.picture.width(), kWidth);          // shown scaled up
  session.on_mouse_button(MouseButton::left, false, 60.0, 30.0);

  // Settled: full size again, a fresh film.
  frame = session.render_frame(kWidth, kHeight, 1.0 + kSettleTime_s);
  EXPECT_EQ(session.film().film().width(), kWidth);
  EXPECT_EQ(session.film().samples_per_pixel(), 1);
  EXPECT_EQ(session.film().restarts(), 3u);

  // Moving the cursor with no button held moves nothing.
  session.on_cursor_moved(10.0, 10.0, kHeight, 2.0);
  EXPECT_FALSE(session.camera_moving(2.0));
}

TEST(ViewerSession, PanScrollAndResetView) {
  Fixture f;
  const render::Camera start = south_wall_camera();
  ViewerSession session(f.renderer, f.source, start);
  session.on_mouse_button(MouseButton::right, true, 10.0, 10.0);
  session.on_cursor_moved(20.0, 10.0, kHeight, 0.0);
  EXPECT_LT(session.orbit().target().x, start.look_at.x);  // the scene moved right: the camera left
  session.on_mouse_button(MouseButton::right, false, 20.0, 10.0);
  session.on_scroll(1.0, 0.1);
  EXPECT_NEAR(session.orbit().distance_m(), 20.0 * kZoomPerScrollStep, 1e-9);
  EXPECT_TRUE(session.on_action(ViewAction::reset_view, 0.2).changed);
  const render::Camera reset = session.orbit().camera(kWidth, kHeight);
  EXPECT_NEAR(length(reset.eye - start.eye), 0.0, 1e-9);
  EXPECT_NEAR(length(reset.look_at - start.look_at), 0.0, 1e-9);
}

TEST(ViewerSession, WindowsShowTheirOwnValueWithDetailAndThePatchMeanWithout) {
  Fixture f;
  ViewerSession session(f.renderer, f.source, south_wall_camera());
  EXPECT_EQ(session.choices().modes,
            (std::vector<render::RenderMode>{render::RenderMode::visual(),
                                             testing::mode_named("temperature"),
                                             testing::mode_named("sky_view")}));
  EXPECT_EQ(session.choices().step_count, 3);
  ASSERT_TRUE(session.on_action(ViewAction::show_mode_2, 0.0).changed);
  FramePictures frame;
  for (int i = 0; i < 4; ++i) frame = session.render_frame(kWidth, kHeight, 0.0);
  const auto window = render::CameraFrame(south_wall_camera()).project({3.0, 0.0, 4.5});
  ASSERT_TRUE(window.has_value());
  const int wx = static_cast<int>(window->x), wy = static_cast<int>(window->y);
  // Glass is 10, the top of the range: the map's last colour (within the view shading's
  // 1 - 0.3 (1 - cos) of a ray 6 degrees off the wall's normal).
  EXPECT_LE(channel_difference(frame.picture.at(wx, wy),
                               render::colour_map_srgb8(render::ColourMap::viridis, 1.0)),
            3);
  // The field picture carries the colour bar; the screenshot picture has no status line.
  EXPECT_EQ(frame.picture, display_picture(session.film().film(), kWidth, kHeight,
                                           colour_bar_of(f.source, session.view())));

  ASSERT_TRUE(session.on_action(ViewAction::toggle_detail, 0.0).changed);
  for (int i = 0; i < 4; ++i) frame = session.render_frame(kWidth, kHeight, 0.0);
  // Detail off: the window's patch, x in [2, 4) by z in [3.6, 5.4), is 2 x 1.5 m of glass in
  // 2 x 1.8 m, 0.833 of it; the element table's area sampling (32 x 32 cell centres) finds
  // the window in 26 of the 32 rows: the patch shows 0.8125 of 10.
  const double glass_share = 26.0 / 32.0;
  EXPECT_NEAR(glass_share, (2.0 * 1.5) / (2.0 * 1.8), 1.0 / 32.0);
  EXPECT_LE(channel_difference(frame.picture.at(wx, wy),
                               render::colour_map_srgb8(render::ColourMap::viridis, glass_share)),
            3);
  EXPECT_GT(channel_difference(frame.picture.at(wx, wy),
                               render::colour_map_srgb8(render::ColourMap::viridis, 1.0)),
            10);
}

TEST(ViewerSession, ARefusedModeIsExplainedOnScreenNotInTheScreenshot) {
  Fixture f;
  ViewerSession session(f.renderer, f.source, south_wall_camera());
  const ActionOutcome refused = session.on_action(ViewAction::show_mode_7, 0.0);
  EXPECT_FALSE(refused.changed);
  EXPECT_FALSE(refused.notice.empty());
  EXPECT_EQ(session.view().mode, render::RenderMode::visual());
  const FramePictures frame = session.render_frame(kWidth, kHeight, 0.0);
  EXPECT_EQ(frame.picture, display_picture(session.film().film(), kWidth, kHeight, std::nullopt));
  EXPECT_NE(frame.displayed.at(1, kHeight - 2),
            frame.picture.at(1, kHeight - 2));  // the status strip
  EXPECT_EQ(frame.displayed.at(kWidth / 2, 0), frame.picture.at(kWidth / 2, 0));  // nothing else
}

TEST(ViewerSession, TheTimeStepMovesTheSun) {
  // The south wall faces a southern sun at step 0 and is in its own shade at step 1 (a western
  // sun grazes it at 90 degrees) and at night (step 2): the picture darkens.
  Fixture f;
  ViewerSession session(f.renderer, f.source, south_wall_camera(), {}, 2);
  const double day = mean_level(session.render_frame(kWidth, kHeight, 0.0).picture);
  session.on_action(ViewAction::next_step, 0.0);
  session.on_action(ViewAction::next_step, 0.0);
  EXPECT_EQ(session.view().step, 2);
  const double night = mean_level(session.render_frame(kWidth, kHeight, 0.0).picture);
  EXPECT_LT(night, 0.5 * day);
}

}  // namespace
}  // namespace urbanray::viewer
