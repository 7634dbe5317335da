#include "pipeline/run_options.h"

namespace urbanray::pipeline {

RunOptions run_options_for(const scene::Scene& scene) {
  RunOptions options;
  options.physics = scene.physics;
  options.material_detail = scene.settings.material_detail;
  return options;
}

}  // namespace urbanray::pipeline
