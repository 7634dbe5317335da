// The camera `urbanray view` starts from: the one the command line asks for (render_camera.h:
// --camera NAME, or --eye and --look-at), else the scene's first <camera>, else an overview of
// the whole mesh.
#pragma once

#include "apps/urbanray/render_camera.h"
#include "mesh/mesh.h"
#include "render/camera.h"
#include "scene/scene.h"

namespace urbanray::cli {

// With --camera or --eye given, camera_from_options; else the scene's first camera (with
// --size's size when given), else overview_camera at --size (default 1280x720). Throws
// InputError as camera_from_options does.
render::Camera view_camera(const scene::Scene& scene, const mesh::Mesh& mesh,
                           const CameraOptions& options);

// A camera that sees the whole mesh: looking north-north-east (azimuth 30 deg) and 35 deg down
// at the centre of the mesh's bounding box, from where the box's bounding sphere fits the
// field of view (60 deg vertically, less horizontally for a portrait image).
render::Camera overview_camera(const mesh::Mesh& mesh, int width, int height);

}  // namespace urbanray::cli
