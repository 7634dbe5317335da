#include "texture_generator/window_design.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"
#include "texture_generator/noise.h"

namespace urbanray::texture_generator {
namespace {

// The glass and bars inside an opening [x0, x1] x [y0, y1]: a frame of frame_m round it and
// the mullions (vertical) and transoms (horizontal) between pane_columns x pane_rows panes.
WindowPoint opening_point(const WindowDesign& d, Vec2 p, double x0, double y0, double x1,
                          double y1) {
  const double to_left = p.x - x0, to_right = x1 - p.x;
  const double to_bottom = p.y - y0, to_top = y1 - p.y;
  if (std::min({to_left, to_right, to_bottom, to_top}) < d.frame_m) {
    const bool vertical = std::min(to_left, to_right) < std::min(to_bottom, to_top);
    return {WindowPart::frame, vertical, 0};
  }
  // The panes share the inside of the frame equally; a bar is centred on each division.
  const double inner_x0 = x0 + d.frame_m, inner_y0 = y0 + d.frame_m;
  const double pane_w = (x1 - x0 - 2.0 * d.frame_m) / d.pane_columns;
  const double pane_h = (y1 - y0 - 2.0 * d.frame_m) / d.pane_rows;
  const double cx = (p.x - inner_x0) / pane_w;
  const double cy = (p.y - inner_y0) / pane_h;
  const int column = std::clamp(static_cast<int>(cx), 0, d.pane_columns - 1);
  const int row = std::clamp(static_cast<int>(cy), 0, d.pane_rows - 1);
  const double half_bar = 0.5 * d.mullion_m;
  for (int k = 1; k < d.pane_columns; ++k) {
    if (std::abs(p.x - (inner_x0 + k * pane_w)) < half_bar) return {WindowPart::frame, true, 0};
  }
  for (int k = 1; k < d.pane_rows; ++k) {
    if (std::abs(p.y - (inner_y0 + k * pane_h)) < half_bar) return {WindowPart::frame, false, 0};
  }
  return {WindowPart::glass, false, row * d.pane_columns + column};
}

WindowPoint round_point(const WindowDesign& d, Vec2 p) {
  const double radius = 0.5 * std::min(d.width_m, d.height_m) - d.round_margin_m;
  const double r = std::hypot(p.x - 0.5 * d.width_m, p.y - 0.5 * d.height_m);
  if (r >= radius) return {WindowPart::wall, false, 0};
  if (r >= radius - d.frame_m) return {WindowPart::frame, false, 0};
  return {WindowPart::glass, false, 0};
}

// A rectangle up to the springing line, a semicircle above it (a round arch).
WindowPoint arched_point(const WindowDesign& d, Vec2 p) {
  const double radius = 0.5 * d.width_m;
  const double springing = d.height_m - radius;
  if (p.y < springing) {
    // The transom on the springing line is centred on it, half below and half above.
    if (springing - p.y < 0.5 * d.mullion_m) return {WindowPart::frame, false, 0};
    return opening_point(d, p, 0.0, 0.0, d.width_m, springing + d.frame_m);
  }
  const double r = std::hypot(p.x - radius, p.y - springing);
  if (r >= radius) return {WindowPart::wall, false, 0};
  if (r >= radius - d.frame_m || p.y - springing < 0.5 * d.mullion_m) {
    return {WindowPart::frame, false, 0};
  }
  // The arch's glass, split by the mullions carried up from below.
  const double inner_x0 = d.frame_m;
  const double pane_w = (d.width_m - 2.0 * d.frame_m) / d.pane_columns;
  for (int k = 1; k < d.pane_columns; ++k) {
    if (std::abs(p.x - (inner_x0 + k * pane_w)) < 0.5 * d.mullion_m) {
      return {WindowPart::frame, true, 0};
    }
  }
  return {WindowPart::glass, false, d.pane_columns * d.pane_rows};
}

double bevel(const WindowDesign& d, Vec2 p) {
  // Light from the top left: members are lighter towards their upper and left edges.
  return 1.0 + 0.06 * std::sin(37.0 * (p.x - p.y) / std::max(d.frame_m, 0.02));
}

Colour frame_colour(const WindowDesign& d, const WindowPoint& point, Vec2 p) {
  const Vec2 t{p.x / d.width_m, p.y / d.height_m};
  switch (d.frame_look) {
    case FrameLook::wood: {
      // Grain along the member: noise stretched along its length.
      const NoiseSpec grain =
          point.vertical_member ? NoiseSpec{48, 3, 3, d.seed + 1} : NoiseSpec{3, 48, 3, d.seed + 2};
      const double g = gradient_noise(t, grain);
      const double rings = 0.5 + 0.5 * std::sin(18.0 * g);
      return d.frame_colour * (0.8 + 0.25 * rings);
    }
    case FrameLook::metal: return d.frame_colour * (0.96 + 0.08 * t.y) * bevel(d, p);
    case FrameLook::painted:
    default: return d.frame_colour * (0.97 + 0.03 * value_noise(t, {32, 32, 2, d.seed + 3}));
  }
}

// Glass shows the sky reflected: lighter at the top, darker low down, a soft diagonal
// highlight whose place shifts from pane to pane, and the tint of the glass.
Colour glass_colour(const WindowDesign& d, const WindowPoint& point, Vec2 p) {
  const double up = p.y / d.height_m;
  const Colour dark = d.glass_tint * 0.38;
  const Colour light = mix(d.glass_tint, rgb255(236, 244, 250), 0.55);
  Colour colour = mix(dark, light, smoothstep(-0.2, 1.2, up));
  const double shift = unit_interval(hash_lattice(point.pane, 0, d.seed + 4));
  const double diagonal = (p.x + 0.8 * p.y) / std::max(d.width_m, 0.5) + 0.35 * shift;
  const double band = diagonal - std::floor(diagonal);
  const double highlight = smoothstep(0.25, 0.33, band) * (1.0 - smoothstep(0.38, 0.5, band));
  const double streak = smoothstep(0.6, 0.63, band) * (1.0 - smoothstep(0.65, 0.68, band));
  colour = mix(colour, rgb255(250, 252, 255), 0.28 * highlight + 0.15 * streak);
  return colour;
}

Colour shutter_colour(const WindowDesign& d, Vec2 p) {
  // Louvres: slats every 6 cm, each lighter at its top edge.
  const double slat = p.y / 0.06 - std::floor(p.y / 0.06);
  const double edge = std::min(p.x, d.width_m - p.x);
  const double border = edge < 0.04 || std::abs(edge - d.shutter_m) < 0.04 ? 0.9 : 1.0;
  return d.shutter_colour * ((0.7 + 0.4 * slat) * border);
}

Colour spandrel_colour(const WindowDesign& d, Vec2 p) {
  const Vec2 t{p.x / d.width_m, p.y / d.height_m};
  return d.spandrel_colour * (1.0 + 0.05 * gradient_noise(t, {3, 60, 2, d.seed + 5}));
}

}  // namespace

materials::Rgb8 window_map_colour(WindowPart part) {
  switch (part) {
    case WindowPart::glass: return {255, 0, 0};
    case WindowPart::frame: return {0, 0, 0};
    case WindowPart::spandrel: return {0, 0, 255};
    case WindowPart::wall:
    default: return {255, 255, 255};
  }
}

WindowPoint window_point(const WindowDesign& d, Vec2 p) {
  UR_CHECK(d.width_m > 0.0 && d.height_m > 0.0 && d.pane_columns > 0 && d.pane_rows > 0,
           "a window design has a size and at least one pane");
  if (p.y < d.wall_fraction * d.height_m) return {WindowPart::wall, false, 0};
  switch (d.shape) {
    case WindowShape::round: return round_point(d, p);
    case WindowShape::arched: return arched_point(d, p);
    case WindowShape::rectangle:
    default: break;
  }
  if (d.shutter_m > 0.0 && (p.x < d.shutter_m || p.x >= d.width_m - d.shutter_m)) {
    return {WindowPart::frame, true, 0};
  }
  const double x0 = d.shutter_m, x1 = d.width_m - d.shutter_m;
  const double bottom = d.wall_fraction * d.height_m;
  if (d.spandrel_fraction > 0.0) {
    // The spandrel panel and the glass are two framed openings, one on the other: the
    // spandrel the bottom spandrel_fraction, the transom between them two frames wide,
    // centred on the line between them.
    const double top = bottom + d.spandrel_fraction * (d.height_m - bottom);
    if (p.y < top) {
      const WindowPoint lower = opening_point(d, p, x0, bottom, x1, top);
      return lower.part == WindowPart::glass ? WindowPoint{WindowPart::spandrel, false, 0} : lower;
    }
    return opening_point(d, p, x0, top, x1, d.height_m);
  }
  return opening_point(d, p, x0, bottom, x1, d.height_m);
}

Colour window_colour(const WindowDesign& d, const WallSkin& wall, Vec2 p) {
  const WindowPoint point = window_point(d, p);
  switch (point.part) {
    case WindowPart::glass: return glass_colour(d, point, p);
    case WindowPart::spandrel: return spandrel_colour(d, p);
    case WindowPart::wall: return wall(p);
    case WindowPart::frame:
    default:
      if (d.shutter_m > 0.0 && (p.x < d.shutter_m || p.x >= d.width_m - d.shutter_m)) {
        return shutter_colour(d, p);
      }
      return frame_colour(d, point, p);
  }
}

}  // namespace urbanray::texture_generator
