#include "render/colour_map.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"
#include "render/colour_map_tables.h"

namespace urbanray::render {
namespace {

const std::array<std::array<float, 3>, 256>& table_of(ColourMap map) {
  return map == ColourMap::inferno ? detail::kInfernoTable : detail::kViridisTable;
}

// The interpolated sRGB-encoded value at t.
std::array<double, 3> encoded_at(ColourMap map, double t) {
  const double position = (std::isnan(t) ? 0.0 : std::clamp(t, 0.0, 1.0)) * (kColourMapEntries - 1);
  const int i = std::min(static_cast<int>(position), kColourMapEntries - 2);
  const double f = position - i;
  const auto& table = table_of(map);
  std::array<double, 3> c{};
  for (std::size_t k = 0; k < 3; ++k) {
    c[k] = (1.0 - f) * table[i][k] + f * table[i + 1][k];
  }
  return c;
}

std::uint8_t to_byte(double encoded) {
  return static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(encoded, 0.0, 1.0)));
}

}  // namespace

std::array<float, 3> colour_map_entry(ColourMap map, int i) {
  UR_CHECK(i >= 0 && i < kColourMapEntries, "colour-map entry within the table");
  return table_of(map)[static_cast<std::size_t>(i)];
}

LinearRgb colour_map_linear(ColourMap map, double t) {
  const auto c = encoded_at(map, t);
  return {static_cast<float>(srgb_decode(c[0])), static_cast<float>(srgb_decode(c[1])),
          static_cast<float>(srgb_decode(c[2]))};
}

materials::Rgb8 colour_map_srgb8(ColourMap map, double t) {
  const auto c = encoded_at(map, t);
  return {to_byte(c[0]), to_byte(c[1]), to_byte(c[2])};
}

}  // namespace urbanray::render
