// `urbanray import quic QU_buildings.inp -o scene.xml`: a QUIC project's buildings as a
// version-1 scene.
#include <memory>
#include <string>

#include "apps/urbanray/command.h"
#include "apps/urbanray/output_path.h"
#include "core/atomic_file.h"
#include "scene/quic_import.h"

namespace urbanray::cli {

void add_import_command(CLI::App& app, CommandAction& action) {
  auto* import = app.add_subcommand("import", "Convert other formats into a urbanray scene");
  import->require_subcommand(1);

  struct Options {
    std::string quic_path;
    std::string output_path;
  };
  auto options = std::make_shared<Options>();
  auto* quic = import->add_subcommand(
      "quic", "Read a QUIC QU_buildings.inp (QUIC 5.92, 6.01, 6.1) and write a scene XML");
  quic->add_option("qu_buildings", options->quic_path, "QU_buildings.inp")->required();
  quic->add_option("-o,--output", options->output_path, "Scene XML to write")->required();
  quic->callback([options, &action] {
    action = [options] {
      require_writable_file_location(options->output_path);
      write_file_atomically(options->output_path,
                            scene::import_quic_as_scene_xml(options->quic_path));
    };
  });
}

}  // namespace urbanray::cli
