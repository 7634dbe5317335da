#include "materials/face_layout.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"

namespace urbanray::materials {
namespace {

// Quotients of the layout (windows per floor, floors) are computed from decimal values that
// are not exact in binary: 3.3 / 1.1 comes out 2.9999999999999996. floor() of such a
// quotient would drop a whole window, so quotients within a relative 1e-9 below an integer
// count as that integer (1e-9 m per metre of wall: far below any sampling of the layout).
constexpr double kQuotientRelativeTolerance = 1e-9;

int guarded_floor(double quotient) {
  if (!(quotient > 0.0)) return 0;
  return static_cast<int>(std::floor(quotient * (1.0 + kQuotientRelativeTolerance)));
}

struct GridCell {
  long index = 0;
  double offset_in_cell = 0.0;
};

// The cell of a regular grid of `count` cells [k * pitch, (k + 1) * pitch), k = 0 ... count - 1,
// that holds `offset`, and the offset within it; none outside the grid (and for NaN). One
// division, then a correction of at most one cell each way for the rounding of that division,
// so a point exactly on a cell's start is always in that cell (the half-open intervals of
// docs/building-types.md). O(1).

std::optional<GridCell> grid_cell(double offset, double pitch, int count) {
  // Also keeps the cast below within range of long.
  if (!(offset >= 0.0 && offset < static_cast<double>(count) * pitch)) return std::nullopt;
  GridCell cell;
  cell.index = static_cast<long>(std::floor(offset / pitch));
  cell.offset_in_cell = offset - static_cast<double>(cell.index) * pitch;
  if (cell.offset_in_cell < 0.0) {
    --cell.index;
    cell.offset_in_cell += pitch;
  } else if (cell.offset_in_cell >= pitch) {
    ++cell.index;
    cell.offset_in_cell -= pitch;
  }
  if (cell.index < 0 || cell.index >= count) return std::nullopt;
  return cell;
}

}  // namespace

FaceLayout FaceLayout::uniform(MaterialId material) {
  FaceLayout layout;
  layout.base_material_ = material;
  return layout;
}

std::optional<MaterialId> MaterialGrid::at(Vec2 point_m) const {
  const double column = std::floor((point_m.x - origin_m.x) / cell_m.x);
  const double row = std::floor((point_m.y - origin_m.y) / cell_m.y);
  if (!(column >= 0 && row >= 0 && column < columns && row < rows)) return std::nullopt;
  return cells[static_cast<std::size_t>(row) * static_cast<std::size_t>(columns) +
               static_cast<std::size_t>(column)];
}

FaceLayout FaceLayout::gridded(std::shared_ptr<const MaterialGrid> grid, GridPlacement placement,
                               MaterialId base_material) {
  UR_CHECK(grid != nullptr && grid->cell_m.x > 0 && grid->cell_m.y > 0, "a grid has cells");
  UR_CHECK_EQ(grid->cells.size(),
              static_cast<std::size_t>(grid->rows) * static_cast<std::size_t>(grid->columns),
              "one material per cell");
  FaceLayout layout;
  layout.grid_ = std::move(grid);
  layout.placement_ = placement;
  layout.base_material_ = base_material;
  return layout;
}

FaceLayout FaceLayout::windowed(const BuildingType& type, Vec2 face_extent_m,
                                std::optional<MaterialId> base_material) {
  const WallProperties& wall = type.wall;
  UR_CHECK(wall.window_width_m > 0.0 && wall.window_height_m > 0.0 && wall.floor_height_m > 0.0,
           "building type wall sizes are positive (checked when type.xml is read)");
  UR_CHECK_GE(wall.window_gap_m, 0.0, "building type window gap is not negative");
  FaceLayout layout;
  layout.type_ = &type;
  layout.base_material_ = base_material.value_or(type.base_material);
  // The face extent is a size, always positive: the thesis listing's "if (plane_width < 1.0)
  // plane_width *= -1.0" (meant as < 0) is not reproduced, so faces under 1 m stay positive.
  const double width_m = std::abs(face_extent_m.x);
  const double height_m = std::abs(face_extent_m.y);
  // Thesis section 3.2.1, "Performing Calculations": windows per floor n = floor(w perc *
  // plane width / (window width + window gap)); floors = floor(plane height / floor height).
  const double pitch_m = wall.window_width_m + wall.window_gap_m;
  layout.windows_per_floor_ = guarded_floor(wall.window_fraction * width_m / pitch_m);
  layout.floors_ = guarded_floor(height_m / wall.floor_height_m);
  if (layout.windows_per_floor_ == 0 || layout.floors_ == 0) return layout;  // no windows
  // The row of n windows and n - 1 gaps is centred: the edge gap and any remainder of the
  // floor() split equally between the two ends (the thesis text: "the gap at the beginning
  // and the end of the wall"; its listing puts the whole corner gap before the first window).
  const double n = static_cast<double>(layout.windows_per_floor_);
  const double row_m = n * wall.window_width_m + (n - 1.0) * wall.window_gap_m;
  layout.first_window_u_m_ = 0.5 * (width_m - row_m);
  return layout;
}

namespace {

// Where face point uv falls in a windowed layout's window grid, when it is on a window (the
// part of it inside its floor): the window's column and floor, and uv's offsets from the
// lower left corner of the unclipped window.
struct WindowHit {
  long column = 0;
  long floor = 0;
  Vec2 offset_m;  // u in [0, ww); v in [0, wh) and within the floor
};

std::optional<WindowHit> locate_window(const WallProperties& wall, int windows_per_floor,
                                       int floors, double first_window_u_m, Vec2 uv) {
  if (windows_per_floor == 0 || floors == 0) return std::nullopt;
  // Horizontal: window i covers [u0 + i (ww + wg), u0 + i (ww + wg) + ww).
  const auto column = grid_cell(uv.x - first_window_u_m, wall.window_width_m + wall.window_gap_m,
                                windows_per_floor);
  if (!column || column->offset_in_cell >= wall.window_width_m) return std::nullopt;
  // Vertical: floor k covers [k fh, (k + 1) fh); above the last whole floor is wall.
  const auto floor = grid_cell(uv.y, wall.floor_height_m, floors);
  if (!floor) return std::nullopt;
  // The window is centred in its floor; a window taller than the floor (HalfAndHalf) is
  // clipped to the floor (the grid cell already is), its texture still spanning the whole
  // unclipped window.
  const double bottom_in_floor_m = 0.5 * (wall.floor_height_m - wall.window_height_m);
  const double v_in_window_m = floor->offset_in_cell - bottom_in_floor_m;
  if (v_in_window_m < 0.0 || v_in_window_m >= wall.window_height_m) return std::nullopt;
  return WindowHit{column->index, floor->index, Vec2{column->offset_in_cell, v_in_window_m}};
}

}  // namespace

FaceLayout::SkinSample FaceLayout::skin_at(Vec2 face_uv_m) const {
  if (type_ == nullptr) return SkinSample{Skin::base, face_uv_m};
  const WallProperties& wall = type_->wall;
  const auto hit = locate_window(wall, windows_per_floor_, floors_, first_window_u_m_, face_uv_m);
  if (!hit) {
    // The base texture tiles in metres.
    return SkinSample{Skin::base,
                      Vec2{face_uv_m.x / type_->base_tile_m.x, face_uv_m.y / type_->base_tile_m.y}};
  }
  // The window texture is stretched over the (unclipped) window: the thesis' xTexCord =
  // (perc_width - perc_min_quantity) / actual_win_len, likewise for the height.
  return SkinSample{Skin::window, Vec2{hit->offset_m.x / wall.window_width_m,
                                       hit->offset_m.y / wall.window_height_m}};
}

LayoutSample FaceLayout::at(Vec2 face_uv_m) const {
  if (grid_ != nullptr) {
    return LayoutSample{grid_->at(placement_.grid_point(face_uv_m)).value_or(base_material_),
                        Skin::base, face_uv_m};
  }
  const SkinSample sample = skin_at(face_uv_m);
  if (sample.skin == Skin::base) return LayoutSample{base_material_, Skin::base, sample.texture_st};
  // A type built in code without a window map is window_material across the whole window.
  const MaterialId material = type_->window_map.colours.empty()
                                  ? type_->window_material
                                  : type_->window_map.material_at(sample.texture_st);
  return LayoutSample{material, Skin::window, sample.texture_st};
}

std::optional<WindowRect> FaceLayout::window_at(Vec2 face_uv_m) const {
  if (type_ == nullptr) return std::nullopt;
  const WallProperties& wall = type_->wall;
  const auto hit = locate_window(wall, windows_per_floor_, floors_, first_window_u_m_, face_uv_m);
  if (!hit) return std::nullopt;
  // The part of the window on the face: the window centred in its floor, clipped to it.
  const double u0_m = first_window_u_m_ +
                      static_cast<double>(hit->column) * (wall.window_width_m + wall.window_gap_m);
  const double floor_bottom_m = static_cast<double>(hit->floor) * wall.floor_height_m;
  const double margin_m = 0.5 * (wall.floor_height_m - wall.window_height_m);
  WindowRect rect;
  rect.min_m = {u0_m, floor_bottom_m + std::max(margin_m, 0.0)};
  rect.max_m = {u0_m + wall.window_width_m,
                floor_bottom_m + wall.floor_height_m - std::max(margin_m, 0.0)};
  return rect;
}

}  // namespace urbanray::materials
