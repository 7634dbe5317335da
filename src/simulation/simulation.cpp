#include "simulation/simulation.h"

#include "core/check.h"

namespace urbanray::simulation {

void Model::setup(Simulation&) {}
void Model::initialise(Simulation&) {}
void Model::finish(Simulation&) {}

Simulation::Simulation(const mesh::Mesh& mesh, std::size_t element_count,
                       const rt::RayTracer& tracer, std::vector<sky::ForcingStep> forcing,
                       double step_s, std::size_t spin_up_steps)
    : mesh_(mesh),
      tracer_(tracer),
      forcing_(std::move(forcing)),
      step_s_(step_s),
      spin_up_steps_(spin_up_steps),
      state_(element_count) {
  UR_CHECK_GT(step_s, 0.0, "a positive step");
  UR_CHECK_LE(spin_up_steps, forcing_.size(), "spin-up steps are steps of the forcing");
}

void Simulation::run(const std::function<void(std::size_t, std::size_t)>& progress) {
  start();
  for (std::size_t i = 0; i < forcing_.size(); ++i) {
    run_step(i);
    if (progress) progress(i + 1, forcing_.size());
  }
  finish();
}

// Each phase through every model in order, timing each model's share.
template <typename Call>
void Simulation::for_each_model(Call&& call) {
  using Clock = std::chrono::steady_clock;
  for (std::size_t m = 0; m < models_.size(); ++m) {
    const auto start = Clock::now();
    call(*models_[m]);
    seconds_[m] += std::chrono::duration<double>(Clock::now() - start).count();
  }
}

void Simulation::start() {
  UR_CHECK(!started_, "a simulation starts once");
  started_ = true;
  seconds_.assign(models_.size(), 0.0);
  for_each_model([&](Model& model) { model.setup(*this); });
  for_each_model([&](Model& model) { model.initialise(*this); });
}

void Simulation::run_step(std::size_t index) {
  UR_CHECK(started_, "a simulation is started before its steps");
  UR_CHECK_LT(index, forcing_.size(), "a step of the forcing");
  const StepContext step{index, forcing_.size(), step_s_, &forcing_[index], index < spin_up_steps_};
  for_each_model([&](Model& model) { model.step(*this, step); });
}

void Simulation::finish() {
  UR_CHECK(started_, "a simulation is started before it finishes");
  for_each_model([&](Model& model) { model.finish(*this); });
}

std::vector<Simulation::ModelTime> Simulation::model_times() const {
  std::vector<ModelTime> times;
  for (std::size_t m = 0; m < models_.size(); ++m) {
    times.push_back({std::string(models_[m]->name()), m < seconds_.size() ? seconds_[m] : 0.0});
  }
  return times;
}

}  // namespace urbanray::simulation
