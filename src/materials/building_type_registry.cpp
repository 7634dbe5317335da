#include "materials/building_type_registry.h"

#include <algorithm>
#include <limits>
#include <system_error>

#include "core/check.h"
#include "core/input_error.h"
#include "core/resource_path.h"
#include "materials/material_database.h"

namespace urbanray::materials {
namespace {

namespace fs = std::filesystem;

// The type folders of one building_types/ root, sorted by name (directory order is the file
// system's and differs between machines). Files beside the folders (a README) and hidden
// folders (".git") are not types.
std::vector<fs::path> type_folders(const fs::path& root) {
  std::vector<fs::path> folders;
  std::error_code error;
  if (!fs::is_directory(root, error)) return folders;
  for (const fs::directory_entry& entry : fs::directory_iterator(root, error)) {
    std::error_code entry_error;
    if (!entry.is_directory(entry_error)) continue;
    if (entry.path().filename().string().starts_with(".")) continue;
    folders.push_back(entry.path());
  }
  if (error) {
    throw InputError(FileLocation{root.string()},
                     "cannot list the building types folder: " + error.message());
  }
  std::sort(folders.begin(), folders.end());
  return folders;
}

}  // namespace

const BuildingTypeRegistry& BuildingTypeRegistry::standard() {
  // A function-local static: initialised once, thread-safe (C++11 [stmt.dcl]/4). A throw
  // leaves it uninitialised, so the next call reports the same error again.
  static const BuildingTypeRegistry registry = [] {
    std::vector<fs::path> roots;
    for (const fs::path& directory : resource_search_path()) {
      roots.push_back(directory / "building_types");
    }
    return scan(roots, MaterialDatabase::standard());
  }();
  return registry;
}

BuildingTypeRegistry BuildingTypeRegistry::scan(const std::vector<fs::path>& type_roots,
                                                const MaterialDatabase& materials) {
  BuildingTypeRegistry registry;
  for (const fs::path& root : type_roots) {
    for (const fs::path& folder : type_folders(root)) {
      const std::string name = folder.filename().string();
      // An earlier root on the search path hides the same name further on.
      const bool hidden = std::any_of(registry.types_.begin(), registry.types_.end(),
                                      [&](const BuildingType& type) { return type.name == name; });
      if (hidden) continue;
      registry.types_.push_back(read_building_type(folder, materials));
    }
  }
  UR_CHECK(registry.types_.size() <= std::numeric_limits<std::uint16_t>::max(),
           "building type ids fit BuildingTypeId");
  std::sort(registry.types_.begin(), registry.types_.end(),
            [](const BuildingType& a, const BuildingType& b) { return a.name < b.name; });
  return registry;
}

const BuildingType& BuildingTypeRegistry::type(BuildingTypeId id) const {
  UR_CHECK_LT(id.index, types_.size(), "building type id from this registry");
  return types_[id.index];
}

std::optional<BuildingTypeId> BuildingTypeRegistry::find(std::string_view name) const {
  const auto found = std::lower_bound(
      types_.begin(), types_.end(), name,
      [](const BuildingType& type, std::string_view key) { return type.name < key; });
  if (found == types_.end() || found->name != name) return std::nullopt;
  return BuildingTypeId{static_cast<std::uint16_t>(found - types_.begin())};
}

std::string BuildingTypeRegistry::names_joined() const {
  std::string text;
  for (const BuildingType& type : types_) {
    if (!text.empty()) text += ", ";
    text += type.name;
  }
  return text;
}

BuildingTypeId BuildingTypeRegistry::require(std::string_view name, const FileLocation& where,
                                             std::string_view label) const {
  if (const auto id = find(name)) return *id;
  throw InputError(where, std::string(label) + ": unknown building type '" + std::string(name) +
                              "'; known: " + (types_.empty() ? "none" : names_joined()));
}

}  // namespace urbanray::materials
