#include "materials/material_catalog.h"

#include "core/check.h"
#include "materials/material_database.h"

namespace urbanray::materials {
namespace {

const MaterialDatabase& database() { return MaterialDatabase::standard(); }

MaterialId id_of(std::string_view name) {
  const auto id = database().find(name);
  // MaterialDatabase::standard() has checked that it defines every default.
  UR_CHECK(id.has_value(), "default material is in the database");
  return *id;
}

}  // namespace

const MaterialCatalog& MaterialCatalog::builtin() {
  static const MaterialCatalog catalog = [] {
    MaterialCatalog built;
    for (const Material& material : database().materials()) built.names_.push_back(material.name);
    built.default_wall_ = id_of("red_brick");
    built.default_roof_ = id_of("tar_paper");
    built.default_ground_ = id_of("asphalt");
    built.default_surface_ = id_of("concrete");
    return built;
  }();
  return catalog;
}

std::optional<MaterialId> MaterialCatalog::find(std::string_view name) const {
  return database().find(name);
}

std::string_view MaterialCatalog::name(MaterialId id) const {
  UR_CHECK_LT(id.index, names_.size(), "material id within the catalog");
  return names_[id.index];
}

std::span<const std::string_view> MaterialCatalog::names() const { return names_; }

std::string MaterialCatalog::names_joined() const { return database().names_joined(); }

MaterialId MaterialCatalog::default_wall() const { return default_wall_; }
MaterialId MaterialCatalog::default_roof() const { return default_roof_; }
MaterialId MaterialCatalog::default_ground() const { return default_ground_; }
MaterialId MaterialCatalog::default_surface() const { return default_surface_; }

}  // namespace urbanray::materials
