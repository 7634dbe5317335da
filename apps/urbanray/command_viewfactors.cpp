// `urbanray viewfactors scene.xml --out DIR`: sky view factors and sparse patch-to-patch view
// factors by ray-traced sampling, written as DIR/patches.csv (the columns of `urbanray
// patches` plus sky_view_factor,sky_view_factor_stderr) and DIR/viewfactors.csv
// (from_patch,to_patch,F,F_stderr). The sample counts are CLI options until the scene's
// <settings> element carries sample_grid_n and rays_per_point.
#include <memory>
#include <optional>
#include <string>

#include "apps/urbanray/backend_option.h"
#include "apps/urbanray/command.h"
#include "apps/urbanray/output_path.h"
#include "core/atomic_file.h"
#include "core/input_error.h"
#include "mesh/element.h"
#include "mesh/mesh.h"
#include "output/viewfactor_tables.h"
#include "rt/ray_tracer_factory.h"
#include "scene/scene_loader.h"
#include "viewfactor/view_factors.h"

namespace urbanray::cli {

void add_viewfactors_command(CLI::App& app, CommandAction& action) {
  struct Options {
    std::string scene_path;
    std::string output_directory;
    std::string backend;
    // When given, these override the scene's <physics>.
    std::optional<int> sample_grid_n;
    std::optional<int> rays_per_point;
  };
  auto options = std::make_shared<Options>();
  auto* command = app.add_subcommand(
      "viewfactors", "Compute sky view factors and patch-to-patch view factors of a scene");
  command->add_option("scene", options->scene_path, "Scene file (XML, version 1)")->required();
  command
      ->add_option("--out", options->output_directory, "Folder for patches.csv and viewfactors.csv")
      ->required();
  command
      ->add_option("--sample-grid", options->sample_grid_n,
                   "Sample points per patch: an N x N stratified grid (default: the scene's "
                   "<physics sample_grid_n>, 4)")
      ->check(CLI::Range(1, 64));
  command
      ->add_option("--rays-per-point", options->rays_per_point,
                   "Cosine-weighted hemisphere rays per sample point (default: the scene's "
                   "<physics rays_per_point>, 64)")
      ->check(CLI::Range(1, 1 << 20));
  add_backend_option(*command, options->backend);
  command->callback([options, &action] {
    action = [options] {
      const auto scene = scene::load_scene(options->scene_path);
      const auto mesh = mesh::build_mesh(scene);
      const auto elements = mesh::one_element_per_patch(mesh);
      const auto tracer = rt::make_ray_tracer(options->backend, mesh);
      PhysicsSettings physics = scene.physics;
      if (options->sample_grid_n) physics.sample_grid_n = *options->sample_grid_n;
      if (options->rays_per_point) physics.rays_per_point = *options->rays_per_point;
      const viewfactor::ViewFactorSettings settings = viewfactor::view_factor_settings(physics);
      const auto view_factors =
          viewfactor::compute_view_factors(mesh, elements, *tracer, settings, scene.settings.seed);
      // Everything that can fail on the input has run: only now touch the output folder.
      prepare_output_directory(options->output_directory);
      const std::filesystem::path out = options->output_directory;
      write_file_atomically(out / "patches.csv",
                            output::viewfactor_patch_table_csv(mesh, elements, view_factors));
      write_file_atomically(out / "viewfactors.csv",
                            output::viewfactor_pairs_csv(mesh, elements, view_factors));
    };
  });
}

}  // namespace urbanray::cli
