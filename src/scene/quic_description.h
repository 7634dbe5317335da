// QUIC's buildings as scene descriptions (stage 2 of scene loading, scene_description.h): each
// solid building of a QU_buildings.inp (quic_buildings_file.h) becomes a BuildingDescription
// located at its lines of the QUIC file, so that the scene builder checks and builds it like
// any <building>, and errors name the QUIC file and "QUIC building N". Rectangular and
// elliptical buildings (read as their bounding box) become boxes rotated about
// quic_box_corner, polygon ones footprints; default materials. Two uses:
//
//   <buildings quic="QU_buildings.inp"/> in a scene file: append_quic_buildings adds them after
//   the file's own buildings;
//   a QUIC project given alone (`urbanray info QU_buildings.inp`, the QUIC scene importer):
//   quic_project_description makes a whole scene of them.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scene/quic_buildings_file.h"
#include "scene/scene.h"
#include "scene/scene_description.h"

namespace urbanray::scene {

// The solid buildings of the file as building descriptions, in file order.
std::vector<BuildingDescription> quic_building_descriptions(const QuicBuildingsFile& file);

// The note that the file's canopies (vegetation) were skipped, when it had any.
std::optional<std::string> quic_canopy_warning(const QuicBuildingsFile& file);

// Reads the file of description.buildings->quic (relative to the scene file) and appends its
// buildings to description.buildings->buildings; the canopy note goes to `warnings`. Throws
// InputError at the quic attribute for an empty or missing file, and as the QUIC reader does.
void append_quic_buildings(SceneDescription& description, std::vector<std::string>& warnings);

// A QUIC project as a scene: no site (QUIC files carry none: latitude, longitude, UTC offset
// and elevation 0), the default settings, a ground of the default ground material covering
// the buildings' bounding box plus a margin of the tallest building's top (so that shadows and
// reflections near the edge land on it), and the buildings. Duplicate building numbers are an
// InputError at the second one. `name` is the scene's name (the file's stem).
SceneDescription quic_project_description(const QuicBuildingsFile& file, const std::string& name);

}  // namespace urbanray::scene
