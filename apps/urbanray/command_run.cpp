// `urbanray run scene.xml --out DIR`: the main job. Loads and meshes the scene, computes its
// forcing, runs the pipeline (view factors, shortwave, longwave, energy balance, sensors) over
// the scene's <time>, and writes the results to DIR (docs/outputs.md). Nothing is written
// unless the input is valid and the run succeeded.
#include <chrono>
#include <iostream>
#include <memory>
#include <string>

#include "apps/urbanray/backend_option.h"
#include "apps/urbanray/command.h"
#include "apps/urbanray/output_path.h"
#include "apps/urbanray/progress_bar.h"
#include "apps/urbanray/run_outputs.h"
#include "apps/urbanray/run_pipeline.h"
#include "scene/scene_loader.h"

namespace urbanray::cli {

void add_run_command(CLI::App& app, CommandAction& action) {
  struct Options {
    std::string scene_path;
    std::string output_directory;
    std::string epw_path;
    std::string umep_path;
    std::string sky = "perez";
    std::optional<double> deep_soil_temperature_C;
    RunOptions run;
  };
  auto options = std::make_shared<Options>();
  auto* command = app.add_subcommand("run", "Run a scene over its <time> and write the results");
  command->add_option("scene", options->scene_path, "Scene file (XML, version 1)")->required();
  command->add_option("--out", options->output_directory, "Folder for the results")->required();
  auto* epw = command->add_option("--epw", options->epw_path,
                                  "Weather from this EPW file instead of the scene's <weather>");
  command->add_option("--umep", options->umep_path,
                      "Weather from this UMEP met file instead of the scene's <weather>")
      ->excludes(epw);
  command->add_option("--sample-grid", options->run.view_factors.sample_grid_n,
                      "Sample points per patch: an N x N stratified grid")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  command->add_option("--rays-per-point", options->run.view_factors.rays_per_point,
                      "Cosine-weighted hemisphere rays per sample point")
      ->check(CLI::Range(1, 1 << 20))
      ->capture_default_str();
  command->add_option("--sensor-rays", options->run.sensor_rays,
                      "Cosine-weighted rays per sensor plane")
      ->check(CLI::Range(1, 1 << 24))
      ->capture_default_str();
  command->add_option("--sky", options->sky, "Diffuse sky radiance: perez or isotropic")
      ->check(CLI::IsMember({"perez", "isotropic"}))
      ->capture_default_str();
  command->add_option("--spin-up-days", options->run.spin_up_days,
                      "Repeats of the first day before the period, so results do not depend "
                      "on the initial temperatures")
      ->check(CLI::Range(0, 30))
      ->capture_default_str();
  command->add_option("--indoor-temperature", options->run.indoor_temperature_C,
                      "Indoor air temperature behind walls and roofs, C")
      ->check(CLI::Range(-50.0, 60.0))
      ->capture_default_str();
  command->add_option("--deep-soil-temperature", options->deep_soil_temperature_C,
                      "Soil temperature 1 m below the ground, C (default: the period's mean air "
                      "temperature)")
      ->check(CLI::Range(-50.0, 60.0));
  add_backend_option(*command, options->run.backend);
  command->callback([options, &action] {
    action = [options] {
      using Clock = std::chrono::steady_clock;
      const auto start = Clock::now();
      RunOptions run = options->run;
      run.sky = options->sky == "isotropic" ? radiation::DiffuseSkyModel::isotropic
                                            : radiation::DiffuseSkyModel::perez;
      run.deep_soil_temperature_C = options->deep_soil_temperature_C;
      const FileLocation command_line{"command line", 0, 0};
      if (!options->epw_path.empty()) {
        run.weather = sky::WeatherSource{sky::WeatherSourceKind::epw, options->epw_path, {}, command_line};
      } else if (!options->umep_path.empty()) {
        run.weather = sky::WeatherSource{sky::WeatherSourceKind::umep, options->umep_path, {}, command_line};
      }
      RunPipeline pipeline(scene::load_scene(options->scene_path), run);
      for (const auto& warning : pipeline.warnings()) std::cerr << "urbanray: warning: " << warning << "\n";
      RunTiming timing;
      timing.setup_s = std::chrono::duration<double>(Clock::now() - start).count();
      {
        ProgressBar bar("running " + pipeline.scene().name);
        pipeline.run([&bar](std::size_t done, std::size_t total) { bar.update(done, total); });
      }
      timing.run_s = std::chrono::duration<double>(Clock::now() - start).count() - timing.setup_s;

      // Everything that can fail on the input has run: only now touch the output folder.
      prepare_output_directory(options->output_directory);
      const std::vector<std::string> written =
          write_run_outputs(pipeline, timing, options->output_directory);
      const simulation::Simulation& sim = pipeline.simulation();
      std::cout << "scene      " << pipeline.scene().name << "\n"
                << "elements   " << pipeline.elements().elements.size() << "\n"
                << "steps      " << sim.forcing().size() - sim.spin_up_steps() << " (+"
                << sim.spin_up_steps() << " spin-up)\n"
                << "ray tracer " << pipeline.tracer().backend_name() << "\n"
                << "time       " << timing.setup_s + timing.run_s << " s\n"
                << "max energy residual " << pipeline.energy_model().max_residual_W_m2()
                << " W/m2\n"
                << "wrote      " << options->output_directory << "/{";
      for (std::size_t i = 0; i < written.size(); ++i) std::cout << (i ? ", " : "") << written[i];
      std::cout << "}\n";
    };
  });
}

}  // namespace urbanray::cli
