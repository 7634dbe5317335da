// `urbanray run scene.xml --out DIR`: the main job. It loads and meshes the scene, builds the
// ray tracer over it, and writes DIR/summary.json and DIR/patches.csv. The physics models
// (view factors, radiation, energy balance) join this pipeline as they land.
#include <iostream>
#include <memory>
#include <string>

#include "apps/urbanray/backend_option.h"
#include "apps/urbanray/command.h"
#include "apps/urbanray/output_path.h"
#include "core/atomic_file.h"
#include "mesh/mesh.h"
#include "output/patch_table.h"
#include "output/scene_summary.h"
#include "rt/ray_tracer_factory.h"
#include "scene/scene_loader.h"

namespace urbanray::cli {

void add_run_command(CLI::App& app, CommandAction& action) {
  struct Options {
    std::string scene_path;
    std::string output_directory;
    std::string backend;
  };
  auto options = std::make_shared<Options>();
  auto* command = app.add_subcommand("run", "Run a scene and write its results to a folder");
  command->add_option("scene", options->scene_path, "Scene file (XML, version 1)")->required();
  command->add_option("--out", options->output_directory, "Folder for the results")->required();
  add_backend_option(*command, options->backend);
  command->callback([options, &action] {
    action = [options] {
      const auto scene = scene::load_scene(options->scene_path);
      const auto mesh = mesh::build_mesh(scene);
      const auto tracer = rt::make_ray_tracer(options->backend, mesh);
      // Everything that can fail on the input has run: only now touch the output folder.
      prepare_output_directory(options->output_directory);
      const std::filesystem::path out = options->output_directory;
      const auto summary = output::summarize(scene, mesh);
      write_file_atomically(out / "summary.json", output::summary_json(summary));
      write_file_atomically(out / "patches.csv", output::patch_table_csv(mesh));
      std::cout << output::summary_text(summary) << "ray tracer " << tracer->backend_name()
                << "\nwrote      " << (out / "summary.json").string() << ", "
                << (out / "patches.csv").string() << "\n";
    };
  });
}

}  // namespace urbanray::cli
