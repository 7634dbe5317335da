#include "sky/diffuse_split.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/angles.h"
#include "core/check.h"
#include "sky/clear_sky.h"

namespace urbanray::sky {

double erbs_diffuse_fraction(double clearness_index) {
  UR_CHECK(std::isfinite(clearness_index), "clearness index is finite");
  const double kt = std::max(clearness_index, 0.0);
  // Erbs, Klein & Duffie (1982): the three branches.
  if (kt <= 0.22) return 1.0 - 0.09 * kt;
  if (kt <= 0.80) {
    return 0.9511 + kt * (-0.1604 + kt * (4.388 + kt * (-16.638 + kt * 12.336)));
  }
  return 0.165;
}

IrradianceSplit split_global_erbs(double ghi_W_m2, double zenith_deg, int day_of_year) {
  UR_CHECK(std::isfinite(ghi_W_m2) && std::isfinite(zenith_deg), "finite GHI and zenith");
  IrradianceSplit split;
  if (ghi_W_m2 <= 0.0 || zenith_deg > kErbsMaxZenith_deg) {
    split.dhi_W_m2 = std::max(ghi_W_m2, 0.0);
    return split;
  }
  const double cos_z = std::cos(radians(zenith_deg));
  const double e0_horizontal = extraterrestrial_normal_irradiance_W_m2(day_of_year) * cos_z;
  split.clearness_index = std::clamp(ghi_W_m2 / e0_horizontal, 0.0, 1.0);
  // Beam from the (clamped) clearness, diffuse as the remainder: the two agree with
  // DHI = kd GHI whenever kt <= 1, and above it the excess (cloud enhancement, which is
  // scattered light) goes to the diffuse part instead of a beam stronger than E0.
  const double kd = erbs_diffuse_fraction(split.clearness_index);
  split.dni_W_m2 = (1.0 - kd) * std::min(ghi_W_m2, e0_horizontal) / cos_z;
  split.dhi_W_m2 = std::max(ghi_W_m2 - split.dni_W_m2 * cos_z, 0.0);
  return split;
}

}  // namespace urbanray::sky
