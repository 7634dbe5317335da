// The importer of a CityGML model given alone: its buildings as a whole scene
// (city_description.h).
#include "scene/city_description.h"
#include "scene/citygml_reader.h"
#include "scene/scene_importer.h"

namespace urbanray::scene {
namespace {

class CityGmlSceneImporter final : public SceneImporter {
 public:
  std::string_view name() const override { return "CityGML"; }
  std::string_view reads() const override {
    return "a CityGML 1.0 or 2.0 model (Building and BuildingPart, LoD0 to LoD2, libcitygml)";
  }
  bool accepts(const SceneInput& input) const override { return is_city_gml(input.text); }
  SceneDescription describe(const SceneInput& input,
                            std::vector<std::string>& warnings) const override {
    return city_model_scene_description(read_city_gml(input.path, input.text, {}, warnings));
  }
};

}  // namespace

const SceneImporter& citygml_scene_importer() {
  static const CityGmlSceneImporter importer;
  return importer;
}

}  // namespace urbanray::scene
