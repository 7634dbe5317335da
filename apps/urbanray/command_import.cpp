// `urbanray import quic QU_buildings.inp -o scene.xml`: a QUIC project's buildings as a
// version-1 scene; `urbanray import cityjson|citygml|obj MODEL -o scene.xml` and
// `urbanray import raster DSM --dem DEM -o scene.xml`: scenes that refer to the data.
#include <memory>
#include <string>

#include "apps/urbanray/command.h"
#include "apps/urbanray/output_path.h"
#include "core/atomic_file.h"
#include "scene/city_import.h"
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

  // City models: a scene that refers to the model (scene/city_import.h).
  struct CityOptions {
    std::string model_path;
    std::string output_path;
    std::string up = "z";
  };
  const auto add_city = [&](const char* name, const char* what, scene::CityModelFormat format) {
    auto city_options = std::make_shared<CityOptions>();
    auto* command = import->add_subcommand(name, what);
    command->add_option("model", city_options->model_path, "The model file")->required();
    command->add_option("-o,--output", city_options->output_path, "Scene XML to write")->required();
    if (format == scene::CityModelFormat::obj) {
      command->add_option("--up", city_options->up, "The axis that points up in the file")
          ->check(CLI::IsMember({"z", "y"}));
    }
    command->callback([city_options, format, &action] {
      action = [city_options, format] {
        require_writable_file_location(city_options->output_path);
        write_file_atomically(
            city_options->output_path,
            scene::import_city_as_scene_xml(city_options->model_path, format,
                                            city_options->output_path, city_options->up.front()));
      };
    });
  };
  add_city("cityjson",
           "Write a scene XML for a CityJSON model (1.0, 1.1, 2.0, CityJSONSeq, zipped)",
           scene::CityModelFormat::city_json);
  add_city("citygml", "Write a scene XML for a CityGML model (1.0, 2.0)",
           scene::CityModelFormat::city_gml);
  add_city("obj", "Write a scene XML for an OBJ model (objects or groups as buildings)",
           scene::CityModelFormat::obj);

  // Rasters: DSM and DEM, optionally land cover and canopy.
  struct RasterOptions {
    std::string dsm, dem, landcover, cdsm, output_path;
  };
  auto raster_options = std::make_shared<RasterOptions>();
  auto* raster = import->add_subcommand(
      "raster",
      "Write a scene XML for GeoTIFF rasters as SOLWEIG has them (DSM, DEM, land cover, CDSM)");
  raster->add_option("dsm", raster_options->dsm, "Surface heights, buildings included (GeoTIFF)")
      ->required();
  raster->add_option("--dem", raster_options->dem, "Ground heights (GeoTIFF)")->required();
  raster->add_option("--landcover", raster_options->landcover, "UMEP land-cover classes (GeoTIFF)");
  raster->add_option("--cdsm", raster_options->cdsm, "Tree canopy heights (GeoTIFF)");
  raster->add_option("-o,--output", raster_options->output_path, "Scene XML to write")->required();
  raster->callback([raster_options, &action] {
    action = [raster_options] {
      require_writable_file_location(raster_options->output_path);
      scene::RasterImportFiles files{raster_options->dsm, raster_options->dem, {}, {}};
      if (!raster_options->landcover.empty()) files.landcover = raster_options->landcover;
      if (!raster_options->cdsm.empty()) files.cdsm = raster_options->cdsm;
      write_file_atomically(raster_options->output_path,
                            scene::import_rasters_as_scene_xml(files, raster_options->output_path));
    };
  });
}

}  // namespace urbanray::cli
