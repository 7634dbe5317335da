#include "output/building_type_table.h"

#include <algorithm>
#include <array>
#include <nlohmann/json.hpp>

#include "core/number_format.h"

namespace urbanray::output {

std::string building_types_json(const materials::BuildingTypeRegistry& registry,
                                const materials::MaterialDatabase& database) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const materials::BuildingType& type : registry.types()) {
    nlohmann::ordered_json entry;
    entry["name"] = type.name;
    entry["window_width_m"] = type.wall.window_width_m;
    entry["window_height_m"] = type.wall.window_height_m;
    entry["window_gap_m"] = type.wall.window_gap_m;
    entry["floor_height_m"] = type.wall.floor_height_m;
    entry["window_fraction"] = type.wall.window_fraction;
    entry["edge_gap_fraction"] = type.wall.edge_gap_fraction;
    entry["base_material"] = database.material(type.base_material).name;
    entry["window_material"] = database.material(type.window_material).name;
    entry["roof_material"] = database.material(type.roof_material).name;
    entry["folder"] = type.folder.string();
    list.push_back(std::move(entry));
  }
  return list.dump(2) + "\n";
}

std::string building_types_table(const materials::BuildingTypeRegistry& registry,
                                 const materials::MaterialDatabase& database,
                                 const std::vector<std::filesystem::path>& searched) {
  constexpr std::size_t kColumns = 11;
  using Row = std::array<std::string, kColumns>;
  std::vector<Row> rows;
  rows.push_back(Row{"name", "window_width_m", "window_height_m", "window_gap_m", "floor_height_m",
                     "window_fraction", "edge_gap_fraction", "base_material", "window_material",
                     "roof_material", "folder"});
  for (const materials::BuildingType& type : registry.types()) {
    rows.push_back(
        Row{type.name, format_number(type.wall.window_width_m),
            format_number(type.wall.window_height_m), format_number(type.wall.window_gap_m),
            format_number(type.wall.floor_height_m), format_number(type.wall.window_fraction),
            format_number(type.wall.edge_gap_fraction), database.material(type.base_material).name,
            database.material(type.window_material).name,
            database.material(type.roof_material).name, type.folder.string()});
  }
  std::array<std::size_t, kColumns> widths{};
  for (const Row& row : rows) {
    for (std::size_t c = 0; c < kColumns; ++c) widths[c] = std::max(widths[c], row[c].size());
  }
  std::string text;
  for (const Row& row : rows) {
    for (std::size_t c = 0; c < kColumns; ++c) {
      text += row[c];
      if (c + 1 < kColumns) text += std::string(widths[c] - row[c].size() + 2, ' ');
    }
    text += "\n";
  }
  text += std::to_string(registry.size()) + " building type" + (registry.size() == 1 ? "" : "s") +
          " found in the building_types/ folders of:";
  for (const auto& directory : searched) text += " " + directory.string();
  return text + "\n";
}

}  // namespace urbanray::output
