// A camera that sees a whole mesh, for a scene without a camera of its own (`urbanray view`).
#pragma once

#include "mesh/mesh.h"
#include "render/camera.h"

namespace urbanray::render {

// Looking north-north-east (azimuth 30 deg) and 35 deg down at the centre of the mesh's
// bounding box, from where the box's bounding sphere fits the field of view (60 deg
// vertically, less horizontally for a portrait image).
Camera overview_camera(const mesh::Mesh& mesh, int width, int height);

}  // namespace urbanray::render
