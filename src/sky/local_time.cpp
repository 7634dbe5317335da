#include "sky/local_time.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "core/input_error.h"

namespace urbanray::sky {
namespace {

constexpr const char* kExpectedForm =
    "expected YYYY-MM-DDTHH:MM[:SS] followed by Z or a UTC offset +HH:MM / -HH:MM, "
    "e.g. 2003-10-17T12:30:30-07:00";

[[noreturn]] void reject(std::string_view text, const std::string& what_is_wrong) {
  throw InputError("time \"" + std::string(text) + "\": " + what_is_wrong);
}

// A cursor over the text that reads fixed-width digit groups and separators.
class Reader {
 public:
  explicit Reader(std::string_view text) : text_(text) {}

  bool at_end() const { return position_ == text_.size(); }
  char peek() const { return at_end() ? '\0' : text_[position_]; }
  bool is_digit() const { return peek() >= '0' && peek() <= '9'; }

  int digits(int count, const char* field) {
    int value = 0;
    for (int i = 0; i < count; ++i) {
      if (!is_digit()) reject(text_, std::string("bad ") + field + "; " + kExpectedForm);
      value = value * 10 + (text_[position_++] - '0');
    }
    return value;
  }

  void expect(char separator, const char* after) {
    if (peek() != separator) {
      reject(text_,
             std::string("expected '") + separator + "' after the " + after + "; " + kExpectedForm);
    }
    ++position_;
  }

  bool accept(char c) {
    if (peek() != c) return false;
    ++position_;
    return true;
  }

 private:
  std::string_view text_;
  std::size_t position_ = 0;
};

// Days since 1970-01-01 of a proleptic Gregorian date (the usual era/day-of-era reduction).
long long days_from_civil(int year, int month, int day) {
  const long long y = static_cast<long long>(year) - (month <= 2 ? 1 : 0);
  const long long era = (y >= 0 ? y : y - 399) / 400;
  const long long year_of_era = y - era * 400;
  const long long shifted_month = month > 2 ? month - 3 : month + 9;
  const long long day_of_year = (153 * shifted_month + 2) / 5 + day - 1;
  const long long day_of_era =
      year_of_era * 365 + year_of_era / 4 - year_of_era / 100 + day_of_year;
  return era * 146097 + day_of_era - 719468;
}

void civil_from_days(long long days, int& year, int& month, int& day) {
  days += 719468;
  const long long era = (days >= 0 ? days : days - 146096) / 146097;
  const long long day_of_era = days - era * 146097;
  const long long year_of_era =
      (day_of_era - day_of_era / 1460 + day_of_era / 36524 - day_of_era / 146096) / 365;
  const long long day_of_year =
      day_of_era - (365 * year_of_era + year_of_era / 4 - year_of_era / 100);
  const long long shifted_month = (5 * day_of_year + 2) / 153;
  day = static_cast<int>(day_of_year - (153 * shifted_month + 2) / 5 + 1);
  month = static_cast<int>(shifted_month < 10 ? shifted_month + 3 : shifted_month - 9);
  year = static_cast<int>(year_of_era + era * 400 + (month <= 2 ? 1 : 0));
}

std::string range_message(const char* field, double value, const std::string& range) {
  char number[32];
  std::snprintf(number, sizeof number, "%g", value);
  return std::string(field) + " " + number + " out of range; expected " + range;
}

}  // namespace

bool is_leap_year(int year) { return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0; }

int days_in_month(int year, int month) {
  static constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  if (month < 1 || month > 12) return 0;
  return month == 2 && is_leap_year(year) ? 29 : kDays[month - 1];
}

void validate(const LocalDateTime& time, std::string_view what) {
  const auto fail = [&](const std::string& message) {
    throw InputError(std::string(what) + " " + format_iso(time) + ": " + message);
  };
  // Eq. 4 of Reda & Andreas switches to the Julian calendar before 1582-10-15, while the ranges
  // below are Gregorian: dates before the first whole Gregorian year are refused.
  if (time.year < 1583 || time.year > 9999) {
    fail(range_message("year", time.year, "1583..9999 (Gregorian calendar)"));
  }
  if (time.month < 1 || time.month > 12) fail(range_message("month", time.month, "1..12"));
  const int month_days = days_in_month(time.year, time.month);
  if (time.day < 1 || time.day > month_days) {
    std::string range = "1.." + std::to_string(month_days);
    if (time.month == 2) {
      range += is_leap_year(time.year) ? " (leap year)"
                                       : " (" + std::to_string(time.year) + " is not a leap year)";
    }
    fail(range_message("day", time.day, range));
  }
  if (time.hour < 0 || time.hour > 23) fail(range_message("hour", time.hour, "0..23"));
  if (time.minute < 0 || time.minute > 59) fail(range_message("minute", time.minute, "0..59"));
  if (!(time.second >= 0.0 && time.second < 60.0)) {
    fail(range_message("second", time.second, "0 <= second < 60"));
  }
  // -12 (Baker Island) to +14 (Line Islands) are the offsets in civil use.
  if (!(time.utc_offset_h >= -12.0 && time.utc_offset_h <= 14.0)) {
    fail(range_message("UTC offset", time.utc_offset_h, "-12..+14 hours"));
  }
}

LocalDateTime parse_local_date_time(std::string_view text,
                                    std::optional<double> default_utc_offset_h) {
  Reader reader(text);
  LocalDateTime time;
  time.year = reader.digits(4, "year");
  reader.expect('-', "year");
  time.month = reader.digits(2, "month");
  reader.expect('-', "month");
  time.day = reader.digits(2, "day");
  if (!reader.accept('T') && !reader.accept(' ')) {
    reject(text, std::string("expected 'T' between date and time; ") + kExpectedForm);
  }
  time.hour = reader.digits(2, "hour");
  reader.expect(':', "hour");
  time.minute = reader.digits(2, "minute");
  if (reader.accept(':')) {
    time.second = reader.digits(2, "second");
    if (reader.accept('.')) {
      double scale = 0.1;
      if (!reader.is_digit()) reject(text, std::string("bad fraction of second; ") + kExpectedForm);
      while (reader.is_digit()) {
        time.second += scale * reader.digits(1, "fraction of second");
        scale *= 0.1;
      }
    }
  }
  if (reader.at_end()) {
    if (!default_utc_offset_h) {
      reject(text, std::string("no UTC offset; ") + kExpectedForm);
    }
    time.utc_offset_h = *default_utc_offset_h;
  } else if (reader.accept('Z') || reader.accept('z')) {
    time.utc_offset_h = 0.0;
  } else {
    const char sign = reader.peek();
    if (!reader.accept('+') && !reader.accept('-')) {
      reject(text, std::string("unexpected text after the time; ") + kExpectedForm);
    }
    const int hours = reader.digits(2, "UTC offset hours");
    int minutes = 0;
    if (reader.accept(':') || reader.is_digit()) minutes = reader.digits(2, "UTC offset minutes");
    if (minutes > 59) reject(text, range_message("UTC offset minutes", minutes, "0..59"));
    time.utc_offset_h = (sign == '-' ? -1.0 : 1.0) * (hours + minutes / 60.0);
  }
  if (!reader.at_end())
    reject(text, std::string("unexpected text after the offset; ") + kExpectedForm);
  validate(time, "time \"" + std::string(text) + "\" read as");
  return time;
}

std::string format_iso(const LocalDateTime& time) {
  char seconds[16];
  const double whole = std::floor(time.second);
  if (time.second == whole) {
    std::snprintf(seconds, sizeof seconds, "%02d", static_cast<int>(whole));
  } else {
    std::snprintf(seconds, sizeof seconds, "%06.3f", time.second);
  }
  const long offset_minutes = std::lround(std::fabs(time.utc_offset_h) * 60.0);
  char text[96];
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%s%c%02ld:%02ld", time.year,
                time.month, time.day, time.hour, time.minute, seconds,
                time.utc_offset_h < 0.0 ? '-' : '+', offset_minutes / 60, offset_minutes % 60);
  return text;
}

