// The infinite street canyon, H/W = 1 (Harman, Best & Belcher 2004): a 40 m long canyon whose
// middle 10 m (ends 15 m away, so the open ends subtend almost nothing) stands for the
// infinite one. The per-patch values of an infinite canyon equal the per-surface ones by
// translational symmetry, so the middle section's area-weighted means are compared.
#include <gtest/gtest.h>

#include <cmath>

#include "view_factor_scenes.h"
#include "viewfactor/view_factors.h"

namespace urbanray::viewfactor {
namespace {

constexpr double kWidthM = 1.0;
constexpr double kHeightM = 1.0;
constexpr double kLengthM = 40.0;
// Patches of 1/8 m at the default per-patch counts (16 points x 64 rays): the middle section's
// 640 patches per surface put the standard error near 0.2% of each factor, so the 1% bound
// holds at about 5 standard errors, not by the luck of one seed.
constexpr double kPatchSizeM = 0.125;
// H/W = 1: floor->sky = sqrt(1 + (H/W)^2) - H/W, wall->wall = sqrt(1 + (W/H)^2) - W/H,
// wall->sky = (1 - wall->wall) / 2.
const double kFloorSky = std::sqrt(2.0) - 1.0;
const double kWallWall = std::sqrt(2.0) - 1.0;
const double kWallSky = (1.0 - kWallWall) / 2.0;

class StreetCanyon : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    prepared_ = new testing::Prepared(
        testing::prepare(testing::street_canyon(kWidthM, kHeightM, kLengthM, kPatchSizeM)));
    vf_ = new ViewFactors(
        compute_view_factors(*prepared_->mesh, prepared_->elements, *prepared_->tracer, {}, 7));
  }
  static void TearDownTestSuite() {
    delete vf_;
    delete prepared_;
  }
  static std::vector<std::uint32_t> middle(std::uint32_t surface) {
    return testing::elements_of_surface(*prepared_->mesh, prepared_->elements, surface,
                                        0.5 * kLengthM - 5.0, 0.5 * kLengthM + 5.0);
  }
  static std::vector<std::uint32_t> all(std::uint32_t surface) {
    return testing::elements_of_surface(*prepared_->mesh, prepared_->elements, surface);
  }
  static void expect_analytic(const testing::GroupEstimate& g, double truth, const char* what) {
    EXPECT_LE(std::abs(g.mean - truth), 3.0 * g.stderr_) << what << " " << g.mean;
    EXPECT_LE(std::abs(g.mean - truth), 0.01 * truth) << what << " " << g.mean;
  }

  static testing::Prepared* prepared_;
  static ViewFactors* vf_;
};
testing::Prepared* StreetCanyon::prepared_ = nullptr;
ViewFactors* StreetCanyon::vf_ = nullptr;

TEST_F(StreetCanyon, FloorSkyViewMatchesTheInfiniteCanyon) {
  expect_analytic(testing::group_sky_view(*vf_, prepared_->elements, middle(0)), kFloorSky,
                  "floor->sky");
}

TEST_F(StreetCanyon, WallSeesTheOppositeWallAndTheSkyAsTheInfiniteCanyon) {
  expect_analytic(testing::group_factor(*vf_, prepared_->elements, middle(1), all(2)), kWallWall,
                  "south->north wall");
  expect_analytic(testing::group_factor(*vf_, prepared_->elements, middle(2), all(1)), kWallWall,
                  "north->south wall");
  expect_analytic(testing::group_sky_view(*vf_, prepared_->elements, middle(1)), kWallSky,
                  "south wall->sky");
  expect_analytic(testing::group_factor(*vf_, prepared_->elements, middle(1), all(0)), kWallSky,
                  "south wall->floor");
}

TEST_F(StreetCanyon, ClosureHoldsExactlyAndEndLossesAreSmallInTheMiddle) {
  for (std::uint32_t e = 0; e < vf_->factors.element_count(); ++e) {
    EXPECT_NEAR(
        vf_->sky.sky_view_factor[e] + vf_->factors.row_sum(e) + vf_->sky.beyond_domain_fraction[e],
        1.0, 1e-12);
  }
  for (const std::uint32_t e : middle(1)) EXPECT_LT(vf_->sky.beyond_domain_fraction[e], 0.01);
}

TEST_F(StreetCanyon, ReciprocityHoldsForEveryStronglyCoupledPair) {
  const auto& f = vf_->factors;
  const auto& elements = prepared_->elements.elements;
  int checked = 0;
  for (std::uint32_t i = 0; i < f.element_count(); ++i) {
    for (std::uint32_t k = f.row_start[i]; k < f.row_start[i + 1]; ++k) {
      const std::uint32_t j = f.to_element[k];
      if (j <= i || f.factor[k] < 0.05) continue;
      const double lhs = elements[i].area_m2 * f.factor[k];
      const double rhs = elements[j].area_m2 * f.factor_between(j, i);
      const double combined = std::hypot(elements[i].area_m2 * f.factor_stderr[k],
                                         elements[j].area_m2 * f.stderr_between(j, i));
      // 4 sigma: this checks hundreds of pairs at once.
      EXPECT_LE(std::abs(lhs - rhs), 4.0 * combined) << i << " -> " << j;
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

}  // namespace
}  // namespace urbanray::viewfactor
