#include "scene/city_description.h"

#include <filesystem>

#include "core/input_error.h"
#include "core/text_file.h"
#include "scene/cityjson_reader.h"
#include "scene/input_kind.h"

namespace urbanray::scene {

void append_city_models(SceneDescription& description, std::vector<std::string>& warnings) {
  if (!description.buildings) return;
  for (CityModelDescription& city : description.buildings->cities) {
    if (city.file.value.empty()) {
      throw InputError(city.file.where, city.file.label + ": file must name a city model");
    }
    const std::filesystem::path resolved =
        std::filesystem::path(description.path).parent_path() / city.file.value;
    std::error_code error;
    if (!std::filesystem::is_regular_file(resolved, error)) {
      throw InputError(city.file.where,
                       city.file.label + ": city model file not found: " + resolved.string());
    }
    const std::string text =
        city_model_text(resolved.string(), read_text_file(resolved, "city model"));
    if (!is_city_json(text)) {
      throw InputError(city.file.where, city.file.label + ": " + resolved.string() +
                                            " looks like " + input_kind(text) +
                                            "; <city> reads CityJSON 1.0, 1.1, 2.0 and "
                                            "CityJSONSeq (also zipped)");
    }
    CityModelOptions options;
    if (city.lod) options.lod = city.lod->value;
    city.model = read_city_json(resolved.string(), text, options, warnings);
  }
}

SceneDescription city_model_scene_description(CityModel model) {
  SceneDescription scene;
  scene.path = model.path;
  scene.where = FileLocation{model.path, 1, 1};
  const std::string label = "city model " + model.path;
  scene.version = Located<std::string>{"1", "1", scene.where, label};
  // "DenHaag_01.city.json.zip" -> "DenHaag_01".
  std::string name = std::filesystem::path(model.path).filename().string();
  for (const char* extension : {".zip", ".jsonl", ".json", ".city"}) {
    if (name.size() > std::string_view(extension).size() && name.ends_with(extension))
      name.erase(name.size() - std::string_view(extension).size());
  }
  scene.name = Located<std::string>{name, name, scene.where, label};
  BuildingsDescription buildings;
  buildings.where = scene.where;
  CityModelDescription city;
  city.where = scene.where;
  city.label = label;
  city.file = Located<std::string>{model.path, model.path, scene.where, label};
  city.model = std::move(model);
  buildings.cities.push_back(std::move(city));
  scene.buildings = std::move(buildings);
  return scene;
}

}  // namespace urbanray::scene
