#include "scene/city_model.h"

#include "core/enum_names.h"

namespace urbanray::scene {
namespace {

std::string named(const std::vector<std::string>& ids, std::size_t count) {
  std::string text;
  for (const std::string& id : ids) text += (text.empty() ? "" : ", ") + id;
  if (count > ids.size()) text += ", ...";
  return text;
}

}  // namespace

namespace {
constexpr EnumName<GroundCoverType> kGroundCoverNames[] = {
    {GroundCoverType::road, "Road"},
    {GroundCoverType::railway, "Railway"},
    {GroundCoverType::transport_square, "TransportSquare"},
    {GroundCoverType::land_use, "LandUse"},
    {GroundCoverType::plant_cover, "PlantCover"},
    {GroundCoverType::water_body, "WaterBody"},
};
}  // namespace

std::string_view ground_cover_type_name(GroundCoverType type) {
  return name_of(kGroundCoverNames, type);
}

std::optional<GroundCoverType> ground_cover_type(std::string_view name) {
  return value_named(kGroundCoverNames, name);
}

std::vector<std::string> ground_cover_type_names() { return names_of(kGroundCoverNames); }

std::vector<std::string> not_imported_warnings(const std::string& path,
                                               const std::map<std::string, std::size_t>& counts) {
  if (counts.empty()) return {};
  std::string list;
  for (const auto& [type, count] : counts) {
    list += (list.empty() ? "" : ", ") + std::to_string(count) + " " + type;
  }
  return {path +
          ": city objects urbanray does not import (it reads Building, BuildingPart, TINRelief, "
          "Road, Railway, TransportSquare, LandUse, PlantCover and WaterBody): " +
          list};
}

std::vector<std::string> repair_warnings(const CityModel& model) {
  const CityRepairs& r = model.repairs;
  std::vector<std::string> warnings;
  auto add = [&](std::size_t count, const std::string& what, const std::vector<std::string>& ids) {
    if (count == 0) return;
    std::string line = model.path + ": " + std::to_string(count) + " " + what;
    if (!ids.empty()) line += " (in " + named(ids, count) + ")";
    warnings.push_back(std::move(line));
  };
  add(r.degenerate_polygons, "polygon(s) without area dropped", r.degenerate_ids);
  add(r.triangulated_polygons, "polygon(s) farther than 2 cm off their plane cut into triangles",
      r.triangulated_ids);
  add(r.repaired_polygons, "self-touching or self-crossing polygon(s) made valid", r.repaired_ids);
  add(r.reversed_solids, "solid(s) whose polygons faced inwards turned outwards", r.reversed_ids);
  add(r.skipped_objects,
      model.lod.empty() ? "building(s) without usable geometry left out"
                        : "building(s) without usable LoD " + model.lod + " geometry left out",
      r.skipped_ids);
  return warnings;
}

}  // namespace urbanray::scene
