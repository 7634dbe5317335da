// CityGML 1.0 and 2.0 (and what of 3.0 libcitygml reads) through libcitygml: buildings and
// building parts with their semantic surfaces (WallSurface, RoofSurface, GroundSurface,
// ClosureSurface, OuterCeilingSurface, OuterFloorSurface) at LoD1 and LoD2, the srsName, and
// the attributes urbanray uses. LoD0 buildings (a footprint and a roof edge, which
// libcitygml 2.4 does not read) are extruded from their footprint to their roof edge (or
// measured height), read from the XML with pugixml.
#pragma once

#include <string>
#include <vector>

#include "scene/city_model.h"
#include "scene/cityjson_reader.h"

namespace urbanray::scene {

// Whether the text is a CityGML document (its root element a CityModel).
bool is_city_gml(const std::string& text);

// The model's buildings, cleaned (city_hull.h). InputError at the line and column of an XML
// error; warnings as read_city_json's.
CityModel read_city_gml(const std::string& path, const std::string& text,
                        const CityModelOptions& options, std::vector<std::string>& warnings);

}  // namespace urbanray::scene
