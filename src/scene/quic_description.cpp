#include "scene/quic_description.h"

#include <algorithm>
#include <limits>
#include <map>
#include <type_traits>

#include "core/input_error.h"
#include "core/number_format.h"
#include "materials/material_catalog.h"
#include "scene/building_builder.h"
#include "scene/city_buildings.h"
#include "scene/referenced_file.h"

namespace urbanray::scene {
namespace {

// A value of the QUIC file, located at the building's "!Start Building N" line.
template <typename T>
Located<T> quic_value(T value, const FileLocation& where, const std::string& label) {
  Located<T> located;
  located.value = value;
  if constexpr (std::is_same_v<T, std::string>) {
    located.text = value;
  } else if constexpr (std::is_same_v<T, Vec2>) {
    located.text = format_number(value.x) + "," + format_number(value.y);
  } else {
    located.text = format_number(static_cast<double>(value));
  }
  located.where = where;
  located.label = label;
  return located;
}

BuildingDescription building_description(const QuicBuilding& quic) {
  const std::string label = "QUIC building " + std::to_string(quic.id);
  BuildingDescription building;
  building.where = quic.where;
  building.label = label;
  building.id = quic_value<std::int64_t>(quic.id, quic.where, label);
  building.height_m = quic_value(quic.height_m, quic.where, label);
  building.base_height_m = quic_value(quic.base_height_m, quic.where, label);
  if (quic.geometry == QuicGeometry::polygon) {
    PointListDescription<Vec2> footprint;
    footprint.where = quic.nodes_where;
    footprint.label = label;
    for (const Vec2& node : quic.nodes_m) {
      footprint.points.push_back(quic_value(node, quic.nodes_where, label));
    }
    building.footprint = std::move(footprint);
  } else {
    // Elliptical buildings (geometry 2) are read as their bounding box.
    const Vec2 corner = quic_box_corner(quic);
    building.x_m = quic_value(corner.x, quic.where, label);
    building.y_m = quic_value(corner.y, quic.where, label);
    building.length_m = quic_value(quic.length_m, quic.where, label);
    building.width_m = quic_value(quic.width_m, quic.where, label);
    building.rotation_deg = quic_value(quic.rotation_deg, quic.where, label);
  }
  return building;
}

template <typename T>
Located<T> project_value(T value, const std::string& path, const std::string& label) {
  return quic_value(value, FileLocation{path, 1, 1}, label);
}

// The ground of a project's buildings: their bounding box and a margin of the tallest top.
struct QuicGroundExtent {
  double x0_m = 0, y0_m = 0, x1_m = 0, y1_m = 0;
};

std::optional<QuicGroundExtent> quic_ground_extent(const std::vector<Building>& buildings) {
  if (buildings.empty()) return std::nullopt;
  const Ground ground = ground_around(buildings, FileLocation{});
  return QuicGroundExtent{ground.x0_m, ground.y0_m, ground.x1_m, ground.y1_m};
}

}  // namespace

std::vector<BuildingDescription> quic_building_descriptions(const QuicBuildingsFile& file) {
  std::vector<BuildingDescription> buildings;
  buildings.reserve(file.buildings.size());
  for (const QuicBuilding& quic : file.buildings) buildings.push_back(building_description(quic));
  return buildings;
}

std::optional<std::string> quic_canopy_warning(const QuicBuildingsFile& file) {
  if (file.canopies_skipped == 0) return std::nullopt;
  return file.path + ": skipped " + std::to_string(file.canopies_skipped) +
         " canopy building(s) (Building Type 2, vegetation): urbanray models solid buildings only";
}

void append_quic_buildings(SceneDescription& description, std::vector<std::string>& warnings) {
  if (!description.buildings || !description.buildings->quic) return;
  const Located<std::string>& quic = *description.buildings->quic;
  if (quic.value.empty()) {
    throw InputError(quic.where, quic.label + ": quic must name a QU_buildings.inp file");
  }
  const std::filesystem::path resolved =
      referenced_file(description.path, quic, "QUIC buildings file");
  const QuicBuildingsFile file = read_quic_buildings(resolved);
  for (BuildingDescription& building : quic_building_descriptions(file)) {
    description.buildings->buildings.push_back(std::move(building));
  }
  if (const std::optional<std::string> warning = quic_canopy_warning(file)) {
    warnings.push_back(*warning);
  }
}

SceneDescription quic_project_description(const QuicBuildingsFile& file, const std::string& name) {
  SceneDescription scene;
  scene.path = file.path;
  scene.where = FileLocation{file.path, 1, 1};
  const std::string label = "QUIC project " + file.path;
  scene.version = project_value<std::string>("1", file.path, label);
  scene.name = project_value(name, file.path, label);

  // The buildings, checked as the scene builder will (ids unique as QUIC numbers).
  std::map<int, FileLocation> by_id;
  std::vector<Building> built;
  BuildingsDescription buildings;
  buildings.where = scene.where;
  for (BuildingDescription& building : quic_building_descriptions(file)) {
    const int id = static_cast<int>(building.id.value);
    if (const auto [it, inserted] = by_id.emplace(id, building.where); !inserted) {
      throw InputError(building.where, building.label +
                                           ": duplicate building number (first defined at " +
                                           it->second.to_string() + ")");
    }
    built.push_back(build_building(building));
    buildings.buildings.push_back(std::move(building));
  }
  if (const std::optional<QuicGroundExtent> extent = quic_ground_extent(built)) {
    const std::string ground_label = label + " (its ground)";
    GroundDescription ground;
    ground.where = scene.where;
    ground.x0_m = project_value(extent->x0_m, file.path, ground_label);
    ground.y0_m = project_value(extent->y0_m, file.path, ground_label);
    ground.x1_m = project_value(extent->x1_m, file.path, ground_label);
    ground.y1_m = project_value(extent->y1_m, file.path, ground_label);
    scene.ground = std::move(ground);
  }
  scene.buildings = std::move(buildings);
  return scene;
}

}  // namespace urbanray::scene
