// The importer of a QUIC project given alone: its QU_buildings.inp (quic_buildings_file.h) as a
// whole scene (quic_description.h: no site, default settings, a ground around the buildings).
#include <filesystem>

#include "scene/input_kind.h"
#include "scene/quic_buildings_file.h"
#include "scene/quic_description.h"
#include "scene/scene_importer.h"

namespace urbanray::scene {
namespace {

class QuicSceneImporter final : public SceneImporter {
 public:
  std::string_view name() const override { return "QUIC project"; }
  std::string_view reads() const override {
    return "a QU_buildings.inp (QUIC 5.92, 6.01, 6.1; its first line \"!QUIC <version>\")";
  }
  // By its first line, or by the .inp name QUIC gives it (whose errors the QUIC reader then
  // explains line by line).
  bool accepts(const SceneInput& input) const override {
    return input_format(input.text) == InputFormat::quic ||
           std::filesystem::path(input.path).extension() == ".inp";
  }
  SceneDescription describe(const SceneInput& input,
                            std::vector<std::string>& warnings) const override {
    const QuicBuildingsFile file = parse_quic_buildings(input.path, input.text);
    if (const std::optional<std::string> warning = quic_canopy_warning(file)) {
      warnings.push_back(*warning);
    }
    return quic_project_description(file, std::filesystem::path(input.path).stem().string());
  }
};

}  // namespace

const SceneImporter& quic_scene_importer() {
  static const QuicSceneImporter importer;
  return importer;
}

}  // namespace urbanray::scene
