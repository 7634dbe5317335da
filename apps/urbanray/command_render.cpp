// `urbanray render scene.xml (--camera NAME | --eye X,Y,Z --look-at X,Y,Z) [--mode ...]
// [--time ISO] [--run DIR] ... -o image.png`: one picture of the scene, in the visual mode
// (textures, sun and shadows) or a per-element field in false colour, from a finished run or
// simulated on the spot (docs/rendering.md, "urbanray render"). Every input is checked before
// the picture is made, and the PNG is written whole or not at all.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "apps/urbanray/backend_option.h"
#include "apps/urbanray/command.h"
#include "apps/urbanray/output_path.h"
#include "apps/urbanray/progress_bar.h"
#include "apps/urbanray/render_camera.h"
#include "core/angles.h"
#include "core/input_error.h"
#include "core/number_parsing.h"
#include "pipeline/run_options.h"
#include "render/picture_time.h"
#include "render/render_inputs.h"
#include "render/render_mode.h"
#include "render/renderer.h"
#include "scene/scene_loader.h"

namespace urbanray::cli {
namespace {

std::string in_quotes(std::string_view text) { return "\"" + std::string(text) + "\""; }

// "%.6g": short enough for a message, and enough digits to tell values apart.
std::string short_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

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

// "sun elevation 53.2 deg, azimuth 181.4 deg", or that it is night.
std::string describe_sun(const Vec3& sun) {
  if (sun.z <= 0.0) return "sun below the horizon (night)";
  double azimuth_deg = std::atan2(sun.x, sun.y) * kDegreesPerRadian;  // clockwise from north
  if (azimuth_deg < 0.0) azimuth_deg += 360.0;
  char text[96];
  std::snprintf(text, sizeof text, "sun elevation %.1f deg, azimuth %.1f deg",
                std::asin(std::min(1.0, sun.z)) * kDegreesPerRadian, azimuth_deg);
  return text;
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

      // Step 2: the inputs (geometry and fields) and the step or time of the picture.
      std::unique_ptr<render::RenderInputs> inputs;
      std::size_t step = 0;
      std::optional<sky::LocalDateTime> picture_time;  // none for sky_view without a run
      Vec3 sun{0.0, 0.0, 1.0};
      bool material_detail = options->material_detail.value_or(scene.settings.material_detail);
      if (!options->run_directory.empty()) {
        inputs = render::RenderInputs::from_run(std::move(scene), options->run_directory,
                                                options->backend);
        if (options->material_detail.value_or(false) && !inputs->material_detail()) {
          throw InputError("--material-detail: the run " + options->run_directory +
                           " was made without material detail, so it has one value per patch; "
                           "leave the option out, or run the scene with --material-detail");
        }
        material_detail = options->material_detail.value_or(inputs->material_detail());
        const std::vector<sky::LocalDateTime> times = inputs->step_times();
        step = time ? render::step_at_time(times, *time,
                                           "the run's steps (" + options->run_directory + ")")
                    : render::default_step(times, location);
        picture_time = inputs->steps()[step].time;
        sun = inputs->steps()[step].sun_direction;
      } else if (!is_step_field_mode(mode)) {
        // Visual and sky view need no physics run: the geometry (and the sun) is enough.
        if (mode.is_visual()) {
          if (time) {
            picture_time = *time;
          } else if (scene.period) {
            const std::vector<sky::LocalDateTime> times = render::period_step_times(*scene.period);
            picture_time = times[render::default_step(times, location)];
          } else {
            throw InputError(
                "--time: needed for a visual picture of a scene without <time> "
                "(the default is solar noon of its first day), e.g. --time "
                "2003-07-30T12:00");
          }
          sun = render::sun_direction_at(location, *picture_time);
        }
        inputs =
            render::RenderInputs::geometry(std::move(scene), material_detail, options->backend);
      } else {
        // A step field on the spot: the run's pipeline over the spin-up and the period up to
        // the picture's step (all of the period for a range over it).
        if (!scene.period) {
          throw InputError("--mode " + options->mode +
                           ": needs --run DIR (a finished `urbanray run`) or a scene with <time> "
                           "and <weather> to simulate up to --time; the scene " +
                           scene.source_path.string() + " has no <time>");
        }
        const std::vector<sky::LocalDateTime> times = render::period_step_times(*scene.period);
        step =
            time ? render::step_at_time(
                       times, *time, "the scene's <time> (" + scene.period->where.to_string() + ")")
                 : render::default_step(times, location);
        pipeline::RunOptions run = pipeline::run_options_for(scene);
        run.backend = options->backend;
        run.material_detail = material_detail;
        const std::optional<std::size_t> last_step =
            period_range ? std::nullopt : std::optional<std::size_t>(step);
        const std::string name = scene.name;
        {
          ProgressBar bar("simulating " + name +
                          (last_step ? " up to " + sky::format_iso(times[step]) : ""));
          inputs = render::RenderInputs::simulate(
              std::move(scene), run, last_step,
              [&bar](std::size_t done, std::size_t total) { bar.update(done, total); });
        }
        for (const auto& warning : inputs->warnings()) {
          std::cerr << "urbanray: warning: " << warning << "\n";
        }
        picture_time = inputs->steps()[step].time;
      }

      if (period_range) range = inputs->field_range(mode, material_detail);

      // Step 3: the picture.
      const render::Renderer renderer(inputs->mesh(), inputs->render_tracer());
      materials::Image image;
      std::string what = std::string(to_string(mode));
      if (picture_time && (mode.is_visual() || render::is_step_field_mode(mode))) {
        what += " at " + sky::format_iso(*picture_time);
      }
      if (mode.is_visual()) {
        render::VisualSettings settings;
        settings.sun_direction = sun;
        // Windows are drawn unless --no-material-detail asks for the physics' uniform walls.
        settings.material_detail = options->material_detail.value_or(true);
        settings.samples_per_pixel = options->samples_per_pixel;
        settings.seed = options->seed;
        image = renderer.render_visual(camera, settings);
        what += ", " + describe_sun(sun);
      } else {
        const render::FieldValues field = inputs->field(mode, step, material_detail);
        render::FieldSettings settings;
        settings.label = field.label;
        settings.unit = field.unit;
        settings.colour_map =
            options->colour_map ? *colour_map_from_string(*options->colour_map) : field.colour_map;
        settings.range = range;
        settings.samples_per_pixel = options->samples_per_pixel;
        settings.seed = options->seed;
        const render::FieldImage picture =
            renderer.render_field_image(camera, field.values, *field.elements, settings);
        image = picture.image;
        what += ", range " + short_number(picture.range.min) + " to " +
                short_number(picture.range.max) + " " + field.unit +
                (period_range ? " (over the period)"
                 : range      ? ""
                              : " (automatic)") +
                (inputs->material_detail()
                     ? (material_detail ? ", per element" : ", per patch (mean of its elements)")
                     : "");
      }
      image.write_png(options->output_path);
      std::cout << "wrote " << options->output_path << ": " << image.width() << "x"
                << image.height() << ", " << what << "\n";
    };
  });
}

}  // namespace urbanray::cli
