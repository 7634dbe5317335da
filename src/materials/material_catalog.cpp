#include "materials/material_catalog.h"

#include <algorithm>
#include <array>

#include "core/check.h"

namespace urbanray::materials {
namespace {

// Sorted, so that error messages list them in a predictable order.
constexpr std::array<std::string_view, 14> kNames = {
    "asphalt", "black",  "clay_tile", "concrete", "glass",      "granite",   "grass",
    "gravel",  "metal_roof", "red_brick", "soil", "tar_paper", "white", "wood",
};

MaterialId id_of(std::string_view name) {
  const auto it = std::find(kNames.begin(), kNames.end(), name);
  UR_CHECK(it != kNames.end(), "default material is in the catalog");
  return MaterialId{static_cast<std::uint16_t>(it - kNames.begin())};
}

}  // namespace

const MaterialCatalog& MaterialCatalog::builtin() {
  static const MaterialCatalog catalog;
  return catalog;
}

std::optional<MaterialId> MaterialCatalog::find(std::string_view name) const {
  const auto it = std::find(kNames.begin(), kNames.end(), name);
  if (it == kNames.end()) return std::nullopt;
  return MaterialId{static_cast<std::uint16_t>(it - kNames.begin())};
}

std::string_view MaterialCatalog::name(MaterialId id) const {
  UR_CHECK(id.index < kNames.size(), "material id within the catalog");
  return kNames[id.index];
}

std::span<const std::string_view> MaterialCatalog::names() const { return kNames; }

std::string MaterialCatalog::names_joined() const {
  std::string joined;
  for (const auto name : kNames) {
    if (!joined.empty()) joined += ", ";
    joined += name;
  }
  return joined;
}

MaterialId MaterialCatalog::default_wall() const { return id_of("red_brick"); }
MaterialId MaterialCatalog::default_roof() const { return id_of("tar_paper"); }
MaterialId MaterialCatalog::default_ground() const { return id_of("asphalt"); }
MaterialId MaterialCatalog::default_surface() const { return id_of("concrete"); }

}  // namespace urbanray::materials