double julian_day(int year, int month, double day) {
  // Reda & Andreas (2004), eq. 4: January and February count as months 13 and 14 of the
  // previous year; B corrects for the Gregorian reform (zero in the Julian calendar, before
  // 1582-10-15, i.e. JD < 2299160).
  int y = year;
  int m = month;
  if (m < 3) {
    y -= 1;
    m += 12;
  }
  const double jd =
      std::trunc(365.25 * (y + 4716.0)) + std::trunc(30.6001 * (m + 1.0)) + day - 1524.5;
  if (jd > 2299160.0) {
    const double a = std::trunc(y / 100.0);
    return jd + 2.0 - a + std::trunc(a / 4.0);
  }
  return jd;
}

double julian_day_ut(const LocalDateTime& time, double delta_ut1_s) {
  // The local clock runs utc_offset_h ahead of UTC; UT1 = UTC + ΔUT1 (eq. 4's "D" is the day
  // of month with the UT time of day as its fraction).
  const double seconds_of_day = time.hour * 3600.0 + time.minute * 60.0 + time.second -
                                time.utc_offset_h * 3600.0 + delta_ut1_s;
  return julian_day(time.year, time.month, time.day + seconds_of_day / 86400.0);
}

double decimal_year(const LocalDateTime& time) { return time.year + (time.month - 0.5) / 12.0; }

LocalDateTime local_midnight_plus(const LocalDateTime& time, double seconds) {
  const double whole_days = std::floor(seconds / 86400.0);
  double rest = seconds - whole_days * 86400.0;  // [0, 86400)
  long long days =
      days_from_civil(time.year, time.month, time.day) + static_cast<long long>(whole_days);
  if (rest >= 86400.0) {  // rounding at the top of the day
    rest -= 86400.0;
    ++days;
  }
  LocalDateTime result;
  civil_from_days(days, result.year, result.month, result.day);
  result.hour = static_cast<int>(rest / 3600.0);
  rest -= result.hour * 3600.0;
  result.minute = static_cast<int>(rest / 60.0);
  result.second = rest - result.minute * 60.0;
  result.utc_offset_h = time.utc_offset_h;
  return result;
}

}  // namespace urbanray::sky
