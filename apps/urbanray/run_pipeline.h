// The pipeline of `urbanray run`: a scene's mesh and elements, its ray tracer and forcing,
// and the models joined in order - view factors, shortwave, longwave, energy balance,
// sensors, and the recorder of per-element fields for the output files.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "apps/urbanray/field_recorder.h"
#include "core/physics_settings.h"
#include "energy/energy_balance_model.h"
#include "mesh/element.h"
#include "mesh/mesh.h"
#include "radiation/element_surfaces.h"
#include "radiation/longwave_model.h"
#include "radiation/sensor_model.h"
#include "radiation/shortwave_model.h"
#include "rt/ray_tracer.h"
#include "rt/ray_tracer_factory.h"
#include "scene/scene.h"
#include "simulation/simulation.h"
#include "sky/weather_source.h"
#include "viewfactor/view_factor_model.h"

namespace urbanray::cli {

struct RunOptions {
  std::string backend = std::string(rt::default_backend());
  PhysicsSettings physics;  // the scene's <physics> with the command line's overrides
  std::optional<sky::WeatherSource> weather;  // replaces the scene's <weather>
  // Elements per material of the face layouts (windows) rather than one per patch.
  bool material_detail = false;
  // Stop after this step of the period (0-based; spin-up steps not counted) instead of its
  // last: `urbanray render` needs the state at one step. The default deep-soil temperature is
  // still the whole period's mean, so every step run equals the same step of a full run.
  std::optional<std::size_t> last_period_step;
};

class RunPipeline {
 public:
  // Builds everything and computes the forcing; throws InputError on bad input (before any
  // output is written).
  RunPipeline(scene::Scene scene, const RunOptions& options);
  ~RunPipeline();

  void run(const std::function<void(std::size_t, std::size_t)>& progress = {});

  const scene::Scene& scene() const { return scene_; }
  const mesh::Mesh& mesh() const { return mesh_; }
  const mesh::ElementTable& elements() const { return elements_; }
  const rt::RayTracer& tracer() const { return *tracer_; }
  const simulation::Simulation& simulation() const { return *simulation_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  const RunOptions& options() const { return options_; }

  const viewfactor::ViewFactorModel& view_factor_model() const { return *view_factors_; }
  const radiation::ShortwaveModel& shortwave_model() const { return *shortwave_; }
  const radiation::LongwaveModel& longwave_model() const { return *longwave_; }
  const energy::EnergyBalanceModel& energy_model() const { return *energy_; }
  const radiation::SensorModel& sensor_model() const { return *sensors_; }
  const FieldRecorder& recorder() const { return *recorder_; }
  simulation::Field<double> surface_temperature() const { return surface_temperature_; }

 private:
  scene::Scene scene_;
  RunOptions options_;
  mesh::Mesh mesh_;
  mesh::ElementTable elements_;
  std::unique_ptr<rt::RayTracer> tracer_;
  radiation::ElementSurfaces surfaces_;
  std::vector<std::string> warnings_;
  std::unique_ptr<simulation::Simulation> simulation_;
  simulation::Field<double> surface_temperature_;
  viewfactor::ViewFactorModel* view_factors_ = nullptr;
  radiation::ShortwaveModel* shortwave_ = nullptr;
  radiation::LongwaveModel* longwave_ = nullptr;
  energy::EnergyBalanceModel* energy_ = nullptr;
  radiation::SensorModel* sensors_ = nullptr;
  FieldRecorder* recorder_ = nullptr;
};

// The run options a scene's <physics> asks for (the command line may override them).
RunOptions run_options_from(const PhysicsSettings& physics);

// The forcing of a run: the first day's steps repeated spin_up_days times, then every step
// of the period. first_day_steps: how many steps the first day has (the steps before start +
// 24 h, all of them for a shorter period).
std::vector<sky::ForcingStep> with_spin_up(const std::vector<sky::ForcingStep>& period,
                                           std::size_t first_day_steps, int spin_up_days);

}  // namespace urbanray::cli
