// `urbanray sun --lat DEG --lon DEG --time ISO [...] [--json]`: where the sun is, seen from a
// site at a local time (NREL SPA, sky/solar_position.h), and that day's sunrise, transit and
// sunset.
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "apps/urbanray/command.h"
#include "output/sun_report.h"
#include "sky/solar_position.h"

namespace urbanray::cli {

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
      std::cout << (options->json ? output::sun_report_json(input)
                                  : output::sun_report_text(input));
    };
  });
}

}  // namespace urbanray::cli
