// The bundled canyon with few rays, shared by the pipeline tests: the checks hold with margins
// far above the Monte Carlo error of these counts, and the suite stays fast (also under the
// sanitizers).
#pragma once

#include <string>

#include "pipeline/run_options.h"
#include "scene/scene.h"
#include "scene/scene_loader.h"

namespace urbanray::pipeline::testing {

inline const std::string kCanyon = URBANRAY_EXAMPLES_DIR "/gothenburg-canyon/scene.xml";

inline scene::Scene canyon() { return scene::load_scene(kCanyon); }

inline RunOptions quick_options(const scene::Scene& scene) {
  RunOptions options = run_options_for(scene);
  options.physics.sample_grid_n = 2;
  options.physics.rays_per_point = 32;
  options.physics.sensor_rays = 1024;
  return options;
}

}  // namespace urbanray::pipeline::testing
