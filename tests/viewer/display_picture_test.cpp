// The picture the window shows: the film's mean scaled to the display by the nearest film
// pixel, the colour bar of field modes, the status line at the bottom left and never over
// the colour bar.
#include <gtest/gtest.h>

#include "render/bitmap_font.h"
#include "render/colour_bar.h"
#include "test_modes.h"
#include "viewer/display_picture.h"

namespace urbanray::viewer {
namespace {

// A film whose pixel (x, y) has the linear value (x / w, y / h, 0.5), one sample each.
render::ImageFilm gradient_film(int width, int height) {
  render::ImageFilm film(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      film.add(x, y,
               {static_cast<float>(x) / static_cast<float>(width),
                static_cast<float>(y) / static_cast<float>(height), 0.5f});
    }
  }
  return film;
}

TEST(DisplayPicture, AFilmOfTheDisplaysSizeIsItsMean) {
  const render::ImageFilm film = gradient_film(20, 10);
  EXPECT_EQ(display_picture(film, 20, 10, std::nullopt), film.to_srgb8());
}

TEST(DisplayPicture, AHalfSizeFilmShowsAsTwoByTwoBlocks) {
  const render::ImageFilm film = gradient_film(10, 6);
  const materials::Image mean = film.to_srgb8();
  const materials::Image picture = display_picture(film, 20, 12, std::nullopt);
  ASSERT_EQ(picture.width(), 20);
  ASSERT_EQ(picture.height(), 12);
  for (int y = 0; y < 12; ++y) {
    for (int x = 0; x < 20; ++x)
      ASSERT_EQ(picture.at(x, y), mean.at(x / 2, y / 2)) << x << "," << y;
  }
  // An odd display size (the film rounded up): every display pixel still has a film pixel.
  const materials::Image odd = display_picture(gradient_film(11, 7), 21, 13, std::nullopt);
  EXPECT_EQ(odd.width(), 21);
  EXPECT_EQ(odd.height(), 13);
}

TEST(DisplayPicture, FieldModesCarryTheColourBar) {
  const render::ImageFilm film = gradient_film(160, 90);
  const render::ColourBar bar{.range = {280.0, 320.0}, .label = "surface temperature", .unit = "K"};
  const materials::Image picture = display_picture(film, 160, 90, bar);
  materials::Image expected = film.to_srgb8();
  render::draw_colour_bar(expected, bar);
  EXPECT_EQ(picture, expected);
}

TEST(StatusLine, SaysTheRateModeTimeAndSamples) {
  const StatusLine status{.frames_per_second = 12.46,
                          .mode = testing::mode_named("temperature"),
                          .step_label = "2003-07-30T12:30:00+01:00",
                          .step = 2,
                          .step_count = 24,
                          .samples_per_pixel = 64,
                          .sample_cap = 256,
                          .material_detail = false,
                          .notice = {}};
  EXPECT_EQ(status_text(status),
            "12.5 fps  temperature  2003-07-30T12:30:00+01:00 (3/24)  64/256 spp  detail off");
  StatusLine visual = status;
  visual.mode = render::RenderMode::visual();
  visual.frames_per_second = 0.0;
  visual.notice = "no shortwave field to show";
  EXPECT_EQ(status_text(visual),
            "no shortwave field to show  - fps  visual  2003-07-30T12:30:00+01:00 (3/24)  64/256 "
            "spp  detail off");
}

TEST(StatusLine, IsDrawnBottomLeftAndStopsAtTheColourBar) {
  const materials::Rgb8 white{255, 255, 255};
  materials::Image image(120, 40, white);
  const render::ColourBar bar{.range = {0.0, 1.0}, .label = "sunlit fraction", .unit = {}};
  const int panel_x = render::colour_bar_layout(bar, 120, 40).panel_x;
  draw_status_line(image, std::string(200, 'W'), bar);
  // The strip covers the bottom rows from the left edge, and nothing at or right of the
  // colour bar's panel, nor above the strip.
  const int strip_height = render::text_height(1) + 4;
  EXPECT_NE(image.at(0, 39), white);
  EXPECT_NE(image.at(0, 40 - strip_height), white);
  EXPECT_EQ(image.at(0, 40 - strip_height - 1), white);
  for (int y = 0; y < 40; ++y) {
    for (int x = panel_x; x < 120; ++x) ASSERT_EQ(image.at(x, y), white) << x << "," << y;
  }
}

}  // namespace
}  // namespace urbanray::viewer
