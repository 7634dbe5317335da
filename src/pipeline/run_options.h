// What a run is asked to do besides its scene: the physics settings (the scene's <physics>,
// which the command line may override), the ray-tracing backend, material detail, the weather
// when it replaces the scene's <weather>, and where to stop.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "core/physics_settings.h"
#include "scene/scene.h"
#include "sky/weather_source.h"

namespace urbanray::pipeline {

struct RunOptions {
  std::string backend;  // a built backend's name (rt/ray_tracer_factory.h); empty: the default
  PhysicsSettings physics;
  // Elements per material of the face layouts (windows) rather than one per patch.
  bool material_detail = false;
  std::optional<sky::WeatherSource> weather;  // replaces the scene's <weather>
  // Stop after this step of the period (0-based; spin-up steps not counted) instead of its
  // last: a picture needs the state at one step. The default deep-soil temperature is still
  // the whole period's mean, so every step run equals the same step of a full run.
  std::optional<std::size_t> last_period_step;
};

// What the scene asks for: its <physics> and its <settings material_detail>, the default
// backend, its own <weather>, every step.
RunOptions run_options_for(const scene::Scene& scene);

}  // namespace urbanray::pipeline
