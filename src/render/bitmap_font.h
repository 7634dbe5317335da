// A small built-in bitmap font for the text the renderer draws into images (colour-bar labels):
// 5 x 7 pixel glyphs in a 6 x 9 cell (one column and two rows of spacing) for printable ASCII
// 32-126, scaled by an integer factor. The glyphs are urbanray's own, drawn for this file.
#pragma once

#include <string_view>

#include "materials/image.h"

namespace urbanray::render {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;
inline constexpr int kGlyphAdvance = 6;     // horizontal pitch of the characters
inline constexpr int kGlyphLineHeight = 9;  // vertical pitch of lines

// Whether pixel (column, row) of the glyph of c is set, column 0 at the left, row 0 at the
// top. Characters outside 32-126 are drawn as '?'.
bool glyph_pixel(char c, int column, int row);

// The width and height in pixels of text drawn at this scale (one line; no trailing space).
int text_width(std::string_view text, int scale);
inline int text_height(int scale) { return kGlyphHeight * scale; }

// Draws one line of text with its top-left corner at (x, y), each glyph pixel a scale x scale
// square of colour; pixels outside the image are skipped.
void draw_text(materials::Image& image, int x, int y, std::string_view text, int scale,
               materials::Rgb8 colour);

}  // namespace urbanray::render
