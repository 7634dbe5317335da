#include "pipeline/field_recorder.h"

#include <optional>

#include "core/check.h"
#include "pipeline/field_registry.h"

namespace urbanray::pipeline {

void FieldRecorder::setup(simulation::Simulation& simulation) {
  const simulation::FieldState& state = simulation.state();
  for (const simulation::FieldDescriptor* published : state.published()) {
    UR_CHECK(
        is_run_field(*published),
        "every field a model publishes is in the run's registry (pipeline/field_registry.cpp)");
  }
  for (const simulation::FieldDescriptor* field : recorded_run_fields()) {
    if (const std::optional<simulation::Field<double>> handle = state.find(*field)) {
      columns_.push_back(field);
      handles_.push_back(*handle);
    }
  }
}

void FieldRecorder::step(simulation::Simulation& simulation, const simulation::StepContext& step) {
  if (step.spin_up) return;
  steps_.push_back(step.index);
  for (const simulation::Field<double> handle : handles_) {
    const std::span<const double> values = simulation.state().values(handle);
    values_.emplace_back(values.begin(), values.end());
  }
}

}  // namespace urbanray::pipeline
