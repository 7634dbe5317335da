#include "sky/air_temperature_cycle.h"

#include <cmath>
#include <numbers>

#include "core/check.h"
#include "core/input_error.h"
#include "core/number_format.h"

namespace urbanray::sky {

void validate(const DailyTemperatureCycle& cycle) {
  if (!(std::isfinite(cycle.min_C) && std::isfinite(cycle.max_C) && cycle.min_C <= cycle.max_C)) {
    throw InputError("clear sky air temperature min_C=\"" + format_number(cycle.min_C) +
                     "\" max_C=\"" + format_number(cycle.max_C) +
                     "\": expected finite values with min_C <= max_C");
  }
  const auto is_hour = [](double h) { return std::isfinite(h) && h >= 0.0 && h < 24.0; };
  if (!is_hour(cycle.hour_of_min) || !is_hour(cycle.hour_of_max) ||
      !(cycle.hour_of_min < cycle.hour_of_max)) {
    throw InputError("clear sky air temperature hour_of_min=\"" + format_number(cycle.hour_of_min) +
                     "\" hour_of_max=\"" + format_number(cycle.hour_of_max) +
                     "\": expected hours in [0, 24) with the minimum before the maximum "
                     "(defaults 5 and 15)");
  }
}

double air_temperature_C(const DailyTemperatureCycle& cycle, double hour_of_day) {
  UR_CHECK(std::isfinite(hour_of_day), "finite hour");
  UR_CHECK_LT(cycle.hour_of_min, cycle.hour_of_max, "validated cycle");
  const double range = cycle.max_C - cycle.min_C;
  double t = std::fmod(hour_of_day, 24.0);
  if (t < 0.0) t += 24.0;
  // Hours after the minimum, in [0, 24): the rising half comes first, then the falling one.
  double since_min = t - cycle.hour_of_min;
  if (since_min < 0.0) since_min += 24.0;
  const double rise_h = cycle.hour_of_max - cycle.hour_of_min;
  const double fall_h = 24.0 - rise_h;
  constexpr double kPi = std::numbers::pi;
  if (since_min <= rise_h) {
    return cycle.min_C + range * 0.5 * (1.0 - std::cos(kPi * since_min / rise_h));
  }
  const double since_max = since_min - rise_h;
  return cycle.max_C - range * 0.5 * (1.0 - std::cos(kPi * since_max / fall_h));
}

}  // namespace urbanray::sky
