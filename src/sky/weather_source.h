// Where a simulation's weather comes from (a scene's <weather>): an EPW file, a UMEP met
// file, or the synthetic clear sky for users without a weather file.
#pragma once

#include <filesystem>

#include "core/file_location.h"
#include "sky/air_temperature_cycle.h"
#include "sky/clear_sky.h"
#include "sky/sky_longwave.h"
#include "sky/weather_gaps.h"

namespace urbanray::sky {

enum class WeatherSourceKind { epw, umep, clear_sky };

// The synthetic clear sky: Ineichen-Perez irradiance (clear_sky.h) under a daily air
// temperature cycle, with constant humidity and wind. Defaults are a mild summer day.
struct SyntheticWeather {
  double linke_turbidity = kDefaultLinkeTurbidity;
  DailyTemperatureCycle air_temperature;  // min 15 C at 05 h, max 25 C at 15 h
  double relative_humidity_percent = 60.0;
  double wind_speed_m_s = 2.0;
};

struct WeatherSource {
  WeatherSourceKind kind = WeatherSourceKind::clear_sky;
  std::filesystem::path file;  // epw and umep: resolved relative to the scene file
  SyntheticWeather synthetic;  // clear_sky
  // Files: the wind where the file gives none in any row (weather_gaps.h).
  double missing_wind_speed_m_s = kMissingWindSpeed_m_s;
  // How the sky's longwave is completed where the weather does not give it (sky_longwave.h).
  ClearSkyEmissivity sky_emissivity = ClearSkyEmissivity::clark_allen;
  FileLocation where;
};

}  // namespace urbanray::sky
