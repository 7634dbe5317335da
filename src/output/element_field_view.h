// A per-element field as the output writers see it: a name, a unit and one value per element
// (ElementTable order). The writers label a field's column (CSV) or array (VTK) with
// simulation::column_name(name, unit), so every output of a run uses the same labels.
#pragma once

#include <span>
#include <string_view>

namespace urbanray::output {

struct ElementFieldView {
  std::string_view name;  // e.g. "surface_temperature"
  std::string_view unit;  // e.g. "K", "W/m2"; "" or "1" for a dimensionless field
  std::span<const double> values;
};

}  // namespace urbanray::output
