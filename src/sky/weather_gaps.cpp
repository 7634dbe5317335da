#include "sky/weather_gaps.h"

#include <cstddef>
#include <optional>

#include "core/number_format.h"

namespace urbanray::sky {
namespace {

struct GapField {
  const char* name;  // as the warning names it
  std::optional<double> WeatherRecord::*value;
};
constexpr GapField kGapFields[] = {
    {"air temperature", &WeatherRecord::air_temperature_C},
    {"dew point", &WeatherRecord::dew_point_C},
    {"relative humidity", &WeatherRecord::relative_humidity_percent},
    {"pressure", &WeatherRecord::pressure_Pa},
    {"wind speed", &WeatherRecord::wind_speed_m_s},
};

}  // namespace

std::vector<std::string> fill_weather_gaps(WeatherSeries& series, double missing_wind_speed_m_s) {
  std::vector<std::string> warnings;
  std::vector<WeatherRecord>& records = series.records;
  const std::size_t rows = records.size();
  for (const GapField& field : kGapFields) {
    std::size_t missing = 0;
    std::optional<std::size_t> first_missing;
    for (std::size_t i = 0; i < rows; ++i) {
      if (records[i].*field.value) continue;
      ++missing;
      if (!first_missing) first_missing = i;
    }
    if (missing == 0) continue;
    const std::string count = std::to_string(missing) + " of " + std::to_string(rows) + " rows";
    if (missing == rows) {
      if (field.value != &WeatherRecord::wind_speed_m_s) continue;  // modelled or an error
      for (WeatherRecord& record : records) record.wind_speed_m_s = missing_wind_speed_m_s;
      warnings.push_back(series.source + ": no row gives a wind speed: the wind is " +
                         format_number(missing_wind_speed_m_s) +
                         " m/s throughout (<weather wind_speed_m_s=...>; by default 2 m/s, "
                         "FAO-56's estimate where wind is not measured)");
      continue;
    }
    // Each gap between the valued rows `before` and `after`, linearly by row.
    std::optional<std::size_t> before;
    for (std::size_t i = 0; i < rows; ++i) {
      if (records[i].*field.value) {
        before = i;
        continue;
      }
      std::size_t after = i;
      while (after < rows && !(records[after].*field.value)) ++after;
      for (std::size_t k = i; k < after; ++k) {
        if (!before) {
          records[k].*field.value = *(records[after].*field.value);
        } else if (after == rows) {
          records[k].*field.value = *(records[*before].*field.value);
        } else {
          const double a = *(records[*before].*field.value);
          const double b = *(records[after].*field.value);
          const double t = static_cast<double>(k - *before) / static_cast<double>(after - *before);
          records[k].*field.value = a + (b - a) * t;
        }
      }
      i = after - 1;  // the loop's ++i lands on `after`
    }
    warnings.push_back(records[*first_missing].where.to_string() + ": " + count + " give no " +
                       field.name +
                       " (this is the first): filled by linear interpolation between the "
                       "nearest rows that give it");
  }
  return warnings;
}

}  // namespace urbanray::sky
