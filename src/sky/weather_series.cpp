#include "sky/weather_series.h"

#include <cmath>

#include "core/check.h"
#include "sky/local_time.h"

namespace urbanray::sky {
namespace {

bool holds(const WeatherRecord& record, int month, int day, int hour) {
  return record.month == month && record.day == day && record.hour == hour;
}

// Day of the year (1-based) of month/day in a calendar with or without February 29.
int day_of_year(int month, int day, bool leap) {
  int days = day;
  for (int m = 1; m < month; ++m) days += days_in_month(leap ? 2000 : 2001, m);
  return days;
}

const WeatherRecord* find_exact(const WeatherSeries& series, int month, int day, int hour) {
  const auto& records = series.records;
  if (records.empty()) return nullptr;
  // Hourly files run in order without gaps: guess the index from the first record, in a
  // calendar with and without February 29, before scanning.
  const WeatherRecord& first = records.front();
  for (const bool leap : {false, true}) {
    const long long offset_h = (static_cast<long long>(day_of_year(month, day, leap)) -
                                day_of_year(first.month, first.day, leap)) *
                                   24 +
                               (hour - first.hour);
    if (offset_h >= 0 && offset_h < static_cast<long long>(records.size())) {
      const WeatherRecord& guess = records[static_cast<std::size_t>(offset_h)];
      if (holds(guess, month, day, hour)) {
        // The first match is wanted; only a series longer than a leap year can hold an earlier
        // one (before the guess in a multi-year series), so only such a series is scanned.
        bool earlier = false;
        const std::size_t scan = records.size() > 8784 ? static_cast<std::size_t>(offset_h) : 0;
        for (std::size_t i = 0; i < scan && !earlier; ++i) {
          earlier = holds(records[i], month, day, hour);
        }
        if (!earlier) return &guess;
        break;
      }
    }
  }
  for (const WeatherRecord& record : records) {
    if (holds(record, month, day, hour)) return &record;
  }
  return nullptr;
}

std::optional<double> lerp(const std::optional<double>& at_start,
                           const std::optional<double>& at_end, double fraction) {
  if (!at_start || !at_end) return at_end;
  return *at_start + (*at_end - *at_start) * fraction;
}

// Wind direction along the shorter arc (350 deg -> 10 deg passes north), result in [0, 360).
std::optional<double> lerp_direction(const std::optional<double>& at_start,
                                     const std::optional<double>& at_end, double fraction) {
  if (!at_start || !at_end) return at_end;
  double change = std::fmod(*at_end - *at_start, 360.0);
  if (change > 180.0) change -= 360.0;
  if (change < -180.0) change += 360.0;
  double direction = std::fmod(*at_start + change * fraction, 360.0);
  if (direction < 0.0) direction += 360.0;
  return direction;
}

struct MonthDay {
  int month;
  int day;
};

// The day before month/day in a calendar with February 29 (find_record falls back to the
// 28th when a series has no 29th); January 1 wraps to December 31.
MonthDay previous_day(int month, int day) {
  if (day > 1) return {month, day - 1};
  if (month == 1) return {12, 31};
  return {month - 1, days_in_month(2000, month - 1)};
}

}  // namespace

const WeatherRecord* find_record(const WeatherSeries& series, int month, int day, int hour) {
  if (const WeatherRecord* record = find_exact(series, month, day, hour)) return record;
  if (month == 2 && day == 29) return find_exact(series, 2, 28, hour);
  return nullptr;
}

std::optional<WeatherRecord> weather_at(const WeatherSeries& series, int month, int day,
                                        double time_of_day_h) {
  UR_CHECK(time_of_day_h >= 0.0 && time_of_day_h <= 24.0, "time of day within [0, 24] hours");
  if (time_of_day_h == 0.0) {
    const MonthDay before = previous_day(month, day);
    return weather_at(series, before.month, before.day, 24.0);
  }
  // The hour (h-1, h] that holds the instant.
  const int hour = static_cast<int>(std::ceil(time_of_day_h));
  const WeatherRecord* covering = find_record(series, month, day, hour);
  if (!covering) return std::nullopt;
  // The record whose end, (h-1):00, starts the interpolation interval.
  const WeatherRecord* before = nullptr;
  if (hour > 1) {
    before = find_record(series, month, day, hour - 1);
  } else {
    const MonthDay previous = previous_day(month, day);
    before = find_record(series, previous.month, previous.day, 24);
  }
  WeatherRecord result = *covering;  // radiation and sky cover held over the hour
  if (!before) return result;
  const double fraction = time_of_day_h - (hour - 1);  // (0, 1]
  result.air_temperature_C = lerp(before->air_temperature_C, covering->air_temperature_C, fraction);
  result.dew_point_C = lerp(before->dew_point_C, covering->dew_point_C, fraction);
  result.relative_humidity_percent =
      lerp(before->relative_humidity_percent, covering->relative_humidity_percent, fraction);
  result.pressure_Pa = lerp(before->pressure_Pa, covering->pressure_Pa, fraction);
  result.wind_speed_m_s = lerp(before->wind_speed_m_s, covering->wind_speed_m_s, fraction);
  result.wind_direction_deg =
      lerp_direction(before->wind_direction_deg, covering->wind_direction_deg, fraction);
  return result;
}

}  // namespace urbanray::sky
