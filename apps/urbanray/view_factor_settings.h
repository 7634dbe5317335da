// The view-factor sampling a scene's <physics> asks for, shared by `run` and `viewfactors`.
#pragma once

#include "scene/scene.h"
#include "viewfactor/view_factors.h"

namespace urbanray::cli {

viewfactor::ViewFactorSettings view_factor_settings_from(const scene::PhysicsSettings& physics);

}  // namespace urbanray::cli
