// Loading a scene file (docs/scene-format.md) in three stages, as Mitsuba 3 does:
//   1. parse:       file -> XML document with offsets (core/xml_file.h),
//   2. describe:    document -> SceneDescription, typed and located (scene_description_reader.h),
//   3. instantiate: description -> Scene, every rule checked (scene_builder.h).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace urbanray::materials {
class BuildingTypeRegistry;
}

namespace urbanray::scene {

// Throws urbanray::InputError ("file:line:col: <element attr="value">: ...") on bad input.
// Warnings (QUIC canopies skipped, buildings no type admits) go to stderr.
Scene load_scene(const std::filesystem::path& scene_xml);
// The same, with warnings appended to `warnings` instead of printed.
Scene load_scene(const std::filesystem::path& scene_xml, std::vector<std::string>& warnings);
// The same, with building types looked up in `building_types` instead of
// BuildingTypeRegistry::standard() (tests, tools with their own type folders).
Scene load_scene(const std::filesystem::path& scene_xml,
                 const materials::BuildingTypeRegistry& building_types,
                 std::vector<std::string>& warnings);

}  // namespace urbanray::scene
