#include "sky/simulation_period.h"

#include <cmath>

#include "core/check.h"

namespace urbanray::sky {

double seconds_between(const LocalDateTime& a, const LocalDateTime& b) {
  // Julian days in UT differ by whole days exactly; the day fraction carries the time.
  constexpr double kSecondsPerDay = 86400.0;
  return (julian_day_ut(b) - julian_day_ut(a)) * kSecondsPerDay;
}

std::size_t SimulationPeriod::step_count() const {
  UR_CHECK_GT(step_min, 0.0, "a positive step");
  const double span_s = seconds_between(start, end);
  UR_CHECK_GE(span_s, 0.0, "the period ends at or after its start");
  // Julian days hold times to ~10 microseconds: round to the millisecond before flooring.
  const double steps = std::round(span_s * 1000.0) / 1000.0 / (step_min * 60.0);
  return static_cast<std::size_t>(std::floor(steps + 1e-9)) + 1;
}

LocalDateTime SimulationPeriod::step_time(std::size_t step) const {
  const double from_midnight_s = start.hour * 3600.0 + start.minute * 60.0 + start.second +
                                 static_cast<double>(step) * step_min * 60.0;
  return local_midnight_plus(start, from_midnight_s);
}

}  // namespace urbanray::sky
