// The forcing table (`urbanray weather --csv`): one row per simulation step with the header
//   time,sun_zenith_deg,sun_azimuth_deg,dni_W_m2,dhi_W_m2,ghi_W_m2,air_temperature_C,
//   relative_humidity_percent,wind_speed_m_s,sky_longwave_W_m2
// time is the step's local standard time in ISO 8601 with its UTC offset.
#pragma once

#include <string>
#include <vector>

#include "sky/forcing.h"

namespace urbanray::output {

std::string forcing_table_csv(const std::vector<sky::ForcingStep>& steps);

}  // namespace urbanray::output
