// A simulation owns the pipeline of one run: the scene's mesh and elements, the ray tracer,
// the forcing per step, the per-element field state, and the models joined in order.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "rt/ray_tracer.h"
#include "simulation/field_state.h"
#include "simulation/model.h"
#include "sky/forcing.h"

namespace urbanray::simulation {

class Simulation {
 public:
  // The mesh and ray tracer must outlive the simulation. element_count: the physics arrays'
  // length (patches x materials; one per patch with material detail off).
  // The first spin_up_steps of `forcing` are spin-up (StepContext::spin_up).
  Simulation(const mesh::Mesh& mesh, std::size_t element_count, const rt::RayTracer& tracer,
             std::vector<sky::ForcingStep> forcing, double step_s, std::size_t spin_up_steps = 0);

  // Joins a model at the end of the pipeline and returns it, so that later models can be
  // given its field handles.
  template <typename M>
  M& add(std::unique_ptr<M> model) {
    M& added = *model;
    models_.push_back(std::move(model));
    return added;
  }

  // setup and initialise every model, run every step through every model in order, finish.
  // `progress`, when given, is called after each step with (steps done, steps in all).
  void run(const std::function<void(std::size_t, std::size_t)>& progress = {});

  // run() in parts, for callers that step on their own (benchmarks, viewers): start() once,
  // then run_step(i) for steps in order (a step may be repeated: a spin-up step evolves the
  // models' state but records nothing), then finish() once.
  void start();
  void run_step(std::size_t index);
  void finish();

  const mesh::Mesh& mesh() const { return mesh_; }
  const rt::RayTracer& ray_tracer() const { return tracer_; }
  const std::vector<sky::ForcingStep>& forcing() const { return forcing_; }
  std::size_t spin_up_steps() const { return spin_up_steps_; }
  double step_s() const { return step_s_; }
  FieldState& state() { return state_; }
  const FieldState& state() const { return state_; }

  // Wall-clock seconds spent in each model (setup to finish), in pipeline order.
  struct ModelTime {
    std::string name;
    double seconds = 0.0;
  };
  std::vector<ModelTime> model_times() const;

 private:
  const mesh::Mesh& mesh_;
  const rt::RayTracer& tracer_;
  std::vector<sky::ForcingStep> forcing_;
  double step_s_;
  std::size_t spin_up_steps_;
  FieldState state_;
  std::vector<std::unique_ptr<Model>> models_;
  std::vector<double> seconds_;
  bool started_ = false;

  template <typename Call>
  void for_each_model(Call&& call);
};

}  // namespace urbanray::simulation
