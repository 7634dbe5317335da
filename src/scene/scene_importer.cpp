#include "scene/scene_importer.h"

#include <array>

#include "core/input_error.h"
#include "core/text_file.h"
#include "scene/input_kind.h"

namespace urbanray::scene {

SceneInput read_scene_input(const std::filesystem::path& path, std::string_view what) {
  return SceneInput{path.string(), read_text_file(path, what)};
}

std::span<const SceneImporter* const> scene_importers() {
  static const std::array<const SceneImporter*, 5> importers = {
      &xml_scene_importer(), &quic_scene_importer(), &cityjson_scene_importer(),
      &citygml_scene_importer(), &obj_scene_importer()};
  return importers;
}

const SceneImporter* importer_for(const SceneInput& input) {
  for (const SceneImporter* importer : scene_importers()) {
    if (importer->accepts(input)) return importer;
  }
  return nullptr;
}

SceneDescription describe_scene(const SceneInput& input, std::vector<std::string>& warnings) {
  if (const SceneImporter* importer = importer_for(input)) {
    return importer->describe(input, warnings);
  }
  std::string readable;
  for (const SceneImporter* importer : scene_importers()) {
    readable += (readable.empty() ? "" : "; ") + std::string(importer->name()) + ": " +
                std::string(importer->reads());
  }
  throw InputError(FileLocation{input.path, 1, 1},
                   "not a scene urbanray can read: the file looks like " + input_kind(input.text) +
                       "; urbanray reads " + readable);
}

}  // namespace urbanray::scene
