// Wavefront OBJ models (SketchUp, Rhino, Blender exports) through tinyobjloader: each object
// ("o") or group ("g") is a building, its faces the hull's polygons (classified by their
// normals), each face keeping the name of its material ("usemtl") for the scene's map from
// OBJ materials to urbanray materials (<city><material obj="..." is="..."/>).
#pragma once

#include <string>
#include <vector>

#include "scene/city_model.h"
#include "scene/cityjson_reader.h"

namespace urbanray::scene {

bool is_obj(const std::string& text);

// The model's buildings. Coordinates are metres; `options.up_axis` 'y' turns a Y-up file
// (Blender's default export) to urbanray's Z-up: (x, y, z) -> (x, -z, y). OBJ names no CRS.
// InputError at path:line for what tinyobjloader rejects.
CityModel read_obj(const std::string& path, const std::string& text,
                   const CityModelOptions& options, std::vector<std::string>& warnings);

}  // namespace urbanray::scene
