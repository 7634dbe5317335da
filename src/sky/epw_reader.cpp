#include "sky/epw_reader.h"

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

#include "core/input_error.h"
#include "core/number_format.h"
#include "core/number_parsing.h"
#include "core/text_file.h"
#include "sky/local_time.h"
#include "sky/weather_text.h"

namespace urbanray::sky {
namespace {

using detail::TextField;
using detail::TextLine;

constexpr int kHeaderLines = 8;
constexpr std::size_t kDataFields = 35;

// The header lines in the order the EPW data dictionary gives them.
constexpr std::array<std::string_view, kHeaderLines> kHeaderNames = {"LOCATION",
                                                                     "DESIGN CONDITIONS",
                                                                     "TYPICAL/EXTREME PERIODS",
                                                                     "GROUND TEMPERATURES",
                                                                     "HOLIDAYS/DAYLIGHT SAVINGS",
                                                                     "COMMENTS 1",
                                                                     "COMMENTS 2",
                                                                     "DATA PERIODS"};

std::string trimmed(std::string_view text) {
  constexpr std::string_view kBlanks = " \t";
  const auto first = text.find_first_not_of(kBlanks);
  if (first == std::string_view::npos) return {};
  return std::string(text.substr(first, text.find_last_not_of(kBlanks) - first + 1));
}

std::string upper(std::string text) {
  for (char& c : text) {
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  }
  return text;
}

class EpwParser {
 public:
  explicit EpwParser(const std::filesystem::path& path) : path_(path.string()) {}

  WeatherSeries parse(std::string_view text) {
    WeatherSeries series;
    series.source = path_;
    const std::vector<TextLine> lines = detail::split_lines(text);
    if (lines.size() < static_cast<std::size_t>(kHeaderLines)) {
      const int last = lines.empty() ? 0 : lines.back().number;
      throw InputError(FileLocation{path_, last, 0},
                       "the file ends after " + std::to_string(lines.size()) +
                           " lines; an EPW file starts with 8 header lines (LOCATION, DESIGN "
                           "CONDITIONS, TYPICAL/EXTREME PERIODS, GROUND TEMPERATURES, "
                           "HOLIDAYS/DAYLIGHT SAVINGS, COMMENTS 1, COMMENTS 2, DATA PERIODS)");
    }
    for (int i = 0; i < kHeaderLines; ++i) {
      const TextLine& line = lines[static_cast<std::size_t>(i)];
      const std::vector<TextField> fields = detail::split_csv(line.text, at(line.number, 0));
      check_header_name(line, fields, kHeaderNames[static_cast<std::size_t>(i)]);
      if (i == 0) series.site = parse_location(line, fields);
      if (i == 5 || i == 6) {
        // COMMENTS n,<text>: the text is one field when quoted; unquoted, its commas split it.
        std::string comment;
        for (std::size_t f = 1; f < fields.size(); ++f) {
          comment += (f > 1 ? "," : "") + fields[f].text;
        }
        comment = trimmed(comment);
        if (!comment.empty()) series.comments.push_back(std::move(comment));
      }
      if (i == kHeaderLines - 1) check_data_periods(line, fields);
    }
    // Blank lines may end the file; anywhere else they are an error.
    std::size_t end = lines.size();
    while (end > static_cast<std::size_t>(kHeaderLines) && trimmed(lines[end - 1].text).empty()) {
      --end;
    }
    if (end == static_cast<std::size_t>(kHeaderLines)) {
      throw InputError(FileLocation{path_, lines.back().number, 0},
                       "no data rows after the 8 header lines; expected one row of 35 fields "
                       "per hour");
    }
    series.records.reserve(end - static_cast<std::size_t>(kHeaderLines));
    for (std::size_t i = static_cast<std::size_t>(kHeaderLines); i < end; ++i) {
      series.records.push_back(parse_row(lines[i]));
    }
    return series;
  }

 private:
  FileLocation at(int line, int column) const { return FileLocation{path_, line, column}; }

