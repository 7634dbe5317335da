// Mean radiant temperature by the six-directional method: in an isothermal black enclosure it
// is the enclosure's temperature for every posture (its definition), and a hand-worked
// sunlit case matches Thorsson et al. (2007) eq. 1-2 with their weights and absorptivities.
#include "radiation/mean_radiant_temperature.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/physical_constants.h"

namespace urbanray::radiation {
namespace {

TEST(MeanRadiantTemperature, InAnIsothermalEnclosureItIsTheEnclosuresTemperature) {
  for (const double t_C : {-20.0, 0.0, 25.0, 60.0}) {
    const double exitance = black_body_exitance_W_m2(t_C + kZeroCelsius_K);
    const std::array<double, 6> longwave{exitance, exitance, exitance,
                                         exitance, exitance, exitance};
    for (const Posture posture : {Posture::standing, Posture::sphere}) {
      EXPECT_NEAR(mean_radiant_temperature_C({}, longwave, posture), t_C, 1e-9)
          << to_string(posture);
    }
  }
}

TEST(MeanRadiantTemperature, TheWeightsOfEachPostureSumToOne) {
  for (const Posture posture : {Posture::standing, Posture::sphere}) {
    double sum = 0.0;
    for (const double w : posture_weights(posture)) sum += w;
    EXPECT_NEAR(sum, 1.0, 1e-15);
  }
}

TEST(MeanRadiantTemperature, ASunlitSquareByHand) {
  // K from above 600, below 60, each side 200; L from above 350, below 450, each side 400 W/m2.
  // Standing: S_str = 0.70 (0.06 x 660 + 0.22 x 800) + 0.97 (0.06 x 800 + 0.22 x 1600)
  //                 = 150.92 + 388.00 = 538.92 W/m2, Tmrt = (538.92 / (0.97 sigma))^(1/4) - 273.15.
  const std::array<double, 6> shortwave{600, 60, 200, 200, 200, 200};
  const std::array<double, 6> longwave{350, 450, 400, 400, 400, 400};
  EXPECT_NEAR(mean_radiant_temperature_C(shortwave, longwave, Posture::standing), 41.4692, 1e-4);
  // A sphere weighs above and below as much as each side: S_str = 558.33 W/m2.
  EXPECT_NEAR(mean_radiant_temperature_C(shortwave, longwave, Posture::sphere), 44.2651, 1e-4);
}

TEST(MeanRadiantTemperature, PosturesAreNamed) {
  EXPECT_EQ(posture_from_string("standing"), Posture::standing);
  EXPECT_EQ(posture_from_string("sphere"), Posture::sphere);
  EXPECT_FALSE(posture_from_string("lying").has_value());
}

}  // namespace
}  // namespace urbanray::radiation
