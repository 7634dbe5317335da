// Howell's catalogue (C-11, C-14): view factors between unit squares, closure and reciprocity.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "view_factor_scenes.h"
#include "viewfactor/view_factors.h"

namespace urbanray::viewfactor {
namespace {

using testing::prepare;

constexpr std::uint64_t kSeed = 20240601;

// |estimate - truth| within 3 standard errors and within 1 % of the truth.
void expect_analytic(double estimate, double stderr_, double truth, const char* what) {
  EXPECT_LE(std::abs(estimate - truth), 3.0 * stderr_) << what << " estimate " << estimate;
  EXPECT_LE(std::abs(estimate - truth), 0.01 * truth) << what << " estimate " << estimate;
}

void expect_closure(const ViewFactors& vf) {
  for (std::uint32_t e = 0; e < vf.factors.element_count(); ++e) {
    const double total =
        vf.sky.sky_view_factor[e] + vf.factors.row_sum(e) + vf.sky.beyond_domain_fraction[e];
    EXPECT_NEAR(total, 1.0, 1e-12) << "element " << e;
  }
}

// The default sample count is per patch (4 x 4 points x 64 rays). A whole 1 m square as one
// patch has only 1024 rays, whose standard error (several % of F = 0.2) cannot promise 1 %;
// so the squares are cut into 1/32 m patches (1024 patches, ~1M rays a square), as a scene
// with a finer patch size would be, and the square-to-square factor is their area-weighted
// sum (group_factor). Its standard error is then ~0.2 % of F: the 1 % bound holds at ~5
// standard errors, for any seed rather than by the luck of one.
constexpr double kFinePatchM = 1.0 / 32.0;

TEST(AnalyticViewFactor, OpposedUnitSquaresMatchHowellC11) {
  const auto p = prepare(testing::opposed_unit_squares(kFinePatchM));
  ASSERT_EQ(p.mesh->patches.size(), 2048u);
  const ViewFactors vf = compute_view_factors(*p.mesh, p.elements, *p.tracer, {}, kSeed);
  const auto bottom = testing::elements_of_surface(*p.mesh, p.elements, 0);
  const auto top = testing::elements_of_surface(*p.mesh, p.elements, 1);
  constexpr double kHowellC11 = 0.199825;
  const auto up = testing::group_factor(vf, p.elements, bottom, top);
  const auto down = testing::group_factor(vf, p.elements, top, bottom);
  expect_analytic(up.mean, up.stderr_, kHowellC11, "F bottom->top");
  expect_analytic(down.mean, down.stderr_, kHowellC11, "F top->bottom");
  // Nothing else in the scene: the other rays escape, above the horizon for the bottom
  // square, below it (beyond the domain) for the top one, which has no sky.
  const auto sky = testing::group_sky_view(vf, p.elements, bottom);
  expect_analytic(sky.mean, sky.stderr_, 1.0 - kHowellC11, "sky bottom");
  for (const std::uint32_t e : top) EXPECT_EQ(vf.sky.sky_view_factor[e], 0.0);
  for (const std::uint32_t e : bottom) EXPECT_EQ(vf.sky.beyond_domain_fraction[e], 0.0);
  expect_closure(vf);
}

TEST(AnalyticViewFactor, PerpendicularUnitSquaresMatchHowellC14) {
  const auto p = prepare(testing::perpendicular_unit_squares(kFinePatchM));
  ASSERT_EQ(p.mesh->patches.size(), 2048u);
  const ViewFactors vf = compute_view_factors(*p.mesh, p.elements, *p.tracer, {}, kSeed);
  const auto floor = testing::elements_of_surface(*p.mesh, p.elements, 0);
  const auto wall = testing::elements_of_surface(*p.mesh, p.elements, 1);
  constexpr double kHowellC14 = 0.200044;
  const auto fw = testing::group_factor(vf, p.elements, floor, wall);
  const auto wf = testing::group_factor(vf, p.elements, wall, floor);
  expect_analytic(fw.mean, fw.stderr_, kHowellC14, "F floor->wall");
  expect_analytic(wf.mean, wf.stderr_, kHowellC14, "F wall->floor");
  expect_closure(vf);
}

TEST(AnalyticViewFactor, OneUnitSquarePatchIsWithinThreeStandardErrors) {
  // At 1 m patches each square is a single element: the estimate must still sit within 3 of
  // its (conservative) standard errors.
  const auto p = prepare(testing::perpendicular_unit_squares());
  ASSERT_EQ(p.mesh->patches.size(), 2u);
  const ViewFactors vf = compute_view_factors(*p.mesh, p.elements, *p.tracer, {}, kSeed);
  for (const auto& [i, j] : {std::pair<std::uint32_t, std::uint32_t>{0, 1}, {1, 0}}) {
    EXPECT_LE(std::abs(vf.factors.factor_between(i, j) - 0.200044),
              3.0 * vf.factors.stderr_between(i, j));
  }
  expect_closure(vf);
}

TEST(AnalyticViewFactor, ReciprocityHoldsWithinTheCombinedStandardError) {
  for (const auto& scene :
       {testing::opposed_unit_squares(), testing::perpendicular_unit_squares()}) {
    const auto p = prepare(scene);
    const ViewFactors vf = compute_view_factors(*p.mesh, p.elements, *p.tracer, {}, kSeed);
    const double a0 = p.elements.elements[0].area_m2;
    const double a1 = p.elements.elements[1].area_m2;
    const double lhs = a0 * vf.factors.factor_between(0, 1);
    const double rhs = a1 * vf.factors.factor_between(1, 0);
    const double combined =
        std::hypot(a0 * vf.factors.stderr_between(0, 1), a1 * vf.factors.stderr_between(1, 0));
    EXPECT_GT(combined, 0.0);
    EXPECT_LE(std::abs(lhs - rhs), 3.0 * combined);
  }
}

TEST(AnalyticViewFactor, SkyBinsSumToTheSkyViewFactorAndStaySparse) {
  const auto p = prepare(testing::opposed_unit_squares());
  const ViewFactors vf = compute_view_factors(*p.mesh, p.elements, *p.tracer, {}, kSeed);
  double bins = 0.0;
  const SkyPatchWeights weights = vf.sky.patch_weights(0);
  const std::vector<float> dense = vf.sky.dense_patch_weights(0);
  ASSERT_FALSE(weights.patch.empty());
  for (std::size_t k = 0; k < weights.patch.size(); ++k) {
    bins += weights.weight[k];
    EXPECT_GT(weights.weight[k], 0.0f);  // only the patches the rays escaped through
    if (k > 0) {
      EXPECT_LT(weights.patch[k - 1], weights.patch[k]);
    }
    // The dense row holds the same weights.
    EXPECT_EQ(dense[weights.patch[k]], weights.weight[k]);
  }
  EXPECT_NEAR(bins, vf.sky.sky_view_factor[0], 1e-6);
  EXPECT_EQ(vf.sky.patch_start.size(), p.elements.elements.size() + 1);
  // Two elements that only see each other: one entry per row.
  EXPECT_EQ(vf.factors.entry_count(), 2u);
  EXPECT_EQ(vf.rays_traced, static_cast<std::uint64_t>(vf.samples.points.size()) * 64u);
}

}  // namespace
}  // namespace urbanray::viewfactor
