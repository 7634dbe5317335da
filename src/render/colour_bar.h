// The colour bar of a false-colour image, drawn into its right edge: a dark panel with the
// field's name and unit at the top, the colour map as a vertical gradient (max at the top,
// min at the bottom), and tick labels at min, mid and max, in the built-in bitmap font.
#pragma once

#include <string>

#include "materials/image.h"
#include "render/colour_map.h"
#include "render/field_settings.h"

namespace urbanray::render {

struct ColourBar {
  ColourMap colour_map = ColourMap::viridis;
  ValueRange range;
  std::string label;
  std::string unit;  // shown as "[unit]"; no line when empty
};

// Where the parts of the bar go in an image of this size (all in pixels).
struct ColourBarLayout {
  int scale = 1;    // of the font and the bar: max(1, image height / 360)
  int panel_x = 0;  // the panel covers columns [panel_x, image width), every row
  int bar_x = 0;    // the gradient covers columns [bar_x, bar_x + bar_width)
  int bar_width = 0;
  int bar_top = 0;     // rows [bar_top, bar_bottom): the top row is the map's t = 1,
  int bar_bottom = 0;  // the last row t = 0 (no gradient when it has under 2 rows)
  int label_x = 0;     // tick labels start here
};

// The panel is as wide as its widest text needs, at most half the image (longer text is cut
// at the image's edge).
ColourBarLayout colour_bar_layout(const ColourBar& bar, int image_width, int image_height);

// Draws the bar over the right edge of image.
void draw_colour_bar(materials::Image& image, const ColourBar& bar);

// A tick label: printf's %.4g for magnitudes in [0.01, 1e5) and zero, else %.2e ("1.23e+05").
std::string format_tick(double value);

}  // namespace urbanray::render
