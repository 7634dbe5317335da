#include "scene/city_description.h"

#include <filesystem>

#include "core/check.h"
#include "core/input_error.h"
#include "core/text_file.h"
#include "scene/citygml_reader.h"
#include "scene/cityjson_reader.h"
#include "scene/input_kind.h"
#include "scene/obj_reader.h"
#include "scene/referenced_file.h"

namespace urbanray::scene {

std::string_view city_model_format_name(CityModelFormat format) {
  switch (format) {
    case CityModelFormat::city_json: return "CityJSON";
    case CityModelFormat::city_gml: return "CityGML";
    case CityModelFormat::obj: return "OBJ";
  }
  return "";
}

std::optional<CityModelFormat> city_model_format(const std::string& text) {
  if (is_city_json(text)) return CityModelFormat::city_json;
  if (is_city_gml(text)) return CityModelFormat::city_gml;
  if (is_obj(text)) return CityModelFormat::obj;
  return std::nullopt;
}

std::string not_a_city_model(const std::string& text) {
  return "not a city model urbanray reads: the file looks like " + input_kind(text) +
         "; city models are CityJSON 1.0, 1.1, 2.0 and CityJSONSeq (also zipped), CityGML 1.0 "
         "and 2.0, and OBJ";
}

CityModel read_city_model(const std::string& path, const std::string& text, CityModelFormat format,
                          const CityModelOptions& options, std::vector<std::string>& warnings) {
  switch (format) {
    case CityModelFormat::city_json: return read_city_json(path, text, options, warnings);
    case CityModelFormat::city_gml: return read_city_gml(path, text, options, warnings);
    case CityModelFormat::obj: return read_obj(path, text, options, warnings);
  }
  UR_CHECK(false, "every city-model format has a reader");
  return {};
}

namespace {

// The relief of a model as the terrain's triangles, in the input's coordinates.
void take_relief(const CityModel& model, TerrainDescription& terrain) {
  terrain.relief_triangles.clear();
  terrain.relief_triangles.reserve(model.relief_triangles.size());
  for (const auto& triangle : model.relief_triangles) {
    terrain.relief_triangles.push_back({triangle[0] + model.reference_m,
                                        triangle[1] + model.reference_m,
                                        triangle[2] + model.reference_m});
  }
  terrain.relief_source = model.relief_id + " of " + model.path;
  terrain.relief_crs = model.crs;
}

// The relief <terrain relief="..."> names: from the <city> that reads the same file, else read
// for it. InputError at the attribute when the model has no relief.
void append_relief(SceneDescription& description) {
  TerrainDescription& terrain = *description.terrain;
  const Located<std::string>& name = *terrain.relief;
  if (name.value.empty()) throw InputError(name.where, name.label + ": expected a city model file");
  const std::filesystem::path resolved = referenced_file(description.path, name, "relief file");
  const CityModel* model = nullptr;
  if (description.buildings) {
    for (const CityModelDescription& city : description.buildings->cities) {
      if (std::filesystem::path(city.model.path) == resolved) model = &city.model;
    }
  }
  CityModel own;
  if (model == nullptr) {
    const std::string text = city_model_text(resolved.string(), read_text_file(resolved, "relief"));
    const std::optional<CityModelFormat> format = city_model_format(text);
    if (!format) {
      throw InputError(name.where,
                       name.label + ": " + resolved.string() + ": " + not_a_city_model(text));
    }
    std::vector<std::string> ignored;  // the model's own warnings are about its buildings
    own = read_city_model(resolved.string(), text, *format, {}, ignored);
    model = &own;
  }
  if (model->relief_triangles.empty()) {
    throw InputError(name.where, name.label + ": " + resolved.string() +
                                     " has no TINRelief; a relief comes from a CityJSON "
                                     "TINRelief object (or give <terrain dem=\"DEM.tif\">)");
  }
  take_relief(*model, terrain);
}

void append_city_model_buildings(SceneDescription& description,
                                 std::vector<std::string>& warnings) {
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
    const std::string text =
        city_model_text(resolved.string(), read_text_file(resolved, "city model"));
    const std::optional<CityModelFormat> format = city_model_format(text);
    if (!format) {
      throw InputError(city.file.where,
                       city.file.label + ": " + resolved.string() + ": " + not_a_city_model(text));
    }
    city.model = read_city_model(resolved.string(), text, *format, options, warnings);
  }
}

}  // namespace

void append_city_models(SceneDescription& description, std::vector<std::string>& warnings) {
  if (description.buildings) append_city_model_buildings(description, warnings);
  if (description.terrain && description.terrain->relief) append_relief(description);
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
  // A model with a relief stands on it.
  if (!model.relief_triangles.empty()) {
    TerrainDescription terrain;
    terrain.where = scene.where;
    terrain.relief = Located<std::string>{model.path, model.path, scene.where, label};
    take_relief(model, terrain);
    scene.terrain = std::move(terrain);
  }
  city.model = std::move(model);
  buildings.cities.push_back(std::move(city));
  scene.buildings = std::move(buildings);
  return scene;
}

}  // namespace urbanray::scene
