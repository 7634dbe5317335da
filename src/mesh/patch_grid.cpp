#include "mesh/patch_grid.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"

namespace urbanray::mesh {
namespace {

std::vector<double> equal_bounds(double extent_m, std::uint32_t count) {
  std::vector<double> bounds(count + 1);
  for (std::uint32_t i = 0; i < count; ++i) {
    bounds[i] = extent_m * static_cast<double>(i) / static_cast<double>(count);
  }
  bounds[count] = extent_m;
  return bounds;
}

// Index of the band [bounds[j], bounds[j+1]) holding v, clamped to [0, count - 1].
std::uint32_t band_of(const std::vector<double>& bounds, double v) {
  const auto count = static_cast<std::uint32_t>(bounds.size() - 1);
  const double extent = bounds.back();
  if (!(extent > 0.0)) return 0;
  double guess = std::floor(v / extent * static_cast<double>(count));
  guess = std::clamp(guess, 0.0, static_cast<double>(count - 1));
  auto j = static_cast<std::uint32_t>(guess);
  while (j > 0 && v < bounds[j]) --j;
  while (j + 1 < count && v >= bounds[j + 1]) ++j;
  return j;
}

}  // namespace

std::uint32_t patch_cell_count(double extent_m, double patch_size_m) {
  UR_CHECK_GT(patch_size_m, 0.0, "the patch size is positive");
  UR_CHECK(extent_m >= 0.0 && std::isfinite(extent_m), "face extents are finite");
  const double cells = std::ceil(extent_m / patch_size_m - 1e-9);
  UR_CHECK_LT(cells, 4.0e9, "a face has fewer than 4e9 patch columns or rows");
  return std::max<std::uint32_t>(1, static_cast<std::uint32_t>(std::max(cells, 1.0)));
}

PatchGrid make_patch_grid(Vec2 extent_m, double patch_size_m) {
  PatchGrid grid;
  grid.columns = patch_cell_count(extent_m.x, patch_size_m);
  grid.rows = patch_cell_count(extent_m.y, patch_size_m);
  grid.u_bounds_m = equal_bounds(extent_m.x, grid.columns);
  grid.v_bounds_m = equal_bounds(extent_m.y, grid.rows);
  return grid;
}

PatchGrid::RowRange PatchGrid::rows_overlapping(double v_min, double v_max) const {
  RowRange range;
  if (!(v_max > v_bounds_m.front()) || !(v_min < v_bounds_m.back()) || !(v_min < v_max)) {
    range.first = 1;
    range.last = 0;
    return range;
  }
  range.first = band_of(v_bounds_m, v_min);
  range.last = band_of(v_bounds_m, v_max);
  // v_max on a row's lower bound does not reach into that row.
  if (range.last > range.first && v_max <= v_bounds_m[range.last]) --range.last;
  return range;
}

}  // namespace urbanray::mesh
