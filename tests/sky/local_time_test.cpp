#include "sky/local_time.h"

#include <gtest/gtest.h>

#include <string>

#include "core/input_error.h"
#include "sky/delta_t.h"

namespace urbanray::sky {
namespace {

// The message of the InputError that parsing `text` throws ("" when it does not throw).
std::string parse_error(const std::string& text) {
  try {
    parse_local_date_time(text);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(LocalTime, ParsesTheSpaExample) {
  const auto time = parse_local_date_time("2003-10-17T12:30:30-07:00");
  EXPECT_EQ(time.year, 2003);
  EXPECT_EQ(time.month, 10);
  EXPECT_EQ(time.day, 17);
  EXPECT_EQ(time.hour, 12);
  EXPECT_EQ(time.minute, 30);
  EXPECT_DOUBLE_EQ(time.second, 30.0);
  EXPECT_DOUBLE_EQ(time.utc_offset_h, -7.0);
  EXPECT_EQ(format_iso(time), "2003-10-17T12:30:30-07:00");
}

TEST(LocalTime, ParsesZuluOffsetsWithMinutesAndNoSeconds) {
  EXPECT_DOUBLE_EQ(parse_local_date_time("2024-06-21T12:00:00Z").utc_offset_h, 0.0);
  EXPECT_DOUBLE_EQ(parse_local_date_time("2024-06-21T12:00+01:00").utc_offset_h, 1.0);
  EXPECT_DOUBLE_EQ(parse_local_date_time("2024-06-21T12:00+0545").utc_offset_h, 5.75);
  EXPECT_DOUBLE_EQ(parse_local_date_time("2024-06-21T12:00-03:30").utc_offset_h, -3.5);
  EXPECT_DOUBLE_EQ(parse_local_date_time("2024-06-21T12:00+14:00").utc_offset_h, 14.0);
  EXPECT_DOUBLE_EQ(parse_local_date_time("2024-06-21T12:00-12:00").utc_offset_h, -12.0);
  const auto no_seconds = parse_local_date_time("2024-06-21T07:05+01:00");
  EXPECT_EQ(no_seconds.minute, 5);
  EXPECT_DOUBLE_EQ(no_seconds.second, 0.0);
  EXPECT_EQ(format_iso(no_seconds), "2024-06-21T07:05:00+01:00");
  const auto fraction = parse_local_date_time("2024-06-21T07:05:09.25Z");
  EXPECT_DOUBLE_EQ(fraction.second, 9.25);
  EXPECT_EQ(format_iso(fraction), "2024-06-21T07:05:09.250+00:00");
  EXPECT_EQ(format_iso(parse_local_date_time("2024-06-21T12:00+05:45")),
            "2024-06-21T12:00:00+05:45");
}

TEST(LocalTime, UsesTheDefaultOffsetOnlyWhenTheTextHasNone) {
  EXPECT_DOUBLE_EQ(parse_local_date_time("2003-07-30T00:00", 2.0).utc_offset_h, 2.0);
  EXPECT_DOUBLE_EQ(parse_local_date_time("2003-07-30T00:00-05:00", 2.0).utc_offset_h, -5.0);
  EXPECT_NE(parse_error("2003-07-30T00:00").find("no UTC offset"), std::string::npos);
}

TEST(LocalTime, AcceptsLeapDaysOfLeapYearsOnly) {
  EXPECT_EQ(parse_local_date_time("2024-02-29T12:00:00+01:00").day, 29);
  EXPECT_EQ(parse_local_date_time("2000-02-29T12:00:00Z").day, 29);  // divisible by 400
  const std::string not_leap = parse_error("2023-02-29T12:00:00Z");
  EXPECT_NE(not_leap.find("day 29 out of range; expected 1..28 (2023 is not a leap year)"),
            std::string::npos)
      << not_leap;
  EXPECT_NE(parse_error("1900-02-29T12:00:00Z").find("1900 is not a leap year"),
            std::string::npos);  // divisible by 100, not by 400
  EXPECT_TRUE(is_leap_year(2024));
  EXPECT_FALSE(is_leap_year(2100));
  EXPECT_EQ(days_in_month(2024, 2), 29);
  EXPECT_EQ(days_in_month(2023, 4), 30);
}

TEST(LocalTime, RejectsOutOfRangeFieldsWithTheRange) {
  struct Case {
    const char* text;
    const char* message;
  };
  const Case cases[] = {
      {"2003-13-17T12:30:30Z", "month 13 out of range; expected 1..12"},
      {"2003-00-17T12:30:30Z", "month 0 out of range"},
      {"2003-04-31T12:30:30Z", "day 31 out of range; expected 1..30"},
      {"2003-01-00T12:30:30Z", "day 0 out of range; expected 1..31"},
      {"2003-10-17T24:00:00Z", "hour 24 out of range; expected 0..23"},
      {"2003-10-17T12:60:00Z", "minute 60 out of range"},
      {"2003-10-17T12:30:60Z", "second 60 out of range"},
      {"2003-10-17T12:30:30+15:00", "UTC offset 15 out of range; expected -12..+14 hours"},
      {"2003-10-17T12:30:30-13:00", "UTC offset -13 out of range"},
      {"2003-10-17T12:30:30+05:75", "UTC offset minutes 75 out of range"},
      {"1500-10-17T12:30:30Z", "year 1500 out of range; expected 1583..9999"},
  };
  for (const auto& c : cases) {
    const std::string message = parse_error(c.text);
    EXPECT_NE(message.find(c.message), std::string::npos) << c.text << " -> " << message;
    EXPECT_NE(message.find(c.text), std::string::npos) << "names the text: " << message;
  }
}

TEST(LocalTime, RejectsMalformedTextSayingWhatIsExpected) {
  for (const char* text :
       {"", "2003", "2003-10-17", "2003/10/17T12:30Z", "2003-10-17T12", "2003-10-17T1230Z",
        "2003-10-17T12:30:30 -07:00", "2003-10-17T12:30:30-07:00x", "2003-10-17T12:30:30.Z",
        "x003-10-17T12:30Z"}) {
    const std::string message = parse_error(text);
    EXPECT_NE(message.find("expected"), std::string::npos) << '"' << text << "\" -> " << message;
  }
}

TEST(LocalTime, JulianDaysOfTheSpaPaper) {
  // Reda & Andreas (2004), Table A4.1 (Julian calendar before 1582-10-15).
  EXPECT_DOUBLE_EQ(julian_day(2000, 1, 1.5), 2451545.0);
  EXPECT_DOUBLE_EQ(julian_day(1999, 1, 1.0), 2451179.5);
  EXPECT_DOUBLE_EQ(julian_day(1987, 1, 27.0), 2446822.5);
  EXPECT_DOUBLE_EQ(julian_day(1987, 6, 19.5), 2446966.0);
  EXPECT_DOUBLE_EQ(julian_day(1988, 1, 27.0), 2447187.5);
  EXPECT_DOUBLE_EQ(julian_day(1988, 6, 19.5), 2447332.0);
  EXPECT_DOUBLE_EQ(julian_day(1900, 1, 1.0), 2415020.5);
  EXPECT_DOUBLE_EQ(julian_day(1600, 1, 1.0), 2305447.5);
  EXPECT_DOUBLE_EQ(julian_day(1600, 12, 31.0), 2305812.5);
  EXPECT_NEAR(julian_day(837, 4, 10.3), 2026871.8, 1e-6);
  EXPECT_DOUBLE_EQ(julian_day(-123, 12, 31.0), 1676496.5);
  EXPECT_DOUBLE_EQ(julian_day(-122, 1, 1.0), 1676497.5);
  EXPECT_DOUBLE_EQ(julian_day(-1000, 7, 12.5), 1356001.0);
  EXPECT_DOUBLE_EQ(julian_day(-1000, 2, 29.0), 1355866.5);
  EXPECT_NEAR(julian_day(-1001, 8, 17.9), 1355671.4, 1e-6);
  EXPECT_DOUBLE_EQ(julian_day(-4712, 1, 1.5), 0.0);
}

TEST(LocalTime, JulianDayInUtOfALocalTime) {
  // The SPA example: 12:30:30 at UTC-7 is 19:30:30 UT; the paper gives JD = 2452930.312847.
  const double jd = julian_day_ut(parse_local_date_time("2003-10-17T12:30:30-07:00"));
  EXPECT_NEAR(jd, 2452930.312847, 0.5e-6);
  // Leap day: 2024-01-01 0 UT is JD 2460310.5; 31 + 28 days later is 2024-02-29.
  EXPECT_DOUBLE_EQ(julian_day_ut(parse_local_date_time("2024-02-29T13:00:00+01:00")),
                   2460310.5 + 59.0 + 0.5);
  // The same instant written with two offsets is one Julian day.
  EXPECT_NEAR(julian_day_ut(parse_local_date_time("2024-03-01T00:30:00+12:00")),
              julian_day_ut(parse_local_date_time("2024-02-29T01:30:00-11:00")), 1e-9);
}

TEST(LocalTime, AddsSecondsAcrossDaysMonthsAndYears) {
  const auto base = parse_local_date_time("2024-02-28T15:00:00+12:00");
  EXPECT_EQ(format_iso(local_midnight_plus(base, 86400.0 + 6 * 3600.0 + 83.0)),
            "2024-02-29T06:01:23+12:00");
  EXPECT_EQ(format_iso(local_midnight_plus(base, 2 * 86400.0)), "2024-03-01T00:00:00+12:00");
  EXPECT_EQ(format_iso(local_midnight_plus(base, -1.0)), "2024-02-27T23:59:59+12:00");
  const auto new_year = parse_local_date_time("2023-12-31T00:00:00Z");
  EXPECT_EQ(format_iso(local_midnight_plus(new_year, 86400.0)), "2024-01-01T00:00:00+00:00");
}

TEST(DeltaT, PublishedValues) {
  // Espenak & Meeus (2006) with the observed values they fit (their table of ΔT): 2000.0
  // 63.83 s (polynomial 63.86), 2005.0 64.69 s, 1990.0 56.86 s, 1950.0 29.15 s, 1900.0 -2.7 s.
  EXPECT_NEAR(delta_t_s(2000.0), 63.86, 0.1);
  EXPECT_NEAR(delta_t_s(2005.0), 64.69, 0.1);
  EXPECT_NEAR(delta_t_s(1990.0), 56.86, 0.1);
  EXPECT_NEAR(delta_t_s(1950.0), 29.15, 0.2);
  EXPECT_NEAR(delta_t_s(1900.0), -2.7, 0.2);
  // The SPA example's 2003.79 lies between the observed 64.47 (2003.0) and 64.69 (2005.0).
  const double y2003 = decimal_year(parse_local_date_time("2003-10-17T12:30:30-07:00"));
  EXPECT_NEAR(y2003, 2003.0 + 9.5 / 12.0, 1e-12);
  EXPECT_GT(delta_t_s(y2003), 64.3);
  EXPECT_LT(delta_t_s(y2003), 64.8);
}

TEST(DeltaT, ContinuousAcrossIntervalBoundaries) {
  // The expressions are fitted to join; the largest published step is ~1 s (at 1600 and 2050
  // the fits meet within a few seconds).
  for (const double year : {1600.0, 1700.0, 1800.0, 1860.0, 1900.0, 1920.0, 1941.0, 1961.0, 1986.0,
                            2005.0, 2050.0, 2150.0}) {
    EXPECT_NEAR(delta_t_s(year - 1e-6), delta_t_s(year), 1.0) << year;
  }
}

TEST(DeltaT, RefusesYearsOutsideTheExpressions) {
  EXPECT_THROW(delta_t_s(-2500.0), InputError);
  EXPECT_THROW(delta_t_s(3500.0), InputError);
  EXPECT_NO_THROW(delta_t_s(kDeltaTFirstYear));
  EXPECT_NO_THROW(delta_t_s(kDeltaTLastYear));
}

}  // namespace
}  // namespace urbanray::sky
