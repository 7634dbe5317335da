// Loading a scene in three stages, as Mitsuba 3 does:
//   1. parse and 2. describe: the input -> SceneDescription, typed and located, by the
//      importer that takes it (scene_importer.h: a scene XML file or text, a QUIC project),
//   3. instantiate: description -> Scene, every rule checked (scene_builder.h).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scene/scene.h"
#include "scene/scene_importer.h"

namespace urbanray::materials {
class BuildingTypeRegistry;
}

namespace urbanray::scene {

// Throws urbanray::InputError ("file:line:col: <element attr="value">: ...") on bad input,
// and for a file no importer reads (naming what it looks like). Warnings (QUIC canopies
// skipped, buildings no type admits) go to stderr.
Scene load_scene(const std::filesystem::path& scene_file);
// The same, with warnings appended to `warnings` instead of printed.
Scene load_scene(const std::filesystem::path& scene_file, std::vector<std::string>& warnings);
// The same, with building types looked up in `building_types` instead of
// BuildingTypeRegistry::standard() (tests, tools with their own type folders).
Scene load_scene(const std::filesystem::path& scene_file,
                 const materials::BuildingTypeRegistry& building_types,
                 std::vector<std::string>& warnings);
// An input already in memory (XML text, a QUIC file's text): scene_importer.h's SceneInput.
// Building types in `building_types`, or the standard registry when it is null.
Scene load_scene(const SceneInput& input, std::vector<std::string>& warnings,
                 const materials::BuildingTypeRegistry* building_types = nullptr);

}  // namespace urbanray::scene
