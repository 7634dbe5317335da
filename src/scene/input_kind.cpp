#include "scene/input_kind.h"

#include <algorithm>
#include <cctype>
#include <string_view>

namespace urbanray::scene {
namespace {

using namespace std::string_view_literals;

constexpr std::size_t kLookAhead = 4096;  // bytes read for a guess

bool starts_with(std::string_view text, std::string_view prefix) {
  return text.substr(0, prefix.size()) == prefix;
}

std::string_view without_bom_and_blanks(std::string_view text) {
  if (starts_with(text, "\xEF\xBB\xBF")) text.remove_prefix(3);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) {
    text.remove_prefix(1);
  }
  return text;
}

std::string first_line(std::string_view text) {
  const std::size_t end = std::min(text.find_first_of("\r\n"), std::size_t{60});
  std::string line(text.substr(0, end));
  if (end < text.size() && text[end] != '\r' && text[end] != '\n') line += "...";
  return line;
}

// Lines of an OBJ file: vertices "v x y z" and faces "f i j k" before anything else.
bool looks_like_obj(std::string_view text) {
  bool vertex = false, face = false;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(start, end - start);
    if (starts_with(line, "v ")) vertex = true;
    if (starts_with(line, "f ")) face = true;
    start = end + 1;
  }
  return vertex && face;
}

}  // namespace

std::string first_xml_element(std::string_view text) {
  text = without_bom_and_blanks(text.substr(0, kLookAhead));
  while (starts_with(text, "<?") || starts_with(text, "<!")) {
    const std::string_view end_mark = starts_with(text, "<!--") ? "-->" : ">";
    const std::size_t end = text.find(end_mark);
    if (end == std::string_view::npos) return {};
    text = without_bom_and_blanks(text.substr(end + end_mark.size()));
  }
  if (!starts_with(text, "<")) return {};
  std::size_t end = 1;
  while (end < text.size() &&
         (std::isalnum(static_cast<unsigned char>(text[end])) || text[end] == '_' ||
          text[end] == ':' || text[end] == '-' || text[end] == '.')) {
    ++end;
  }
  std::string name(text.substr(1, end - 1));
  if (const std::size_t colon = name.rfind(':'); colon != std::string::npos) {
    name.erase(0, colon + 1);
  }
  return name;
}

InputFormat input_format(std::string_view text) {
  const std::string_view head = text.substr(0, kLookAhead);
  if (starts_with(head, "II*\0"sv) || starts_with(head, "MM\0*"sv)) return InputFormat::tiff;
  if (starts_with(head, "\x89PNG")) return InputFormat::png;
  if (starts_with(head, "\xFF\xD8\xFF")) return InputFormat::jpeg;
  if (starts_with(head, "PK\x03\x04")) return InputFormat::zip;
  if (starts_with(head, "\x1F\x8B")) return InputFormat::gzip;
  if (std::find(head.begin(), head.end(), '\0') != head.end()) return InputFormat::binary;
  const std::string_view content = without_bom_and_blanks(head);
  if (content.empty()) return InputFormat::empty;
  if (content.front() == '{' || content.front() == '[') {
    // A CityJSON file's "type" may come last (its keys are unordered): look at all of it.
    if (text.find("\"CityJSON\"") != std::string_view::npos ||
        content.find("\"CityObjects\"") != std::string_view::npos) {
      return InputFormat::city_json;
    }
    if (content.find("\"FeatureCollection\"") != std::string_view::npos) {
      return InputFormat::geojson;
    }
    return InputFormat::json;
  }
  if (content.front() == '<') {
    return first_xml_element(content) == "CityModel" ? InputFormat::city_gml : InputFormat::xml;
  }
  if (starts_with(content, "!QUIC")) return InputFormat::quic;
  if (starts_with(content, "LOCATION,")) return InputFormat::epw;
  if (starts_with(content, "%iy") || starts_with(content, "% iy")) return InputFormat::umep_met;
  if (looks_like_obj(head)) return InputFormat::obj;
  return InputFormat::text;
}

std::string input_kind(std::string_view text) {
  switch (input_format(text)) {
    case InputFormat::empty: return "an empty file";
    case InputFormat::xml: {
      const std::string root = first_xml_element(text);
      return root.empty() ? "an XML file" : "an XML file with a <" + root + "> root";
    }
    case InputFormat::city_gml: return "a CityGML city model (XML with a <CityModel> root)";
    case InputFormat::city_json: return "a CityJSON city model (JSON with \"type\": \"CityJSON\")";
    case InputFormat::geojson: return "a GeoJSON file (JSON with \"type\": \"FeatureCollection\")";
    case InputFormat::json: return "a JSON file";
    case InputFormat::tiff: return "a TIFF image (a GeoTIFF raster?)";
    case InputFormat::png: return "a PNG image";
    case InputFormat::jpeg: return "a JPEG image";
    case InputFormat::zip: return "a ZIP archive (a zipped city model?)";
    case InputFormat::gzip: return "a gzip-compressed file";
    case InputFormat::binary: return "a binary file";
    case InputFormat::quic: return "a QUIC buildings file (QU_buildings.inp)";
    case InputFormat::epw: return "an EnergyPlus weather file (EPW; give it to urbanray run --epw)";
    case InputFormat::umep_met: return "a UMEP met file (give it to urbanray run --umep)";
    case InputFormat::obj: return "a Wavefront OBJ mesh";
    case InputFormat::text: break;
  }
  return "a text file starting \"" +
         first_line(without_bom_and_blanks(text.substr(0, kLookAhead))) + "\"";
}

}  // namespace urbanray::scene
