#include "pipeline/field_registry.h"

#include <algorithm>
#include <array>

#include "energy/energy_balance_model.h"
#include "radiation/longwave_model.h"
#include "radiation/sensor_model.h"
#include "radiation/shortwave_model.h"
#include "viewfactor/view_factor_model.h"

namespace urbanray::pipeline {
namespace {

using simulation::FieldDescriptor;

// The order of elements.csv's columns since the first release: the energy balance's terms,
// then what explains them.
constexpr auto kRunFields = std::to_array<const FieldDescriptor*>({
    &energy::kSurfaceTemperatureField,
    &radiation::kAbsorbedShortwaveField,
    &radiation::kIncomingLongwaveField,
    &energy::kSensibleHeatField,
    &viewfactor::kSkyViewFactorField,
    &viewfactor::kSunlitFractionField,
    &radiation::kReflectedShortwaveField,
    &radiation::kMirroredShortwaveField,
    &radiation::kTransmittedShortwaveField,
    // The sensors' fields, in sensors.csv's order.
    &radiation::kSensorFields[0],
    &radiation::kSensorFields[1],
    &radiation::kSensorFields[2],
    &radiation::kSensorFields[3],
    &radiation::kSensorFields[4],
    &radiation::kSensorFields[5],
    &radiation::kSensorFields[6],
    &radiation::kSensorFields[7],
    &radiation::kSensorFields[8],
    &radiation::kSensorFields[9],
    &radiation::kSensorFields[10],
    &radiation::kSensorFields[11],
    &radiation::kSensorFields[12],
    &radiation::kSensorFields[13],
});

}  // namespace

std::span<const FieldDescriptor* const> run_fields() { return kRunFields; }

std::vector<const FieldDescriptor*> run_fields(simulation::FieldScope scope) {
  std::vector<const FieldDescriptor*> fields;
  for (const FieldDescriptor* field : kRunFields) {
    if (field->scope == scope) fields.push_back(field);
  }
  return fields;
}

std::vector<const FieldDescriptor*> recorded_run_fields() {
  std::vector<const FieldDescriptor*> fields;
  for (const FieldDescriptor* field : run_fields(simulation::FieldScope::element)) {
    if (field->timing == simulation::FieldTiming::per_step) fields.push_back(field);
  }
  return fields;
}

const FieldDescriptor* run_field_of_mode(std::string_view mode) {
  for (const FieldDescriptor* field : run_fields(simulation::FieldScope::element)) {
    if (field->mode == mode) return field;
  }
  return nullptr;
}

bool is_run_field(const FieldDescriptor& field) {
  return std::find(kRunFields.begin(), kRunFields.end(), &field) != kRunFields.end();
}

}  // namespace urbanray::pipeline
