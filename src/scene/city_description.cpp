#include "scene/city_description.h"

#include <filesystem>

#include "core/input_error.h"
#include "core/text_file.h"
#include "scene/citygml_reader.h"
#include "scene/cityjson_reader.h"
#include "scene/input_kind.h"
#include "scene/obj_reader.h"
#include "scene/referenced_file.h"

namespace urbanray::scene {

CityModel read_city_model(const std::string& path, const std::string& bytes,
                          const CityModelOptions& options, std::vector<std::string>& warnings) {
  const std::string text = city_model_text(path, bytes);
  if (is_city_json(text)) return read_city_json(path, text, options, warnings);
  if (is_city_gml(text)) return read_city_gml(path, text, options, warnings);
  if (is_obj(text)) return read_obj(path, text, options, warnings);
  throw InputError(FileLocation{path, 1, 1},
                   "not a city model urbanray reads: the file looks like " + input_kind(text) +
                       "; city models are CityJSON 1.0, 1.1, 2.0 and CityJSONSeq (also zipped) "
                       "CityGML 1.0 and 2.0, and OBJ");
}

void append_city_models(SceneDescription& description, std::vector<std::string>& warnings) {
  if (!description.buildings) return;
  for (CityModelDescription& city : description.buildings->cities) {
    if (city.file.value.empty()) {
      throw InputError(city.file.where, city.file.label + ": file must name a city model");
    }
    const std::filesystem::path resolved =
        referenced_file(description.path, city.file, "city model file");
    CityModelOptions options;
    if (city.lod) options.lod = city.lod->value;
    if (city.up) {
      if (city.up->value != "z" && city.up->value != "y") {
        throw InputError(city.up->where, city.up->label +
                                             ": up must be z or y (the axis that "
                                             "points up in the model's file)");
      }
      options.up_axis = city.up->value.front();
    }
    try {
      city.model = read_city_model(resolved.string(), read_text_file(resolved, "city model"),
                                   options, warnings);
    } catch (const InputError& failure) {
      // Not a model at all: said at the <city> element; the model's own errors stay at their
      // line in the model.
      if (failure.message().rfind("not a city model", 0) != 0) throw;
      throw InputError(city.file.where,
                       city.file.label + ": " + resolved.string() + ": " + failure.message());
    }
  }
}

SceneDescription city_model_scene_description(CityModel model) {
  SceneDescription scene;
  scene.path = model.path;
  scene.where = FileLocation{model.path, 1, 1};
  const std::string label = "city model " + model.path;
  scene.version = Located<std::string>{"1", "1", scene.where, label};
  // "DenHaag_01.city.json.zip" -> "DenHaag_01", "berlin.citygml" -> "berlin".
  std::string name = std::filesystem::path(model.path).filename().string();
  for (const char* extension : {".zip", ".jsonl", ".json", ".citygml", ".gml", ".city"}) {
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
