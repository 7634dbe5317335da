// One picture as `urbanray render` makes it (docs/rendering.md, "urbanray render"): from the
// scene, a camera and what is asked - the mode, the time, a finished run or none - it chooses
// the inputs (a run's fields, a simulation up to the picture's step, or the geometry alone for
// the visual mode and the sky view factor), the step and the sun, and renders. Every input is
// checked before any slow work; errors are InputErrors naming the command line's options.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/colour_map_name.h"
#include "materials/image.h"
#include "render/camera.h"
#include "render/field_settings.h"
#include "render/render_mode.h"
#include "scene/scene.h"
#include "sky/local_time.h"

namespace urbanray::render {

struct PictureRequest {
  RenderMode mode;                         // visual unless set
  std::optional<sky::LocalDateTime> time;  // default: the first step at or after solar noon
  std::filesystem::path run_directory;     // a finished run's folder; empty: none
  std::optional<bool> material_detail;     // default: the run's, or the scene's setting
  std::string backend;                     // a built ray-tracing backend
  std::optional<ValueRange> range;         // a field mode's colours; default: automatic
  bool range_over_period = false;          // the range of every step instead
  std::optional<ColourMap> colour_map;     // default: the field's own
  int samples_per_pixel = 4;
  std::uint64_t seed = 1;
  // Told, when the picture needs a simulation, what is simulated and how far it got.
  std::function<void(const std::string& what, std::size_t done, std::size_t total)> progress;
};

struct Picture {
  materials::Image image;
  // What it shows: "temperature at 2003-07-30T13:00:00+01:00, range 290 to 320 K (automatic)".
  std::string description;
  std::vector<std::string> warnings;  // of a simulation (a weather file far from the site, ...)
};

Picture make_picture(scene::Scene scene, const Camera& camera, const PictureRequest& request);

// "sun elevation 53.2 deg, azimuth 181.4 deg", or that it is night.
std::string describe_sun(const Vec3& sun_direction);

}  // namespace urbanray::render
