// A model that keeps chosen per-element fields at every step after the spin-up, for the run's
// output files, which are written only once the whole run has succeeded.
#pragma once

#include <string>
#include <vector>

#include "simulation/model.h"
#include "simulation/simulation.h"

namespace urbanray::cli {

class FieldRecorder final : public simulation::Model {
 public:
  struct Column {
    // The producer's handle (a public member of an upstream model, registered at its setup).
    const simulation::Field<double>* field = nullptr;
    std::string name;  // e.g. "surface_temperature"
    std::string unit;  // as in column names: "K", "W_m2", "" for a fraction
  };
  explicit FieldRecorder(std::vector<Column> columns) : columns_(std::move(columns)) {}

  std::string_view name() const override { return "recorder"; }
  void step(simulation::Simulation& simulation, const simulation::StepContext& step) override;

  const std::vector<Column>& columns() const { return columns_; }
  std::size_t recorded_steps() const { return steps_.size(); }
  // The simulation step of recorded step r, and the values of column c there.
  std::size_t step_index(std::size_t r) const { return steps_[r]; }
  const std::vector<double>& values(std::size_t r, std::size_t c) const {
    return values_[r * columns_.size() + c];
  }

 private:
  std::vector<Column> columns_;
  std::vector<std::size_t> steps_;
  std::vector<std::vector<double>> values_;  // recorded step-major, then column
};

}  // namespace urbanray::cli
