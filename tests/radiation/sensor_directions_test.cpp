// A six-directional sensor whose arms are turned (a station not aligned with north): the
// lateral facings turn counter-clockwise seen from above, up and down stay.
#include <gtest/gtest.h>

#include "radiation/sensor_model.h"

namespace urbanray::radiation {
namespace {

TEST(SensorDirections, TurningByAQuarterMovesNorthToWest) {
  const std::array<Vec3, 6> turned = six_directions(90.0);
  EXPECT_EQ(turned[0], kSixDirections[0]);
  EXPECT_EQ(turned[1], kSixDirections[1]);
  // North (0, 1) -> west (-1, 0), east -> north, south -> east, west -> south.
  for (std::size_t d = 2; d < 6; ++d) {
    const Vec3 expected = kSixDirections[d == 2 ? 5 : d - 1];
    EXPECT_NEAR(turned[d].x, expected.x, 1e-15) << d;
    EXPECT_NEAR(turned[d].y, expected.y, 1e-15) << d;
  }
  EXPECT_EQ(six_directions(0.0), kSixDirections);
}

TEST(SensorDirections, TheArmsStayUnitAndOpposite) {
  const std::array<Vec3, 6> turned = six_directions(18.0);
  for (const Vec3& v : turned) EXPECT_NEAR(length(v), 1.0, 1e-15);
  EXPECT_NEAR(turned[2].x + turned[4].x, 0.0, 1e-15);
  EXPECT_NEAR(turned[3].y + turned[5].y, 0.0, 1e-15);
  // 18 degrees counter-clockwise: the north arm points a little west of north.
  EXPECT_LT(turned[2].x, 0.0);
}

}  // namespace
}  // namespace urbanray::radiation
