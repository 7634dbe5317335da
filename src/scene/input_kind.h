// What a file looks like, from its first bytes: for the importers to tell their inputs
// (scene_importer.h), and for the message when none takes it, so that a user who gives urbanray a
// CityJSON model, a raster or a weather file learns what it took the file for instead of reading an
// XML parser's error.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace urbanray::scene {

// The formats told apart, by their first bytes (a CityJSON object by its "type" anywhere).
enum class InputFormat : std::uint8_t {
  empty,      // nothing but blanks
  xml,        // XML of any root but CityGML's
  city_gml,   // XML with a <CityModel> root
  city_json,  // JSON with "type": "CityJSON" (or "CityObjects")
  geojson,    // JSON with "type": "FeatureCollection"
  json,
  tiff,  // a TIFF image, such as a GeoTIFF raster
  png,
  jpeg,
  zip,
  gzip,
  binary,    // other bytes with a NUL among them
  quic,      // QUIC's QU_buildings.inp: "!QUIC <version>" first
  epw,       // "LOCATION," first
  umep_met,  // "%iy" first
  obj,       // "v " and "f " lines
  text,      // anything else
};

InputFormat input_format(std::string_view text);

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
