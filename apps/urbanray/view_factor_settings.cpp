#include "apps/urbanray/view_factor_settings.h"

namespace urbanray::cli {

viewfactor::ViewFactorSettings view_factor_settings_from(const scene::PhysicsSettings& physics) {
  viewfactor::ViewFactorSettings settings;
  settings.sample_grid_n = physics.sample_grid_n;
  settings.rays_per_point = physics.rays_per_point;
  settings.below_horizon_miss = physics.below_horizon == scene::BelowHorizonMiss::sky
                                    ? viewfactor::BelowHorizonMiss::sky
                                    : viewfactor::BelowHorizonMiss::ground_beyond_domain;
  return settings;
}

}  // namespace urbanray::cli
