// Stage 3 for building types (thesis section 3.2.2): <building genre="...">, <buildingList>
// and <cityConfiguration> -> each Building's building_type, its materials, and the Scene's
// CityAssignmentReport. The random part is city_assignment.h; the rules for users are in
// docs/scene-format.md ("Building types and pseudo-urban cities").
#pragma once

#include <string>
#include <vector>

#include "scene/scene.h"
#include "scene/scene_description.h"

namespace urbanray::materials {
class BuildingTypeRegistry;
}

namespace urbanray::scene {

// Whether the description names building types at all (then a registry is needed).
bool uses_building_types(const SceneDescription& description);

// `scene.buildings` must be those built from `description`, in order: its <building>
// children first, then the QUIC buildings. Throws InputError for unknown type names, ids of
// no building, conflicting or repeated assignments, bad percentages and rules. Appends a
// warning when some buildings are admitted by no type's rules. Sets scene.building_types
// to &types, which must outlive the scene.
void assign_building_types(const SceneDescription& description,
                           const materials::BuildingTypeRegistry& registry, Scene& scene,
                           std::vector<std::string>* warnings);

}  // namespace urbanray::scene
