// The local frame a scene is computed in. Ray tracers store single-precision coordinates: at
// x = 85,000 m a float resolves 8 mm, at 447,000 m 31 mm, so a city in its map coordinates
// (EPSG:7415, EPSG:3006, ...) would be traced with centimetre-sized gaps and overlaps. The
// scene is moved so that its origin is near its middle; the point that became the origin is
// kept (Scene::georeference) and written to the outputs.
#pragma once

#include "core/vec.h"
#include "scene/scene.h"

namespace urbanray::scene {

// The grid the origin is rounded to: whole kilometres, so a scene within 500 m of 0 keeps
// origin 0 (its coordinates unchanged) and moving a scene by whole kilometres moves its
// origin by the same amount, leaving the local coordinates - and the results - bit for bit
// the same (x - origin is exact when both lie on the same kilometre scale, Sterbenz).
inline constexpr double kOriginGrid_m = 1000.0;

// The centre of the bounds of the ground, buildings and surfaces (sensors when there is none
// of those) rounded to kOriginGrid_m in x and y; z stays 0 (heights are above the ground).
Vec3 local_origin(const Scene& scene);

// Subtracts `origin` from every position in the scene (ground, terrain, footprints, hulls,
// surfaces, sensors, cameras) and records it in scene.georeference.origin_m.
void move_to_local_origin(Scene& scene, const Vec3& origin);

}  // namespace urbanray::scene
