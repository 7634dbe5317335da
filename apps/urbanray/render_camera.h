// The camera a picture is taken with, from the command line: a named camera of the scene's
// <cameras> (--camera NAME) or one given by --eye, --look-at, --up and --fov, and the image
// size (--size WxH). Every bad value is an InputError naming the option (or, for a scene
// camera that cannot render, its element in the scene file).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "core/vec.h"
#include "mesh/mesh.h"
#include "render/camera.h"
#include "scene/scene.h"

namespace urbanray::cli {

struct ImageSize {
  int width = 1280;
  int height = 720;
};

// "WxH" (also "WXH"), each an integer in [1, 16384] as a scene camera's width and height.
ImageSize parse_image_size(std::string_view text, std::string_view option = "--size");

// "X,Y,Z": three finite numbers separated by commas.
Vec3 parse_vec3(std::string_view text, std::string_view option);

// The command line's camera options, as given.
struct CameraOptions {
  std::optional<std::string> name;     // --camera
  std::optional<std::string> eye;      // --eye X,Y,Z
  std::optional<std::string> look_at;  // --look-at X,Y,Z
  std::optional<std::string> up;       // --up X,Y,Z (default 0,0,1)
  std::optional<double> fov_deg;       // --fov DEG (default 60)
  std::optional<std::string> size;     // --size WxH (default: the scene camera's, or 1280x720)
};

// The camera the options ask for: the scene camera `name` (unknown: InputError listing the
// scene's camera names), or eye/look_at/up/fov; --size replaces the size. It must be able to
// render (render::Camera::problem()): else an InputError at the scene camera's element, or
// naming the options. Exactly one of name and eye must be given (InputError otherwise).
render::Camera camera_from_options(const scene::Scene& scene, const CameraOptions& options);

// The camera `urbanray view` starts from: with --camera or --eye given, camera_from_options;
// else the scene's first camera (with --size's size when given), else an overview of the whole
// mesh (render/overview_camera.h) at --size (default 1280x720). Throws InputError as
// camera_from_options does.
render::Camera view_camera(const scene::Scene& scene, const mesh::Mesh& mesh,
                           const CameraOptions& options);

}  // namespace urbanray::cli
