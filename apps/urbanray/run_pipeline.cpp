#include "apps/urbanray/run_pipeline.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"
#include "core/input_error.h"
#include "core/physical_constants.h"
#include "materials/material_catalog.h"
#include "rt/ray_tracer_factory.h"
#include "sky/forcing.h"

namespace urbanray::cli {

std::vector<sky::ForcingStep> with_spin_up(const std::vector<sky::ForcingStep>& period,
                                           std::size_t first_day_steps, int spin_up_days) {
  UR_CHECK(spin_up_days >= 0 && first_day_steps <= period.size(), "a spin-up within the period");
  std::vector<sky::ForcingStep> forcing;
  forcing.reserve(period.size() + static_cast<std::size_t>(spin_up_days) * first_day_steps);
  for (int day = 0; day < spin_up_days; ++day) {
    forcing.insert(forcing.end(), period.begin(),
                   period.begin() + static_cast<std::ptrdiff_t>(first_day_steps));
  }
  forcing.insert(forcing.end(), period.begin(), period.end());
  return forcing;
}

RunOptions run_options_from(const PhysicsSettings& physics) {
  RunOptions options;
  options.physics = physics;
  return options;
}

namespace {

std::vector<radiation::SensorPoint> sensor_points(const scene::Scene& scene) {
  std::vector<radiation::SensorPoint> points;
  for (const scene::Sensor& sensor : scene.sensors) {
    points.push_back({sensor.name, sensor.position_m,
                      sensor.type == scene::SensorType::six_directional, sensor.normal});
  }
  return points;
}

}  // namespace

RunPipeline::RunPipeline(scene::Scene scene, const RunOptions& options)
    : scene_(std::move(scene)), options_(options) {
  const FileLocation scene_file{scene_.source_path.string(), 0, 0};
  if (!scene_.period) {
    throw InputError(scene_file,
                     "<scene>: `urbanray run` needs a <time start=... end=... step_min=...> "
                     "element: the period to simulate");
  }
  if (!options_.weather && !scene_.weather) {
    throw InputError(scene_file,
                     "<scene>: `urbanray run` needs a <weather epw=...|umep=...|"
                     "clear_sky=\"true\"> element, or --epw / --umep on the command line");
  }
  if (options_.physics.spin_up_days < 0) {
    throw InputError("--spin-up-days " + std::to_string(options_.physics.spin_up_days) +
                     ": expected 0 or more days");
  }

  // Step 1: geometry, elements, ray tracer.
  mesh_ = mesh::build_mesh(scene_);
  // Material detail (the thesis' -atex): one element per material of each patch's layout.
  elements_ = options_.material_detail ? mesh::detailed_elements(mesh_)
                                       : mesh::one_element_per_patch(mesh_);
  tracer_ = rt::make_ray_tracer(options_.backend, mesh_);
  surfaces_ = radiation::element_surfaces(mesh_, elements_);

  // Step 2: the forcing of every step, with the spin-up days in front.
  const sky::WeatherSource& weather = options_.weather ? *options_.weather : *scene_.weather;
  const std::vector<sky::ForcingStep> period =
      sky::compute_forcing(scene_.location.site(), *scene_.period, weather, &warnings_);
  const double step_s = scene_.period->step_min * 60.0;
  const auto steps_per_day = static_cast<std::size_t>(std::llround(86400.0 / step_s));
  const std::size_t first_day_steps =
      std::min(period.size(), std::max<std::size_t>(1, steps_per_day));
  std::vector<sky::ForcingStep> forcing =
      with_spin_up(period, first_day_steps, options_.physics.spin_up_days);
  const std::size_t spin_up_steps = forcing.size() - period.size();
  std::optional<double> deep_soil_temperature_K;
  if (options_.physics.deep_soil_temperature_C) {
    deep_soil_temperature_K = *options_.physics.deep_soil_temperature_C + kZeroCelsius_K;
  }
  if (options_.last_period_step) {
    UR_CHECK_LT(*options_.last_period_step, period.size(), "the last step is a step of the period");
    // The default deep-soil temperature is the mean air temperature of the whole forcing
    // (EnergyBalanceModel::initialise): fix it before cutting the forcing short, summed in
    // the same order so that the truncated run is bit-identical to the full one so far.
    if (!deep_soil_temperature_K) {
      double sum_C = 0.0;
      for (const sky::ForcingStep& step : forcing) sum_C += step.air_temperature_C;
      deep_soil_temperature_K = sum_C / static_cast<double>(forcing.size()) + kZeroCelsius_K;
    }
    forcing.resize(spin_up_steps + *options_.last_period_step + 1);
  }

  // Step 3: the models, in pipeline order.
  simulation_ = std::make_unique<simulation::Simulation>(mesh_, elements_.elements.size(), *tracer_,
                                                         std::move(forcing), step_s, spin_up_steps);
  surface_temperature_ = simulation_->state().add<double>("surface_temperature", "K", 0.0);
  const materials::MaterialId ground_material =
      scene_.ground ? scene_.ground->material
                    : materials::MaterialCatalog::builtin().default_ground();

  view_factors_ = &simulation_->add(std::make_unique<viewfactor::ViewFactorModel>(
      elements_, viewfactor::view_factor_settings(options_.physics), scene_.settings.seed,
      surfaces_.specular_reflectance));
  radiation::ShortwaveSettings shortwave_settings;
  shortwave_settings.sky = options_.physics.sky;
  shortwave_settings.beyond_domain_ground = ground_material;
  shortwave_ = &simulation_->add(
      std::make_unique<radiation::ShortwaveModel>(*view_factors_, surfaces_, shortwave_settings));
  radiation::LongwaveSettings longwave_settings;
  longwave_settings.beyond_domain_ground = ground_material;
  longwave_ = &simulation_->add(std::make_unique<radiation::LongwaveModel>(
      *view_factors_, surfaces_, surface_temperature_, longwave_settings));

  energy::EnergyBalanceSettings energy_settings;
  energy_settings.indoor_temperature_K = options_.physics.indoor_temperature_C + kZeroCelsius_K;
  energy_settings.deep_soil_temperature_K = deep_soil_temperature_K;
  energy_ = &simulation_->add(std::make_unique<energy::EnergyBalanceModel>(
      elements_, surface_temperature_, shortwave_->absorbed, longwave_->incoming, energy_settings));

  radiation::SensorSettings sensor_settings;
  sensor_settings.rays = options_.physics.sensor_rays;
  sensor_settings.below_horizon_miss = options_.physics.below_horizon;
  sensor_settings.seed = scene_.settings.seed;
  sensors_ = &simulation_->add(std::make_unique<radiation::SensorModel>(
      sensor_points(scene_), *view_factors_, *shortwave_, *longwave_, sensor_settings));

  // What the output files hold per element and step.
  recorder_ = &simulation_->add(std::make_unique<FieldRecorder>(std::vector<FieldRecorder::Column>{
      {&surface_temperature_, "surface_temperature", "K"},
      {&shortwave_->absorbed, "absorbed_shortwave", "W_m2"},
      {&longwave_->incoming, "incoming_longwave", "W_m2"},
      {&energy_->sensible_heat, "sensible_heat", "W_m2"},
      {&view_factors_->sunlit_fraction, "sunlit_fraction", ""},
      {&shortwave_->reflected, "reflected_shortwave", "W_m2"},
      {&shortwave_->mirrored, "mirrored_shortwave", "W_m2"},
      {&shortwave_->transmitted, "transmitted_shortwave", "W_m2"},
  }));
}

RunPipeline::~RunPipeline() = default;

void RunPipeline::run(const std::function<void(std::size_t, std::size_t)>& progress) {
  simulation_->run(progress);
}

}  // namespace urbanray::cli
