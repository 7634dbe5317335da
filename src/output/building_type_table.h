// What `urbanray types` prints: the building types of a registry with the wall properties of
// the thesis' Table 3.1 and their materials, as an aligned table (with the folders searched)
// or as JSON (a list of objects with keys name, window_width_m, window_height_m, window_gap_m,
// floor_height_m, window_fraction, edge_gap_fraction, base_material, window_material,
// roof_material, folder).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "materials/building_type_registry.h"
#include "materials/material_database.h"

namespace urbanray::output {

std::string building_types_json(const materials::BuildingTypeRegistry& registry,
                                const materials::MaterialDatabase& database);

// One row a type, columns padded to their widest cell, then a line naming the folders whose
// building_types/ were searched.
std::string building_types_table(const materials::BuildingTypeRegistry& registry,
                                 const materials::MaterialDatabase& database,
                                 const std::vector<std::filesystem::path>& searched);

}  // namespace urbanray::output
