// `urbanray weather scene.xml [--csv FILE]`: the forcing the simulation will use at each step
// of the scene's <time>, from its <weather>.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "apps/urbanray/command.h"
#include "apps/urbanray/output_path.h"
#include "core/atomic_file.h"
#include "core/input_error.h"
#include "output/forcing_table.h"
#include "scene/scene_loader.h"
#include "sky/forcing.h"

namespace urbanray::cli {

void add_weather_command(CLI::App& app, CommandAction& action) {
  struct Options {
    std::string scene_path;
    std::string csv_path;
  };
  auto options = std::make_shared<Options>();
  auto* command = app.add_subcommand(
      "weather",
      "Per step: sun position, irradiance, air temperature, humidity, wind, sky longwave");
  command->add_option("scene", options->scene_path, "Scene file with <time> and <weather>")
      ->required();
  command->add_option("--csv", options->csv_path,
                      "Write the table to this CSV file instead of stdout");
  command->callback([options, &action] {
    action = [options] {
      if (!options->csv_path.empty()) require_writable_file_location(options->csv_path);
      const auto scene = scene::load_scene(options->scene_path);
      if (!scene.period || !scene.weather) {
        throw InputError(
            FileLocation{options->scene_path, 0, 0},
            std::string("<scene>: `urbanray weather` needs ") +
                (!scene.period ? "a <time start=... end=... step_min=...> element"
                               : "a <weather epw=...|umep=...|clear_sky=\"true\"> element"));
      }
      std::vector<std::string> warnings;
      const auto steps =
          sky::compute_forcing(scene.location.site(), *scene.period, *scene.weather, &warnings);
      for (const auto& warning : warnings) std::cerr << "urbanray: warning: " << warning << "\n";
      const std::string csv = output::forcing_table_csv(steps);
      if (options->csv_path.empty()) {
        std::cout << csv;
      } else {
        write_file_atomically(options->csv_path, csv);
      }
    };
  });
}

}  // namespace urbanray::cli
