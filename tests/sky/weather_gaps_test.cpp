// Gaps in weather files: filled linearly between the nearest rows that have a value, ends by
// the nearest value, a file without any wind given the stated default - and each counted in a
// warning, never silently zero.
#include "sky/weather_gaps.h"

#include <gtest/gtest.h>

namespace urbanray::sky {
namespace {

WeatherSeries series_of(const std::vector<std::optional<double>>& temperatures) {
  WeatherSeries series;
  series.source = "met.txt";
  for (std::size_t i = 0; i < temperatures.size(); ++i) {
    WeatherRecord record;
    record.hour = static_cast<int>(i) + 1;
    record.air_temperature_C = temperatures[i];
    record.relative_humidity_percent = 50.0;
    record.where = FileLocation{"met.txt", static_cast<int>(i) + 2, 1};
    series.records.push_back(record);
  }
  return series;
}

TEST(WeatherGaps, AGapIsFilledLinearlyBetweenItsNeighbours) {
  WeatherSeries series = series_of({10.0, std::nullopt, std::nullopt, 16.0, 18.0});
  const std::vector<std::string> warnings = fill_weather_gaps(series, kMissingWindSpeed_m_s);
  EXPECT_DOUBLE_EQ(*series.records[1].air_temperature_C, 12.0);
  EXPECT_DOUBLE_EQ(*series.records[2].air_temperature_C, 14.0);
  EXPECT_DOUBLE_EQ(*series.records[3].air_temperature_C, 16.0);
  ASSERT_EQ(warnings.size(), 2u);  // the temperature's gap, and no wind at all
  EXPECT_EQ(warnings[0],
            "met.txt:3:1: 2 of 5 rows give no air temperature (this is the first): filled by "
            "linear interpolation between the nearest rows that give it");
}

TEST(WeatherGaps, RowsBeforeTheFirstAndAfterTheLastValueTakeIt) {
  WeatherSeries series = series_of({std::nullopt, 11.0, 13.0, std::nullopt});
  fill_weather_gaps(series, kMissingWindSpeed_m_s);
  EXPECT_DOUBLE_EQ(*series.records[0].air_temperature_C, 11.0);
  EXPECT_DOUBLE_EQ(*series.records[3].air_temperature_C, 13.0);
}

TEST(WeatherGaps, AFileWithoutWindIsNeverCalm) {
  WeatherSeries series = series_of({10.0, 11.0});
  const std::vector<std::string> warnings = fill_weather_gaps(series, kMissingWindSpeed_m_s);
  for (const WeatherRecord& record : series.records) {
    ASSERT_TRUE(record.wind_speed_m_s.has_value());
    EXPECT_DOUBLE_EQ(*record.wind_speed_m_s, 2.0);
  }
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("no row gives a wind speed: the wind is 2 m/s throughout"),
            std::string::npos)
      << warnings[0];
  // Another default, from <weather wind_speed_m_s=...>.
  WeatherSeries windy = series_of({10.0});
  fill_weather_gaps(windy, 3.5);
  EXPECT_DOUBLE_EQ(*windy.records[0].wind_speed_m_s, 3.5);
}

TEST(WeatherGaps, AFieldMissingEverywhereIsLeftToTheForcing) {
  WeatherSeries series = series_of({std::nullopt, std::nullopt});
  fill_weather_gaps(series, kMissingWindSpeed_m_s);
  EXPECT_FALSE(series.records[0].air_temperature_C.has_value());
  EXPECT_FALSE(series.records[0].pressure_Pa.has_value());
}

}  // namespace
}  // namespace urbanray::sky
