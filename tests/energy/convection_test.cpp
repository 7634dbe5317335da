#include "energy/convection.h"

#include <gtest/gtest.h>

namespace urbanray::energy {
namespace {

TEST(Convection, PublishedLinearFits) {
  // Watmuff et al. (1977): 2.8 + 3.0 v; McAdams (1954): 5.7 + 3.8 v.
  EXPECT_DOUBLE_EQ(watmuff_convection_W_m2K(0.0), 2.8);
  EXPECT_DOUBLE_EQ(watmuff_convection_W_m2K(4.0), 14.8);
  EXPECT_DOUBLE_EQ(mcadams_combined_W_m2K(0.0), 5.7);
  EXPECT_DOUBLE_EQ(mcadams_combined_W_m2K(4.0), 20.9);
  // The default is the convection-only fit (longwave is modelled separately).
  EXPECT_DOUBLE_EQ(exterior_convection_W_m2K(2.5), watmuff_convection_W_m2K(2.5));
  // The combined fit exceeds convection alone by roughly a linearised radiative
  // coefficient (4 eps sigma T^3 ~ 5 W/m2K near 290 K) at low wind.
  EXPECT_NEAR(mcadams_combined_W_m2K(0.0) - watmuff_convection_W_m2K(0.0), 2.9, 1e-12);
}

}  // namespace
}  // namespace urbanray::energy
