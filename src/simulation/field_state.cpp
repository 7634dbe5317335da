#include "simulation/field_state.h"

namespace urbanray::simulation {

std::vector<FieldState::DoubleFieldView> FieldState::double_fields() const {
  std::vector<DoubleFieldView> views;
  for (const auto& field : fields_) {
    if (field->type() != typeid(double)) continue;
    const auto& storage = static_cast<const Storage<double>&>(*field);
    views.push_back({storage.name, storage.unit, storage.values});
  }
  return views;
}

std::optional<Field<double>> FieldState::find(const FieldDescriptor& published) const {
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    if (fields_[i]->published == &published) {
      UR_CHECK(fields_[i]->type() == typeid(double), "a published field holds doubles");
      return Field<double>{static_cast<std::uint32_t>(i)};
    }
  }
  return std::nullopt;
}

std::vector<const FieldDescriptor*> FieldState::published() const {
  std::vector<const FieldDescriptor*> descriptors;
  for (const auto& field : fields_) {
    if (field->published != nullptr) descriptors.push_back(field->published);
  }
  return descriptors;
}

}  // namespace urbanray::simulation
