// Stage 3 for buildings: a building description (from the scene file or from QUIC) -> a
// validated scene::Building with a counter-clockwise footprint.
#pragma once

#include "scene/quic_buildings_file.h"
#include "scene/scene.h"
#include "scene/scene_description.h"

namespace urbanray::scene {

// A <building>: either a box (x_m, y_m, length_m, width_m, optional rotation_deg) or a
// <footprint>. Throws InputError for mixed or missing geometry, non-positive sizes, a
// negative base, an id out of range, unknown materials or a bad footprint. Does not check
// that the id is unique (that needs the whole scene).
Building build_building(const BuildingDescription& description);

// A solid QUIC building, with the default wall and roof materials. Sizes were checked when
// the file was read; a polygon footprint is checked here (errors at its "!Start Polygon"
// line).
Building build_quic_building(const QuicBuilding& quic);

}  // namespace urbanray::scene
