// Stage 3 for a scene's <time> and <weather>: the simulation period in the scene's local
// standard time and the weather source with its file resolved and its parameters checked.
#pragma once

#include <string>

#include "scene/scene.h"
#include "scene/scene_description.h"

namespace urbanray::scene {

// Times without an offset are in the scene's utc_offset_h; an explicit offset must equal it.
sky::SimulationPeriod build_period(const TimeDescription& description, const Location& location);

// Exactly one of epw, umep and clear_sky="true"; files relative to the scene file must exist.
sky::WeatherSource build_weather(const WeatherDescription& description,
                                 const std::string& scene_path);

}  // namespace urbanray::scene
