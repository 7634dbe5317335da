// The importer of urbanray's own scene files (docs/scene-format.md), from a file or from XML
// text: parse (core/xml_file.h), describe (scene_description_reader.h), and read the QUIC
// buildings file a <buildings quic="..."> names into the description (quic_description.h).
#include "core/xml_file.h"
#include "scene/city_description.h"
#include "scene/input_kind.h"
#include "scene/quic_description.h"
#include "scene/scene_description_reader.h"
#include "scene/scene_importer.h"

namespace urbanray::scene {
namespace {

class XmlSceneImporter final : public SceneImporter {
 public:
  std::string_view name() const override { return "urbanray scene XML"; }
  std::string_view reads() const override {
    return "a <scene version=\"1\"> XML file (docs/scene-format.md)";
  }
  // Any XML but another format's (a CityGML <CityModel>), and an empty file, whose error is
  // then the XML parser's: a scene file with a typo gets the scene reader's message.
  bool accepts(const SceneInput& input) const override {
    const InputFormat format = input_format(input.text);
    return format == InputFormat::empty || format == InputFormat::xml;
  }
  SceneDescription describe(const SceneInput& input,
                            std::vector<std::string>& warnings) const override {
    const XmlFile source(input.path, input.text);
    SceneDescription description = read_scene_description(source);
    append_quic_buildings(description, warnings);
    append_city_models(description, warnings);
    return description;
  }
};

}  // namespace

const SceneImporter& xml_scene_importer() {
  static const XmlSceneImporter importer;
  return importer;
}

}  // namespace urbanray::scene
