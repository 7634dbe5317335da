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

std::string sensor_table_csv(std::span<const simulation::FieldDescriptor* const> fields,
                             std::span<const SensorRow> rows) {
  std::string csv = "time,sensor";
  for (const simulation::FieldDescriptor* field : fields)
    csv += "," + simulation::column_name(*field);
  csv += '\n';
  csv.reserve(csv.size() + rows.size() * (40 + 12 * fields.size()));
  for (const SensorRow& row : rows) {
    UR_CHECK_EQ(row.values.size(), fields.size(), "a value or an empty cell per sensor field");
    append_csv_field(csv, row.time_iso);
    csv += ',';
    append_csv_field(csv, row.sensor);
    for (const std::optional<double>& value : row.values) {
      csv += ',';
      if (value) append_number(csv, *value);
    }
    csv += '\n';
  }
  return csv;
}

}  // namespace urbanray::output
