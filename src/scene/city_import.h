// `urbanray import cityjson|citygml|obj|raster`: a scene file for a city model or a set of
// rasters, ready to edit: it refers to the data (by a path relative to the scene file, so
// nothing is copied), and writes out what urbanray would otherwise choose silently - the site
// taken from the data's CRS, the ground around the buildings, default settings, one clear-sky
// summer day.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "scene/city_description.h"

namespace urbanray::scene {

// The scene text for the model, to be written at `scene_path`. Throws InputError when the
// model is not of `format` or does not load.
std::string import_city_as_scene_xml(const std::filesystem::path& model, CityModelFormat format,
                                     const std::filesystem::path& scene_path,
                                     char obj_up_axis = 'z');

struct RasterImportFiles {
  std::filesystem::path dsm, dem;
  std::optional<std::filesystem::path> landcover, cdsm;
};

// The scene text for the rasters, to be written at `scene_path`.
std::string import_rasters_as_scene_xml(const RasterImportFiles& files,
                                        const std::filesystem::path& scene_path);

}  // namespace urbanray::scene
