// The built-in bitmap font and the colour bar drawn with it.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <vector>

#include "render/bitmap_font.h"
#include "render/colour_bar.h"

namespace urbanray::render {
namespace {

std::vector<bool> bitmap_of(char c) {
  std::vector<bool> bits;
  for (int row = 0; row < kGlyphHeight; ++row) {
    for (int column = 0; column < kGlyphWidth; ++column)
      bits.push_back(glyph_pixel(c, column, row));
  }
  return bits;
}

TEST(BitmapFont, EveryPrintableCharacterHasItsOwnGlyph) {
  std::set<std::vector<bool>> seen;
  for (int code = 33; code <= 126; ++code) {
    const auto bits = bitmap_of(static_cast<char>(code));
    EXPECT_NE(std::count(bits.begin(), bits.end(), true), 0)
        << "'" << static_cast<char>(code) << "'";
    EXPECT_TRUE(seen.insert(bits).second)
        << "'" << static_cast<char>(code) << "' looks like another glyph";
  }
  const auto space = bitmap_of(' ');
  EXPECT_EQ(std::count(space.begin(), space.end(), true), 0);
  // Outside ASCII 32-126: drawn as '?'.
  EXPECT_EQ(bitmap_of('\t'), bitmap_of('?'));
  EXPECT_EQ(bitmap_of(static_cast<char>(200)), bitmap_of('?'));
  EXPECT_FALSE(glyph_pixel('A', 5, 0)) << "outside the 5 x 7 cell";
}

TEST(BitmapFont, TextIsDrawnScaledAndClippedToTheImage) {
  EXPECT_EQ(text_width("", 3), 0);
  EXPECT_EQ(text_width("K", 1), 5);
  EXPECT_EQ(text_width("300 K", 2), (5 * 6 - 1) * 2);
  materials::Image image(20, 20);
  const materials::Rgb8 white{255, 255, 255};
  // 'l' and '|' share the middle column; draw '|' at scale 2 from (3, 4): column 2 of the
  // glyph is pixels 7-8, rows 0-6 are pixels 4-17.
  draw_text(image, 3, 4, "|", 2, white);
  for (int y = 0; y < 20; ++y) {
    for (int x = 0; x < 20; ++x) {
      const bool expected = (x == 7 || x == 8) && y >= 4 && y < 18;
      EXPECT_EQ(image.at(x, y) == white, expected) << x << "," << y;
    }
  }
  // Partly and wholly outside: no crash, only the inside pixels drawn.
  draw_text(image, -4, -4, "WWWWWWWW", 3, white);
  draw_text(image, 100, 100, "x", 1, white);
  SUCCEED();
}

TEST(ColourBar, TickLabelsAreShort) {
  EXPECT_EQ(format_tick(0.0), "0");
  EXPECT_EQ(format_tick(-0.0), "0");
  EXPECT_EQ(format_tick(293.5), "293.5");
  EXPECT_EQ(format_tick(-12.25), "-12.25");
  EXPECT_EQ(format_tick(0.5), "0.5");
  EXPECT_EQ(format_tick(1234.5678), "1235");
  EXPECT_EQ(format_tick(1.0e6), "1.00e+06");
  EXPECT_EQ(format_tick(0.001), "1.00e-03");
}

TEST(ColourBar, GradientRunsFromMaxAtTheTopToMinAtTheBottom) {
  materials::Image image(320, 240, {200, 0, 0});
  const ColourBar bar{ColourMap::inferno, {280.0, 320.0}, "surface temperature", "K"};
  draw_colour_bar(image, bar);
  const ColourBarLayout layout = colour_bar_layout(bar, 320, 240);
  EXPECT_EQ(layout.scale, 1);
  // The panel is as wide as the title needs: 19 characters, 3 px margins.
  EXPECT_EQ(layout.panel_x, 320 - (19 * 6 - 1) - 6);
  EXPECT_GT(layout.bar_bottom - layout.bar_top, 100);
  const int x = layout.bar_x + layout.bar_width / 2;
  EXPECT_EQ(image.at(x, layout.bar_top), colour_map_srgb8(ColourMap::inferno, 1.0));
  EXPECT_EQ(image.at(x, layout.bar_bottom - 1), colour_map_srgb8(ColourMap::inferno, 0.0));
  // Left of the panel the image is untouched; the title's first letter 's' is drawn at the
  // panel's margin (its third row is .###.).
  EXPECT_EQ(image.at(layout.panel_x - 1, 100), (materials::Rgb8{200, 0, 0}));
  EXPECT_NE(image.at(layout.panel_x, 100), (materials::Rgb8{200, 0, 0}));
  const materials::Rgb8 text = image.at(layout.panel_x + 3 + 1, 3 + 2);
  EXPECT_GT(text.r, 200);
  // Some text pixels beside the bar: the labels "320", "300", "280".
  int label_pixels = 0;
  for (int y = 0; y < 240; ++y) {
    for (int xx = layout.label_x; xx < 320; ++xx) label_pixels += image.at(xx, y).r > 200 ? 1 : 0;
  }
  EXPECT_GT(label_pixels, 3 * 3 * 10);
}

TEST(ColourBar, ScalesWithTheImageAndStaysWithinHalfOfIt) {
  const ColourBar bar{ColourMap::viridis, {0.0, 1.0}, "sky view factor", ""};
  EXPECT_EQ(colour_bar_layout(bar, 1280, 720).scale, 2);
  const ColourBarLayout tiny = colour_bar_layout(bar, 40, 30);
  EXPECT_EQ(tiny.panel_x, 20);
  materials::Image image(40, 30);
  draw_colour_bar(image, bar);  // text cut at the edge, no crash
  materials::Image one(1, 1);
  draw_colour_bar(one, bar);
  SUCCEED();
}

}  // namespace
}  // namespace urbanray::render
