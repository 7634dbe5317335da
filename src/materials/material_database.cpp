#include "materials/material_database.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <system_error>

#include "core/check.h"
#include "core/input_error.h"
#include "core/resource_path.h"
#include "materials/material_file.h"

namespace urbanray::materials {
namespace {

// Materials urbanray's own code names (MaterialCatalog's defaults, ground_construction's
// soil), so every standard database must define them.
struct RequiredMaterial {
  std::string_view name;
  std::string_view use;
};
constexpr std::array<RequiredMaterial, 5> kRequiredMaterials = {{
    {"asphalt", "the default ground material"},
    {"concrete", "the default surface material"},
    {"red_brick", "the default wall material"},
    {"soil", "the soil beneath ground materials"},
    {"tar_paper", "the default roof material"},
}};

std::string files_joined(const std::vector<std::filesystem::path>& files) {
  std::string text;
  for (const auto& file : files) {
    if (!text.empty()) text += ", ";
    text += file.string();
  }
  return text;
}

}  // namespace

MaterialDatabase MaterialDatabase::read(const std::vector<std::filesystem::path>& files) {
  std::vector<Material> all;
  for (const auto& file : files) {
    std::vector<Material> materials = read_material_file(file);
    all.insert(all.end(), std::make_move_iterator(materials.begin()),
               std::make_move_iterator(materials.end()));
  }
  // Ids follow the names' order, so that lists in messages are predictable. The sort is
  // stable: of two equal names the one read first (earlier file, earlier line) stays first.
  std::stable_sort(all.begin(), all.end(),
                   [](const Material& a, const Material& b) { return a.name < b.name; });
  for (std::size_t i = 1; i < all.size(); ++i) {
    if (all[i].name == all[i - 1].name) {
      throw InputError(all[i].where, "<material name=\"" + all[i].name +
                                         "\">: duplicate material name (first defined at " +
                                         all[i - 1].where.to_string() +
                                         "); a name may be defined once on the resource path");
    }
  }
  // MaterialId holds 16 bits.
  constexpr std::size_t kMaxMaterials = std::numeric_limits<std::uint16_t>::max();
  if (all.size() > kMaxMaterials) {
    throw InputError(all.back().where, "too many materials (" + std::to_string(all.size()) +
                                           "); at most " + std::to_string(kMaxMaterials));
  }
  MaterialDatabase database;
  database.materials_ = std::move(all);
  return database;
}

std::vector<std::filesystem::path> MaterialDatabase::standard_files() {
  std::vector<std::filesystem::path> files;
  for (const auto& directory : resource_search_path()) {
    const std::filesystem::path file = directory / "materials.xml";
    std::error_code error;
    if (std::filesystem::is_regular_file(file, error)) files.push_back(file);
  }
  return files;
}

const MaterialDatabase& MaterialDatabase::standard() {
  static const MaterialDatabase database = [] {
    const std::vector<std::filesystem::path> files = standard_files();
    if (files.empty()) {
      std::string directories;
      for (const auto& directory : resource_search_path()) {
        if (!directories.empty()) directories += ", ";
        directories += directory.string();
      }
      throw InputError("no materials.xml on the resource search path (" + directories + "); set " +
                       kResourceDirVariable + " to the folder of urbanray's shipped resources");
    }
    MaterialDatabase read_database = read(files);
    for (const RequiredMaterial& required : kRequiredMaterials) {
      if (!read_database.find(required.name)) {
        throw InputError("the material database (" + files_joined(files) + ") lacks '" +
                         std::string(required.name) + "', " + std::string(required.use));
      }
    }
    return read_database;
  }();
  return database;
}

std::optional<MaterialId> MaterialDatabase::find(std::string_view name) const {
  const auto it = std::lower_bound(
      materials_.begin(), materials_.end(), name,
      [](const Material& material, std::string_view key) { return material.name < key; });
  if (it == materials_.end() || it->name != name) return std::nullopt;
  return MaterialId{static_cast<std::uint16_t>(it - materials_.begin())};
}

const Material& MaterialDatabase::material(MaterialId id) const {
  UR_CHECK_LT(id.index, materials_.size(), "material id within the database");
  return materials_[id.index];
}

std::string MaterialDatabase::names_joined() const {
  std::string joined;
  for (const Material& material : materials_) {
    if (!joined.empty()) joined += ", ";
    joined += material.name;
  }
  return joined;
}

MaterialId MaterialDatabase::require(std::string_view name, const FileLocation& where,
                                     std::string_view label) const {
  if (const auto id = find(name)) return *id;
  throw InputError(where, std::string(label) + ": unknown material '" + std::string(name) +
                              "'; known: " + names_joined());
}

}  // namespace urbanray::materials
