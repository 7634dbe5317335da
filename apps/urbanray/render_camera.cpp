#include "apps/urbanray/render_camera.h"

#include "core/input_error.h"
#include "core/number_parsing.h"
#include "render/overview_camera.h"

namespace urbanray::cli {
namespace {

constexpr int kMaxImageSide = 16384;  // as a scene camera's width and height

std::string in_quotes(std::string_view text) { return "\"" + std::string(text) + "\""; }

}  // namespace

ImageSize parse_image_size(std::string_view text, std::string_view option) {
  const auto bad = [&]() -> InputError {
    return InputError(std::string(option) + " " + in_quotes(text) +
                      ": expected WIDTHxHEIGHT in pixels, each an integer from 1 to " +
                      std::to_string(kMaxImageSide) + ", e.g. 1280x720");
  };
  const std::size_t x = text.find_first_of("xX");
  if (x == std::string_view::npos) throw bad();
  const std::optional<int> width = parse_int(text.substr(0, x));
  const std::optional<int> height = parse_int(text.substr(x + 1));
  if (!width || !height || *width < 1 || *height < 1 || *width > kMaxImageSide ||
      *height > kMaxImageSide) {
    throw bad();
  }
  return {*width, *height};
}

Vec3 parse_vec3(std::string_view text, std::string_view option) {
  double values[3] = {0.0, 0.0, 0.0};
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t comma = i < 2 ? text.find(',', start) : text.size();
    const std::optional<double> value =
        comma == std::string_view::npos ? std::nullopt
                                        : parse_finite_double(text.substr(start, comma - start));
    if (!value || (i == 2 && text.find(',', start) != std::string_view::npos)) {
      throw InputError(std::string(option) + " " + in_quotes(text) +
                       ": expected three finite numbers X,Y,Z in metres separated by commas, "
                       "e.g. " +
                       std::string(option) + " -40,-60,35");
    }
    values[i] = *value;
    start = comma + 1;
  }
  return {values[0], values[1], values[2]};
}

render::Camera camera_from_options(const scene::Scene& scene, const CameraOptions& options) {
  if (options.name.has_value() == options.eye.has_value()) {
    throw InputError(options.name ? "--camera and --eye: give one of them, not both"
                                  : "no camera: give --camera NAME (a <camera> of the scene) "
                                    "or --eye X,Y,Z --look-at X,Y,Z");
  }
  render::Camera camera;
  std::optional<FileLocation> where;  // a scene camera's element
  std::string what;                   // how the message names the camera
  if (options.name) {
    const scene::Camera* found = nullptr;
    std::string names;
    for (const scene::Camera& candidate : scene.cameras) {
      if (candidate.name == *options.name) found = &candidate;
      names += (names.empty() ? "" : ", ") + candidate.name;
    }
    if (found == nullptr) {
      throw InputError("--camera " + in_quotes(*options.name) + ": the scene " +
                       scene.source_path.string() + " has no such camera; " +
                       (names.empty() ? std::string("it has no <cameras>; use --eye and --look-at")
                                      : "its cameras: " + names));
    }
    camera = {found->eye_m,   found->look_at_m, found->up,
              found->fov_deg, found->width,     found->height};
    where = found->where;
    what = "<camera name=" + in_quotes(found->name) + ">";
  } else {
    if (!options.look_at)
      throw InputError("--eye needs --look-at X,Y,Z: the point the camera looks at");
    camera.eye = parse_vec3(*options.eye, "--eye");
    camera.look_at = parse_vec3(*options.look_at, "--look-at");
    if (options.up) camera.up = parse_vec3(*options.up, "--up");
    if (options.fov_deg) camera.fov_deg = *options.fov_deg;
    what = "--eye/--look-at/--up/--fov";
  }
  if (options.size) {
    const ImageSize size = parse_image_size(*options.size);
    camera.width = size.width;
    camera.height = size.height;
  }
  if (const std::optional<std::string> problem = camera.problem()) {
    if (where) throw InputError(*where, what + ": cannot render: " + *problem);
    throw InputError(what + ": cannot render: " + *problem);
  }
  return camera;
}

render::Camera view_camera(const scene::Scene& scene, const mesh::Mesh& mesh,
                           const CameraOptions& options) {
  if (options.name || options.eye) return camera_from_options(scene, options);
  if (!scene.cameras.empty()) {
    CameraOptions first = options;
    first.name = scene.cameras.front().name;
    return camera_from_options(scene, first);
  }
  const ImageSize size = options.size ? parse_image_size(*options.size) : ImageSize{};
  return render::overview_camera(mesh, size.width, size.height);
}

}  // namespace urbanray::cli
