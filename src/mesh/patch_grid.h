// The patch grid of a face: equal columns along u and equal rows along v over
// [0, extent.x] x [0, extent.y], as few as keep every cell at most patch_size_m on a side.
#pragma once

#include <cstdint>
#include <vector>

#include "core/vec.h"

namespace urbanray::mesh {

struct PatchGrid {
  std::uint32_t columns = 1;
  std::uint32_t rows = 1;
  std::vector<double> u_bounds_m;  // columns + 1 values, 0 first and extent.x exactly last
  std::vector<double> v_bounds_m;  // rows + 1 values, 0 first and extent.y exactly last

  // Rows [first, last] whose open band (v_j, v_j+1) meets the open interval (v_min, v_max),
  // clamped to the grid; first > last when none does.
  struct RowRange {
    std::uint32_t first = 0;
    std::uint32_t last = 0;
  };
  RowRange rows_overlapping(double v_min, double v_max) const;
};

// n = max(1, ceil(extent / patch_size_m - 1e-9)) cells per direction; the 1e-9 keeps an
// extent that is a multiple of the patch size up to rounding from gaining a sliver cell.
PatchGrid make_patch_grid(Vec2 extent_m, double patch_size_m);

// Cells of `extent_m / patch_size_m` along one direction, by the rule above.
std::uint32_t patch_cell_count(double extent_m, double patch_size_m);

}  // namespace urbanray::mesh
