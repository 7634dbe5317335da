// Faces of a scene: walls and roofs of buildings, free surfaces, and the ground with the
// footprints of the buildings standing on it cut out. The frame rules are those of face.h.
#pragma once

#include <vector>

#include "mesh/face.h"
#include "scene/scene.h"

namespace urbanray::mesh {

// All faces, with Face::id their index: for each building (in scene order) one wall per
// footprint edge (in edge order) then its roof; then the free surfaces in scene order; then
// the ground, if the scene has one. Face::area_m2 is the area of each face's region (for the
// ground: its rectangle minus the union of the footprints of buildings with base_height_m 0,
// integrated by the slab decomposition over the patch grid's columns).
// Throws InputError for a free surface whose polygon has no area (its normal is undefined).
std::vector<Face> build_faces(const scene::Scene& scene);

}  // namespace urbanray::mesh
