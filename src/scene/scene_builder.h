// Stage 3 of scene loading: a SceneDescription -> the resolved Scene, with every semantic
// rule of docs/scene-format.md checked (ranges, positive sizes, known materials, simple
// footprints and polygons, unique ids and names, sensors outside buildings), and building types
// given (city_builder.h). Whatever the description came from (scene_importer.h), it is built
// the same way.
#pragma once

#include <string>
#include <vector>

#include "scene/scene.h"
#include "scene/scene_description.h"

namespace urbanray::materials {
class BuildingTypeRegistry;
}

namespace urbanray::scene {

// Throws InputError at the offending element or attribute. Notes that are not errors
// (buildings no type admits) are appended to `warnings` when it is given.
// Building types (genre=, <buildingList>, <cityConfiguration>) are looked up in
// `building_types`, or in BuildingTypeRegistry::standard() when it is null; the registry is
// only consulted when the description names a type.
Scene build_scene(const SceneDescription& description, std::vector<std::string>* warnings = nullptr,
                  const materials::BuildingTypeRegistry* building_types = nullptr);

}  // namespace urbanray::scene
