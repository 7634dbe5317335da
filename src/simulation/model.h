// A model is one step of a simulation (view factors, shortwave, longwave, energy balance,
// outputs): docs/architecture.md's "adding a physical process means adding a model, not editing the
// others". A simulation calls, in the order the models were added:
//   setup(sim)       once, every model: register fields, read the geometry, allocate
//   initialise(sim)  once, every model, after every setup: initial values
//   step(sim, step)  once per time step, every model
//   finish(sim)      once, every model, after the last step: flush outputs
// docs/models.md shows how to write one.
#pragma once

#include <cstddef>
#include <string_view>

#include "sky/forcing.h"

namespace urbanray::simulation {

class Simulation;

struct StepContext {
  std::size_t index = 0;                      // 0-based step number
  std::size_t count = 0;                      // steps in the run
  double step_s = 3600.0;                     // length of the step
  const sky::ForcingStep* forcing = nullptr;  // the sun and weather of this step
  // A spin-up step (a repeat of the first day before the period, so that results do not
  // depend on the initial temperatures): models evolve their state but write no output.
  bool spin_up = false;
};

class Model {
 public:
  virtual ~Model() = default;
  virtual std::string_view name() const = 0;
  virtual void setup(Simulation& simulation);
  virtual void initialise(Simulation& simulation);
  virtual void step(Simulation& simulation, const StepContext& step) = 0;
  virtual void finish(Simulation& simulation);
};

}  // namespace urbanray::simulation
