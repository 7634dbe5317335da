#include "simulation/field_descriptor.h"

#include "core/check.h"

namespace urbanray::simulation {
namespace {

bool is_label_character(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

void append_safe(std::string& label, std::string_view text) {
  for (const char c : text) label += is_label_character(c) ? c : '_';
}

}  // namespace

std::string column_name(std::string_view name, std::string_view unit) {
  UR_CHECK(!name.empty(), "a field has a name");
  std::string label;
  label.reserve(name.size() + 1 + unit.size());
  append_safe(label, name);
  if (!unit.empty() && unit != "1") {
    label += '_';
    append_safe(label, unit);
  }
  return label;
}

std::string column_name(const FieldDescriptor& field) {
  return column_name(field.name, field.unit);
}

std::string_view display_unit(const FieldDescriptor& field) {
  return field.unit.empty() || field.unit == "1" ? std::string_view("-") : field.unit;
}

}  // namespace urbanray::simulation
