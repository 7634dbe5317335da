// The sensor table of a run (DIR/sensors.csv): one row per sensor and step, header
//   time,sensor,<a column per sensor field>
// the fields being the run's published sensor fields (pipeline/field_registry.h; today
//   Kdown_W_m2,Kup_W_m2,Kn_W_m2,Ke_W_m2,Ks_W_m2,Kw_W_m2,
//   Ldown_W_m2,Lup_W_m2,Ln_W_m2,Le_W_m2,Ls_W_m2,Lw_W_m2,shortwave_W_m2,longwave_W_m2
// as radiation/sensor_model.h describes them), each column labelled
// simulation::column_name(field). A sensor without a field (a plane sensor has no Kdown) has
// that cell empty. time is the step's local time in ISO 8601; a sensor name with a comma,
// quote or line break is quoted (RFC 4180). Numbers are the shortest text that reads back to
// the same double.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "simulation/field_descriptor.h"

namespace urbanray::output {

struct SensorRow {
  std::string time_iso;
  std::string sensor;
  std::vector<std::optional<double>> values;  // one per field; nothing: an empty cell
};

// The header line, then one line per row in the given order; every row has one value (or
// nothing) per field, and every value is finite.
std::string sensor_table_csv(std::span<const simulation::FieldDescriptor* const> fields,
                             std::span<const SensorRow> rows);

}  // namespace urbanray::output
