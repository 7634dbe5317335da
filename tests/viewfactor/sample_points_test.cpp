// Sample points: N x N per full patch, all inside the clipped patch, the right element, and
// deterministic.
#include <gtest/gtest.h>

#include <cmath>

#include "view_factor_scenes.h"
#include "viewfactor/sample_points.h"

namespace urbanray::viewfactor {
namespace {

TEST(SamplePoints, FullPatchesGetAStratifiedGridOfPoints) {
  const auto p = testing::prepare(testing::opposed_unit_squares(0.5));
  const SamplePoints s = make_sample_points(*p.mesh, p.elements, 4, 9);
  ASSERT_EQ(s.first_point_of_patch.size(), p.mesh->patches.size() + 1);
  for (std::uint32_t patch = 0; patch < p.mesh->patches.size(); ++patch) {
    ASSERT_EQ(s.first_point_of_patch[patch + 1] - s.first_point_of_patch[patch], 16u);
    const auto& cell = p.mesh->patches[patch].cell;
    for (std::uint32_t k = s.first_point_of_patch[patch]; k < s.first_point_of_patch[patch + 1];
         ++k) {
      const SamplePoint& point = s.points[k];
      EXPECT_EQ(point.patch_id, patch);
      EXPECT_EQ(point.element_id, p.elements.element_at(patch, point.face_uv_m));
      // One point per stratum: stratum (k % 4, k / 4) of the cell.
      const std::uint32_t index = k - s.first_point_of_patch[patch];
      const double su = (point.face_uv_m.x - cell.min_m.x) / (cell.max_m.x - cell.min_m.x);
      const double sv = (point.face_uv_m.y - cell.min_m.y) / (cell.max_m.y - cell.min_m.y);
      EXPECT_EQ(static_cast<std::uint32_t>(su * 4.0), index % 4);
      EXPECT_EQ(static_cast<std::uint32_t>(sv * 4.0), index / 4);
    }
  }
}

TEST(SamplePoints, PointsOfAClippedPatchStayInsideTheOutline) {
  // A right triangle x + y <= 1 on z = 0 as one patch: every point satisfies it, and strata on
  // the far side of the hypotenuse are dropped.
  const auto p = testing::prepare(
      testing::scene_of({testing::surface("triangle", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}})}));
  ASSERT_EQ(p.mesh->patches.size(), 1u);
  const SamplePoints s = make_sample_points(*p.mesh, p.elements, 4, 9);
  EXPECT_GE(s.points.size(), 10u);  // the 10 strata the triangle wholly or partly covers...
  EXPECT_LT(s.points.size(), 16u);  // ...not the 6 beyond it
  for (const SamplePoint& point : s.points) {
    EXPECT_LE(point.position_m.x + point.position_m.y, 1.0 + 1e-9);
    EXPECT_NEAR(point.position_m.z, 0.0, 1e-12);
  }
  EXPECT_EQ(s.points_per_element[0], s.points.size());
}

TEST(SamplePoints, SameSeedSamePoints) {
  const auto p = testing::prepare(testing::opposed_unit_squares(0.5));
  const SamplePoints a = make_sample_points(*p.mesh, p.elements, 3, 9);
  const SamplePoints b = make_sample_points(*p.mesh, p.elements, 3, 9);
  const SamplePoints c = make_sample_points(*p.mesh, p.elements, 3, 10);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t k = 0; k < a.points.size(); ++k) {
    EXPECT_EQ(a.points[k].position_m, b.points[k].position_m);
  }
  EXPECT_NE(a.points[0].position_m, c.points[0].position_m);
}

}  // namespace
}  // namespace urbanray::viewfactor
