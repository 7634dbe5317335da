#include "materials/surface_textures.h"

#include <algorithm>
#include <system_error>

#include "core/input_error.h"
#include "core/resource_path.h"

namespace urbanray::materials {
namespace fs = std::filesystem;

const SurfaceTextures& SurfaceTextures::standard() {
  // A function-local static: initialised once, thread-safe (C++11 [stmt.dcl]/4).
  static const SurfaceTextures textures = [] {
    std::vector<fs::path> roots;
    for (const fs::path& directory : resource_search_path())
      roots.push_back(directory / "surface_textures");
    return scan(roots, MaterialCatalog::builtin());
  }();
  return textures;
}

SurfaceTextures SurfaceTextures::scan(const std::vector<fs::path>& roots,
                                      const MaterialCatalog& catalog) {
  SurfaceTextures textures;
  textures.by_material_.resize(catalog.names().size());
  for (const fs::path& root : roots) {
    std::error_code error;
    if (!fs::is_directory(root, error)) continue;
    // Sorted, so that which file an error names does not depend on the directory order.
    std::vector<fs::path> files;
    for (const fs::directory_entry& entry : fs::directory_iterator(root)) {
      const std::string extension = entry.path().extension().string();
      if (entry.is_regular_file() && (extension == ".png" || extension == ".ppm"))
        files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& file : files) {
      const std::string name = file.stem().string();
      const auto material = catalog.find(name);
      if (!material) {
        throw InputError(file.string() + ": a surface texture is named after its material, and " +
                         name + " is no material; known: " + catalog.names_joined());
      }
      Image& slot = textures.by_material_[material->index];
      if (slot.empty()) slot = Image::read(file);  // an earlier root hides later ones
    }
  }
  return textures;
}

const Image* SurfaceTextures::texture_of(MaterialId material) const {
  if (material.index >= by_material_.size() || by_material_[material.index].empty()) return nullptr;
  return &by_material_[material.index];
}

std::size_t SurfaceTextures::size() const {
  return static_cast<std::size_t>(std::count_if(by_material_.begin(), by_material_.end(),
                                                [](const Image& i) { return !i.empty(); }));
}

}  // namespace urbanray::materials
