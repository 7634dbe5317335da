// The physical properties of each built-in material: what the radiation and energy models
// read per element. Issue 5 replaces this table by a documented material database file; the
// values and their sources carry over.
#pragma once

#include <string_view>

#include "materials/construction.h"
#include "materials/material_catalog.h"

namespace urbanray::materials {

struct MaterialProperties {
  double albedo = 0.3;      // shortwave, hemispherical; reflection is diffuse (Lambertian)
  double emissivity = 0.9;  // longwave, hemispherical; absorptivity = emissivity (Kirchhoff)
  // Layers from the exposed surface inward, as on a wall or roof. On the ground,
  // ground_construction() extends it with soil to kGroundDepth_m.
  Construction construction;
  std::string_view source;  // where albedo and emissivity come from
};

// The properties of a built-in material (MaterialCatalog::builtin()).
const MaterialProperties& material_properties(MaterialId id);

// The ground is modelled to this depth, where the deep-soil temperature holds.
inline constexpr double kGroundDepth_m = 1.0;

// The construction of a ground element of this material: the material's own layers, with
// clay/silt soil added beneath them to kGroundDepth_m (unchanged if already that deep).
Construction ground_construction(MaterialId id);

}  // namespace urbanray::materials
