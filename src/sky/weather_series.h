// The hourly weather every reader returns (EPW, UMEP met) and the simulation consumes, and the
// lookups a simulation needs: the record for a local standard date-time, and values for steps
// shorter than an hour.
//
// Time convention (EnergyPlus, and docs/architecture.md): times are local standard time (no
// daylight saving) of the site's utc_offset_h. A record's `hour` h (1-24) covers the interval (h-1,
// h]: hour 1 is 00:00-01:00, hour 24 is 23:00-24:00.
//
// What a value means over its hour, and so how it is used for a step shorter than an hour:
// - Radiation (global, direct normal, diffuse, sky longwave) and sky cover are totals or
//   averages over the hour (EPW: Wh/m2 over the preceding hour; read here as the mean
//   irradiance in W/m2 over the hour). They are held constant over (h-1, h]: every step
//   inside the hour gets the hour's value. Interpolating them would move energy between
//   hours and smear sunrise and sunset.
// - State variables (air temperature, dew point, relative humidity, pressure, wind speed and
//   direction) are instantaneous values at the end of the hour, h:00 (EnergyPlus Auxiliary
//   Programs, "Weather data file (EPW) format"; EnergyPlus itself interpolates them linearly
//   between hours for sub-hourly time steps). They are interpolated linearly between the
//   value at (h-1):00, from the previous record, and the value at h:00; wind direction along
//   the shorter arc. When the previous record or one of the two values is missing, the hour's
//   own value is used.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/file_location.h"

namespace urbanray::sky {

struct WeatherRecord {
  // The row's own date; typical-year (TMY) files take each month from a different year.
  int year = 0;
  int month = 0;   // 1-12
  int day = 0;     // 1-31
  int hour = 0;    // 1-24: the interval (hour-1, hour] in local standard time
  int minute = 0;  // as the file gives it (EPW: 0 or 60 in hourly files; UMEP: 0)
  // Missing values are nullopt.
  std::optional<double> air_temperature_C;
  std::optional<double> dew_point_C;
  std::optional<double> relative_humidity_percent;
  std::optional<double> pressure_Pa;
  std::optional<double> sky_longwave_W_m2;  // horizontal infrared radiation from the sky
  std::optional<double> global_horizontal_W_m2;
  std::optional<double> direct_normal_W_m2;
  std::optional<double> diffuse_horizontal_W_m2;
  std::optional<double> wind_speed_m_s;
  std::optional<double> wind_direction_deg;  // where the wind comes from, N=0, E=90
  std::optional<double> total_sky_cover_tenths;
  std::optional<double> opaque_sky_cover_tenths;
  FileLocation where;  // the row in the file (for error messages)
};

// Where the weather was taken, as far as the file says.
struct WeatherSite {
  std::string name;
  std::optional<double> latitude_deg;   // north positive
  std::optional<double> longitude_deg;  // east positive
  std::optional<double> utc_offset_h;   // of the file's local standard time
  std::optional<double> elevation_m;
};

struct WeatherSeries {
  std::string source;  // the file's path
  WeatherSite site;
  // Free text the file carries about itself (EPW: the COMMENTS 1 and 2 lines, unquoted, e.g.
  // which year each month of a typical year came from); empty when none.
  std::vector<std::string> comments;
  std::vector<WeatherRecord> records;  // in the file's order
};

// The record covering hour `hour` (1-24, the interval (hour-1, hour]) of month/day, the
// rows' years ignored (a typical-year file mixes years; the simulation's year is the scene's).
// When a series holds the same month/day/hour more than once (several years), the first.
// February 29 falls back to February 28 when the series has no February 29 (a typical year
// has none; EnergyPlus does the same). nullptr when the series does not hold that hour.
const WeatherRecord* find_record(const WeatherSeries& series, int month, int day, int hour);

// The weather for the instant `time_of_day_h` hours after local standard midnight of
// month/day (0 <= time_of_day_h <= 24; 0 is 24:00 of the previous day), as the header
// describes: radiation and sky cover of the hour covering the instant (a step ending at 10:15
// gets hour 11's, (10, 11]; one ending at exactly 11:00 also hour 11's), state variables
// interpolated between the hours' ends. The result's date and hour are the covering
// record's; `where` is that record's row. nullopt when the series does not hold that hour.
// January 1's previous day is December 31 (a typical year wraps around).
std::optional<WeatherRecord> weather_at(const WeatherSeries& series, int month, int day,
                                        double time_of_day_h);

}  // namespace urbanray::sky
