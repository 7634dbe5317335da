#include "apps/urbanray/field_recorder.h"

namespace urbanray::cli {

void FieldRecorder::step(simulation::Simulation& simulation, const simulation::StepContext& step) {
  if (step.spin_up) return;
  steps_.push_back(step.index);
  for (const Column& column : columns_) {
    const std::span<const double> values = simulation.state().values(*column.field);
    values_.emplace_back(values.begin(), values.end());
  }
}

}  // namespace urbanray::cli
