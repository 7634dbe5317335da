// The progressive restart logic: one pass per frame with seed = its index since the restart,
// up to the cap; any change of the camera (size included), mode, step or detail restarts.
#include <gtest/gtest.h>

#include "test_modes.h"
#include "viewer/progressive_film.h"

namespace urbanray::viewer {
namespace {

FrameRequest still_request() {
  return FrameRequest{
      render::Camera{
          .eye = {0.0, -50.0, 20.0}, .look_at = {0.0, 0.0, 5.0}, .width = 32, .height = 24},
      ViewState{}};
}

// Runs one frame, adding the pass (no pixels: the logic is what is tested).
std::optional<std::uint64_t> frame(ProgressiveFilm& film, const FrameRequest& request) {
  const auto seed = film.begin_frame(request);
  if (seed) film.pass_added();
  return seed;
}

TEST(ProgressiveFilm, AStillViewAddsOnePassAFrameWithSeedsCountingUpToTheCap) {
  ProgressiveFilm film(5);
  const FrameRequest request = still_request();
  for (std::uint64_t i = 0; i < 5; ++i) {
    EXPECT_EQ(frame(film, request), std::optional<std::uint64_t>(i));
    EXPECT_EQ(film.samples_per_pixel(), static_cast<int>(i) + 1);
  }
  EXPECT_TRUE(film.complete());
  EXPECT_FALSE(frame(film, request).has_value());  // at the cap: nothing more to add
  EXPECT_EQ(film.samples_per_pixel(), 5);
  EXPECT_EQ(film.restarts(), 1u);
  EXPECT_EQ(film.film().width(), 32);
  EXPECT_EQ(film.film().height(), 24);
}

TEST(ProgressiveFilm, AnyChangeRestartsTheFilm) {
  const FrameRequest base = still_request();
  std::vector<FrameRequest> changed(7, base);
  changed[0].camera.eye.x += 1e-9;
  changed[1].camera.look_at.z += 1.0;
  changed[2].camera.fov_deg = 45.0;
  changed[3].camera.width = 16;  // the interactive resolution's half size
  changed[4].view.mode = testing::mode_named("temperature");
  changed[5].view.step = 3;
  changed[6].view.material_detail = false;
  for (std::size_t i = 0; i < changed.size(); ++i) {
    ProgressiveFilm film(256);
    frame(film, base);
    frame(film, base);
    ASSERT_EQ(film.samples_per_pixel(), 2);
    EXPECT_EQ(frame(film, changed[i]), std::optional<std::uint64_t>(0)) << "change " << i;
    EXPECT_EQ(film.samples_per_pixel(), 1) << "change " << i;
    EXPECT_EQ(film.restarts(), 2u) << "change " << i;
    EXPECT_EQ(film.film().width(), changed[i].camera.width);
    EXPECT_EQ(film.film().pixel(0, 0), render::LinearRgb{});  // emptied
    // Back to the first picture: a restart again (the film keeps one picture).
    EXPECT_EQ(frame(film, base), std::optional<std::uint64_t>(0)) << "change " << i;
  }
}

TEST(ProgressiveFilm, AFullFilmRestartsOnAChangeToo) {
  ProgressiveFilm film(1);
  FrameRequest request = still_request();
  frame(film, request);
  EXPECT_FALSE(frame(film, request).has_value());
  request.view.step = 1;
  EXPECT_EQ(frame(film, request), std::optional<std::uint64_t>(0));
}

}  // namespace
}  // namespace urbanray::viewer
