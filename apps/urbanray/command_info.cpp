// `urbanray info scene.xml [--json]`: what a scene holds once meshed.
#include <iostream>
#include <memory>
#include <string>

#include "apps/urbanray/command.h"
#include "mesh/mesh.h"
#include "output/scene_summary.h"
#include "scene/scene_loader.h"

namespace urbanray::cli {

void add_info_command(CLI::App& app, CommandAction& action) {
  struct Options {
    std::string scene_path;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  auto* command = app.add_subcommand(
      "info", "Counts of buildings, faces, patches and triangles, and area by surface kind");
  command->add_option("scene", options->scene_path, "Scene file (XML, version 1)")->required();
  command->add_flag("--json", options->json,
                    "JSON with keys buildings, faces, patches, triangles, area_m2");
  command->callback([options, &action] {
    action = [options] {
      const auto scene = scene::load_scene(options->scene_path);
      const auto mesh = mesh::build_mesh(scene);
      const auto summary = output::summarize(scene, mesh);
      std::cout << (options->json ? output::summary_json(summary) : output::summary_text(summary));
    };
  });
}

}  // namespace urbanray::cli
