#include "energy/convection.h"

#include <cmath>

#include "core/check.h"

namespace urbanray::energy {

double watmuff_convection_W_m2K(double wind_speed_m_s) {
  UR_CHECK(wind_speed_m_s >= 0.0 && std::isfinite(wind_speed_m_s), "a wind speed >= 0");
  return 2.8 + 3.0 * wind_speed_m_s;
}

double mcadams_combined_W_m2K(double wind_speed_m_s) {
  UR_CHECK(wind_speed_m_s >= 0.0 && std::isfinite(wind_speed_m_s), "a wind speed >= 0");
  return 5.7 + 3.8 * wind_speed_m_s;
}

}  // namespace urbanray::energy
