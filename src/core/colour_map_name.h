// The colour maps a false-colour picture can use, by name: the choice alone, so that a model
// can name the default map of the fields it publishes (simulation/field_descriptor.h) without
// knowing how pictures are drawn. The maps themselves are render/colour_map.h's.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace urbanray {

// Matplotlib's perceptually uniform maps (S. van der Walt and N. Smith, 2015): viridis for
// most quantities, inferno (black through red to yellow) for temperatures.
enum class ColourMap : std::uint8_t { viridis, inferno };

// "viridis" or "inferno".
std::string_view to_string(ColourMap map);
// The map of that name; nothing for any other name.
std::optional<ColourMap> colour_map_from_string(std::string_view name);

}  // namespace urbanray
