// `urbanray render scene.xml (--camera NAME | --eye X,Y,Z --look-at X,Y,Z) [--mode ...]
// [--time ISO] [--run DIR] ... -o image.png`: one picture of the scene, in the visual mode
// (textures, sun and shadows) or a per-element field in false colour, from a finished run or
// simulated on the spot (docs/rendering.md, "urbanray render"). Every input is checked before
// the picture is made, and the PNG is written whole or not at all.
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "apps/urbanray/backend_option.h"
#include "apps/urbanray/command.h"
#include "apps/urbanray/output_path.h"
#include "apps/urbanray/progress_bar.h"
#include "apps/urbanray/render_camera.h"
#include "core/input_error.h"
#include "core/number_parsing.h"
#include "render/picture.h"
#include "render/picture_time.h"
#include "render/render_mode.h"
#include "scene/scene_loader.h"

namespace urbanray::cli {
namespace {

std::string in_quotes(std::string_view text) { return "\"" + std::string(text) + "\""; }

// --range MIN,MAX: two finite numbers, MIN < MAX (the other choice, `period`, is read apart).
render::ValueRange parse_range(std::string_view text) {
  const std::size_t comma = text.find(',');
  const std::optional<double> min =
      comma == std::string_view::npos ? std::nullopt : parse_finite_double(text.substr(0, comma));
  const std::optional<double> max =
      comma == std::string_view::npos ? std::nullopt : parse_finite_double(text.substr(comma + 1));
  if (!min || !max || !(*min < *max)) {
    throw InputError("--range " + in_quotes(text) +
                     ": expected MIN,MAX, two finite numbers with MIN < MAX in the mode's unit "
                     "(e.g. --range 280,330 for temperature in K), or period: the range over "
                     "every step");
  }
  return {*min, *max};
}

}  // namespace

void add_render_command(CLI::App& app, CommandAction& action) {
  struct Options {
    std::string scene_path;
    std::string output_path;
    CameraOptions camera;
    std::string mode = "visual";
    std::optional<std::string> time;
    std::string run_directory;
    int samples_per_pixel = 4;
    std::optional<std::string> range;
    std::uint64_t seed = 1;
    std::optional<std::string> colour_map;
    std::optional<bool> material_detail;
    std::string backend;
  };
  auto options = std::make_shared<Options>();
  auto* command = app.add_subcommand(
      "render", "Render a picture of a scene: visual (sun and shadows) or a field in false colour");
  command->add_option("scene", options->scene_path, "Scene file (XML, version 1)")->required();
  command->add_option("-o,--output", options->output_path, "The picture, a PNG file")->required();
  auto* camera_option =
      command->add_option("--camera", options->camera.name, "A <camera> of the scene, by name");
  auto* eye_option = command->add_option("--eye", options->camera.eye,
                                         "Camera position X,Y,Z in metres (instead of --camera)");
  camera_option->excludes(eye_option);
  command
      ->add_option("--look-at", options->camera.look_at,
                   "The point X,Y,Z at the image's centre (with --eye)")
      ->needs(eye_option);
  command->add_option("--up", options->camera.up, "The image's up direction X,Y,Z (default 0,0,1)")
      ->needs(eye_option);
  command
      ->add_option("--fov", options->camera.fov_deg,
                   "Vertical field of view in degrees, in (0, 180) (default 60)")
      ->needs(eye_option);
  command->add_option("--size", options->camera.size,
                      "Image size WIDTHxHEIGHT in pixels (default: the camera's, or 1280x720)");
  command
      ->add_option("--mode", options->mode,
                   "What the picture shows: " + render::render_mode_names())
      ->check(CLI::IsMember(render::render_mode_name_list()))
      ->capture_default_str();
  command->add_option(
      "--time", options->time,
      "Local time of the picture, ISO 8601 (2003-07-30T12:00[+01:00]); default: the "
      "first step at or after solar noon of the first day");
  command->add_option("--run", options->run_directory,
                      "Fields from this finished `urbanray run` output folder (default: simulate "
                      "up to --time)");
  command->add_option("--spp", options->samples_per_pixel, "Samples per pixel")
      ->check(CLI::Range(1, 1 << 16))
      ->capture_default_str();
  command->add_option(
      "--range", options->range,
      "Colour range MIN,MAX of a field mode, or `period`: over every step (default: "
      "what the picture shows)");
  command->add_option("--seed", options->seed, "Seed of the pixel sampling")->capture_default_str();
  command
      ->add_option("--colour-map", options->colour_map,
                   "Colour map of a field mode: viridis or inferno (default: the field's own, "
                   "inferno for temperature)")
      ->check(CLI::IsMember({"viridis", "inferno"}));
  // A flag function, not add_flag on the optional: CLI11 sets an add_flag optional<bool> to
  // false when the flag is absent, which would hide the run's or the scene's default.
  command->add_flag_function(
      "--material-detail,!--no-material-detail",
      [options](std::int64_t count) { options->material_detail = count > 0; },
      "Field values per material of the windows (default: as the run, or the scene's "
      "<settings material_detail>); off shows each patch's mean");
  add_backend_option(*command, options->backend);

  command->callback([options, &action] {
    action = [options] {
      // Step 1: everything the command line and the scene say, checked before any work.
      scene::Scene scene = scene::load_scene(options->scene_path);
      const render::Camera camera = camera_from_options(scene, options->camera);
      require_png_location(options->output_path, "-o");
      const render::RenderMode mode = *render::render_mode_from_string(options->mode);
      std::optional<render::ValueRange> range;
      const bool period_range = options->range == "period";
      if (options->range) {
        if (!is_field_mode(mode)) {
          throw InputError("--range: only for the false-colour modes (" +
                           render::render_mode_names() + " but visual); --mode is visual");
        }
        if (!period_range) range = parse_range(*options->range);
      }
      const scene::Location location = scene.location;
      std::optional<sky::LocalDateTime> time;
      if (options->time) time = render::parse_time_option(*options->time, location);

      // Step 2: the picture (render/picture.h).
      render::PictureRequest request;
      request.mode = mode;
      request.time = time;
      request.run_directory = options->run_directory;
      request.material_detail = options->material_detail;
      request.backend = options->backend;
      request.range = range;
      request.range_over_period = period_range;
      if (options->colour_map) request.colour_map = colour_map_from_string(*options->colour_map);
      request.samples_per_pixel = options->samples_per_pixel;
      request.seed = options->seed;
      std::unique_ptr<ProgressBar> bar;
      request.progress = [&bar](const std::string& what, std::size_t done, std::size_t total) {
        if (!bar) bar = std::make_unique<ProgressBar>(what);
        bar->update(done, total);
      };
      const render::Picture picture = render::make_picture(std::move(scene), camera, request);
      bar.reset();
      for (const auto& warning : picture.warnings) {
        std::cerr << "urbanray: warning: " << warning << "\n";
      }
      const materials::Image& image = picture.image;
      const std::string& what = picture.description;
      image.write_png(options->output_path);
      std::cout << "wrote " << options->output_path << ": " << image.width() << "x"
                << image.height() << ", " << what << "\n";
    };
  });
}

}  // namespace urbanray::cli
