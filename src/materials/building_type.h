// Building types (the thesis' building genres, section 3.2.1): a folder
// <root>/building_types/<Name>/ with base.png (wall skin, tiled in metres), window.png (window
// skin, stretched over each window), window_map.png (colour-coded window materials) and
// type.xml (the wall properties of the thesis' Table 3.1 and the materials). PPM images
// (base.ppm, ...) are accepted where no PNG of that name exists. docs/building-types.md.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/file_location.h"
#include "core/vec.h"
#include "materials/image.h"
#include "materials/material_catalog.h"

namespace urbanray::materials {

class MaterialDatabase;

// Index into BuildingTypeRegistry::types(); stable for one registry.
struct BuildingTypeId {
  std::uint16_t index = 0;
  constexpr bool operator==(const BuildingTypeId&) const = default;
};

// The thesis' Table 3.1, per building type. window_fraction + edge_gap_fraction = 1.
struct WallProperties {
  double window_width_m = 0.0;
  double window_height_m = 0.0;
  double window_gap_m = 0.0;  // between neighbouring windows of a floor
  double floor_height_m = 0.0;
  double window_fraction = 0.0;    // share of the face width given to the row of windows
  double edge_gap_fraction = 0.0;  // share left at the two ends of the face together
};

// window_map.png's colours -> materials (type.xml's <window_map>). Every texel's colour is in
// the table (checked when the type is read), so material_at never fails.
struct WindowMap {
  Image colours;
  std::vector<std::pair<Rgb8, MaterialId>> table;

  // The material at window texture coordinates (s, t) in [0, 1]^2 (s along u, t up), by
  // nearest texel.
  MaterialId material_at(Vec2 window_st) const;
};

struct BuildingType {
  std::string name;  // the folder's name
  std::filesystem::path folder;
  FileLocation where;  // type.xml's root element
  WallProperties wall;
  MaterialId base_material;    // the wall between and around windows
  MaterialId window_material;  // the window's main material (e.g. for reports)
  MaterialId roof_material;
  Image base_texture;
  Image window_texture;
  WindowMap window_map;
  // One tile of base_texture covers base_tile_m.x by base_tile_m.y metres of wall.
  Vec2 base_tile_m{1.0, 1.0};
};

// Reads the building type in `folder` (<root>/building_types/<Name>/): type.xml, checked
// against docs/building-types.md, and its three images, every window-map texel checked
// against the colour table. The type's name is the folder's name. Throws InputError naming
// file:line:column (type.xml) or the image file.
BuildingType read_building_type(const std::filesystem::path& folder,
                                const MaterialDatabase& materials);

}  // namespace urbanray::materials
