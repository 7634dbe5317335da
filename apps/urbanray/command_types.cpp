#include "apps/urbanray/command_types.h"

#include <iostream>
#include <memory>
#include <string>

#include "core/resource_path.h"
#include "materials/building_type_registry.h"
#include "materials/material_database.h"
#include "output/building_type_table.h"

namespace urbanray::cli {

void add_types_command(CLI::App& app, CommandAction& action) {
  struct Options {
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  auto* command = app.add_subcommand(
      "types", "The building types found (wall properties of the thesis' Table 3.1, materials)");
  command->add_flag("--json", options->json,
                    "JSON list of objects with keys name, window_width_m, window_height_m, "
                    "window_gap_m, floor_height_m, window_fraction, edge_gap_fraction, "
                    "base_material, window_material, roof_material, folder");
  command->callback([options, &action] {
    action = [options] {
      const auto& registry = materials::BuildingTypeRegistry::standard();
      const auto& database = materials::MaterialDatabase::standard();
      std::cout << (options->json
                        ? output::building_types_json(registry, database)
                        : output::building_types_table(registry, database, resource_search_path()));
    };
  });
}

void add_resources_option(CLI::App& app, std::vector<std::string>& directories) {
  app.add_option("--resources", directories,
                 "Also read materials.xml and building_types/ from DIR, before "
                 "URBANRAY_RESOURCE_PATH and the shipped resources (repeatable; give it before "
                 "the command)")
      ->type_name("DIR")
      ->allow_extra_args(false)
      ->check(CLI::ExistingDirectory);
}

void use_resource_directories(const std::vector<std::string>& directories) {
  for (const std::string& directory : directories) add_resource_directory(directory);
}

}  // namespace urbanray::cli
