// The importer of a CityJSON model (or CityJSONSeq, or either zipped) given alone: its
// buildings as a whole scene (city_description.h).
#include "core/input_error.h"
#include "scene/city_description.h"
#include "scene/cityjson_reader.h"
#include "scene/input_kind.h"
#include "scene/scene_importer.h"

namespace urbanray::scene {
namespace {

class CityJsonSceneImporter final : public SceneImporter {
 public:
  std::string_view name() const override { return "CityJSON"; }
  std::string_view reads() const override {
    return "a CityJSON 1.0, 1.1 or 2.0 model or a CityJSONSeq, also zipped (Building and "
           "BuildingPart, any LoD)";
  }
  // A zip is taken too: the message for one without a model inside names what it lacks.
  bool accepts(const SceneInput& input) const override {
    const InputFormat format = input_format(input.text);
    return format == InputFormat::city_json || format == InputFormat::zip;
  }
  SceneDescription describe(const SceneInput& input,
                            std::vector<std::string>& warnings) const override {
    const std::string text = city_model_text(input.path, input.text);
    if (!is_city_json(text)) {
      throw InputError(FileLocation{input.path, 1, 1},
                       "the zip archive holds " + input_kind(text) + ", not a CityJSON model");
    }
    return city_model_scene_description(read_city_json(input.path, text, {}, warnings));
  }
};

}  // namespace

const SceneImporter& cityjson_scene_importer() {
  static const CityJsonSceneImporter importer;
  return importer;
}

}  // namespace urbanray::scene
