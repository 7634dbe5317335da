// CityJSON 1.0, 1.1 and 2.0 and CityJSONSeq (https://www.cityjson.org/specs/), read with
// nlohmann-json: the vertex transform, geometry templates, semantic surfaces, Building and
// BuildingPart, the choice of LoD, and the attributes urbanray uses. Zipped files (a .zip
// holding one .json) are read through GDAL's /vsizip/.
#pragma once

#include <string>
#include <vector>

#include "scene/city_model.h"

namespace urbanray::scene {

struct CityModelOptions {
  // The LoD to take ("1.2", "2"; "2" takes the highest 2.x a building has); empty: each
  // building's highest.
  std::string lod;
  // OBJ only: 'z' (urbanray's, the default) or 'y' (Blender's default export), the axis that
  // points up in the file.
  char up_axis = 'z';
};

// The model's text: the file's bytes, or for a .zip the one CityJSON file inside it.
// InputError naming the file when it cannot be read or the zip holds no .json.
std::string city_model_text(const std::string& path, const std::string& bytes);

// Whether the text is CityJSON or CityJSONSeq (by content).
bool is_city_json(const std::string& text);

// The model's buildings, cleaned (city_hull.h). InputError at the line and column of a JSON
// syntax error, or at the object's id for a structure error (a vertex index out of range, an
// unknown geometry type), naming the object and what was expected. Warnings list the object
// types that are not imported and what was repaired.
CityModel read_city_json(const std::string& path, const std::string& text,
                         const CityModelOptions& options, std::vector<std::string>& warnings);

}  // namespace urbanray::scene
