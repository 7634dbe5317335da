// EnergyPlus weather files (EPW): EnergyPlus Auxiliary Programs, "Weather Converter Program"
// / "EnergyPlus Weather File (EPW) Data Dictionary"; docs/weather.md summarises the
// format.
#pragma once

#include <filesystem>

#include "sky/weather_series.h"

namespace urbanray::sky {

// Reads an EPW file: the site from the LOCATION line (city, latitude, longitude, time zone,
// elevation), the other seven header lines checked by name and skipped (CSV with quotes
// honoured: COMMENTS lines hold quoted commas), then one record per data row (35 fields;
// LF or CRLF line ends). Radiation in Wh/m2 over the hour is read as the mean W/m2 over the
// hour. Missing-value codes (a value at or above: dry bulb and dew point 99.9, relative
// humidity 999, pressure 999999, radiation 9999, wind direction and speed 999, sky covers 99)
// become nullopt. Only hourly files (DATA PERIODS with 1 record per hour) are read.
//
// Throws InputError naming file:line:column for an unreadable file, a short or misnamed
// header, a bad LOCATION, a row with the wrong number of fields, an unparsable number, an
// invalid date or hour, or a value outside its physical range (negative irradiance, relative
// humidity outside 0-100, ...).
WeatherSeries read_epw(const std::filesystem::path& path);

}  // namespace urbanray::sky
