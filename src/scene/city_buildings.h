// A city model's buildings as scene buildings: each hull in the input's coordinates, set on
// the flat ground, with the footprint, base and height <cityConfiguration> rules and sensor
// checks read.
#pragma once

#include <cstdint>

#include <string>
#include <vector>

#include "scene/scene.h"
#include "scene/scene_description.h"

namespace urbanray::scene {

// How city buildings are placed in height: on the flat ground, or where the model puts them
// (on a terrain, whose heights are the model's too).
enum class CityHeights : std::uint8_t { on_flat_ground, as_modelled };

// The buildings of a <city> (or of a model given alone), with ids first_id, first_id + 1, ...
// in model order. On the flat ground every building - a whole building with all its parts -
// is moved down or up so that its lowest point is at z = 0: a model's heights are above sea
// level, and the ground here is one plane. As modelled, they keep the model's heights. A polygon
// whose model material is mapped by a <material obj=... is=...> gets that material; model materials
// without one are listed in a warning. Throws InputError for unknown materials.
std::vector<Building> city_buildings(const CityModelDescription& city, int first_id,
                                     CityHeights heights, std::vector<std::string>* warnings);

// The first id after every building's: where the buildings a model or raster adds start.
int next_free_building_id(const std::vector<Building>& buildings);

// A ground of the default ground material (asphalt) over the rectangle [lower, upper], for
// scenes whose data bring none (a model, rasters, a terrain).
Ground ground_over(const FileLocation& where, Vec2 lower_m, Vec2 upper_m);

// The ground a model given without a <ground> stands on: the buildings' bounding box with
// a margin on every side of the highest top above the lowest base (on the flat ground, the
// tallest building's height), at z = 0.
Ground ground_around(const std::vector<Building>& buildings, const FileLocation& where);

}  // namespace urbanray::scene
