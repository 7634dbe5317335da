#include "core/colour_map_name.h"

namespace urbanray {

std::string_view to_string(ColourMap map) {
  return map == ColourMap::inferno ? "inferno" : "viridis";
}

std::optional<ColourMap> colour_map_from_string(std::string_view name) {
  if (name == "viridis") return ColourMap::viridis;
  if (name == "inferno") return ColourMap::inferno;
  return std::nullopt;
}

}  // namespace urbanray
