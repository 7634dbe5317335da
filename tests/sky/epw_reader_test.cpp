// EPW reading: the two third-party real files end to end (values hand-checked against the files'
// first and last rows), missing codes, LF and CRLF, quoted commas, every error with its
// file:line:column, and the lookups of weather_series.h on a typical year.
#include <gtest/gtest.h>

#include "input_error_assertions.h"

#include <filesystem>
#include <functional>
#include <string>

#include "core/input_error.h"
#include "sky/epw_reader.h"
#include "sky/weather_series.h"
#include "support/third_party_data.h"

namespace urbanray::sky {
namespace {

const std::filesystem::path kFixtures = std::filesystem::path(URBANRAY_TEST_DATA_DIR) / "sky";

// The third-party weather files (support/third_party_data.h).
constexpr const char* kGothenburgEpw =
    "weather/SWE_VG_Gothenburg-Landvetter.AP.025260_TMYx.2007-2021.epw";
constexpr const char* kGoldenEpw = "weather/USA_CO_Golden-NREL.724666_TMY3.epw";

using testing::fails_with;

::testing::AssertionResult epw_fails(const std::string& fixture, int line, int column,
                                     const std::string& text) {
  return fails_with([&] { read_epw(kFixtures / fixture); }, line, column, text);
}

TEST(EpwReader, GothenburgEndToEnd) {
  UR_REQUIRE_THIRD_PARTY_DATA(gothenburg, kGothenburgEpw);
  const WeatherSeries series = read_epw(gothenburg);
  EXPECT_EQ(series.source, gothenburg.string());
  ASSERT_EQ(series.records.size(), 8760u);
  EXPECT_EQ(series.site.name, "Gothenburg-Landvetter.AP");
  EXPECT_DOUBLE_EQ(*series.site.latitude_deg, 57.663);
  EXPECT_DOUBLE_EQ(*series.site.longitude_deg, 12.28);
  EXPECT_DOUBLE_EQ(*series.site.utc_offset_h, 1.0);
  EXPECT_DOUBLE_EQ(*series.site.elevation_m, 155.2);

  // Line 9: 2017,1,1,1,0,<flags>,6.50,6.10,97,98890,0,0,344,0,0,0,...,240,7.00,10,10,...
  const WeatherRecord& first = series.records.front();
  EXPECT_EQ(first.year, 2017);
  EXPECT_EQ(first.month, 1);
  EXPECT_EQ(first.day, 1);
  EXPECT_EQ(first.hour, 1);
  EXPECT_EQ(first.minute, 0);
  EXPECT_DOUBLE_EQ(*first.air_temperature_C, 6.5);
  EXPECT_DOUBLE_EQ(*first.dew_point_C, 6.1);
  EXPECT_DOUBLE_EQ(*first.relative_humidity_percent, 97);
  EXPECT_DOUBLE_EQ(*first.pressure_Pa, 98890);
  EXPECT_DOUBLE_EQ(*first.sky_longwave_W_m2, 344);
  EXPECT_DOUBLE_EQ(*first.global_horizontal_W_m2, 0);
  EXPECT_DOUBLE_EQ(*first.direct_normal_W_m2, 0);
  EXPECT_DOUBLE_EQ(*first.diffuse_horizontal_W_m2, 0);
  EXPECT_DOUBLE_EQ(*first.wind_direction_deg, 240);
  EXPECT_DOUBLE_EQ(*first.wind_speed_m_s, 7.0);
  EXPECT_DOUBLE_EQ(*first.total_sky_cover_tenths, 10);
  EXPECT_DOUBLE_EQ(*first.opaque_sky_cover_tenths, 10);
  EXPECT_EQ(first.where.line, 9);

  // Line 8768: 2014,12,31,24,0,<flags>,3.00,2.00,93,99401,0,0,317,0,0,0,...,240,5.70,10,10,...
  const WeatherRecord& last = series.records.back();
  EXPECT_EQ(last.year, 2014);
  EXPECT_EQ(last.month, 12);
  EXPECT_EQ(last.day, 31);
  EXPECT_EQ(last.hour, 24);
  EXPECT_DOUBLE_EQ(*last.air_temperature_C, 3.0);
  EXPECT_DOUBLE_EQ(*last.dew_point_C, 2.0);
  EXPECT_DOUBLE_EQ(*last.relative_humidity_percent, 93);
  EXPECT_DOUBLE_EQ(*last.pressure_Pa, 99401);
  EXPECT_DOUBLE_EQ(*last.sky_longwave_W_m2, 317);
  EXPECT_DOUBLE_EQ(*last.wind_direction_deg, 240);
  EXPECT_DOUBLE_EQ(*last.wind_speed_m_s, 5.7);
  EXPECT_EQ(last.where.line, 8768);

  // A sunny hour: 2019,7,1,13: GHI 641, DNI 598, DHI 156 Wh/m2.
  const WeatherRecord* noon = find_record(series, 7, 1, 13);
  ASSERT_NE(noon, nullptr);
  EXPECT_DOUBLE_EQ(*noon->global_horizontal_W_m2, 641);
  EXPECT_DOUBLE_EQ(*noon->direct_normal_W_m2, 598);
  EXPECT_DOUBLE_EQ(*noon->diffuse_horizontal_W_m2, 156);
}

TEST(EpwReader, GothenburgQuotedCommasInComments) {
  UR_REQUIRE_THIRD_PARTY_DATA(gothenburg, kGothenburgEpw);
  // COMMENTS 1 is one quoted field holding 12 commas; it must come back whole, unquoted.
  const WeatherSeries series = read_epw(gothenburg);
  ASSERT_EQ(series.comments.size(), 2u);
  EXPECT_EQ(series.comments[0],
            "NCEI ISD/ERA5 - #years=[15] Period of Record=2007-2021; Jan=2017; Feb=2016; "
            "Mar=2009; Apr=2008; May=2014; Jun=2014; Jul=2019; Aug=2007; Sep=2020; Oct=2011; "
            "Nov=2018; Dec=2014");
}

TEST(EpwReader, GoldenEndToEndWithCrlf) {
  UR_REQUIRE_THIRD_PARTY_DATA(golden, kGoldenEpw);
  const WeatherSeries series = read_epw(golden);
  ASSERT_EQ(series.records.size(), 8760u);
  EXPECT_EQ(series.site.name, "Denver Centennial  Golden   Nr");
  EXPECT_DOUBLE_EQ(*series.site.latitude_deg, 39.74);
  EXPECT_DOUBLE_EQ(*series.site.longitude_deg, -105.18);
  EXPECT_DOUBLE_EQ(*series.site.utc_offset_h, -7.0);
  EXPECT_DOUBLE_EQ(*series.site.elevation_m, 1829.0);

  // 1999,1,1,1,0,<flags>,-3.0,-4.0,92,80600,0,0,257,0,0,0,0,0,0,0,0,0.0,9,8,...
  const WeatherRecord& first = series.records.front();
  EXPECT_EQ(first.year, 1999);
  EXPECT_EQ(first.hour, 1);
  EXPECT_DOUBLE_EQ(*first.air_temperature_C, -3.0);
  EXPECT_DOUBLE_EQ(*first.dew_point_C, -4.0);
  EXPECT_DOUBLE_EQ(*first.relative_humidity_percent, 92);
  EXPECT_DOUBLE_EQ(*first.pressure_Pa, 80600);
  EXPECT_DOUBLE_EQ(*first.sky_longwave_W_m2, 257);
  EXPECT_DOUBLE_EQ(*first.wind_direction_deg, 0);
  EXPECT_DOUBLE_EQ(*first.wind_speed_m_s, 0.0);
  EXPECT_DOUBLE_EQ(*first.total_sky_cover_tenths, 9);
  EXPECT_DOUBLE_EQ(*first.opaque_sky_cover_tenths, 8);

  // 1996,12,31,24,0,<flags>,4.0,-1.0,69,81100,0,0,294,0,0,0,0,0,0,0,130,6.2,9,9,...
  const WeatherRecord& last = series.records.back();
  EXPECT_EQ(last.year, 1996);
  EXPECT_EQ(last.month, 12);
  EXPECT_EQ(last.day, 31);
  EXPECT_EQ(last.hour, 24);
  EXPECT_DOUBLE_EQ(*last.air_temperature_C, 4.0);
  EXPECT_DOUBLE_EQ(*last.dew_point_C, -1.0);
  EXPECT_DOUBLE_EQ(*last.relative_humidity_percent, 69);
  EXPECT_DOUBLE_EQ(*last.pressure_Pa, 81100);
  EXPECT_DOUBLE_EQ(*last.sky_longwave_W_m2, 294);
  EXPECT_DOUBLE_EQ(*last.wind_direction_deg, 130);
  EXPECT_DOUBLE_EQ(*last.wind_speed_m_s, 6.2);
  EXPECT_DOUBLE_EQ(*last.total_sky_cover_tenths, 9);
  EXPECT_DOUBLE_EQ(*last.opaque_sky_cover_tenths, 9);

  // 2004,7,1,13: GHI 1004, DNI 935, DHI 112 Wh/m2 (a clear summer noon at 1829 m).
  const WeatherRecord* noon = find_record(series, 7, 1, 13);
  ASSERT_NE(noon, nullptr);
  EXPECT_EQ(noon->year, 2004);
  EXPECT_DOUBLE_EQ(*noon->global_horizontal_W_m2, 1004);
  EXPECT_DOUBLE_EQ(*noon->direct_normal_W_m2, 935);
  EXPECT_DOUBLE_EQ(*noon->diffuse_horizontal_W_m2, 112);
}

TEST(EpwReader, EveryHourOfTheTypicalYearOnce) {
  UR_REQUIRE_THIRD_PARTY_DATA(golden, kGoldenEpw);
  // A typical year holds each hour of a 365-day year exactly once, in order.
  const WeatherSeries series = read_epw(golden);
  std::size_t i = 0;
  for (int month = 1; month <= 12; ++month) {
    const int days = month == 2                                                ? 28
                     : (month == 4 || month == 6 || month == 9 || month == 11) ? 30
                                                                               : 31;
    for (int day = 1; day <= days; ++day) {
      for (int hour = 1; hour <= 24; ++hour, ++i) {
        ASSERT_EQ(find_record(series, month, day, hour), &series.records[i])
            << month << "/" << day << " hour " << hour;
      }
    }
  }
}

TEST(EpwReader, LfFixtureWithMissingCodes) {
  const WeatherSeries series = read_epw(kFixtures / "epw_valid_lf.epw");
  ASSERT_EQ(series.records.size(), 3u);
  EXPECT_EQ(series.site.name, "Testville");
  EXPECT_DOUBLE_EQ(*series.site.latitude_deg, 45.5);
  EXPECT_DOUBLE_EQ(*series.site.longitude_deg, -73.25);
  EXPECT_DOUBLE_EQ(*series.site.utc_offset_h, -5.0);
  ASSERT_EQ(series.comments.size(), 2u);
  EXPECT_EQ(series.comments[0],
            "Synthetic urbanray fixture, hand-written; commas, inside quotes, are one field");
  EXPECT_EQ(series.comments[1], "plain comment");

  const WeatherRecord& missing = series.records[1];
  EXPECT_EQ(missing.hour, 2);
  EXPECT_FALSE(missing.air_temperature_C);
  EXPECT_FALSE(missing.dew_point_C);
  EXPECT_FALSE(missing.relative_humidity_percent);
  EXPECT_FALSE(missing.pressure_Pa);
  EXPECT_FALSE(missing.sky_longwave_W_m2);
  EXPECT_FALSE(missing.global_horizontal_W_m2);
  EXPECT_FALSE(missing.direct_normal_W_m2);
  EXPECT_FALSE(missing.diffuse_horizontal_W_m2);
  EXPECT_FALSE(missing.wind_direction_deg);
  EXPECT_FALSE(missing.wind_speed_m_s);
  EXPECT_FALSE(missing.total_sky_cover_tenths);
  EXPECT_FALSE(missing.opaque_sky_cover_tenths);

  const WeatherRecord& day = series.records[2];
  EXPECT_DOUBLE_EQ(*day.global_horizontal_W_m2, 412);
  EXPECT_DOUBLE_EQ(*day.direct_normal_W_m2, 655);
  EXPECT_DOUBLE_EQ(*day.diffuse_horizontal_W_m2, 101);
  EXPECT_DOUBLE_EQ(*day.wind_direction_deg, 350);
  EXPECT_EQ(day.where.line, 11);
}

TEST(EpwReaderErrors, MissingFile) {
  const auto path = kFixtures / "no_such_file.epw";
  EXPECT_TRUE(fails_with([&] { read_epw(path); }, 0, 0,
                         "cannot read the EPW weather file: no such file or no permission"));
  try {
    read_epw(path);
  } catch (const InputError& error) {
    EXPECT_EQ(error.location().path, path.string());
  }
}

TEST(EpwReaderErrors, WrongFieldCountNamesTheLine) {
  EXPECT_TRUE(
      epw_fails("epw_wrong_field_count.epw", 10, 0, "EPW data row: expected 35 fields, got 34"));
}

TEST(EpwReaderErrors, NegativeIrradiance) {
  // Field 13 starts at character 91 of line 10.
  EXPECT_TRUE(epw_fails("epw_negative_irradiance.epw", 10, 91,
                        "field 13 (global horizontal radiation, Wh/m2): -5 is negative; expected 0 "
                        "to 2000, or 9999 for missing"));
}

TEST(EpwReaderErrors, RelativeHumidityAbove100) {
  EXPECT_TRUE(epw_fails("epw_rh_120.epw", 11, 73,
                        "field 8 (relative humidity, %): 120 is out of range; expected 0 to 100, "
                        "or 999 for missing"));
}

TEST(EpwReaderErrors, BadDate) {
  EXPECT_TRUE(epw_fails("epw_bad_month.epw", 9, 6,
                        "field 1 (month): 13 is out of range; expected 1 to 12"));
  EXPECT_TRUE(epw_fails("epw_bad_day.epw", 9, 8,
                        "field 2 (day): 30 is out of range for month 2 of 2001; expected 1 to 28"));
  EXPECT_TRUE(epw_fails("epw_bad_hour.epw", 10, 10,
                        "field 3 (hour): 25 is out of range; expected 1 to 24"));
}

TEST(EpwReaderErrors, UnparsableNumber) {
  EXPECT_TRUE(epw_fails("epw_unparsable_number.epw", 9, 65,
                        "field 6 (dry bulb temperature, C): expected a number, got '5.O'"));
}

TEST(EpwReaderErrors, Header) {
  EXPECT_TRUE(epw_fails("epw_short_header.epw", 5, 0,
                        "the file ends after 5 lines; an EPW file starts with 8 header lines"));
  // HOLIDAYS/DAYLIGHT SAVINGS left out: line 5 is COMMENTS 1.
  EXPECT_TRUE(
      epw_fails("epw_missing_header_line.epw", 5, 1,
                "expected the EPW header line HOLIDAYS/DAYLIGHT SAVINGS, got 'COMMENTS 1'"));
  EXPECT_TRUE(epw_fails("epw_bad_location.epw", 1, 44,
                        "LOCATION latitude: 95.5 is out of range; valid: -90 to 90 deg"));
  EXPECT_TRUE(epw_fails("epw_unterminated_quote.epw", 6, 12,
                        "unterminated quoted field; expected a closing '\"' on this line"));
}

// Lookups (weather_series.h) on a typical year whose months come from different years.

TEST(WeatherLookup, TypicalYearIgnoresTheRowsYears) {
  UR_REQUIRE_THIRD_PARTY_DATA(gothenburg, kGothenburgEpw);
  // Gothenburg's COMMENTS 1: Jan=2017, Feb=2016, Aug=2007.
  const WeatherSeries series = read_epw(gothenburg);
  const WeatherRecord* january = find_record(series, 1, 31, 24);
  const WeatherRecord* february = find_record(series, 2, 1, 1);
  const WeatherRecord* august = find_record(series, 8, 15, 13);
  ASSERT_TRUE(january && february && august);
  EXPECT_EQ(january->year, 2017);
  EXPECT_DOUBLE_EQ(*january->air_temperature_C, 0.4);
  EXPECT_EQ(february->year, 2016);
  EXPECT_DOUBLE_EQ(*february->air_temperature_C, 0.6);
  EXPECT_EQ(august->year, 2007);
  EXPECT_DOUBLE_EQ(*august->global_horizontal_W_m2, 118);
  // A typical year has no February 29: a leap-year simulation gets February 28's hour.
  EXPECT_EQ(find_record(series, 2, 29, 7), find_record(series, 2, 28, 7));
  EXPECT_EQ(find_record(series, 13, 1, 1), nullptr);
  EXPECT_EQ(find_record(series, 1, 1, 25), nullptr);
}

TEST(WeatherLookup, HalfHourInterpolatesStateAndHoldsRadiation) {
  UR_REQUIRE_THIRD_PARTY_DATA(gothenburg, kGothenburgEpw);
  const WeatherSeries series = read_epw(gothenburg);
  // 12:30 on August 15 lies in hour 13, (12, 13]. Hour 12 ends at 16.0 C, RH 100 %, 7.7 m/s;
  // hour 13 at 17.0 C, RH 94 %, 7.2 m/s, pressure 99487 -> 99493 Pa; GHI 118, DNI 18, DHI 105.
  const auto at = weather_at(series, 8, 15, 12.5);
  ASSERT_TRUE(at);
  EXPECT_EQ(at->hour, 13);
  EXPECT_NEAR(*at->air_temperature_C, 16.5, 1e-12);
  EXPECT_NEAR(*at->relative_humidity_percent, 97.0, 1e-12);
  EXPECT_NEAR(*at->wind_speed_m_s, 7.45, 1e-12);
  EXPECT_NEAR(*at->pressure_Pa, 99490.0, 1e-9);
  EXPECT_NEAR(*at->dew_point_C, 16.0, 1e-12);
  EXPECT_NEAR(*at->wind_direction_deg, 160.0, 1e-12);
  EXPECT_DOUBLE_EQ(*at->global_horizontal_W_m2, 118);
  EXPECT_DOUBLE_EQ(*at->direct_normal_W_m2, 18);
  EXPECT_DOUBLE_EQ(*at->diffuse_horizontal_W_m2, 105);
  EXPECT_DOUBLE_EQ(*at->sky_longwave_W_m2, 390);

  // On the hour the state is the hour's own value; radiation likewise.
  const auto on_the_hour = weather_at(series, 8, 15, 13.0);
  ASSERT_TRUE(on_the_hour);
  EXPECT_EQ(on_the_hour->hour, 13);
  EXPECT_DOUBLE_EQ(*on_the_hour->air_temperature_C, 17.0);
}

TEST(WeatherLookup, InterpolationAcrossMonthsFromDifferentYears) {
  UR_REQUIRE_THIRD_PARTY_DATA(gothenburg, kGothenburgEpw);
  // 00:30 on February 1 (2016's row) interpolates from 24:00 on January 31 (2017's row):
  // 0.4 C -> 0.6 C, 245 deg -> 272 deg, 3.8 -> 3.5 m/s.
  const WeatherSeries series = read_epw(gothenburg);
  const auto at = weather_at(series, 2, 1, 0.5);
  ASSERT_TRUE(at);
  EXPECT_EQ(at->year, 2016);
  EXPECT_EQ(at->hour, 1);
  EXPECT_NEAR(*at->air_temperature_C, 0.5, 1e-12);
  EXPECT_NEAR(*at->wind_direction_deg, 258.5, 1e-12);
  EXPECT_NEAR(*at->wind_speed_m_s, 3.65, 1e-12);
  // Midnight is the end of the previous day's hour 24.
  const auto midnight = weather_at(series, 2, 1, 0.0);
  ASSERT_TRUE(midnight);
  EXPECT_EQ(midnight->month, 1);
  EXPECT_EQ(midnight->day, 31);
  EXPECT_EQ(midnight->hour, 24);
  // January 1 wraps to December 31 of the typical year: 3.0 C (Dec 31, 24) -> 6.5 C (Jan 1, 1).
  const auto new_year = weather_at(series, 1, 1, 0.25);
  ASSERT_TRUE(new_year);
  EXPECT_NEAR(*new_year->air_temperature_C, 3.0 + 0.25 * 3.5, 1e-12);
}

TEST(WeatherLookup, WindDirectionTakesTheShorterArcAndMissingValuesAreHeld) {
  WeatherSeries series;
  WeatherRecord a;
  a.year = 2001;
  a.month = 3;
  a.day = 1;
  a.hour = 10;
  a.wind_direction_deg = 350;
  a.air_temperature_C = 10;
  a.pressure_Pa = 100000;
  WeatherRecord b = a;
  b.hour = 11;
  b.wind_direction_deg = 10;
  b.air_temperature_C = 12;
  b.pressure_Pa.reset();
  series.records = {a, b};
  const auto at = weather_at(series, 3, 1, 10.5);
  ASSERT_TRUE(at);
  EXPECT_NEAR(*at->wind_direction_deg, 0.0, 1e-12);
  EXPECT_NEAR(*at->air_temperature_C, 11.0, 1e-12);
  EXPECT_FALSE(at->pressure_Pa);  // the hour's own value is missing
  const auto quarter = weather_at(series, 3, 1, 10.25);
  EXPECT_NEAR(*quarter->wind_direction_deg, 355.0, 1e-12);
  // The first hour has no previous record: its own values are held.
  const auto first = weather_at(series, 3, 1, 9.5);
  ASSERT_TRUE(first);
  EXPECT_DOUBLE_EQ(*first->air_temperature_C, 10.0);
  EXPECT_FALSE(weather_at(series, 3, 1, 12.5));
}

}  // namespace
}  // namespace urbanray::sky
