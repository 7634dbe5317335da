#include "scene/scene_loader.h"

#include <iostream>

#include "scene/scene_builder.h"
#include "scene/scene_importer.h"

namespace urbanray::scene {

Scene load_scene(const SceneInput& input, std::vector<std::string>& warnings,
                 const materials::BuildingTypeRegistry* building_types) {
  const SceneDescription description = describe_scene(input, warnings);
  return build_scene(description, &warnings, building_types);
}

Scene load_scene(const std::filesystem::path& scene_file, std::vector<std::string>& warnings) {
  return load_scene(read_scene_input(scene_file), warnings);
}

Scene load_scene(const std::filesystem::path& scene_file,
                 const materials::BuildingTypeRegistry& building_types,
                 std::vector<std::string>& warnings) {
  return load_scene(read_scene_input(scene_file), warnings, &building_types);
}

Scene load_scene(const std::filesystem::path& scene_file) {
  std::vector<std::string> warnings;
  Scene scene = load_scene(scene_file, warnings);
  for (const std::string& warning : warnings) std::cerr << "warning: " << warning << '\n';
  return scene;
}

}  // namespace urbanray::scene
