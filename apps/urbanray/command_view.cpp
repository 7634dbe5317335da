// `urbanray view scene.xml [--run DIR] [--camera NAME | --eye X,Y,Z --look-at X,Y,Z]
// [--size WxH] [--mode MODE] [--screenshot PATH] [--frames N]`: the interactive viewer
// (docs/viewer.md). A window shows the scene progressively ray-traced, in the visual mode or
// a run's fields in false colour; the mouse orbits, pans and zooms, keys switch the mode, the
// time step and material detail. --frames N renders N frames, saves a screenshot and exits.
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "apps/urbanray/backend_option.h"
#include "apps/urbanray/command.h"
#include "apps/urbanray/output_path.h"
#include "apps/urbanray/render_camera.h"
#include "core/input_error.h"
#include "render/picture_time.h"
#include "render/render_inputs.h"
#include "render/render_mode.h"
#include "render/renderer.h"
#include "scene/scene_loader.h"
#include "viewer/render_inputs_view_source.h"
#include "viewer/viewer_session.h"
#include "viewer/viewer_window.h"

namespace urbanray::cli {

void add_view_command(CLI::App& app, CommandAction& action) {
  struct Options {
    std::string scene_path;
    std::string run_directory;
    CameraOptions camera;
    std::string mode = "visual";
    std::optional<std::string> screenshot;
    std::optional<int> frames;
    int max_samples = viewer::kDefaultSampleCap;
    std::string backend;
  };
  auto options = std::make_shared<Options>();
  auto* command = app.add_subcommand(
      "view", "Interactive viewer: the scene ray-traced progressively, visual or a run's fields");
  command->add_option("scene", options->scene_path, "Scene file (XML, version 1)")->required();
  command->add_option("--run", options->run_directory,
                      "Fields from this finished `urbanray run` output folder (default: the "
                      "geometry only: visual and sky_view)");
  auto* camera_option =
      command->add_option("--camera", options->camera.name,
                          "A <camera> of the scene, by name (default: its first, or an "
                          "overview)");
  auto* eye = command->add_option("--eye", options->camera.eye, "Camera position X,Y,Z in metres");
  camera_option->excludes(eye);
  command
      ->add_option("--look-at", options->camera.look_at,
                   "The point X,Y,Z the camera orbits (with --eye)")
      ->needs(eye);
  command
      ->add_option("--fov", options->camera.fov_deg,
                   "Vertical field of view in degrees (with --eye)")
      ->needs(eye);
  command->add_option("--size", options->camera.size,
                      "Window size WIDTHxHEIGHT in pixels (default: the camera's, or 1280x720)");
  command
      ->add_option("--mode", options->mode, "The mode to start in: " + render::render_mode_names())
      ->check(CLI::IsMember(render::render_mode_name_list()))
      ->capture_default_str();
  command->add_option("--screenshot", options->screenshot,
                      "Screenshots (S, F12) go to this PNG (default ./urbanray-view-<n>.png)");
  command->add_option("--frames", options->frames, "Render N frames, save a screenshot and exit")
      ->check(CLI::Range(1, 1 << 20));
  command
      ->add_option("--max-samples", options->max_samples,
                   "Samples per pixel a still view converges to")
      ->check(CLI::Range(1, 1 << 16))
      ->capture_default_str();
  add_backend_option(*command, options->backend);

  command->callback([options, &action] {
    action = [options] {
      // Step 1: the command line and the scene, checked before anything slow; then a display
      // to show the window on, before the long work of loading a run.
      if (options->screenshot) require_png_location(*options->screenshot, "--screenshot");
      const render::RenderMode mode = *render::render_mode_from_string(options->mode);
      const bool with_run = !options->run_directory.empty();
      if (!with_run && render::is_step_field_mode(mode)) {
        throw InputError(
            "--mode " + options->mode +
            ": needs --run DIR, the output folder of a finished "
            "`urbanray run` of the scene; without one the viewer shows visual and sky_view");
      }
      scene::Scene scene = scene::load_scene(options->scene_path);
      if (options->camera.name || options->camera.eye) camera_from_options(scene, options->camera);
      if (options->camera.size) parse_image_size(*options->camera.size);
      const scene::Location location = scene.location;
      viewer::require_display();

      // Step 2: the scene's geometry and fields, and the camera.
      std::unique_ptr<render::RenderInputs> inputs;
      if (with_run) {
        inputs = render::RenderInputs::from_run(std::move(scene), options->run_directory,
                                                options->backend);
      } else {
        const bool material_detail = scene.settings.material_detail;
        inputs =
            render::RenderInputs::geometry(std::move(scene), material_detail, options->backend);
      }
      const render::Camera camera = view_camera(inputs->scene(), inputs->mesh(), options->camera);
      const viewer::RenderInputsViewSource source(*inputs);
      viewer::ViewState view{.mode = mode, .step = 0, .material_detail = inputs->material_detail()};
      if (!inputs->steps().empty())
        view.step = static_cast<int>(render::default_step(inputs->step_times(), location));

      // Step 3: the window.
      const render::Renderer renderer(inputs->mesh(), inputs->render_tracer());
      viewer::ViewerSession session(renderer, source, camera, view, options->max_samples);
      viewer::WindowOptions window{
          .width = camera.width,
          .height = camera.height,
          .title = "urbanray view: " + inputs->scene().name,
          .frames = options->frames,
          .screenshot = options->screenshot
                            ? std::optional<std::filesystem::path>(*options->screenshot)
                            : std::nullopt};
      std::cout
          << "urbanray view: " << inputs->scene().name << ", " << source.step_count() << " step"
          << (source.step_count() == 1 ? "" : "s") << "; left drag orbits, right drag pans, scroll "
          << "zooms; M, 1-9 or 0 mode, Left/Right time, D detail, S screenshot, R reset, Esc quits"
          << std::endl;
      viewer::run_viewer_window(session, window);
    };
  });
}

}  // namespace urbanray::cli
