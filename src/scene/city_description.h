// City models in scene descriptions: the <city> elements of a scene file read into their
// descriptions, and a model given alone as a whole scene (its buildings, a ground around them).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scene/city_model.h"
#include "scene/cityjson_reader.h"
#include "scene/scene_description.h"

namespace urbanray::scene {

// The city-model formats urbanray reads.
enum class CityModelFormat : std::uint8_t { city_json, city_gml, obj };
std::string_view city_model_format_name(CityModelFormat format);  // "CityJSON"

// The format of a model's text (city_model_text's: a zip already opened), by its content;
// nullopt for any other file.
std::optional<CityModelFormat> city_model_format(const std::string& text);

// "not a city model urbanray reads: the file looks like ...; city models are ...", for a
// text city_model_format does not know.
std::string not_a_city_model(const std::string& text);

// The model in `text`, read by the reader of `format`.
CityModel read_city_model(const std::string& path, const std::string& text, CityModelFormat format,
                          const CityModelOptions& options, std::vector<std::string>& warnings);

// Reads the model each <buildings><city file="..."> names (relative to the scene file) into
// its description. InputError at the <city> element when the file is missing or is not a
// city model urbanray reads; the model's own errors at their line in the model. Reads the
// relief a <terrain relief="..."> names too (from the <city> of the same file when there is
// one), and fails at the attribute when that model has no TIN relief.
void append_city_models(SceneDescription& description, std::vector<std::string>& warnings);

// A scene of the model alone: default settings, no site (the location comes from the
// model's CRS), a ground around the buildings (city_buildings.h).
SceneDescription city_model_scene_description(CityModel model);

}  // namespace urbanray::scene
