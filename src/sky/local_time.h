// Local civil date-times with an explicit UTC offset (docs/architecture.md: times are local
// standard time with their offset), read from and written as ISO 8601, and converted to the Julian
// day in UT that the solar position algorithm starts from.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace urbanray::sky {

struct LocalDateTime {
  int year = 2000;
  int month = 1;              // 1..12
  int day = 1;                // 1..days_in_month(year, month)
  int hour = 0;               // 0..23
  int minute = 0;             // 0..59
  double second = 0.0;        // [0, 60)
  double utc_offset_h = 0.0;  // local - UTC, in hours: -7 for "2003-10-17T12:30:30-07:00"
};

bool is_leap_year(int year);  // proleptic Gregorian
int days_in_month(int year, int month);

// Reads "YYYY-MM-DDTHH:MM[:SS[.fff]]" followed by "Z", "+HH:MM", "-HH:MM", "+HHMM" or "+HH".
// Without an offset, default_utc_offset_h is used (a scene's utc_offset_h); when that is empty
// too, the text is rejected. Throws urbanray::InputError naming the text and what was expected
// (calendar ranges including leap years, offsets -12..+14 h).
LocalDateTime parse_local_date_time(std::string_view text,
                                    std::optional<double> default_utc_offset_h = std::nullopt);

// Throws urbanray::InputError when a field is out of range; `what` prefixes the message.
void validate(const LocalDateTime& time, std::string_view what = "date-time");

// "2003-10-17T12:30:30-07:00"; fractional seconds are written to the millisecond when present.
std::string format_iso(const LocalDateTime& time);

// Julian day of a calendar date (Reda & Andreas 2004, eq. 4): day may carry the fraction of the
// day. Gregorian calendar from 1582-10-15 on, Julian calendar before (as in the paper).
double julian_day(int year, int month, double day);

// Julian day in UT (UT1 = UTC + delta_ut1_s) of a local date-time (Reda & Andreas 2004, eq. 4).
double julian_day_ut(const LocalDateTime& time, double delta_ut1_s = 0.0);

// Decimal year for the ΔT polynomials: year + (month - 0.5) / 12 (Espenak & Meeus 2006).
double decimal_year(const LocalDateTime& time);

// The local date-time `seconds` after local midnight starting `time`'s date (seconds may be
// negative or exceed a day: the date rolls over), keeping `time`'s UTC offset.
LocalDateTime local_midnight_plus(const LocalDateTime& time, double seconds);

}  // namespace urbanray::sky
