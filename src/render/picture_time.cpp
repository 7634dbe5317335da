#include "render/picture_time.h"

#include <cmath>
#include <string>

#include "core/check.h"
#include "core/input_error.h"
#include "sky/perez_sky.h"
#include "sky/solar_position.h"

namespace urbanray::render {

sky::LocalDateTime parse_time_option(std::string_view text, const scene::Location& location) {
  try {
    return sky::parse_local_date_time(text, location.utc_offset_h);
  } catch (const InputError& error) {
    // The message already says what was expected; without an offset the scene's applies.
    throw InputError("--time: " + error.message() +
                     " (the offset may be left out: the "
                     "scene's utc_offset_h then applies)");
  }
}

std::vector<sky::LocalDateTime> period_step_times(const sky::SimulationPeriod& period) {
  std::vector<sky::LocalDateTime> times;
  const std::size_t count = period.step_count();
  times.reserve(count);
  for (std::size_t i = 0; i < count; ++i) times.push_back(period.step_time(i));
  return times;
}

std::size_t step_at_time(std::span<const sky::LocalDateTime> steps, const sky::LocalDateTime& time,
                         std::string_view steps_name) {
  UR_CHECK(!steps.empty(), "steps to choose from");
  const double before_first_s = sky::seconds_between(time, steps.front());
  const double after_last_s = sky::seconds_between(steps.back(), time);
  if (before_first_s > 0.0 || after_last_s > 0.0) {
    throw InputError("--time " + sky::format_iso(time) + ": outside " + std::string(steps_name) +
                     "; expected a time from " + sky::format_iso(steps.front()) + " (first) to " +
                     sky::format_iso(steps.back()) + " (last)");
  }
  std::size_t best = 0;
  double best_distance_s = INFINITY;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const double distance_s = std::abs(sky::seconds_between(steps[i], time));
    if (distance_s < best_distance_s) {  // strict: the earlier of two equally near
      best = i;
      best_distance_s = distance_s;
    }
  }
  return best;
}

std::size_t default_step(std::span<const sky::LocalDateTime> steps,
                         const scene::Location& location) {
  UR_CHECK(!steps.empty(), "steps to choose from");
  sky::SolarInput input;
  input.time = steps.front();
  input.latitude_deg = location.latitude_deg;
  input.longitude_deg = location.longitude_deg;
  input.elevation_m = location.elevation_m;
  const double transit_h = sky::sun_times(input).transit_h;
  const sky::LocalDateTime solar_noon = sky::local_midnight_plus(steps.front(), transit_h * 3600.0);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (sky::seconds_between(solar_noon, steps[i]) >= 0.0) return i;
  }
  return steps.size() - 1;
}

Vec3 sun_direction_at(const scene::Location& location, const sky::LocalDateTime& time) {
  sky::SolarInput input;
  input.time = time;
  input.latitude_deg = location.latitude_deg;
  input.longitude_deg = location.longitude_deg;
  input.elevation_m = location.elevation_m;
  const sky::SolarPosition sun = sky::solar_position(input);
  return sky::direction_from_angles(sun.apparent_zenith_deg, sun.azimuth_deg);
}

}  // namespace urbanray::render
