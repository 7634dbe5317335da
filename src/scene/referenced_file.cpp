#include "scene/referenced_file.h"

#include "core/input_error.h"

namespace urbanray::scene {

std::filesystem::path referenced_file(const std::string& scene_path,
                                      const XmlValue<std::string>& name, std::string_view what) {
  const std::filesystem::path path = std::filesystem::path(scene_path).parent_path() / name.value;
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw InputError(name.where,
                     name.label + ": " + std::string(what) + " not found: " + path.string());
  }
  return path;
}

}  // namespace urbanray::scene
