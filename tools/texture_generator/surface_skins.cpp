#include "texture_generator/surface_skins.h"

#include <algorithm>
#include <cmath>

#include "texture_generator/noise.h"
#include "texture_generator/skin_geometry.h"

namespace urbanray::texture_generator {
namespace {

// A shaded row of overlapping roof units (tiles, slates): darker toward the bottom edge of
// each unit, where the unit above casts its shadow, as seen from above.
double lap_shade(const GridCell& cell, double lap_fraction) {
  const double v = cell.offset_m.y / cell.size_m.y;  // 0 at the unit's lower edge
  return 0.72 + 0.28 * smoothstep(0.0, lap_fraction, v);
}

}  // namespace

WallSkin asphalt_surface(std::uint32_t seed) {
  return [seed](Vec2 m) {
    const Vec2 t = tile_uv(m);
    const double binder = 1.0 + 0.10 * gradient_noise(t, {6, 6, 3, seed});
    const double grain = 0.85 + 0.3 * value_noise(t, {200, 200, 2, seed + 1});
    Colour colour = rgb255(78, 78, 80) * (binder * grain);
    // Aggregate chips show as light speckles; a few darker pits.
    const double chips = dots(m, 90, 0.55, 0.006, seed + 2);
    colour = mix(colour, rgb255(150, 146, 140), 0.8 * chips);
    return colour * (1.0 - 0.4 * dots(m, 60, 0.3, 0.004, seed + 3));
  };
}

WallSkin grass_surface(std::uint32_t seed) {
  return [seed](Vec2 m) {
    const Vec2 t = tile_uv(m);
    // Blades: noise stretched along one direction, at a few centimetres.
    const double blades = value_noise(t, {300, 60, 2, seed});
    const double clumps = gradient_noise(t, {5, 5, 3, seed + 1});
    const double dry = smoothstep(0.35, 0.8, value_noise(t, {8, 8, 2, seed + 2}));
    const Colour green = mix(rgb255(62, 110, 40), rgb255(126, 140, 62), 0.6 * dry);
    return green * ((0.7 + 0.55 * blades) * (1.0 + 0.18 * clumps));
  };
}

WallSkin gravel_surface(std::uint32_t seed) {
  return [seed](Vec2 m) {
    // Stones: a dense grid of rounded cells, each its own tone, the grid wandering by about a
    // stone (domain warp, Ebert et al., Texturing and Modeling, ch. 2) so it reads as loose.
    const Vec2 t = tile_uv(m);
    const Vec2 warp{0.02 * gradient_noise(t, {24, 24, 2, seed + 7}),
                    0.02 * gradient_noise(t, {24, 24, 2, seed + 8})};
    const GridCell cell = grid_cell(m + warp, 80, 80, 0.5);
    const std::uint32_t h = hash_lattice(cell.column, cell.row, seed);
    const Vec2 centred = cell.offset_m - cell.size_m * 0.5;
    const double r = 0.5 * cell.size_m.x * (0.55 + 0.4 * unit_interval(hash32(h)));
    const double d = rounded_box_distance(centred, {r, r}, 0.6 * r);
    const Colour stone =
        mix(rgb255(128, 124, 118), rgb255(176, 166, 150), unit_interval(hash32(h ^ 0x9e37U)));
    const double tone = 0.8 + 0.4 * unit_interval(hash32(h ^ 0x51edU));
    if (d > 0.0) return rgb255(60, 56, 52) * (1.0 - 0.2 * smoothstep(0.0, 0.003, d));
    return stone * (tone * (1.0 - 0.25 * smoothstep(-r, 0.0, d)));
  };
}

WallSkin soil_surface(std::uint32_t seed) {
  return [seed](Vec2 m) {
    const Vec2 t = tile_uv(m);
    const double clods = turbulence(t, {10, 10, 4, seed});
    const double moist = gradient_noise(t, {4, 4, 2, seed + 1});
    Colour colour = mix(rgb255(112, 84, 58), rgb255(84, 62, 44), 0.5 + 0.5 * moist);
    colour = colour * (0.8 + 0.45 * clods);
    return mix(colour, rgb255(150, 140, 125), 0.7 * dots(m, 50, 0.25, 0.008, seed + 2));
  };
}

WallSkin tar_paper_surface(std::uint32_t seed) {
  return [seed](Vec2 m) {
    const Vec2 t = tile_uv(m);
    // 1 m rolls: two per tile, laid along u, the upper one lapping the lower by 8 cm.
    const GridCell roll = grid_cell(m, 1, 2, 0.0);
    const double granules = 0.8 + 0.4 * value_noise(t, {220, 220, 2, seed});
    const double roll_tone =
        1.0 + 0.06 * (2.0 * unit_interval(hash_lattice(0, roll.row, seed + 1)) - 1.0);
    Colour colour = rgb255(70, 70, 74) * (granules * roll_tone);
    const double from_lap = roll.offset_m.y;
    if (from_lap < 0.08) colour = colour * (0.8 + 0.2 * smoothstep(0.0, 0.08, from_lap));
    if (from_lap < 0.004) colour = colour * 0.7;  // the lap's edge
    return colour * (1.0 + 0.08 * gradient_noise(t, {4, 4, 2, seed + 2}));
  };
}

WallSkin clay_tile_surface(std::uint32_t seed) {
  return [seed](Vec2 m) {
    const Vec2 t = tile_uv(m);
    // 0.25 m x 0.4 m tiles in staggered rows (8 across, 5 up the 2 m tile).
    const GridCell cell = grid_cell(m, 8, 5, 0.5);
    const std::uint32_t h = hash_lattice(cell.column, cell.row, seed);
    const double tone = 0.88 + 0.24 * unit_interval(h);
    // The tile's curved profile across its width: brightest along its ridge.
    const double across = cell.offset_m.x / cell.size_m.x;
    const double profile = 0.78 + 0.22 * std::sin(across * 3.14159265358979);
    Colour colour = mix(rgb255(176, 82, 52), rgb255(150, 64, 40), unit_interval(hash32(h)));
    colour = colour * (tone * profile * lap_shade(cell, 0.3));
    return colour * (1.0 + 0.05 * gradient_noise(t, {40, 40, 2, seed + 1}));
  };
}

WallSkin slate_surface(std::uint32_t seed) {
  return [seed](Vec2 m) {
    const Vec2 t = tile_uv(m);
    // 0.25 m wide slates, 0.2 m exposed, staggered (8 across, 10 up).
    const GridCell cell = grid_cell(m, 8, 10, 0.5);
    const std::uint32_t h = hash_lattice(cell.column, cell.row, seed);
    const double tone = 0.85 + 0.3 * unit_interval(h);
    Colour colour = mix(rgb255(72, 78, 88), rgb255(90, 92, 98), unit_interval(hash32(h)));
    colour = colour * (tone * lap_shade(cell, 0.25));
    if (cell.offset_m.x < 0.004) colour = colour * 0.55;  // the joint between slates
    return colour * (1.0 + 0.06 * gradient_noise(t, {24, 24, 3, seed + 1}));
  };
}

WallSkin metal_roof_surface(std::uint32_t seed) {
  return [seed](Vec2 m) {
    const Vec2 t = tile_uv(m);
    // Pans 0.5 m wide along v, seams 25 mm wide lit on one side, shaded on the other.
    const GridCell pan = grid_cell(m, 4, 1, 0.0);
    const double x = pan.offset_m.x;
    Colour colour = rgb255(150, 156, 160) * (1.0 + 0.04 * gradient_noise(t, {3, 30, 2, seed}));
    if (x < 0.0125)
      colour = colour * 1.18;
    else if (x < 0.025)
      colour = colour * 0.7;
    return colour;
  };
}

}  // namespace urbanray::texture_generator
