// Stage 3 for buildings: a building description (from the scene file or from QUIC,
// quic_description.h) -> a validated scene::Building with a counter-clockwise footprint.
#pragma once

#include "scene/scene.h"
#include "scene/scene_description.h"

namespace urbanray::scene {

// A <building>: either a box (x_m, y_m, length_m, width_m, optional rotation_deg) or a
// <footprint>. Throws InputError for mixed or missing geometry, non-positive sizes, a
// negative base, an id out of range, unknown materials or a bad footprint. Does not check
// that the id is unique (that needs the whole scene).
Building build_building(const BuildingDescription& description);

}  // namespace urbanray::scene
