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

}  // namespace urbanray::simulation
