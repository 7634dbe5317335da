// The sensor table of a run (DIR/sensors.csv): one row per sensor and step, header
//   time,sensor,Kdown_W_m2,Kup_W_m2,Kn_W_m2,Ke_W_m2,Ks_W_m2,Kw_W_m2,
//   Ldown_W_m2,Lup_W_m2,Ln_W_m2,Le_W_m2,Ls_W_m2,Lw_W_m2,shortwave_W_m2,longwave_W_m2
// K: shortwave and L: longwave irradiance received from above (down), below (up), north,
// east, south and west, as a six-directional radiometer station measures them; filled for
// six-directional sensors, empty for plane sensors. shortwave_W_m2 and longwave_W_m2: the
// irradiance on a plane sensor's plane; empty for six-directional sensors. time is the step's
// local time in ISO 8601; a sensor name with a comma, quote or line break is quoted
// (RFC 4180). Numbers are the shortest text that reads back to the same double.
#pragma once

#include <array>
#include <span>
#include <string>
#include <string_view>

namespace urbanray::output {

inline constexpr std::string_view kSensorTableHeader =
    "time,sensor,Kdown_W_m2,Kup_W_m2,Kn_W_m2,Ke_W_m2,Ks_W_m2,Kw_W_m2,"
    "Ldown_W_m2,Lup_W_m2,Ln_W_m2,Le_W_m2,Ls_W_m2,Lw_W_m2,shortwave_W_m2,longwave_W_m2";

struct SensorRow {
  std::string time_iso;
  std::string sensor;
  bool six_directional = false;
  // Six-directional sensors: irradiance received from down (from above), up (from below),
  // north, east, south, west.
  std::array<double, 6> shortwave_W_m2{};
  std::array<double, 6> longwave_W_m2{};
  // Plane sensors: irradiance on the sensor's plane.
  double plane_shortwave_W_m2 = 0.0;
  double plane_longwave_W_m2 = 0.0;
};

// The header line, then one line per row in the given order.
std::string sensor_table_csv(std::span<const SensorRow> rows);

}  // namespace urbanray::output
