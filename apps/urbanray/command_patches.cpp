// `urbanray patches scene.xml -o patches.csv`: one row per patch.
#include <memory>
#include <string>

#include "apps/urbanray/command.h"
#include "apps/urbanray/output_path.h"
#include "core/atomic_file.h"
#include "mesh/mesh.h"
#include "output/patch_table.h"
#include "scene/scene_loader.h"

namespace urbanray::cli {

void add_patches_command(CLI::App& app, CommandAction& action) {
  struct Options {
    std::string scene_path;
    std::string output_path;
  };
  auto options = std::make_shared<Options>();
  auto* command = app.add_subcommand("patches", "Write the patch table of a scene as CSV");
  command->add_option("scene", options->scene_path, "Scene file (XML, version 1)")->required();
  command
      ->add_option("-o,--output", options->output_path,
                   "CSV file: patch_id,building_id,surface,face_id,cx_m,cy_m,cz_m,nx,ny,nz,"
                   "area_m2,material")
      ->required();
  command->callback([options, &action] {
    action = [options] {
      require_writable_file_location(options->output_path);
      const auto scene = scene::load_scene(options->scene_path);
      const auto mesh = mesh::build_mesh(scene);
      write_file_atomically(options->output_path, output::patch_table_csv(mesh));
    };
  });
}

}  // namespace urbanray::cli
