// Decisions on the UMEP met format, and why.
//
// Kdir is direct NORMAL irradiance. SOLWEIG (Lindberg, Holmer & Thorsson 2008, Int. J.
// Biometeorol. 52:697-713) takes its direct shortwave I on a surface normal to the beam and
// puts I sin(solar altitude) on the ground. The Gustav Adolfs torg files (README "Test data")
// agree: on 2006-07-26 (day 207) row it=12 holds Kdn 766.1, Kdiff 131.7, Kdir 808.7 W/m2; Kdiff +
// Kdir = 940 W/m2 would exceed the global value, while Kdn = Kdiff + Kdir sin(h) holds for h = 51.7
// deg, the sun's altitude at 12:30 local standard time there (51.9 deg at 57.7 N, 12.0 E). The same
// closure holds on every sunny row of the three files.
//
// Row hour `it` labels the hour that begins then. The same closure, row by row, gives the
// altitude of the sun at it+0.5 h (within 0.2 deg from 6 to 26 deg and 0 to 52 deg in
// October and July), not at it h or it-0.5 h (several degrees off): the row's radiation is
// the mean over [it, it+1) local standard time (UTC+1 for Gothenburg). SUEWS documents its
// time stamps as the end of the averaging period, but these SOLWEIG files are not written
// that way; the data decide. So row it maps to the EPW-style hour it+1, covering (it, it+1];
// row it=23 is hour 24 of the same day. The files' imin (10, 7 and 1 in the three files,
// constant within each) matches no minute of the radiation's timing, so it is ignored.
//
// press is in kPa (SUEWS forcing-file documentation); a value outside 30-110 kPa is refused
// rather than guessed at (a file in hPa would give ~1013).
#include "sky/umep_met_reader.h"

#include <array>
#include <cmath>
#include <optional>
#include <string>

#include "core/input_error.h"
#include "core/number_format.h"
#include "core/number_parsing.h"
#include "core/text_file.h"
#include "sky/local_time.h"
#include "sky/weather_text.h"

namespace urbanray::sky {
namespace {

using detail::TextLine;
using detail::TextWord;

constexpr std::size_t kColumns = 24;
constexpr double kMissing = -999.0;

constexpr std::array<const char*, kColumns> kColumnNames = {
    "iy",    "id",   "it",  "imin", "Q*",     "QH",    "QE",   "Qs",
    "Qf",    "Wind", "RH",  "Td",   "press",  "rain",  "Kdn",  "snow",
    "ldown", "fcld", "wuh", "xsmd", "lai_hr", "Kdiff", "Kdir", "Wd"};

class UmepParser {
 public:
  UmepParser(const std::filesystem::path& path, double utc_offset_h)
      : path_(path.string()), utc_offset_h_(utc_offset_h) {}

  WeatherSeries parse(std::string_view text) {
    WeatherSeries series;
    series.source = path_;
    series.site.utc_offset_h = utc_offset_h_;
    const std::vector<TextLine> lines = detail::split_lines(text);
    if (lines.empty() || detail::split_words(lines.front().text).empty() ||
        detail::split_words(lines.front().text).front().text.front() != '%') {
      throw InputError(FileLocation{path_, 1, 1},
                       "expected the UMEP met header line, starting with '%' (%iy id it imin "
                       "Q* QH QE Qs Qf Wind RH Td press rain Kdn snow ldown fcld wuh xsmd lai_hr "
                       "Kdiff Kdir Wd)");
    }
    for (std::size_t i = 1; i < lines.size(); ++i) {
      const std::vector<TextWord> words = detail::split_words(lines[i].text);
      if (words.empty()) continue;  // blank lines carry nothing
      WeatherRecord record = parse_row(lines[i], words);
      if (!series.records.empty()) {
        const WeatherRecord& last = series.records.back();
        if (last.year == record.year && last.month == record.month && last.day == record.day &&
            last.hour == record.hour) {
          throw InputError(record.where,
                           "a second row for hour it=" + std::to_string(record.hour - 1) +
                               " of day " + std::string(words[1].text) +
                               "; only hourly UMEP met files are read (one row per hour)");
        }
      }
      series.records.push_back(std::move(record));
    }
    if (series.records.empty()) {
      throw InputError(FileLocation{path_, lines.back().number, 0},
                       "no data rows after the header line; expected one row of 24 columns per "
                       "hour");
    }
    return series;
  }

 private:
  FileLocation at(int line, int column) const { return FileLocation{path_, line, column}; }