  void check_header_name(const TextLine& line, const std::vector<TextField>& fields,
                         std::string_view expected) const {
    const std::string name = upper(trimmed(fields.front().text));
    if (name == expected) return;
    std::string got = trimmed(fields.front().text);
    if (parse_int(got)) {
      got = "a data row";
    } else {
      got = "'" + got + "'";
    }
    throw InputError(at(line.number, fields.front().column),
                     "expected the EPW header line " + std::string(expected) + ", got " + got +
                         "; an EPW file starts with 8 header lines (LOCATION, DESIGN "
                         "CONDITIONS, TYPICAL/EXTREME PERIODS, GROUND TEMPERATURES, "
                         "HOLIDAYS/DAYLIGHT SAVINGS, COMMENTS 1, COMMENTS 2, DATA PERIODS)");
  }

  double location_number(const TextLine& line, const TextField& field, const char* what, double low,
                         double high, const char* unit) const {
    const auto value = parse_finite_double(field.text);
    const std::string range = format_number(low) + " to " + format_number(high) + " " + unit;
    if (!value) {
      throw InputError(at(line.number, field.column),
                       std::string("LOCATION ") + what + ": expected a number, got '" +
                           trimmed(field.text) + "'; valid: " + range);
    }
    if (*value < low || *value > high) {
      throw InputError(at(line.number, field.column), std::string("LOCATION ") + what + ": " +
                                                          trimmed(field.text) +
                                                          " is out of range; valid: " + range);
    }
    return *value;
  }

  WeatherSite parse_location(const TextLine& line, const std::vector<TextField>& fields) const {
    if (fields.size() < 10) {
      throw InputError(at(line.number, 0),
                       "LOCATION: expected 10 fields (LOCATION, city, state, country, source, "
                       "WMO, latitude, longitude, time zone, elevation), got " +
                           std::to_string(fields.size()));
    }
    WeatherSite site;
    site.name = trimmed(fields[1].text);
    site.latitude_deg = location_number(line, fields[6], "latitude", -90, 90, "deg");
    site.longitude_deg = location_number(line, fields[7], "longitude", -180, 180, "deg");
    site.utc_offset_h = location_number(line, fields[8], "time zone", -12, 14, "h from UTC");
    // The EPW dictionary's range for the elevation.
    site.elevation_m = location_number(line, fields[9], "elevation", -1000, 9999.9, "m");
    return site;
  }

  void check_data_periods(const TextLine& line, const std::vector<TextField>& fields) const {
    if (fields.size() < 3) return;
    const auto per_hour = parse_int(fields[2].text);
    if (per_hour && *per_hour != 1) {
      throw InputError(at(line.number, fields[2].column),
                       "DATA PERIODS: " + std::to_string(*per_hour) +
                           " records per hour; only hourly EPW files (1 record per hour) are "
                           "read");
    }
  }

  int date_field(const TextLine& line, const TextField& field, std::size_t index, const char* what,
                 int low, int high, const std::string& context = {}) const {
    const auto value = parse_int(field.text);
    const std::string head = "field " + std::to_string(index) + " (" + what + "): ";
    if (!value) {
      throw InputError(at(line.number, field.column),
                       head + "expected a whole number, got '" + trimmed(field.text) + "'");
    }
    if (*value < low || *value > high) {
      throw InputError(at(line.number, field.column),
                       head + std::to_string(*value) + " is out of range" + context +
                           "; expected " + std::to_string(low) + " to " + std::to_string(high));
    }
    return *value;
  }

  struct ValueSpec {
    std::size_t index;
    const char* name;
    const char* unit;
    double missing_from;  // the missing-value code: this value and above mean "missing"
    const char* missing_text;
    double low;
    double high;
    std::optional<double> WeatherRecord::*member;
  };

