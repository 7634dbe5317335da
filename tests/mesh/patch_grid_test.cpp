// The patch grid: as few equal cells as keep each at most patch_size_m on a side.
#include "mesh/patch_grid.h"

#include <gtest/gtest.h>

namespace urbanray::mesh {
namespace {

TEST(PatchCellCount, CeilingOfExtentOverPatchSize) {
  EXPECT_EQ(patch_cell_count(10.0, 5.0), 2u);
  EXPECT_EQ(patch_cell_count(10.1, 5.0), 3u);
  EXPECT_EQ(patch_cell_count(0.5, 5.0), 1u);
  EXPECT_EQ(patch_cell_count(7.3, 2.5), 3u);
}

TEST(PatchCellCount, AMultipleUpToRoundingGainsNoSliverCell) {
  EXPECT_EQ(patch_cell_count(0.1 * 3.0, 0.1), 3u);  // 0.30000000000000004
  EXPECT_EQ(patch_cell_count(10.0 * (1.0 + 1e-13), 5.0), 2u);
}

TEST(MakePatchGrid, EqualCellsEndingExactlyAtTheExtent) {
  const PatchGrid grid = make_patch_grid({7.3, 4.1}, 2.5);
  ASSERT_EQ(grid.columns, 3u);
  ASSERT_EQ(grid.rows, 2u);
  ASSERT_EQ(grid.u_bounds_m.size(), 4u);
  EXPECT_EQ(grid.u_bounds_m.front(), 0.0);
  EXPECT_EQ(grid.u_bounds_m.back(), 7.3);
  EXPECT_EQ(grid.v_bounds_m.back(), 4.1);
  for (std::uint32_t i = 0; i < grid.columns; ++i) {
    EXPECT_NEAR(grid.u_bounds_m[i + 1] - grid.u_bounds_m[i], 7.3 / 3.0, 1e-12);
  }
}

TEST(RowsOverlapping, OpenIntervalsAgainstBands) {
  const PatchGrid grid = make_patch_grid({1.0, 10.0}, 2.0);  // rows of 2 m
  auto range = grid.rows_overlapping(2.0, 4.0);
  EXPECT_EQ(range.first, 1u);
  EXPECT_EQ(range.last, 1u);
  range = grid.rows_overlapping(1.0, 4.5);
  EXPECT_EQ(range.first, 0u);
  EXPECT_EQ(range.last, 2u);
  range = grid.rows_overlapping(-3.0, 30.0);  // clamped to the grid
  EXPECT_EQ(range.first, 0u);
  EXPECT_EQ(range.last, 4u);
  range = grid.rows_overlapping(10.0, 12.0);  // beyond the grid
  EXPECT_GT(range.first, range.last);
}

}  // namespace
}  // namespace urbanray::mesh
