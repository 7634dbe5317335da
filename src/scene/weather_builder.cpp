#include "scene/weather_builder.h"

#include <cmath>
#include <filesystem>

#include "core/input_error.h"
#include "core/joined.h"
#include "scene/number_parsing.h"
#include "scene/referenced_file.h"

namespace urbanray::scene {
namespace {

sky::LocalDateTime scene_time(const Located<std::string>& text, const Location& location) {
  sky::LocalDateTime time;
  try {
    time = sky::parse_local_date_time(text.value, location.utc_offset_h);
  } catch (const InputError& error) {
    throw InputError(text.where, text.label + ": " + error.message());
  }
  if (time.utc_offset_h != location.utc_offset_h) {
    throw InputError(text.where,
                     text.label + ": times are in the scene's local standard time (UTC" +
                         (location.utc_offset_h < 0 ? "" : "+") +
                         format_number(location.utc_offset_h) +
                         " h, from <location utc_offset_h>); expected no offset or that one");
  }
  return time;
}

double checked(const std::optional<Located<double>>& value, double fallback, double low,
               double high, const char* what) {
  if (!value) return fallback;
  if (value->value < low || value->value > high) {
    throw InputError(value->where, value->label + ": " + what + " must be within [" +
                                       format_number(low) + ", " + format_number(high) + "]");
  }
  return value->value;
}

}  // namespace

sky::SimulationPeriod build_period(const TimeDescription& description, const Location& location) {
  sky::SimulationPeriod period;
  period.where = description.where;
  period.start = scene_time(description.start, location);
  period.end = scene_time(description.end, location);
  if (description.step_min) {
    if (!(description.step_min->value > 0.0)) {
      throw InputError(
          description.step_min->where,
          description.step_min->label + ": step_min must be a positive number of minutes");
    }
    period.step_min = description.step_min->value;
  }
  if (sky::seconds_between(period.start, period.end) < 0.0) {
    throw InputError(description.end.where,
                     description.end.label + ": the end comes before the start (" +
                         description.start.value + "); expected end >= start");
  }
  return period;
}

sky::WeatherSource build_weather(const WeatherDescription& description,
                                 const std::string& scene_path) {
  sky::WeatherSource source;
  source.where = description.where;
  const int given =
      (description.epw ? 1 : 0) + (description.umep ? 1 : 0) + (description.clear_sky ? 1 : 0);
  if (given != 1) {
    throw InputError(description.where,
                     "<weather>: expected exactly one of epw=\"file.epw\", umep=\"MetFile.txt\" "
                     "or clear_sky=\"true\"");
  }
  const bool synthetic_parameters =
      description.linke_turbidity || description.air_temperature_min_C ||
      description.air_temperature_max_C || description.hour_of_min || description.hour_of_max ||
      description.relative_humidity_percent;
  if (description.sky_emissivity) {
    const auto model = sky::clear_sky_emissivity_from_string(description.sky_emissivity->value);
    if (!model) {
      throw InputError(description.sky_emissivity->where,
                       description.sky_emissivity->label + ": unknown clear-sky emissivity '" +
                           description.sky_emissivity->value +
                           "'; valid: " + joined(sky::clear_sky_emissivity_names()));
    }
    source.sky_emissivity = *model;
  }

  if (description.clear_sky) {
    if (description.clear_sky->value != "true") {
      throw InputError(description.clear_sky->where,
                       description.clear_sky->label + ": expected clear_sky=\"true\"");
    }
    source.kind = sky::WeatherSourceKind::clear_sky;
    sky::SyntheticWeather& weather = source.synthetic;
    weather.linke_turbidity =
        checked(description.linke_turbidity, weather.linke_turbidity, 1.0, 10.0, "linke_turbidity");
    auto& cycle = weather.air_temperature;
    cycle.min_C = checked(description.air_temperature_min_C, cycle.min_C, -90.0, 60.0,
                          "air_temperature_min_C (degrees C)");
    cycle.max_C = checked(description.air_temperature_max_C, cycle.max_C, -90.0, 60.0,
                          "air_temperature_max_C (degrees C)");
    cycle.hour_of_min =
        checked(description.hour_of_min, cycle.hour_of_min, 0.0, 24.0, "hour_of_min");
    cycle.hour_of_max =
        checked(description.hour_of_max, cycle.hour_of_max, 0.0, 24.0, "hour_of_max");
    if (cycle.max_C < cycle.min_C) {
      throw InputError(description.where,
                       "<weather>: air_temperature_max_C is below air_temperature_min_C");
    }
    if (!(cycle.hour_of_min < cycle.hour_of_max)) {
      throw InputError(description.where,
                       "<weather>: hour_of_min must come before hour_of_max in the day");
    }
    weather.relative_humidity_percent =
        checked(description.relative_humidity_percent, weather.relative_humidity_percent, 0.0,
                100.0, "relative_humidity_percent");
    weather.wind_speed_m_s = checked(description.wind_speed_m_s, weather.wind_speed_m_s, 0.0, 100.0,
                                     "wind_speed_m_s (m/s)");
    return source;
  }

  const Located<std::string>& file = description.epw ? *description.epw : *description.umep;
  if (synthetic_parameters) {
    throw InputError(description.where,
                     "<weather>: the clear-sky parameters (linke_turbidity, air_temperature_*, "
                     "hour_of_*, relative_humidity_percent) apply only with clear_sky=\"true\"");
  }
  // With a file, wind_speed_m_s is the wind where the file gives none.
  source.missing_wind_speed_m_s = checked(description.wind_speed_m_s, source.missing_wind_speed_m_s,
                                          0.0, 100.0, "wind_speed_m_s (m/s)");
  source.kind = description.epw ? sky::WeatherSourceKind::epw : sky::WeatherSourceKind::umep;
  source.file = referenced_file(scene_path, file, "weather file");
  return source;
}

}  // namespace urbanray::scene
