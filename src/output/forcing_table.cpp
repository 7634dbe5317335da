#include "output/forcing_table.h"

#include <cmath>

#include "core/number_format.h"

namespace urbanray::output {
namespace {

// Six decimals are far below any instrument's resolution and keep the table readable.
std::string rounded(double value) { return format_number(std::round(value * 1e6) / 1e6); }

}  // namespace

std::string forcing_table_csv(const std::vector<sky::ForcingStep>& steps) {
  std::string csv =
      "time,sun_zenith_deg,sun_azimuth_deg,dni_W_m2,dhi_W_m2,ghi_W_m2,air_temperature_C,"
      "relative_humidity_percent,wind_speed_m_s,sky_longwave_W_m2\n";
  for (const sky::ForcingStep& step : steps) {
    csv += sky::format_iso(step.time);
    for (const double value :
         {step.sun_zenith_deg, step.sun_azimuth_deg, step.dni_W_m2, step.dhi_W_m2, step.ghi_W_m2,
          step.air_temperature_C, step.relative_humidity_percent, step.wind_speed_m_s,
          step.sky_longwave_W_m2}) {
      csv += ',';
      csv += rounded(value);
    }
    csv += '\n';
  }
  return csv;
}

}  // namespace urbanray::output
