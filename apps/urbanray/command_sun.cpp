// `urbanray sun --lat DEG --lon DEG --time ISO [...] [--json]`: where the sun is, seen from a
// site at a local time (NREL SPA, sky/solar_position.h), and that day's sunrise, transit and
// sunset.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "apps/urbanray/command.h"
#include "sky/local_time.h"
#include "sky/solar_position.h"

namespace urbanray::cli {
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

void print_sun(const sky::SolarInput& input, bool json) {
  const sky::SolarPosition position = sky::solar_position(input);
  const sky::SunTimes times = sky::sun_times(input);
  const Vec3 direction = sky::sun_direction(position.azimuth_deg, position.apparent_elevation_deg);
  const std::optional<std::string> sunrise =
      times.sunrise_h ? std::optional(local_iso(input.time, *times.sunrise_h)) : std::nullopt;
  const std::optional<std::string> sunset =
      times.sunset_h ? std::optional(local_iso(input.time, *times.sunset_h)) : std::nullopt;
  const std::string transit = local_iso(input.time, times.transit_h);

  if (json) {
    nlohmann::ordered_json out;
    out["zenith_deg"] = position.zenith_deg;
    out["apparent_zenith_deg"] = position.apparent_zenith_deg;
    out["azimuth_deg"] = position.azimuth_deg;
    out["elevation_deg"] = position.apparent_elevation_deg;
    out["incidence_deg"] = position.incidence_deg;
    out["equation_of_time_min"] = position.equation_of_time_min;
    out["sunrise"] = sunrise ? nlohmann::ordered_json(*sunrise) : nlohmann::ordered_json(nullptr);
    out["transit"] = transit;
    out["sunset"] = sunset ? nlohmann::ordered_json(*sunset) : nlohmann::ordered_json(nullptr);
    out["sun_direction"] = {direction.x, direction.y, direction.z};
    std::cout << out.dump(2) << "\n";
    return;
  }
  const char* no_event = times.kind == sky::DayKind::polar_day
                             ? "none (polar day: the sun stays above the horizon)"
                             : "none (polar night: the sun stays below the horizon)";
  std::cout << "time                  " << sky::format_iso(input.time) << "\n"
            << "delta_t_s             " << fixed(position.delta_t_s, 2)
            << (input.delta_t_s ? "" : " (Espenak & Meeus 2006)") << "\n"
            << "zenith_deg            " << fixed(position.zenith_deg, 6)
            << " (topocentric, without refraction)\n"
            << "apparent_zenith_deg   " << fixed(position.apparent_zenith_deg, 6)
            << " (with refraction)\n"
            << "azimuth_deg           " << fixed(position.azimuth_deg, 6)
            << " (clockwise from north)\n"
            << "elevation_deg         " << fixed(position.apparent_elevation_deg, 6)
            << " (with refraction)\n"
            << "incidence_deg         " << fixed(position.incidence_deg, 6) << "\n"
            << "equation_of_time_min  " << fixed(position.equation_of_time_min, 6) << "\n"
            << "sunrise               " << sunrise.value_or(no_event) << "\n"
            << "transit               " << transit << "\n"
            << "sunset                " << sunset.value_or(no_event) << "\n"
            << "sun_direction         " << fixed(direction.x, 6) << " " << fixed(direction.y, 6)
            << " " << fixed(direction.z, 6) << " (x east, y north, z up)\n";
}

}  // namespace

void add_sun_command(CLI::App& app, CommandAction& action) {
  struct Options {
    double latitude_deg = 0.0;
    double longitude_deg = 0.0;
    std::string time;
    double elevation_m = 0.0;
    double pressure_mbar = 1013.25;
    double temperature_C = 15.0;
    std::optional<double> delta_t_s;
    double slope_deg = 0.0;
    double azimuth_rotation_deg = 0.0;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  auto* command = app.add_subcommand(
      "sun", "Sun position (NREL SPA), sunrise, transit and sunset for a site and local time");
  command->add_option("--lat", options->latitude_deg, "Latitude, degrees north (-90..90)")
      ->required();
  command
      ->add_option("--lon", options->longitude_deg,
                   "Longitude, degrees east (-180..180; west negative)")
      ->required();
  command
      ->add_option("--time", options->time,
                   "Local time with its UTC offset, ISO 8601: 2003-10-17T12:30:30-07:00")
      ->required();
  command->add_option("--elevation", options->elevation_m, "Site elevation, m above sea level")
      ->capture_default_str();
  command
      ->add_option("--pressure", options->pressure_mbar,
                   "Annual mean pressure, mbar (for refraction)")
      ->capture_default_str();
  command
      ->add_option("--temperature", options->temperature_C,
                   "Annual mean temperature, C (for refraction)")
      ->capture_default_str();
  command->add_option("--delta-t", options->delta_t_s,
                      "TT - UT in seconds (default: Espenak & Meeus 2006 for the date)");
  command
      ->add_option("--slope", options->slope_deg,
                   "Surface slope from horizontal, degrees, for incidence_deg")
      ->capture_default_str();
  command
      ->add_option("--azimuth-rotation", options->azimuth_rotation_deg,
                   "Surface azimuth rotation, degrees from south, west positive (SPA's gamma)")
      ->capture_default_str();
  command->add_flag("--json", options->json,
                    "JSON with keys zenith_deg, apparent_zenith_deg, azimuth_deg, elevation_deg, "
                    "incidence_deg, equation_of_time_min, sunrise, transit, sunset, "
                    "sun_direction");
  command->callback([options, &action] {
    action = [options] {
      sky::SolarInput input;
      input.time = sky::parse_local_date_time(options->time);
      input.latitude_deg = options->latitude_deg;
      input.longitude_deg = options->longitude_deg;
      input.elevation_m = options->elevation_m;
      input.pressure_mbar = options->pressure_mbar;
      input.temperature_C = options->temperature_C;
      input.delta_t_s = options->delta_t_s;
      input.slope_deg = options->slope_deg;
      input.azimuth_rotation_deg = options->azimuth_rotation_deg;
      print_sun(input, options->json);
    };
  });
}

}  // namespace urbanray::cli