  void read_value(const TextLine& line, const std::vector<TextField>& fields, const ValueSpec& spec,
                  WeatherRecord& record) const {
    const TextField& field = fields[spec.index];
    const std::string head =
        "field " + std::to_string(spec.index) + " (" + spec.name + ", " + spec.unit + "): ";
    const auto value = parse_finite_double(field.text);
    if (!value) {
      throw InputError(at(line.number, field.column),
                       head + "expected a number, got '" + trimmed(field.text) + "'");
    }
    if (*value >= spec.missing_from) return;  // missing: stays nullopt
    if (*value < spec.low || *value > spec.high) {
      const std::string what = spec.low == 0 && *value < 0 ? " is negative" : " is out of range";
      throw InputError(at(line.number, field.column),
                       head + format_number(*value) + what + "; expected " +
                           format_number(spec.low) + " to " + format_number(spec.high) + ", or " +
                           spec.missing_text + " for missing");
    }
    record.*spec.member = *value;
  }

  WeatherRecord parse_row(const TextLine& line) const {
    const std::vector<TextField> fields = detail::split_csv(line.text, at(line.number, 0));
    if (fields.size() != kDataFields) {
      throw InputError(at(line.number, 0),
                       "EPW data row: expected 35 fields, got " + std::to_string(fields.size()));
    }
    WeatherRecord record;
    record.where = at(line.number, 0);
    record.year = date_field(line, fields[0], 0, "year", 1, 9999);
    record.month = date_field(line, fields[1], 1, "month", 1, 12);
    record.day = date_field(
        line, fields[2], 2, "day", 1, days_in_month(record.year, record.month),
        " for month " + std::to_string(record.month) + " of " + std::to_string(record.year));
    record.hour = date_field(line, fields[3], 3, "hour", 1, 24);
    record.minute = date_field(line, fields[4], 4, "minute", 0, 60);

    // Ranges: the EPW data dictionary's, but relative humidity within 0-100 (the dictionary
    // allows 110) and irradiance within 0 to 2000 W/m2 (above the solar constant, 1361 W/m2,
    // with room for cloud-edge enhancement; anything more is a corrupt value).
    constexpr double kMaxIrradiance = 2000;
    static const std::array<ValueSpec, 12> kSpecs = {{
        {6, "dry bulb temperature", "C", 99.9, "99.9", -70, 70, &WeatherRecord::air_temperature_C},
        {7, "dew point temperature", "C", 99.9, "99.9", -70, 70, &WeatherRecord::dew_point_C},
        {8, "relative humidity", "%", 999, "999", 0, 100,
         &WeatherRecord::relative_humidity_percent},
        {9, "atmospheric station pressure", "Pa", 999999, "999999", 31000, 120000,
         &WeatherRecord::pressure_Pa},
        {12, "horizontal infrared radiation intensity", "Wh/m2", 9999, "9999", 0, kMaxIrradiance,
         &WeatherRecord::sky_longwave_W_m2},
        {13, "global horizontal radiation", "Wh/m2", 9999, "9999", 0, kMaxIrradiance,
         &WeatherRecord::global_horizontal_W_m2},
        {14, "direct normal radiation", "Wh/m2", 9999, "9999", 0, kMaxIrradiance,
         &WeatherRecord::direct_normal_W_m2},
        {15, "diffuse horizontal radiation", "Wh/m2", 9999, "9999", 0, kMaxIrradiance,
         &WeatherRecord::diffuse_horizontal_W_m2},
        {20, "wind direction", "deg", 999, "999", 0, 360, &WeatherRecord::wind_direction_deg},
        {21, "wind speed", "m/s", 999, "999", 0, 40, &WeatherRecord::wind_speed_m_s},
        {22, "total sky cover", "tenths", 99, "99", 0, 10, &WeatherRecord::total_sky_cover_tenths},
        {23, "opaque sky cover", "tenths", 99, "99", 0, 10,
         &WeatherRecord::opaque_sky_cover_tenths},
    }};
    for (const ValueSpec& spec : kSpecs) read_value(line, fields, spec, record);
    return record;
  }

  std::string path_;
};

}  // namespace

WeatherSeries read_epw(const std::filesystem::path& path) {
  const std::string text = read_text_file(path, "EPW weather file");
  return EpwParser(path).parse(text);
}

}  // namespace urbanray::sky
