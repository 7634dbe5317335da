// The importer of an OBJ model given alone (Z up, metres): its objects as the buildings of a
// whole scene (city_description.h).
#include "scene/city_description.h"
#include "scene/obj_reader.h"
#include "scene/scene_importer.h"

namespace urbanray::scene {
namespace {

class ObjSceneImporter final : public SceneImporter {
 public:
  std::string_view name() const override { return "OBJ"; }
  std::string_view reads() const override {
    return "a Wavefront OBJ model, Z up, in metres (each object or group a building)";
  }
  bool accepts(const SceneInput& input) const override { return is_obj(input.text); }
  SceneDescription describe(const SceneInput& input,
                            std::vector<std::string>& warnings) const override {
    return city_model_scene_description(read_obj(input.path, input.text, {}, warnings));
  }
};

}  // namespace

const SceneImporter& obj_scene_importer() {
  static const ObjSceneImporter importer;
  return importer;
}

}  // namespace urbanray::scene
