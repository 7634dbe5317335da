// Face layouts: what a face is made of at each point of its (u, v) coordinates
// (docs/architecture.md, "Layout"). The one source of truth for materials finer than the patch: the
// physics (sample points, ray hits, element area fractions) and the renderer both call
// FaceLayout::at.
//
// Windows follow the thesis (section 3.2.1, "Performing Calculations") on the face's own
// coordinates, never per patch: windows per floor n = floor(window_fraction W / (window
// width + window gap)); floors = floor(H / floor height). docs/building-types.md states how
// the edge gap and the remainder split between the two ends and where a window sits in its
// floor.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/vec.h"
#include "materials/building_type.h"
#include "materials/material_catalog.h"

namespace urbanray::materials {

enum class Skin : std::uint8_t { base, window };

struct LayoutSample {
  MaterialId material;
  Skin skin = Skin::base;
  // base: face metres over the tile size (tile coordinates; their fractional part is the
  // texel, for Image::nearest_tiled); window: (s, t) in [0, 1]^2 across the window.
  Vec2 texture_st;
};

// A window's rectangle in face coordinates.
struct WindowRect {
  Vec2 min_m;
  Vec2 max_m;
};

// Materials on a regular grid seen from above: a land-cover raster on the ground, one
// material per cell, in the scene's (x, y). Points outside the grid are the layout's base
// material.
struct MaterialGrid {
  Vec2 origin_m;  // (x, y) of the grid's (min x, min y) corner
  Vec2 cell_m;    // cell size along x and y, > 0
  int columns = 0;
  int rows = 0;                   // row 0 at min y
  std::vector<MaterialId> cells;  // row-major, rows * columns

  std::optional<MaterialId> at(Vec2 point_m) const;
};

// Where a face lies over a material grid: face point (u, v) is above the grid point
// origin_m + u * u_axis + v * v_axis (the face's frame seen from above; a sloping ground
// face's axes are shorter than 1 seen from above).
struct GridPlacement {
  Vec2 origin_m;
  Vec2 u_axis{1.0, 0.0};
  Vec2 v_axis{0.0, 1.0};

  Vec2 grid_point(Vec2 face_uv_m) const {
    return {origin_m.x + face_uv_m.x * u_axis.x + face_uv_m.y * v_axis.x,
            origin_m.y + face_uv_m.x * u_axis.y + face_uv_m.y * v_axis.y};
  }
};

class FaceLayout {
 public:
  // A face of one material everywhere (roofs, the ground, walls of untyped buildings).
  FaceLayout() = default;
  static FaceLayout uniform(MaterialId material);
  // A wall of the given type, its outline within [0, extent.x] x [0, extent.y]. The type must
  // outlive the layout (the registry's types do). base_material, when given, replaces the
  // type's base material on the wall around the windows (a building's explicit material=);
  // the window map's colours keep their own materials.
  static FaceLayout windowed(const BuildingType& type, Vec2 face_extent_m,
                             std::optional<MaterialId> base_material = std::nullopt);

  // A face whose material comes from a grid (land cover), base_material outside it.
  static FaceLayout gridded(std::shared_ptr<const MaterialGrid> grid, GridPlacement placement,
                            MaterialId base_material);

  // Which material, and which texture coordinates, at face point uv (metres).
  LayoutSample at(Vec2 face_uv_m) const;
  // at() without the window map's material: the skin and its texture coordinates, all the
  // renderer's textures need.
  struct SkinSample {
    Skin skin = Skin::base;
    Vec2 texture_st;  // as LayoutSample::texture_st
  };
  SkinSample skin_at(Vec2 face_uv_m) const;
  // The window containing uv, if any.
  std::optional<WindowRect> window_at(Vec2 face_uv_m) const;

  bool is_uniform() const { return type_ == nullptr && grid_ == nullptr; }
  const MaterialGrid* material_grid() const { return grid_.get(); }
  MaterialId base_material() const { return base_material_; }
  const BuildingType* building_type() const { return type_; }
  int windows_per_floor() const { return windows_per_floor_; }
  int floors() const { return floors_; }
  // Face u of the first window's left edge; windows repeat every window width + gap.
  double first_window_u_m() const { return first_window_u_m_; }

 private:
  const BuildingType* type_ = nullptr;
  std::shared_ptr<const MaterialGrid> grid_;
  GridPlacement placement_;
  MaterialId base_material_;
  int windows_per_floor_ = 0;
  int floors_ = 0;
  double first_window_u_m_ = 0.0;
};

}  // namespace urbanray::materials
