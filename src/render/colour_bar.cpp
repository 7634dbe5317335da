#include "render/colour_bar.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "render/bitmap_font.h"

namespace urbanray::render {
namespace {

constexpr materials::Rgb8 kPanelColour{24, 24, 28};
constexpr materials::Rgb8 kTextColour{235, 235, 235};
// The panel's margin and the bar's width, in font pixels (times the layout's scale).
constexpr int kMargin = 3;
constexpr int kBarWidth = 6;
constexpr int kTickLength = 2;

std::string unit_text(const ColourBar& bar) {
  return bar.unit.empty() ? std::string() : "[" + bar.unit + "]";
}

std::array<double, 3> tick_values(const ValueRange& range) {
  return {range.max, 0.5 * (range.min + range.max), range.min};
}

}  // namespace

std::string format_tick(double value) {
  if (value == 0.0) value = 0.0;  // -0 (a ground at z = -0) reads as "0"
  std::array<char, 32> text{};
  const double magnitude = std::abs(value);
  const bool plain = value == 0.0 || (magnitude >= 0.01 && magnitude < 1e5);
  std::snprintf(text.data(), text.size(), plain ? "%.4g" : "%.2e", value);
  return text.data();
}

ColourBarLayout colour_bar_layout(const ColourBar& bar, int image_width, int image_height) {
  ColourBarLayout layout;
  const int s = std::max(1, image_height / 360);
  layout.scale = s;
  int widest_label = 0;
  for (const double v : tick_values(bar.range))
    widest_label = std::max(widest_label, text_width(format_tick(v), s));
  const int bar_part =
      kMargin * s + kBarWidth * s + kTickLength * s + s + widest_label + kMargin * s;
  const int title_part =
      std::max(text_width(bar.label, s), text_width(unit_text(bar), s)) + 2 * kMargin * s;
  const int panel_width = std::min(std::max(bar_part, title_part), image_width / 2);
  layout.panel_x = image_width - panel_width;
  layout.bar_x = layout.panel_x + kMargin * s;
  layout.bar_width = kBarWidth * s;
  const int title_lines = bar.unit.empty() ? 1 : 2;
  // The top and bottom tick labels are centred on the bar's ends: half a glyph of room.
  layout.bar_top = kMargin * s + title_lines * kGlyphLineHeight * s + (kGlyphHeight * s + 1) / 2;
  layout.bar_bottom = image_height - kMargin * s - (kGlyphHeight * s + 1) / 2;
  layout.label_x = layout.bar_x + layout.bar_width + kTickLength * s + s;
  return layout;
}

void draw_colour_bar(materials::Image& image, const ColourBar& bar) {
  const ColourBarLayout layout = colour_bar_layout(bar, image.width(), image.height());
  const int s = layout.scale;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = std::max(layout.panel_x, 0); x < image.width(); ++x) image.set(x, y, kPanelColour);
  }
  draw_text(image, layout.panel_x + kMargin * s, kMargin * s, bar.label, s, kTextColour);
  draw_text(image, layout.panel_x + kMargin * s, kMargin * s + kGlyphLineHeight * s, unit_text(bar),
            s, kTextColour);

  const int rows = layout.bar_bottom - layout.bar_top;
  if (rows < 2) return;
  const int x_end = std::min(image.width(), layout.bar_x + layout.bar_width);
  for (int y = layout.bar_top; y < layout.bar_bottom; ++y) {
    const double t = 1.0 - static_cast<double>(y - layout.bar_top) / static_cast<double>(rows - 1);
    const materials::Rgb8 colour = colour_map_srgb8(bar.colour_map, t);
    for (int x = layout.bar_x; x < x_end; ++x) image.set(x, y, colour);
  }
  // Ticks and labels at t = 1, 0.5, 0.
  const std::array<double, 3> values = tick_values(bar.range);
  const std::array<int, 3> tick_rows = {layout.bar_top, layout.bar_top + (rows - 1) / 2,
                                        layout.bar_bottom - 1};
  for (std::size_t i = 0; i < 3; ++i) {
    for (int dy = 0; dy < s; ++dy) {
      const int y = std::min(tick_rows[i] + dy, image.height() - 1);
      for (int x = x_end; x < std::min(image.width(), x_end + kTickLength * s); ++x)
        image.set(x, y, kTextColour);
    }
    draw_text(image, layout.label_x, tick_rows[i] - (kGlyphHeight * s) / 2, format_tick(values[i]),
              s, kTextColour);
  }
}

}  // namespace urbanray::render
