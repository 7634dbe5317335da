// What `urbanray sun` prints: where the sun is, seen from a site at a local time (NREL SPA,
// sky/solar_position.h), and that day's sunrise, transit and sunset, as aligned text or as
// JSON (keys zenith_deg, apparent_zenith_deg, azimuth_deg, elevation_deg, incidence_deg,
// equation_of_time_min, sunrise, transit, sunset, sun_direction).
#pragma once

#include <string>

#include "sky/solar_position.h"

namespace urbanray::output {

std::string sun_report_text(const sky::SolarInput& input);
std::string sun_report_json(const sky::SolarInput& input);

}  // namespace urbanray::output
