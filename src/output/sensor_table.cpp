#include "output/sensor_table.h"

#include <cmath>

#include "core/check.h"
#include "core/number_format.h"

namespace urbanray::output {
namespace {

// RFC 4180: a field with a comma, a quote or a line break is quoted, its quotes doubled.
void append_csv_field(std::string& out, std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) {
    out += text;
    return;
  }
  out += '"';
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
}

void append_number(std::string& out, double value) {
  UR_CHECK(std::isfinite(value), "sensor irradiances are finite");
  out += format_number(value);
}

}  // namespace

std::string sensor_table_csv(std::span<const SensorRow> rows) {
  std::string csv(kSensorTableHeader);
  csv += '\n';
  csv.reserve(csv.size() + rows.size() * 160);
  for (const SensorRow& row : rows) {
    append_csv_field(csv, row.time_iso);
    csv += ',';
    append_csv_field(csv, row.sensor);
    // K and L columns: six values each, empty for a plane sensor.
    for (const auto* values : {&row.shortwave_W_m2, &row.longwave_W_m2}) {
      for (const double value : *values) {
        csv += ',';
        if (row.six_directional) append_number(csv, value);
      }
    }
    // The plane columns, empty for a six-directional sensor.
    for (const double value : {row.plane_shortwave_W_m2, row.plane_longwave_W_m2}) {
      csv += ',';
      if (!row.six_directional) append_number(csv, value);
    }
    csv += '\n';
  }
  return csv;
}

}  // namespace urbanray::output
