// Sunlit fractions with analytic answers: a plate in the open, a plate half shaded by a plate
// above it, and surfaces facing away from the sun.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "view_factor_scenes.h"
#include "viewfactor/sample_points.h"
#include "viewfactor/sunlit_fraction.h"

namespace urbanray::viewfactor {
namespace {

using testing::surface;

TEST(SunlitFraction, PlateInTheOpenIsFullyLitAndUnlitFromBelow) {
  const auto p = testing::prepare(
      testing::scene_of({surface("plate", {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}})}));
  const SamplePoints samples = make_sample_points(*p.mesh, p.elements, 4, 5);
  const std::vector<Vec3> suns{normalize(Vec3{0.3, 0.2, 0.9}), Vec3{0, 0, -1},
                               normalize(Vec3{1, 0, -0.01})};
  const SunlitFractions lit = sunlit_fractions(samples, p.elements, *p.tracer, suns);
  EXPECT_EQ(lit.at(0, 0), 1.0);
  EXPECT_EQ(lit.at(1, 0), 0.0);  // sun below the plate's horizon
  EXPECT_EQ(lit.at(2, 0), 0.0);
}

TEST(SunlitFraction, PlateUnderAShiftedPlateIsHalfShaded) {
  // Sun 45 degrees up in the east: a point (x, y, 0) sees the sun through (x + 1, y, 1), which
  // the upper plate x in [1.5, 2.5] blocks exactly for x in [0.5, 1]: the east half. The 4 x 4
  // strata split at x = 0.5, so exactly 8 of the 16 points are shaded.
  const auto p = testing::prepare(testing::scene_of(
      {surface("plate", {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}),
       surface("shade", {{1.5, -0.5, 1}, {1.5, 1.5, 1}, {2.5, 1.5, 1}, {2.5, -0.5, 1}})},
      4.0));
  ASSERT_EQ(p.mesh->patches.size(), 2u);
  const SamplePoints samples = make_sample_points(*p.mesh, p.elements, 4, 5);
  const std::vector<Vec3> suns{normalize(Vec3{1, 0, 1}), normalize(Vec3{-1, 0, 1})};
  const SunlitFractions lit = sunlit_fractions(samples, p.elements, *p.tracer, suns);
  EXPECT_EQ(lit.at(0, 0), 0.5);
  EXPECT_EQ(lit.at(1, 0), 1.0);  // from the west the shade is nowhere near
  EXPECT_EQ(lit.at(0, 1), 0.0);  // the shade faces down, away from the sun
}

TEST(SunlitFraction, WallIsUnlitWhenTheSunIsBehindIt) {
  // A wall facing +y (north): lit by a northern sun, unlit by a southern one.
  const auto p = testing::prepare(
      testing::scene_of({surface("wall", {{0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0}})}));
  const SamplePoints samples = make_sample_points(*p.mesh, p.elements, 4, 5);
  const std::vector<Vec3> suns{normalize(Vec3{0, 1, 0.5}), normalize(Vec3{0, -1, 0.5})};
  const SunlitFractions lit = sunlit_fractions(samples, p.elements, *p.tracer, suns);
  EXPECT_EQ(lit.at(0, 0), 1.0);
  EXPECT_EQ(lit.at(1, 0), 0.0);
}

}  // namespace
}  // namespace urbanray::viewfactor
