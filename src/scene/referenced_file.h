// Files a scene file names - its weather, QUIC buildings, city models, rasters - resolved
// against the scene file's folder, and checked to be there, in one way for all of them.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "core/xml_value.h"

namespace urbanray::scene {

// The file `name` names, relative to the folder of the scene file `scene_path`. InputError at
// the name, "<label>: <what> not found: <path>", when no regular file is there.
std::filesystem::path referenced_file(const std::string& scene_path,
                                      const XmlValue<std::string>& name, std::string_view what);

}  // namespace urbanray::scene
