// City models in scene descriptions: the <city> elements of a scene file read into their
// descriptions, and a model given alone as a whole scene (its buildings, a ground around them).
#pragma once

#include <string>
#include <vector>

#include "scene/city_model.h"
#include "scene/cityjson_reader.h"
#include "scene/scene_description.h"

namespace urbanray::scene {

// The model in `bytes` (a file's content) by its format: CityJSON or CityJSONSeq (also
// zipped), CityGML, OBJ. InputError at path:1:1 "not a city model urbanray reads: ..."
// otherwise.
CityModel read_city_model(const std::string& path, const std::string& bytes,
                          const CityModelOptions& options, std::vector<std::string>& warnings);

// Reads the model each <buildings><city file="..."> names (relative to the scene file) into
// its description. InputError at the <city> element when the file is missing or is not a
// city model urbanray reads; the model's own errors at their line in the model.
void append_city_models(SceneDescription& description, std::vector<std::string>& warnings);

// A scene of the model alone: default settings, no site (the location comes from the
// model's CRS), a ground around the buildings (city_buildings.h).
SceneDescription city_model_scene_description(CityModel model);

}  // namespace urbanray::scene