  double number(const TextLine& line, const TextWord& word, std::size_t index) const {
    const auto value = parse_finite_double(word.text);
    if (!value) {
      throw InputError(at(line.number, word.column),
                       "column " + std::to_string(index + 1) + " (" + kColumnNames[index] +
                           "): expected a number, got '" + std::string(word.text) + "'");
    }
    return *value;
  }

  int whole(const TextLine& line, const TextWord& word, std::size_t index, int low, int high,
            const std::string& context = {}) const {
    const auto value = parse_int(word.text);
    const std::string head =
        "column " + std::to_string(index + 1) + " (" + kColumnNames[index] + "): ";
    if (!value) {
      throw InputError(at(line.number, word.column),
                       head + "expected a whole number, got '" + std::string(word.text) + "'");
    }
    if (*value < low || *value > high) {
      throw InputError(at(line.number, word.column),
                       head + std::to_string(*value) + " is out of range" + context +
                           "; expected " + std::to_string(low) + " to " + std::to_string(high));
    }
    return *value;
  }

  // A value in [low, high] (after `scale`), or nullopt for the missing code -999.
  std::optional<double> value(const TextLine& line, const std::vector<TextWord>& words,
                              std::size_t index, const char* unit, double low, double high,
                              double scale = 1.0) const {
    const double raw = number(line, words[index], index);
    if (std::abs(raw - kMissing) < 1e-9) return std::nullopt;
    if (raw < low || raw > high) {
      const std::string what = low == 0 && raw < 0 ? " is negative" : " is out of range";
      throw InputError(at(line.number, words[index].column),
                       "column " + std::to_string(index + 1) + " (" + kColumnNames[index] + ", " +
                           unit + "): " + format_number(raw) + what + "; expected " +
                           format_number(low) + " to " + format_number(high) +
                           ", or -999 for missing");
    }
    return raw * scale;
  }

  WeatherRecord parse_row(const TextLine& line, const std::vector<TextWord>& words) const {
    if (words.size() != kColumns) {
      throw InputError(at(line.number, 0),
                       "UMEP met row: expected 24 fields, got " + std::to_string(words.size()));
    }
    WeatherRecord record;
    record.where = at(line.number, 0);
    record.year = whole(line, words[0], 0, 1, 9999);
    const int days = is_leap_year(record.year) ? 366 : 365;
    const int day_of_year =
        whole(line, words[1], 1, 1, days, " for " + std::to_string(record.year));
    const int it = whole(line, words[2], 2, 0, 23);
    whole(line, words[3], 3, 0, 59);  // imin: checked, not used (see the top of this file)
    int month = 1;
    int day = day_of_year;
    while (day > days_in_month(record.year, month)) {
      day -= days_in_month(record.year, month);
      ++month;
    }
    record.month = month;
    record.day = day;
    record.hour = it + 1;
    record.minute = 0;
    // Every column must be a number, also those not kept.
    for (std::size_t i = 4; i < kColumns; ++i) number(line, words[i], i);

    constexpr double kMaxIrradiance = 2000;  // as for EPW: above any real surface value
    record.wind_speed_m_s = value(line, words, 9, "m/s", 0, 40);
    record.relative_humidity_percent = value(line, words, 10, "%", 0, 100);
    record.air_temperature_C = value(line, words, 11, "C", -70, 70);
    record.pressure_Pa = value(line, words, 12, "kPa", 30, 110, 1000.0);
    record.global_horizontal_W_m2 = value(line, words, 14, "W/m2", 0, kMaxIrradiance);
    record.sky_longwave_W_m2 = value(line, words, 16, "W/m2", 0, kMaxIrradiance);
    // fcld, the cloud fraction 0..1, as tenths of opaque sky cover (EPW's unit).
    record.opaque_sky_cover_tenths = value(line, words, 17, "fraction", 0, 1, 10.0);
    record.diffuse_horizontal_W_m2 = value(line, words, 21, "W/m2", 0, kMaxIrradiance);
    record.direct_normal_W_m2 = value(line, words, 22, "W/m2", 0, kMaxIrradiance);
    record.wind_direction_deg = value(line, words, 23, "deg", 0, 360);
    return record;
  }

  std::string path_;
  double utc_offset_h_;
};

}  // namespace

WeatherSeries read_umep_met(const std::filesystem::path& path, double utc_offset_h) {
  const std::string text = read_text_file(path, "UMEP met file");
  return UmepParser(path, utc_offset_h).parse(text);
}

}  // namespace urbanray::sky
