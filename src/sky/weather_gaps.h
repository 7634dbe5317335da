// Missing values in a weather file (-999 in a UMEP met file, 99.9 / 999 / 9999 in an EPW) are
// filled by a stated rule and counted in a warning, never read silently as zero: a met file
// without wind would otherwise run calm, its convection at the still-air minimum and its
// ground some 10 K too hot at a summer noon.
#pragma once

#include <string>
#include <vector>

#include "sky/weather_series.h"

namespace urbanray::sky {

// Where a file gives no wind at all: 2 m/s, the estimate FAO-56 recommends where wind is not
// measured (the mean of over 2,000 stations worldwide; Allen, Pereira, Raes & Smith 1998,
// "Crop evapotranspiration", FAO Irrigation and Drainage Paper 56, ch. 3, "Missing wind
// speed data"). <weather wind_speed_m_s=...> sets another.
inline constexpr double kMissingWindSpeed_m_s = 2.0;

// Fills the gaps of air temperature, dew point, relative humidity, pressure and wind speed in
// place: a row without a value takes the linear interpolation, by row, between the nearest
// rows before and after it that have one (the rows are the file's hourly records), and rows
// before the first (after the last) that has one take its value. A field missing in every
// row stays missing - the forcing then models it (dew point from humidity, pressure from the
// standard atmosphere) or stops with an error naming the row (air temperature, humidity) -
// except the wind, which is `missing_wind_speed_m_s` throughout. Returns one warning per
// field filled, with the count of rows and the first row without a value.
std::vector<std::string> fill_weather_gaps(WeatherSeries& series, double missing_wind_speed_m_s);

}  // namespace urbanray::sky
