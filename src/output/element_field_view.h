// A per-element field as the output writers see it: a name, a unit and one value per element
// (ElementTable order). The writers label a field's column (CSV) or array (VTK) with
// field_column_name(name, unit), so every output of a run uses the same labels.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace urbanray::output {

struct ElementFieldView {
  std::string_view name;  // e.g. "surface_temperature"
  std::string_view unit;  // e.g. "K", "W/m2"; "" or "1" for a dimensionless field
  std::span<const double> values;
};

// name + "_" + unit, with every character outside [A-Za-z0-9_] turned into '_' so that the
// label is safe in a CSV header and an XML attribute: ("absorbed_shortwave", "W/m2") ->
// "absorbed_shortwave_W_m2", ("surface_temperature", "K") -> "surface_temperature_K". A
// dimensionless field (unit "" or "1") is labelled by its name alone: "sunlit_fraction".
std::string field_column_name(std::string_view name, std::string_view unit);

}  // namespace urbanray::output
