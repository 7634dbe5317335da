#include "output/sun_report.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "core/vec.h"
#include "sky/local_time.h"

namespace urbanray::output {
namespace {

// The local date-time `hours` after local midnight of `day`, to the whole second.
std::string local_iso(const sky::LocalDateTime& day, double hours) {
  return sky::format_iso(sky::local_midnight_plus(day, std::round(hours * 3600.0)));
}

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

// The sun at the input's time and the day's events, as both reports show them.
struct SunReport {
  sky::SolarPosition position;
  sky::SunTimes times;
  Vec3 direction;
  std::optional<std::string> sunrise, sunset;  // none in a polar day or night
  std::string transit;
};

SunReport sun_report(const sky::SolarInput& input) {
  SunReport report;
  report.position = sky::solar_position(input);
  report.times = sky::sun_times(input);
  report.direction =
      sky::sun_direction(report.position.azimuth_deg, report.position.apparent_elevation_deg);
  if (report.times.sunrise_h) report.sunrise = local_iso(input.time, *report.times.sunrise_h);
  if (report.times.sunset_h) report.sunset = local_iso(input.time, *report.times.sunset_h);
  report.transit = local_iso(input.time, report.times.transit_h);
  return report;
}

}  // namespace

std::string sun_report_json(const sky::SolarInput& input) {
  const SunReport r = sun_report(input);
  nlohmann::ordered_json out;
  out["zenith_deg"] = r.position.zenith_deg;
  out["apparent_zenith_deg"] = r.position.apparent_zenith_deg;
  out["azimuth_deg"] = r.position.azimuth_deg;
  out["elevation_deg"] = r.position.apparent_elevation_deg;
  out["incidence_deg"] = r.position.incidence_deg;
  out["equation_of_time_min"] = r.position.equation_of_time_min;
  out["sunrise"] = r.sunrise ? nlohmann::ordered_json(*r.sunrise) : nlohmann::ordered_json(nullptr);
  out["transit"] = r.transit;
  out["sunset"] = r.sunset ? nlohmann::ordered_json(*r.sunset) : nlohmann::ordered_json(nullptr);
  out["sun_direction"] = {r.direction.x, r.direction.y, r.direction.z};
  return out.dump(2) + "\n";
}

std::string sun_report_text(const sky::SolarInput& input) {
  const SunReport r = sun_report(input);
  const char* no_event = r.times.kind == sky::DayKind::polar_day
                             ? "none (polar day: the sun stays above the horizon)"
                             : "none (polar night: the sun stays below the horizon)";
  std::ostringstream out;
  out << "time                  " << sky::format_iso(input.time) << "\n"
      << "delta_t_s             " << fixed(r.position.delta_t_s, 2)
      << (input.delta_t_s ? "" : " (Espenak & Meeus 2006)") << "\n"
      << "zenith_deg            " << fixed(r.position.zenith_deg, 6)
      << " (topocentric, without refraction)\n"
      << "apparent_zenith_deg   " << fixed(r.position.apparent_zenith_deg, 6)
      << " (with refraction)\n"
      << "azimuth_deg           " << fixed(r.position.azimuth_deg, 6) << " (clockwise from north)\n"
      << "elevation_deg         " << fixed(r.position.apparent_elevation_deg, 6)
      << " (with refraction)\n"
      << "incidence_deg         " << fixed(r.position.incidence_deg, 6) << "\n"
      << "equation_of_time_min  " << fixed(r.position.equation_of_time_min, 6) << "\n"
      << "sunrise               " << r.sunrise.value_or(no_event) << "\n"
      << "transit               " << r.transit << "\n"
      << "sunset                " << r.sunset.value_or(no_event) << "\n"
      << "sun_direction         " << fixed(r.direction.x, 6) << " " << fixed(r.direction.y, 6)
      << " " << fixed(r.direction.z, 6) << " (x east, y north, z up)\n";
  return out.str();
}

}  // namespace urbanray::output
