// What a file looks like, from its first bytes: for the message when no scene importer takes
// it (scene_importer.h), so that a user who gives urbanray a CityJSON model, a raster or a
// weather file learns what it took the file for instead of reading an XML parser's error.
#pragma once

#include <string>
#include <string_view>

namespace urbanray::scene {

// A phrase: "a CityJSON city model (JSON with \"type\": \"CityJSON\")" (looked for in all
// the text: a CityJSON object's keys come in any order), "a TIFF image (a GeoTIFF raster?)",
// "a CityGML city model (XML with a <CityModel> root)", "a Wavefront OBJ mesh", "an
// EnergyPlus weather file (EPW; ...)", "an empty file", "a text file starting \"...\"", ...
std::string input_kind(std::string_view text);

// The name of the first element of an XML text (after a byte order mark, blanks, the
// declaration, comments and a DOCTYPE), without its namespace prefix; empty when there is none
// to be found.
std::string first_xml_element(std::string_view text);

}  // namespace urbanray::scene
