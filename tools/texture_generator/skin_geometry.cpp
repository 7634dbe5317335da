#include "texture_generator/skin_geometry.h"

#include <algorithm>
#include <cmath>

#include "texture_generator/colour.h"
#include "texture_generator/noise.h"
#include "texture_generator/wall_skins.h"

namespace urbanray::texture_generator {

Vec2 tile_uv(Vec2 wall_m) { return {wall_m.x / kTileMetres, wall_m.y / kTileMetres}; }

int wrap_index(double floored, int count) {
  const int i = static_cast<int>(std::fmod(floored, count));
  return i < 0 ? i + count : i;
}

GridCell grid_cell(Vec2 wall_m, int columns, int rows, double row_shift) {
  const Vec2 t = tile_uv(wall_m);
  const double y = t.y * rows;
  const double row_floor = std::floor(y);
  const int row = wrap_index(row_floor, rows);
  const double x = t.x * columns + (row % 2 == 1 ? row_shift : 0.0);
  const double column_floor = std::floor(x);
  const Vec2 size{kTileMetres / columns, kTileMetres / rows};
  return {wrap_index(column_floor, columns), row,
          Vec2{(x - column_floor) * size.x, (y - row_floor) * size.y}, size};
}

double rounded_box_distance(Vec2 p, Vec2 half, double radius) {
  const double qx = std::abs(p.x) - half.x + radius;
  const double qy = std::abs(p.y) - half.y + radius;
  const double outside = std::hypot(std::max(qx, 0.0), std::max(qy, 0.0));
  return outside + std::min(std::max(qx, qy), 0.0) - radius;
}

double dots(Vec2 wall_m, int cells, double density, double radius_m, std::uint32_t seed) {
  const GridCell cell = grid_cell(wall_m, cells, cells, 0.0);
  const std::uint32_t h = hash_lattice(cell.column, cell.row, seed);
  if (unit_interval(h) >= density) return 0.0;
  const double jitter_x = 0.25 + 0.5 * unit_interval(hash32(h ^ 0x68e31da4U));
  const double jitter_y = 0.25 + 0.5 * unit_interval(hash32(h ^ 0xb5297a4dU));
  const double r = radius_m * (0.5 + unit_interval(hash32(h ^ 0x1b56c4e9U)));
  const double d = std::hypot(cell.offset_m.x - jitter_x * cell.size_m.x,
                              cell.offset_m.y - jitter_y * cell.size_m.y);
  return 1.0 - smoothstep(0.6 * r, r, d);
}

}  // namespace urbanray::texture_generator
