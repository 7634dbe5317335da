// Stage 3 of scene loading: a SceneDescription -> the resolved Scene, with every semantic
// rule of docs/scene-format.md checked (ranges, positive sizes, known materials, simple
// footprints and polygons, unique ids and names, sensors outside buildings) and the QUIC
// buildings file named by <buildings quic="..."> read and added.
#pragma once

#include <string>
#include <vector>

#include "scene/scene.h"
#include "scene/scene_description.h"

namespace urbanray::scene {

// Throws InputError at the offending element or attribute. Notes that are not errors (QUIC
// canopies skipped) are appended to `warnings` when it is given.
Scene build_scene(const SceneDescription& description,
                  std::vector<std::string>* warnings = nullptr);

}  // namespace urbanray::scene
