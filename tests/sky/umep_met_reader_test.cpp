// UMEP met files: a third-party Gothenburg file end to end, the hour and direct-normal decisions
// checked against the sun, a fixture of our own (leap day, missing codes, kPa), every error.
#include <gtest/gtest.h>

#include "input_error_assertions.h"

#include <cmath>
#include <filesystem>
#include <functional>
#include <numbers>
#include <string>

#include "core/input_error.h"
#include "sky/umep_met_reader.h"
#include "sky/weather_series.h"
#include "support/third_party_data.h"

namespace urbanray::sky {
namespace {

const std::filesystem::path kFixtures = std::filesystem::path(URBANRAY_TEST_DATA_DIR) / "sky";

// A UMEP met file of Gustav Adolfs torg, relative to the third-party data folder
// (support/third_party_data.h).
std::string met_file(const std::string& date) {
  return "measurements/gothenburg/gustav_adolfs/MetFile_" + date + ".txt";
}

::testing::AssertionResult umep_fails(const std::string& fixture, int line, int column,
                                      const std::string& text) {
  return testing::fails_with([&] { read_umep_met(kFixtures / fixture, 1.0); }, line, column, text);
}

TEST(UmepMetReader, GothenburgJuly26EndToEnd) {
  UR_REQUIRE_THIRD_PARTY_DATA(path, met_file("20060726"));
  const WeatherSeries series = read_umep_met(path, 1.0);
  EXPECT_EQ(series.source, path.string());
  ASSERT_EQ(series.records.size(), 24u);
  EXPECT_DOUBLE_EQ(*series.site.utc_offset_h, 1.0);
  EXPECT_FALSE(series.site.latitude_deg);
  EXPECT_FALSE(series.site.longitude_deg);

  // Line 2: 2006 207 0 7 ... Wind -999, RH 91.00, Td 20.50, press -999, Kdn 0.00, ldown -999,
  // Kdiff 0.00, Kdir 0.00, Wd -999. Day 207 of 2006 is July 26; it=0 is the hour (0, 1].
  const WeatherRecord& first = series.records.front();
  EXPECT_EQ(first.year, 2006);
  EXPECT_EQ(first.month, 7);
  EXPECT_EQ(first.day, 26);
  EXPECT_EQ(first.hour, 1);
  EXPECT_EQ(first.minute, 0);
  EXPECT_EQ(first.where.line, 2);
  EXPECT_DOUBLE_EQ(*first.relative_humidity_percent, 91);
  EXPECT_DOUBLE_EQ(*first.air_temperature_C, 20.5);
  EXPECT_DOUBLE_EQ(*first.global_horizontal_W_m2, 0);
  EXPECT_DOUBLE_EQ(*first.diffuse_horizontal_W_m2, 0);
  EXPECT_DOUBLE_EQ(*first.direct_normal_W_m2, 0);
  EXPECT_FALSE(first.wind_speed_m_s);
  EXPECT_FALSE(first.pressure_Pa);
  EXPECT_FALSE(first.sky_longwave_W_m2);
  EXPECT_FALSE(first.wind_direction_deg);
  EXPECT_FALSE(first.dew_point_C);

  // Line 25: 2006 207 23 7 ... RH 71.00, Td 22.70: the hour (23, 24].
  const WeatherRecord& last = series.records.back();
  EXPECT_EQ(last.day, 26);
  EXPECT_EQ(last.hour, 24);
  EXPECT_EQ(last.where.line, 25);
  EXPECT_DOUBLE_EQ(*last.relative_humidity_percent, 71);
  EXPECT_DOUBLE_EQ(*last.air_temperature_C, 22.7);

  // it=12: Kdn 766.10, Kdiff 131.70, Kdir 808.70 -> the hour (12, 13].
  const WeatherRecord* noon = find_record(series, 7, 26, 13);
  ASSERT_NE(noon, nullptr);
  EXPECT_DOUBLE_EQ(*noon->global_horizontal_W_m2, 766.1);
  EXPECT_DOUBLE_EQ(*noon->diffuse_horizontal_W_m2, 131.7);
  EXPECT_DOUBLE_EQ(*noon->direct_normal_W_m2, 808.7);
}

// Solar altitude from Spencer's (1971) Fourier series for declination and the equation of
// time (Iqbal 1983, "An Introduction to Solar Radiation", eqs. 1.3.1 and 1.4.1), about 0.1 deg
// accurate: enough to tell which half-hour a row's sun belongs to.
double solar_altitude_deg(int day_of_year, double local_standard_hour, double latitude_deg,
                          double longitude_deg, double utc_offset_h) {
  const double pi = std::numbers::pi;
  const double g = 2 * pi * (day_of_year - 1) / 365.0;
  const double declination = 0.006918 - 0.399912 * std::cos(g) + 0.070257 * std::sin(g) -
                             0.006758 * std::cos(2 * g) + 0.000907 * std::sin(2 * g) -
                             0.002697 * std::cos(3 * g) + 0.00148 * std::sin(3 * g);
  const double equation_of_time_min =
      229.18 * (0.000075 + 0.001868 * std::cos(g) - 0.032077 * std::sin(g) -
                0.014615 * std::cos(2 * g) - 0.040849 * std::sin(2 * g));
  const double solar_time_h = local_standard_hour + equation_of_time_min / 60.0 +
                              (longitude_deg - 15.0 * utc_offset_h) / 15.0;
  const double hour_angle = (solar_time_h - 12.0) * pi / 12.0;
  const double latitude = latitude_deg * pi / 180.0;
  const double sin_altitude = std::sin(latitude) * std::sin(declination) +
                              std::cos(latitude) * std::cos(declination) * std::cos(hour_angle);
  return std::asin(sin_altitude) * 180.0 / pi;
}

TEST(UmepMetReader, DirectIsNormalAndTheSunIsAtTheHoursMiddle) {
  // If Kdir is direct normal and the record covers (hour-1, hour], then global = diffuse +
  // direct * sin(altitude at hour-0.5) on every sunny row (Gustav Adolfs torg, 57.707 N,
  // 11.967 E, UTC+1). 2 % of global + 3 W/m2 allows for the 0.1-deg solar formula and the
  // one-decimal values.
  const int days[] = {284, 207, 213};
  const char* dates[] = {"20051011", "20060726", "20060801"};
  UR_REQUIRE_THIRD_PARTY_DATA(october_11, met_file(dates[0]));
  UR_REQUIRE_THIRD_PARTY_DATA(july_26, met_file(dates[1]));
  UR_REQUIRE_THIRD_PARTY_DATA(august_1, met_file(dates[2]));
  const std::filesystem::path paths[] = {october_11, july_26, august_1};
  int sunny_rows = 0;
  double squares_middle = 0;
  double squares_other[3] = {0, 0, 0};
  for (int f = 0; f < 3; ++f) {
    const WeatherSeries series = read_umep_met(paths[f], 1.0);
    for (const WeatherRecord& r : series.records) {
      if (*r.direct_normal_W_m2 < 50) continue;
      ++sunny_rows;
      const double global = *r.global_horizontal_W_m2;
      const double middle = solar_altitude_deg(days[f], r.hour - 0.5, 57.707, 11.967, 1.0);
      const double closure = *r.diffuse_horizontal_W_m2 +
                             *r.direct_normal_W_m2 * std::sin(middle * std::numbers::pi / 180);
      EXPECT_NEAR(closure, global, 0.02 * global + 3.0) << dates[f] << " hour " << r.hour;
      // The other readings of row hour it: the sun at it+1 (the record's end), at it (the
      // label as an instant), or at it-0.5 (SUEWS's documented end-of-period stamp: (it-1, it]).
      const int it = r.hour - 1;
      for (int k = 0; k < 3; ++k) {
        const double hour = k == 0 ? it + 1.0 : k == 1 ? it : it - 0.5;
        const double other = solar_altitude_deg(days[f], hour, 57.707, 11.967, 1.0);
        const double residual = *r.diffuse_horizontal_W_m2 +
                                *r.direct_normal_W_m2 * std::sin(other * std::numbers::pi / 180) -
                                global;
        squares_other[k] += residual * residual;
      }
      squares_middle += (closure - global) * (closure - global);
    }
  }
  // Over all sunny rows the hour's middle fits several times better than either alternative.
  const double rms_middle = std::sqrt(squares_middle / sunny_rows);
  EXPECT_LT(rms_middle, 5.0);
  for (int k = 0; k < 3; ++k) {
    EXPECT_GT(std::sqrt(squares_other[k] / sunny_rows), 4 * rms_middle) << "alternative " << k;
  }
  EXPECT_GE(sunny_rows, 30);
}

TEST(UmepMetReader, FixtureLeapDayMissingCodesAndKilopascals) {
  const WeatherSeries series = read_umep_met(kFixtures / "umep_valid.txt", -5.0);
  ASSERT_EQ(series.records.size(), 3u);
  EXPECT_DOUBLE_EQ(*series.site.utc_offset_h, -5.0);
  // Day 60 of the leap year 2008 is February 29.
  const WeatherRecord& first = series.records[0];
  EXPECT_EQ(first.month, 2);
  EXPECT_EQ(first.day, 29);
  EXPECT_EQ(first.hour, 1);
  EXPECT_DOUBLE_EQ(*first.pressure_Pa, 101300);  // 101.30 kPa
  EXPECT_DOUBLE_EQ(*first.wind_speed_m_s, 2.5);
  EXPECT_DOUBLE_EQ(*first.wind_direction_deg, 270);
  EXPECT_DOUBLE_EQ(*first.relative_humidity_percent, 80);
  EXPECT_DOUBLE_EQ(*first.air_temperature_C, 10);
  EXPECT_DOUBLE_EQ(*first.sky_longwave_W_m2, 310);
  const WeatherRecord& missing = series.records[1];
  EXPECT_FALSE(missing.relative_humidity_percent);
  EXPECT_FALSE(missing.air_temperature_C);  // "-999" without decimals is missing too
  EXPECT_FALSE(missing.pressure_Pa);
  EXPECT_FALSE(missing.global_horizontal_W_m2);
  const WeatherRecord* noon = find_record(series, 2, 29, 13);
  ASSERT_NE(noon, nullptr);
  EXPECT_DOUBLE_EQ(*noon->global_horizontal_W_m2, 500);
  EXPECT_DOUBLE_EQ(*noon->diffuse_horizontal_W_m2, 100);
  EXPECT_DOUBLE_EQ(*noon->direct_normal_W_m2, 800);
}

TEST(UmepMetReaderErrors, MissingFile) {
  const auto path = kFixtures / "no_such_met_file.txt";
  try {
    read_umep_met(path, 1.0);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.location().path, path.string());
    EXPECT_EQ(error.message(), "cannot read the UMEP met file: no such file or no permission");
  }
}

TEST(UmepMetReaderErrors, EachNamesItsLineAndColumn) {
  EXPECT_TRUE(
      umep_fails("umep_wrong_field_count.txt", 3, 0, "UMEP met row: expected 24 fields, got 23"));
  EXPECT_TRUE(umep_fails("umep_negative_kdn.txt", 4, 81,
                         "column 15 (Kdn, W/m2): -3.5 is negative; expected 0 to 2000, or -999 for "
                         "missing"));
  EXPECT_TRUE(umep_fails("umep_rh_120.txt", 2, 57,
                         "column 11 (RH, %): 120 is out of range; expected 0 to 100, or -999 for "
                         "missing"));
  EXPECT_TRUE(umep_fails("umep_bad_day.txt", 2, 6,
                         "column 2 (id): 366 is out of range for 2007; expected 1 to 365"));
  EXPECT_TRUE(
      umep_fails("umep_bad_hour.txt", 2, 9, "column 3 (it): 24 is out of range; expected 0 to 23"));
  EXPECT_TRUE(umep_fails("umep_pressure_hpa.txt", 2, 69,
                         "column 13 (press, kPa): 1013 is out of range; expected 30 to 110"));
  EXPECT_TRUE(umep_fails("umep_no_header.txt", 1, 1,
                         "expected the UMEP met header line, starting with '%'"));
  EXPECT_TRUE(
      umep_fails("umep_duplicate_hour.txt", 3, 0,
                 "a second row for hour it=5 of day 60; only hourly UMEP met files are read"));
}

}  // namespace
}  // namespace urbanray::sky
