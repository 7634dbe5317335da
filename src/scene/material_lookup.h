// Material names in scene files -> catalog ids.
#pragma once

#include <optional>
#include <string>

#include "materials/material_catalog.h"
#include "scene/scene_description.h"

namespace urbanray::scene {

// The named material, or `fallback` when no name was given. Throws InputError
// `<building material="brik">: unknown material 'brik'; valid: asphalt, ...`.
materials::MaterialId lookup_material(const std::optional<Located<std::string>>& name,
                                      materials::MaterialId fallback);

}  // namespace urbanray::scene
