// A model that keeps the run's recorded fields (field_registry.h: the per-element fields that
// change every step) at every step after the spin-up, for the output files, which are written
// only once the whole run has succeeded. It joins the run last, so that at its setup every
// other model has registered its fields; it checks then that every field the models published
// is in the registry, so no field can be published and silently left out of the outputs.
#pragma once

#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include "simulation/field_descriptor.h"
#include "simulation/field_state.h"
#include "simulation/model.h"
#include "simulation/simulation.h"

namespace urbanray::pipeline {

class FieldRecorder final : public simulation::Model {
 public:
  std::string_view name() const override { return "recorder"; }
  void setup(simulation::Simulation& simulation) override;
  void step(simulation::Simulation& simulation, const simulation::StepContext& step) override;

  // The fields recorded, in registry order: the recorded run fields the state has (valid
  // after setup).
  const std::vector<const simulation::FieldDescriptor*>& columns() const { return columns_; }
  std::size_t recorded_steps() const { return steps_.size(); }
  // The simulation step of recorded step r, and the values of column c there.
  std::size_t step_index(std::size_t r) const { return steps_[r]; }
  std::span<const double> values(std::size_t r, std::size_t c) const {
    return values_[r * columns_.size() + c];
  }

 private:
  std::vector<const simulation::FieldDescriptor*> columns_;
  std::vector<simulation::Field<double>> handles_;
  std::vector<std::size_t> steps_;
  std::vector<std::vector<double>> values_;  // recorded step-major, then column
};

}  // namespace urbanray::pipeline
