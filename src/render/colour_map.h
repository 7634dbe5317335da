// Perceptually uniform colour maps for false-colour images: matplotlib's viridis and inferno
// (S. van der Walt and N. Smith, 2015; the 256-entry tables of matplotlib's _cm_listed.py,
// CC0, are in colour_maps.cpp).
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include "core/colour_map_name.h"
#include "materials/image.h"
#include "render/srgb.h"

namespace urbanray::render {

// The choice of map and its names (core/colour_map_name.h).
using urbanray::colour_map_from_string;
using urbanray::ColourMap;
using urbanray::to_string;

inline constexpr int kColourMapEntries = 256;

// Entry i (0 ... 255) of the published table: sRGB-encoded, each channel in [0, 1].
std::array<float, 3> colour_map_entry(ColourMap map, int i);

// The colour at t in [0, 1] (clamped; NaN counts as 0): the table read as 256 samples at
// t = i / 255, interpolated linearly between neighbours in the table's own (sRGB-encoded)
// values, as matplotlib's ListedColormap-based LinearSegmentedColormap does, then decoded to
// linear for shading and averaging. t = 0 and t = 1 give the first and last entries exactly.
LinearRgb colour_map_linear(ColourMap map, double t);
// The same colour as 8-bit sRGB (round(255 value)), without the shading the renderer adds.
materials::Rgb8 colour_map_srgb8(ColourMap map, double t);

}  // namespace urbanray::render
