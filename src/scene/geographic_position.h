// Latitude and longitude of a point given in a projected coordinate reference system, by
// PROJ (the transformation EPSG's database names for the pair; no grid files are needed at
// the metre accuracy the sun's position asks for).
#pragma once

#include <optional>
#include <string>

#include "core/vec.h"

namespace urbanray::scene {

struct GeographicPosition {
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
};

// nullopt, with `error` saying why, when PROJ does not know the CRS or cannot transform the
// point.
std::optional<GeographicPosition> geographic_position(const std::string& crs, const Vec3& point_m,
                                                      std::string& error);

}  // namespace urbanray::scene
